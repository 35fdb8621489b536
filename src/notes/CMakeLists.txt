# The notes stage: caption tracks (WebVTT, SubRip) read into timed notes
# that comic pages show under their panels.
dyncomic_stage(notes
  SOURCES cues.cpp
  DEPENDS dyncomic::common)
