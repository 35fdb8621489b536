#include "dyncomic/render/document_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <cairo-pdf.h>
#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "dyncomic/common/error.h"
#include "dyncomic/common/version.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/comic_pages.h"
#include "dyncomic/document/timebar_document.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/tree/tree_builder.h"

#include "support/example_tree.h"
#include "support/motion_files.h"
#include "support/pdf_inspect.h"
#include "support/shared_data.h"
#include "synthetic_scene.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;
using testing::PdfInfo;

constexpr const char* kJapaneseTitle =
    "\xE6\xAD\xA9\xE3\x81\x84\xE3\x81\xA6\xE6\x89\x8B\xE3\x82\x92\xE6\x8C\xAF\xE3\x82\x8B";  // 歩いて手を振る

std::string render(const ComicDocument& document, const ComicTemplate& look,
                   OutputFormat format = OutputFormat::kPdf, double dpi = 72) {
  RenderOptions options;
  options.format = format;
  options.dpi = dpi;
  return render_document(document, look, options);
}

using testing::rgb;
using testing::squeeze;

bool inside(const Rect& inner, const Rect& outer, double slack) {
  return inner.x >= outer.x - slack && inner.y >= outer.y - slack &&
         inner.x + inner.w <= outer.x + outer.w + slack &&
         inner.y + inner.h <= outer.y + outer.h + slack;
}

// The page count and size, each caption's text, ink in every panel, the
// metadata and the outline: read back by Poppler.
TEST(RenderDocument, PdfReadsBack) {
  const Layout layout = load_layout("a4-storyboard", testing::project_data_dirs());
  const ComicTemplate look = load_template("classic", testing::project_data_dirs());
  const PageLayout plan = testing::synthetic_plan(layout, 23);
  ASSERT_GE(plan.pages.size(), 2u);
  const ComicDocument document = testing::synthetic_document(layout, plan, "Walk test");
  const std::string pdf = render(document, look);
  const PdfInfo info = testing::read_pdf(pdf);
  ASSERT_EQ(info.pages.size(), plan.pages.size());
  EXPECT_EQ(info.title, "Walk test");
  EXPECT_EQ(info.creator, "dyncomic " + std::string(version()));
  ASSERT_FALSE(info.outline.empty());
  EXPECT_EQ(info.outline[0], "Walk test");
  for (std::size_t p = 0; p < plan.pages.size(); ++p) {
    SCOPED_TRACE("page " + std::to_string(p + 1));
    const auto& page = info.pages[p];
    EXPECT_NEAR(page.width, 595.276, 0.01);
    EXPECT_NEAR(page.height, 841.89, 0.01);
    EXPECT_NE(page.text.find("Walk test"), std::string::npos);  // header
    EXPECT_NE(page.text.find("page " + std::to_string(p + 1) + " of " +
                             std::to_string(plan.pages.size())),
              std::string::npos);
    for (const PanelContent& panel : document.pages[p].panels) {
      ASSERT_TRUE(panel.caption);
      EXPECT_NE(squeeze(page.text).find(squeeze(panel.caption->text)), std::string::npos)
          << panel.caption->text;
      const Rect inner{panel.panel.x + 4, panel.panel.y + 4, panel.panel.w - 8, panel.panel.h - 8};
      EXPECT_GT(testing::ink_fraction(pdf, static_cast<int>(p), inner, rgb(look.panel.fill)), 0.02);
    }
  }
}

