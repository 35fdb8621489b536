// The comic-guided time bar (§6.2, Fig. 4 of the paper) as a document: the
// panels of the best-matching comic side by side over a time axis, each
// joined to the stretch of the axis its frames cover. Both `dyncomic
// timebar` (a figure) and `dyncomic comic --timebar` (a layout's page) make
// it here, from the same plan (plan_pages in kTimebar mode).
#pragma once

#include <string>

#include "dyncomic/document/comic_document.h"
#include "dyncomic/document/comic_pages.h"
#include "dyncomic/layout/layout.h"
#include "dyncomic/page/length.h"
#include "dyncomic/page/page_geometry.h"

namespace dyncomic {

// The band under a time bar's panels, points: the links from the panels
// down to the axis (8 mm: steep enough to read which stretch is whose), the
// time ticks below the axis, a point of air, and the tick labels.
inline constexpr double kTimebarLinkHeight = 8 * kPointsPerMillimetre;
inline constexpr double kTimebarTimeTick = 2.5;
inline constexpr double kTimebarLabelGap = 1;
inline constexpr double kTimebarLabelHeight = 9;

// The whole band: what the time bar needs below its row of panels, in place
// of a comic's caption band.
double time_axis_band_height();

// `page` for a time bar `bar_width` points long: its caption band becomes
// the time axis band; with `fit_to_bar`, the page is as wide as the bar
// plus the margins and as high as margins, header, panels, band and footer
// (a strip), else it keeps its size.
PageGeometry timebar_page(PageGeometry page, double bar_width, bool fit_to_bar);

// Margin around the time-bar figure of `dyncomic timebar`, points (3 mm):
// room for the frame strokes and the labels.
inline constexpr double kTimebarMargin = 3 * kPointsPerMillimetre;
// Height of the figure's title line, points.
inline constexpr double kTimebarTitleHeight = 13;

// The bar of a time-bar figure `width` points wide: width − 2 × kTimebarMargin.
double timebar_figure_bar(double width);

// Panels of the time-bar figure are at least this high, points: lower ones
// cannot show a figure (its head would be about 1.5 pt across).
inline constexpr double kMinTimebarPanelHeight = 24;

// The page of the time-bar figure: `width` points wide, kTimebarMargin all
// round, panels `panel_height` high, a title line when `titled`, no header,
// footer or captions. Its bar is width − 2 × kTimebarMargin long. Throws
// RequestError when that bar is shorter than half a panel's height
// ("width") or the panels lower than kMinTimebarPanelHeight ("panel_height").
Layout timebar_figure_layout(double width, double panel_height, bool titled);

// The time bar of `section` (its plan made by plan_pages in kTimebar mode
// on a timebar_page of `layout`'s geometry: one row) on `layout`'s page:
// the panels, their links to the axis, ticks at the panel boundaries (above)
// and at round times of the file's clock (below, labelled), and the
// layout's header and footer. `title` is the PDF title and {title}; with
// `title_line`, it is also drawn across the header band (the figure's own
// title line). One page, no outline.
ComicDocument make_timebar_document(const ComicSection& section, const Layout& layout,
                                    const std::string& title, bool title_line);

}  // namespace dyncomic
