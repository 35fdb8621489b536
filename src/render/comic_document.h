// What the renderer draws: pages of placed panels with their pictures and
// caption texts, independent of how they were chosen (compose/) and made
// (snapshot/).
#pragma once

#include <string>
#include <vector>

#include "dyncomic/compose/page_layout.h"
#include "dyncomic/snapshot/scene2d.h"

namespace dyncomic {

struct PanelContent {
  Rect panel;  // page points, y down from the trim page's top-left
  Rect caption;
  Scene2D scene;             // the snapshot picture (§4)
  std::string caption_text;  // already expanded; "\n" breaks lines
};

struct DocumentPage {
  std::vector<PanelContent> panels;
  std::string motion;  // for {motion}: the motion's name
  std::string file;    // for {file}: the motion's file name
};

// An entry of the PDF outline (bookmarks).
struct OutlineEntry {
  std::string label;
  int page = 0;     // 0-based page it leads to
  int parent = -1;  // index of the parent entry; -1 at the top level
};

struct ComicDocument {
  std::string title;                     // PDF title and {title}
  std::string title_origin = "--title";  // named in messages about the title's text
  std::string text_origin;               // named in messages about captions (the motion file)
  std::vector<DocumentPage> pages;
  std::vector<OutlineEntry> outline;  // parents before children
};

}  // namespace dyncomic