// A page's panels drawn beforehand as a one-page PDF (on a catalog's
// workers) and placed as a drawing look as the panels drawn in place, the
// page's text stays as it was, and the drawing is checked before it is
// taken from a cache.
TEST(RenderDocument, PanelsDrawnBeforehandLookAsDrawnInPlace) {
  const Layout layout = load_layout("a4-storyboard", testing::project_data_dirs());
  const PageLayout plan = testing::synthetic_plan(layout, 23);
  const ComicDocument in_place = testing::synthetic_document(layout, plan, "Walk test");
  for (const char* name : {"classic", "paper", "blueprint"}) {
    SCOPED_TRACE(name);
    const ComicTemplate look = load_template(name, testing::project_data_dirs());
    ComicDocument drawn = in_place;
    DocumentPage& page = drawn.pages[0];
    double left = 1e9, top = 1e9, right = -1e9, bottom = -1e9;
    for (const PanelContent& panel : page.panels) {
      left = std::min(left, panel.panel.x);
      top = std::min(top, panel.panel.y);
      right = std::max(right, panel.panel.x + panel.panel.w);
      bottom = std::max(bottom, panel.panel.y + panel.panel.h);
    }
    const Rect box{left - 6, top - 6, right - left + 12, bottom - top + 12};
    std::vector<PanelContent> panels = page.panels;
    for (PanelContent& panel : panels) panel.caption.reset();
    const std::string drawing = render_panels_pdf(panels, box, look, "rows 1");
    EXPECT_EQ(drawing, render_panels_pdf(panels, box, look, "rows 1"));  // same bytes
    EXPECT_TRUE(is_panels_pdf(drawing, box, "rows 1"));
    EXPECT_FALSE(is_panels_pdf(drawing, box, "rows 2"));
    EXPECT_FALSE(is_panels_pdf(drawing, {box.x, box.y, box.w + 1, box.h}, "rows 1"));
    EXPECT_FALSE(is_panels_pdf(drawing.substr(0, drawing.size() / 2), box, "rows 1"));
    EXPECT_FALSE(is_panels_pdf("not a PDF", box, "rows 1"));
    // The panels come from the drawing, their captions stay text of the page.
    for (const PanelContent& panel : page.panels)
      if (panel.caption) page.texts.push_back(*panel.caption);
    page.panels.clear();
    page.drawings.push_back({box, drawing});
    const std::string expected = render(in_place, look), actual = render(drawn, look);
    const testing::PdfRaster a(expected, 100), b(actual, 100);
    ASSERT_EQ(a.pages(), b.pages());
    for (int p = 0; p < a.pages(); ++p) {
      SCOPED_TRACE("page " + std::to_string(p + 1));
      EXPECT_LT(a.difference(b, p, 48), 1e-4);
    }
    EXPECT_EQ(squeeze(testing::read_pdf(expected).pages[0].text),
              squeeze(testing::read_pdf(actual).pages[0].text));
    const std::string path = testing::write_temp_file(actual, ".pdf");
    const testing::ToolResult check = testing::run_tool("qpdf --check " + path);
    EXPECT_EQ(check.exit_code, 0) << check.output;
    fs::remove(path);
    RenderOptions svg;
    svg.format = OutputFormat::kSvg;
    EXPECT_THROW(render_document(drawn, look, svg), std::invalid_argument);
  }
}

// Captions too long for their box shrink, wrap or end in "…", and every
// character Poppler finds lies inside its own caption box, the header or the
// footer: text never overlaps a neighbour.
TEST(RenderDocument, LongCaptionsStayInTheirBoxes) {
  const Layout layout = load_layout("a4-storyboard", testing::project_data_dirs());
  const ComicTemplate look = load_template("paper", testing::project_data_dirs());
  ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 9), "Captions");
  int k = 0;
  for (PanelContent& panel : document.pages[0].panels) {
    ASSERT_TRUE(panel.caption);
    panel.caption->text = std::string("take ") + std::to_string(k++) + ": ";
    for (int i = 0; i < k * 4; ++i) panel.caption->text += "walking ";
  }
  const PdfInfo info = testing::read_pdf(render(document, look));
  ASSERT_EQ(info.pages.size(), 1u);
  const PageGeometry& g = layout.geometry;
  std::vector<Rect> allowed{{g.margin_left, g.margin_top, g.content_width(), g.header_height},
                            {g.margin_left, g.height - g.margin_bottom - g.footer_height,
                             g.content_width(), g.footer_height}};
  for (const PanelContent& panel : document.pages[0].panels) allowed.push_back(panel.caption->box);
  ASSERT_GT(info.pages[0].chars.size(), 100u);
  for (const testing::PdfCharBox& c : info.pages[0].chars) {
    const bool ok = std::any_of(allowed.begin(), allowed.end(),
                                [&](const Rect& r) { return inside(c.box, r, 0.75); });
    EXPECT_TRUE(ok) << "'" << c.text << "' at " << c.box.x << "," << c.box.y << " " << c.box.w
                    << "x" << c.box.h;
  }
  // The shortest caption is whole; the longest was cut short.
  EXPECT_NE(squeeze(info.pages[0].text).find("take0:walkingwalkingwalkingwalking"),
            std::string::npos);
  EXPECT_NE(info.pages[0].text.find("\xE2\x80\xA6"), std::string::npos);
}

