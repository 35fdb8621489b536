# Sources of the layout stage (layouts/*.xml, templates/*.xml) are listed here as they land.
dyncomic_stage(layout
  SOURCES placeholder.cpp
  DEPENDS dyncomic::compose
  PRIVATE_LIBS pugixml::pugixml)
