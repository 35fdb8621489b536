// A catalog as a book (§6.1's motion database browser on paper): an index
// at the front, sections, one block of rows per motion — its heading (title,
// duration, frames), its full-frame comic, its description band — page
// numbers, an outline, and a last page of the motions not included.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "dyncomic/catalog/catalog_motion.h"
#include "dyncomic/document/comic_document.h"
#include "dyncomic/layout/layout.h"

namespace dyncomic {

struct CatalogBookOptions {
  std::string title;  // the PDF title and {title}; "" means kDefaultCatalogTitle
  // Sections: "" none; "folder" (CatalogEntry::folder); else a manifest
  // column (title, description, tags or another), by its value.
  std::string group_by;
  // Order inside a section: "name" (natural order of the shown titles),
  // "duration" (shortest first), or a column's value (natural order); ties
  // keep the order of the entries.
  std::string sort = "name";
  int rows_per_motion = 1;
};

inline constexpr const char* kDefaultCatalogTitle = "Motion catalog";

// The bands of a catalog page, points: a motion's heading line above its
// rows, a section's heading, one line of the index or of "not included".
// Sized for the shipped templates' heading fonts (9-11 pt; text is shrunk
// to fit a band).
inline constexpr double kMotionHeadingHeight = 14;
inline constexpr double kSectionHeadingHeight = 22;
inline constexpr double kIndexLineHeight = 11;

// Where each motion went: its 0-based page, its section, its place in the book.
struct CatalogPlacement {
  int motion = 0;  // index into the motions given
  int page = 0;    // 0-based page of its rows
  int section = -1;
  double y = 0;  // top of its block (the heading) on that page
};

struct CatalogBook {
  ComicDocument document;
  std::vector<std::string> sections;         // their headings, in order
  std::vector<CatalogPlacement> placements;  // in book order
  int index_pages = 0;                       // pages of the index at the front
};

// Throws RequestError ("sort", "group_by", with the value) for a column none
// of `entries` has; so that a typo costs no time, before any motion is read.
void check_catalog_book_options(std::span<const CatalogEntry> entries,
                                const CatalogBookOptions& options);

// The book of `motions` (CatalogMotion::plan on motion_rows_geometry(
// layout.geometry, rows_per_motion)) on `layout`'s pages. Throws
// RequestError ("sort", "group_by") for a column no entry has. With no
// motions the book is its index and the "not included" page. A motion's
// rows drawn beforehand (CatalogMotion::rows_pdf) are placed as a drawing
// (DocumentPage::drawings: the book is then for PDF only), else its panels.
CatalogBook make_catalog_book(std::span<const CatalogMotion> motions,
                              std::span<const CatalogFailure> failures, const Layout& layout,
                              const CatalogBookOptions& options);

// The book's plan as JSON: page (width, height), index_pages, sections and
// motions in book order, each with path, title, frame_count, frame_time,
// page (1-based), section (its heading or null) and panels (first, last,
// node, page rectangle x, y, w, h), and not_included (path, message).
std::string catalog_plan_json(const CatalogBook& book, std::span<const CatalogMotion> motions,
                              std::span<const CatalogFailure> failures);

}  // namespace dyncomic
