# The layout stage: page geometry (layouts/*.xml) and looks (templates/*.xml),
# read with pugixml, and where the shipped ones are found.
dyncomic_stage(layout
  SOURCES color.cpp xml_reader.cpp layout.cpp comic_template.cpp resources.cpp data_dirs.cpp
  DEPENDS dyncomic::page
  PRIVATE_LIBS pugixml::pugixml)
# pugixml types appear in layout/xml_reader.h, which the render stage's tests include.
target_link_libraries(dyncomic_layout PUBLIC pugixml::pugixml)
