# The layout stage: page geometry (layouts/*.xml) and looks (templates/*.xml),
# read with pugixml, and where the shipped ones are found.
dyncomic_stage(layout
  SOURCES color.cpp xml_reader.cpp layout.cpp comic_template.cpp resources.cpp data_dirs.cpp
  # pugixml types appear in layout/xml_reader.h.
  DEPENDS dyncomic::page pugixml::pugixml)
