dyncomic_stage(common SOURCES error.cpp text_location.cpp)