// The shipped example as two comics in one PDF: the outline reads back, one
// entry per motion and one child per page of a motion with several.
TEST(RenderDocument, OutlineReadsBack) {
  const auto& [poses, body, tree] = testing::example_tree();
  const Layout layout = load_layout("letter-landscape", testing::project_data_dirs());
  const PageLayout many = plan_pages(tree, layout.geometry, testing::every_leaf(tree));
  const PageLayout few = plan_pages(tree, layout.geometry, PlanRequest{});
  const std::vector<ComicSection> sections{{&poses, &body.body, &tree, &many, "all leaves"},
                                           {&poses, &body.body, &tree, &few, ""}};
  const ComicDocument document = make_comic_document(sections, layout, "Two comics");
  const PdfInfo info =
      testing::read_pdf(render(document, load_template("classic", testing::project_data_dirs())));
  EXPECT_EQ(info.pages.size(), document.pages.size());
  ASSERT_GE(info.outline.size(), 3u);
  EXPECT_EQ(info.outline[0], "all leaves");
  EXPECT_TRUE(info.outline[1].starts_with("page 1: frames 0")) << info.outline[1];
  EXPECT_EQ(info.outline.back(), "walk_and_wave");
}

// A time-bar document is one page of its figure's size, its title and tick
// labels extractable text.
TEST(RenderDocument, TimebarFigure) {
  const auto& [poses, body, tree] = testing::example_tree();
  const double width = 150 * kPointsPerMillimetre;
  const Layout figure = timebar_figure_layout(width, 60, true);
  PlanRequest request;
  request.mode = PlanRequest::Mode::kTimebar;
  request.timebar_width = timebar_figure_bar(width);
  const PageLayout plan = plan_pages(tree, figure.geometry, request);
  const ComicSection section{&poses, &body.body, &tree, &plan, ""};
  const ComicDocument document = make_timebar_document(section, figure, "Bar", true);
  const PdfInfo info =
      testing::read_pdf(render(document, load_template("paper", testing::project_data_dirs())));
  ASSERT_EQ(info.pages.size(), 1u);
  EXPECT_NEAR(info.pages[0].width, width, 0.01);
  EXPECT_NEAR(info.pages[0].height, figure.geometry.height, 0.01);
  EXPECT_EQ(info.title, "Bar");
  EXPECT_NE(info.pages[0].text.find("Bar"), std::string::npos);
  EXPECT_NE(info.pages[0].text.find(" s"), std::string::npos) << info.pages[0].text;
}

// Every shipped layout × template: qpdf finds no damage, pdffonts lists only
// embedded fonts and no Type 3, the page size is the layout's.
TEST(RenderDocument, ShippedLooksPassQpdfAndPdffonts) {
  if (!testing::expect_tool("qpdf") || !testing::expect_tool("pdffonts")) return;
  for (const std::string& layout_name : shipped_names(testing::project_data_dirs(), "layouts")) {
    for (const std::string& template_name :
         shipped_names(testing::project_data_dirs(), "templates")) {
      SCOPED_TRACE(layout_name + " × " + template_name);
      const Layout layout = load_layout(layout_name, testing::project_data_dirs());
      const ComicTemplate look = load_template(template_name, testing::project_data_dirs());
      const ComicDocument document = testing::synthetic_document(
          layout, testing::synthetic_plan(layout, 7), std::string("Look ") + kJapaneseTitle);
      const std::string pdf = render(document, look);
      const std::string path = testing::write_temp_file(pdf, ".pdf");
      const testing::ToolResult check = testing::run_tool("qpdf --check '" + path + "'");
      EXPECT_EQ(check.exit_code, 0) << check.output;
      const auto fonts = testing::pdf_fonts(path);
      EXPECT_GE(fonts.size(), 1u);
      for (const testing::PdfFont& font : fonts) {
        EXPECT_TRUE(font.embedded) << font.name;
        EXPECT_EQ(font.type.find("Type 3"), std::string::npos) << font.name << ": " << font.type;
      }
      const PdfInfo info = testing::read_pdf(pdf);
      ASSERT_FALSE(info.pages.empty());
      EXPECT_NEAR(info.pages[0].width, layout.media_width(), 0.01);
      EXPECT_NEAR(info.pages[0].height, layout.media_height(), 0.01);
      fs::remove(path);
    }
  }
}

TEST(RenderDocument, JapaneseTitleIsExtractableText) {
  const Layout layout = load_layout("a4-storyboard", testing::project_data_dirs());
  const ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 3), kJapaneseTitle);
  const PdfInfo info =
      testing::read_pdf(render(document, load_template("classic", testing::project_data_dirs())));
  EXPECT_EQ(info.title, kJapaneseTitle);
  ASSERT_EQ(info.pages.size(), 1u);
  EXPECT_NE(info.pages[0].text.find(kJapaneseTitle), std::string::npos) << info.pages[0].text;
}

