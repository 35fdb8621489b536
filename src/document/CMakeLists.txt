# The document stage: a motion's tree and page plan made into a finished
# document on a layout's pages (comic pages, captions, the time-bar figure),
# which render/ draws.
dyncomic_stage(document
  SOURCES captions.cpp comic_pages.cpp floor_map.cpp timebar_document.cpp timecode.cpp
  DEPENDS dyncomic::compose dyncomic::layout dyncomic::notes)
