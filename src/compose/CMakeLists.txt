# The compose stage (§5.3, §6): cuts of the snapshot tree, the time bar, row
# wrapping and pages, independent of any drawing library.
dyncomic_stage(compose
  SOURCES
    complexity_cuts.cpp
    cut_ranges.cpp
    cut_selection.cpp
    page_planner.cpp
    panel_width.cpp
    row_wrapping.cpp
    timebar.cpp
  DEPENDS dyncomic::tree dyncomic::page
  HEADER_LIBS nlohmann_json::nlohmann_json)