TEST(RenderDocument, TextWithoutAnyFontIsAnError) {
  const Layout layout = load_layout("figure-strip", testing::project_data_dirs());
  ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 2), "x");
  document.pages[0].panels[0].caption->text = "\xF3\xB0\x80\x80";  // U+F0000
  try {
    render(document, load_template("paper", testing::project_data_dirs()));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with(
        "synthetic.bvh: no installed font has a glyph for U+F0000"))
        << e.what();
  }
}

// Same inputs, same bytes: PDF (dates from SOURCE_DATE_EPOCH or the given
// timestamp), SVG and PNG.
TEST(RenderDocument, ByteIdentical) {
  const Layout layout = load_layout("letter-landscape", testing::project_data_dirs());
  const ComicTemplate look = load_template("blueprint", testing::project_data_dirs());
  const ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 8), "Same");
  for (const OutputFormat format : {OutputFormat::kPdf, OutputFormat::kSvg, OutputFormat::kPng}) {
    EXPECT_EQ(render(document, look, format), render(document, look, format));
  }
}

TEST(RenderDocument, SourceDateEpoch) {
  const Layout layout = load_layout("figure-strip", testing::project_data_dirs());
  const ComicTemplate look = load_template("paper", testing::project_data_dirs());
  const ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 3), "Dated");
  RenderOptions options;
  options.timestamp = 1600000000;
  const std::string first = render_document(document, look, options);
  EXPECT_EQ(testing::read_pdf(first).creation_date, 1600000000);
  // The library reads no environment: the command line turns
  // $SOURCE_DATE_EPOCH into options.timestamp.
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  EXPECT_EQ(render_document(document, look, options), first);
  ::unsetenv("SOURCE_DATE_EPOCH");
  EXPECT_EQ(testing::read_pdf(render_document(document, look, RenderOptions{})).creation_date, 0);
}

// SVG: well-formed XML of the layout's size (pages stacked), and rsvg-convert renders it.
TEST(RenderDocument, SvgParsesAndRenders) {
  const Layout layout = load_layout("figure-strip", testing::project_data_dirs());
  const ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 9), "Figure");
  const std::string svg =
      render(document, load_template("paper", testing::project_data_dirs()), OutputFormat::kSvg);
  pugi::xml_document xml;
  ASSERT_TRUE(xml.load_buffer(svg.data(), svg.size())) << svg.substr(0, 200);
  const pugi::xml_node root = xml.document_element();
  EXPECT_STREQ(root.name(), "svg");
  const double pages = static_cast<double>(document.pages.size());
  EXPECT_NEAR(std::stod(root.attribute("width").value()), layout.media_width(), 0.01);
  EXPECT_NEAR(std::stod(root.attribute("height").value()), layout.media_height() * pages, 0.01);
  EXPECT_STREQ(root.child("title").text().get(), "Figure");
  if (!testing::expect_tool("rsvg-convert")) return;
  const std::string in = testing::write_temp_file(svg, ".svg");
  const std::string out = in + ".png";
  const testing::ToolResult converted =
      testing::run_tool("rsvg-convert -o '" + out + "' '" + in + "'");
  EXPECT_EQ(converted.exit_code, 0) << converted.output;
  EXPECT_GT(fs::file_size(out), 1000u);
  fs::remove(in);
  fs::remove(out);
}

// PNG: the pixel size the layout and --dpi ask for.
TEST(RenderDocument, PngHasTheRequestedSize) {
  const Layout layout = load_layout("a4-storyboard", testing::project_data_dirs());
  const ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 4), "Preview");
  for (const double dpi : {72.0, 150.0}) {
    const std::string png = render(document, load_template("classic", testing::project_data_dirs()),
                                   OutputFormat::kPng, dpi);
    ASSERT_GT(png.size(), 24u);
    ASSERT_EQ(png.substr(1, 3), "PNG");
    const auto be32 = [&](std::size_t at) {
      return (static_cast<unsigned char>(png[at]) << 24) |
             (static_cast<unsigned char>(png[at + 1]) << 16) |
             (static_cast<unsigned char>(png[at + 2]) << 8) |
             static_cast<unsigned char>(png[at + 3]);
    };
    EXPECT_EQ(be32(16), std::lround(layout.media_width() * dpi / 72)) << dpi;
    EXPECT_EQ(be32(20), std::lround(layout.media_height() * dpi / 72)) << dpi;
  }
}

