# Sources of the snapshot stage (§4, §5.1) are listed here as they land.
dyncomic_stage(snapshot
  SOURCES scene2d.cpp
  DEPENDS dyncomic::motion)
