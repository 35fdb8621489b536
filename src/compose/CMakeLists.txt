# Sources of the compose stage (§5.3, §6) are listed here as they land.
dyncomic_stage(compose
  SOURCES placeholder.cpp
  DEPENDS dyncomic::tree)
