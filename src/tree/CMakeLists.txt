# The tree stage: bottom-up merging by combining complexity (§5.2).
dyncomic_stage(tree
  SOURCES
    combining_complexity.cpp
    tree_builder.cpp
    tree_json.cpp
  DEPENDS dyncomic::snapshot
  HEADER_LIBS nlohmann_json::nlohmann_json)
