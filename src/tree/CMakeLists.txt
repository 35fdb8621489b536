# Sources of the tree stage (§5.2) are listed here as they land.
dyncomic_stage(tree
  SOURCES tree_builder.cpp
  DEPENDS dyncomic::snapshot)
