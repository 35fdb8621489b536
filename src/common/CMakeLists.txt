dyncomic_stage(common SOURCES error.cpp text_location.cpp utf8.cpp version.cpp worker_pool.cpp)
target_compile_definitions(dyncomic_common PRIVATE DYNCOMIC_VERSION="${PROJECT_VERSION}")