// A PNG's pixels, as Cairo reads them back (premultiplied ARGB32).
struct Pixels {
  int width = 0, height = 0, stride = 0;
  std::vector<unsigned char> data;
};
Pixels decode_png(const std::string& bytes) {
  struct Cursor {
    const std::string* bytes;
    std::size_t at = 0;
  } cursor{&bytes};
  cairo_surface_t* surface = cairo_image_surface_create_from_png_stream(
      [](void* closure, unsigned char* out, unsigned int length) {
        auto* c = static_cast<Cursor*>(closure);
        if (c->at + length > c->bytes->size()) return CAIRO_STATUS_READ_ERROR;
        std::memcpy(out, c->bytes->data() + c->at, length);
        c->at += length;
        return CAIRO_STATUS_SUCCESS;
      },
      &cursor);
  Pixels pixels;
  if (cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS) {
    pixels.width = cairo_image_surface_get_width(surface);
    pixels.height = cairo_image_surface_get_height(surface);
    pixels.stride = cairo_image_surface_get_stride(surface);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    pixels.data.assign(data, data + static_cast<std::size_t>(pixels.stride) * pixels.height);
  }
  cairo_surface_destroy(surface);
  return pixels;
}

// A PNG of several pages is drawn and compressed a page at a time
// (render/png_stream.h), so its memory is one page's raster: its rows hold
// each page exactly as a PNG of that page alone.
TEST(RenderDocument, APngOfSeveralPagesHoldsEachPageAsItsOwnPng) {
  const Layout layout = load_layout("letter-landscape", testing::project_data_dirs());
  const ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 30), "Pages");
  ASSERT_GE(document.pages.size(), 3u);
  const ComicTemplate look = load_template("classic", testing::project_data_dirs());
  constexpr double kDpi = 144;  // whole pixels a page: 612 pt is 1,224 rows
  const double page_rows = document.height * kDpi / 72;
  ASSERT_EQ(page_rows, std::round(page_rows));
  const Pixels all = decode_png(render(document, look, OutputFormat::kPng, kDpi));
  ASSERT_EQ(all.width, std::lround(document.width * kDpi / 72));
  ASSERT_EQ(all.height, std::lround(page_rows * static_cast<double>(document.pages.size())));
  for (std::size_t p = 0; p < document.pages.size(); ++p) {
    SCOPED_TRACE(p);
    ComicDocument one = document;
    one.pages = {document.pages[p]};
    one.outline.clear();
    const Pixels alone = decode_png(render(one, look, OutputFormat::kPng, kDpi));
    ASSERT_EQ(alone.width, all.width);
    ASSERT_EQ(alone.height, static_cast<int>(page_rows));
    const std::size_t band = static_cast<std::size_t>(all.stride) * alone.height;
    EXPECT_TRUE(std::equal(alone.data.begin(), alone.data.end(), all.data.begin() + p * band));
  }
}

// A PNG larger than one image can be is refused, not half-drawn.
TEST(RenderDocument, HugePngIsAnError) {
  const Layout layout = load_layout("a4-storyboard", testing::project_data_dirs());
  const ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 60), "Many");
  try {
    render(document, load_template("classic", testing::project_data_dirs()), OutputFormat::kPng,
           1200);
    ADD_FAILURE() << "no error";
  } catch (const RequestError& e) {
    // A usage error of the resolution, not bad input.
    EXPECT_EQ(e.field(), "dpi");
    EXPECT_EQ(e.value(), "1200");
    EXPECT_TRUE(e.message().starts_with("a PNG page of 9921 × ")) << e.message();
  }
  RenderOptions options;
  options.dpi = 5;
  EXPECT_THROW(
      render_document(document, load_template("classic", testing::project_data_dirs()), options),
      RequestError);
}

// Bleed: the output page is the trim page plus bleed, and the page colour
// reaches its edge.
TEST(RenderDocument, BleedEnlargesThePage) {
  const Layout layout = load_layout("comic-book", testing::project_data_dirs());
  ASSERT_GT(layout.bleed, 0);
  const ComicTemplate look = load_template("blueprint", testing::project_data_dirs());
  const ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 3), "Bleed");
  const std::string pdf = render(document, look);
  const PdfInfo info = testing::read_pdf(pdf);
  ASSERT_EQ(info.pages.size(), 1u);
  EXPECT_NEAR(info.pages[0].width, 6.875 * 72, 0.01);
  EXPECT_NEAR(info.pages[0].height, 10.5 * 72, 0.01);
  // The bleed band is the page colour (dark), not white.
  EXPECT_LT(testing::ink_fraction(pdf, 0, {0, 0, 8, 8}, rgb(look.page_color)), 0.01);
  EXPECT_GT(testing::ink_fraction(pdf, 0, {0, 0, 8, 8}, 0xFFFFFF), 0.99);
}

// A background sheet from a PDF is drawn under every page, as vectors.
TEST(RenderDocument, BackgroundSheet) {
  // The sheet: a green band across the top and a thin rule, made with Cairo.
  const fs::path dir = fs::temp_directory_path() / ("dyncomic-sheet-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    cairo_surface_t* s = cairo_pdf_surface_create((dir / "sheet.pdf").c_str(), 300, 400);
    cairo_t* cr = cairo_create(s);
    cairo_set_source_rgb(cr, 0, 0.6, 0.2);
    cairo_rectangle(cr, 0, 0, 300, 12);
    cairo_fill(cr);
    cairo_show_page(cr);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
  }
  std::ofstream(dir / "sheet.xml") << R"(<template><background pdf="sheet.pdf"/></template>)";
  const ComicTemplate look =
      read_template_file((dir / "sheet.xml").string(), testing::project_data_dirs());
  ASSERT_TRUE(look.background);
  const Layout layout = load_layout("a4-storyboard", testing::project_data_dirs());
  ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 30), "Sheet");
  const std::string pdf = render(document, look);
  const PdfInfo info = testing::read_pdf(pdf);
  ASSERT_GE(info.pages.size(), 2u);
  for (int page = 0; page < static_cast<int>(info.pages.size()); ++page) {
    // The band is stretched over the top 12/400 of the page: green there.
    EXPECT_LT(testing::ink_fraction(pdf, page, {100, 5, 300, 15}, 0x009933), 0.02) << page;
  }
  EXPECT_EQ(pdf.find("/Subtype /Image"), std::string::npos) << "the sheet was rasterised";

  // A page the sheet does not have is an error at the template's line.
  std::ofstream(dir / "bad.xml")
      << "<template>\n  <background pdf=\"sheet.pdf\" page=\"3\"/>\n</template>";
  const ComicTemplate bad =
      read_template_file((dir / "bad.xml").string(), testing::project_data_dirs());
  try {
    render(document, bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("has 1 page, no page 3"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(OutputFormat, FromExtension) {
  EXPECT_EQ(output_format_for_path("a/b.pdf"), OutputFormat::kPdf);
  EXPECT_EQ(output_format_for_path("FIG.SVG"), OutputFormat::kSvg);
  EXPECT_EQ(output_format_for_path("x.png"), OutputFormat::kPng);
  EXPECT_FALSE(output_format_for_path("-"));
  EXPECT_FALSE(output_format_for_path("comic.jpeg"));
  EXPECT_FALSE(output_format_for_path("dir.pdf/file"));
  EXPECT_FALSE(output_format_for_path(".pdf"));
}

}  // namespace
}  // namespace dyncomic

namespace dyncomic {
namespace {

// Pages stacked on one canvas (SVG, PNG) each keep their own band: a later
// page's background does not cover an earlier page.
TEST(RenderDocument, StackedPagesKeepTheirContent) {
  const Layout layout = load_layout("figure-strip", testing::project_data_dirs());
  const ComicTemplate look = load_template("classic", testing::project_data_dirs());
  const ComicDocument document =
      testing::synthetic_document(layout, testing::synthetic_plan(layout, 12), "Stack");
  ASSERT_GE(document.pages.size(), 2u);
  RenderOptions options;
  options.format = OutputFormat::kPng;
  options.dpi = 72;
  const Pixels image = decode_png(render_document(document, look, options));
  ASSERT_GT(image.width, 0);
  // Count dark pixels (figures, frames) in the first page's band.
  const auto band_ink = [&](int page) {
    int dark = 0;
    const int top = static_cast<int>(page * layout.media_height()),
              bottom = static_cast<int>((page + 1) * layout.media_height());
    for (int y = top; y < bottom; ++y)
      for (int x = 0; x < image.width; ++x)
        if (image.data[static_cast<std::size_t>(y * image.stride + 4 * x + 1)] < 80) ++dark;
    return dark;
  };
  for (int page = 0; page < static_cast<int>(document.pages.size()); ++page)
    EXPECT_GT(band_ink(page), 500) << page;
}

}  // namespace
}  // namespace dyncomic
