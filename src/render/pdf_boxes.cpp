#include "dyncomic/render/pdf_boxes.h"

#include <charconv>
#include <cmath>
#include <exception>
#include <map>
#include <memory>
#include <stdexcept>

// qpdf 11's headers ask which stage of its move from PointerHolder to
// std::shared_ptr the code is at: 4, std::shared_ptr only.
#define POINTERHOLDER_TRANSITION 4
#include <qpdf/Buffer.hh>
#include <qpdf/QPDF.hh>
#include <qpdf/QPDFObjectHandle.hh>
#include <qpdf/QPDFPageDocumentHelper.hh>
#include <qpdf/QPDFPageObjectHelper.hh>
#include <qpdf/QPDFWriter.hh>

#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"

namespace dyncomic {
namespace {

// A rectangle of the output page (y down from the top) in PDF space (y up
// from the bottom of a page `height` tall).
QPDFObjectHandle pdf_rectangle(const Rect& r, double height) {
  return QPDFObjectHandle::newFromRectangle(
      QPDFObjectHandle::Rectangle(r.x, height - r.y - r.h, r.x + r.w, height - r.y));
}

// A drawing's page: its one content stream and its resources, read into
// `drawing` from `pdf`; false when `pdf` is not a one-page PDF of `width` ×
// `height` points (and, unless empty, of the subject `subject`).
bool read_drawing(QPDF& drawing, std::string_view pdf, double width, double height,
                  std::string_view subject, QPDFObjectHandle& contents,
                  QPDFObjectHandle& resources) {
  drawing.setSuppressWarnings(true);
  // A damaged file is no drawing: not rebuilt from what is left of it.
  drawing.setAttemptRecovery(false);
  drawing.processMemoryFile("drawing", pdf.data(), pdf.size());
  if (!subject.empty()) {
    QPDFObjectHandle info = drawing.getTrailer().getKey("/Info");
    if (!info.isDictionary() || !info.getKey("/Subject").isString() ||
        info.getKey("/Subject").getUTF8Value() != subject)
      return false;
  }
  std::vector<QPDFPageObjectHelper> pages = QPDFPageDocumentHelper(drawing).getAllPages();
  if (pages.size() != 1) return false;
  const QPDFObjectHandle::Rectangle media = pages[0].getMediaBox().getArrayAsRectangle();
  constexpr double kTolerance = 1e-3;  // points; Cairo writes the size to 1e-6 or better
  if (std::abs(media.urx - media.llx - width) > kTolerance ||
      std::abs(media.ury - media.lly - height) > kTolerance)
    return false;
  QPDFObjectHandle page = pages[0].getObjectHandle();
  contents = page.getKey("/Contents");
  resources = page.getKey("/Resources");
  return contents.isStream() && resources.isDictionary();
}

// A number of a content stream, whatever the locale.
std::string pdf_number(double value) {
  char text[32];
  const auto [end, error] =
      std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, 4);
  return error == std::errc() ? std::string(text, end) : std::string("0");
}

}  // namespace

bool is_pdf_drawing(std::string_view pdf, double width, double height, std::string_view subject) {
  try {
    QPDF drawing;
    QPDFObjectHandle contents, resources;
    return read_drawing(drawing, pdf, width, height, subject, contents, resources);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception&) {
    return false;
  }
}

std::string finish_pdf(const std::string& pdf, const Rect& trim, const Rect& bleed,
                       const std::vector<PdfNote>& notes, const std::vector<PdfDrawing>& drawings,
                       const std::string& source) {
  try {
    QPDF document;
    document.setSuppressWarnings(true);
    document.processMemoryFile("drawing", pdf.data(), pdf.size());
    std::vector<QPDFPageObjectHelper> pages = QPDFPageDocumentHelper(document).getAllPages();
    const bool boxes = trim.w > 0 && trim.h > 0;
    for (std::size_t p = 0; p < pages.size(); ++p) {
      QPDFObjectHandle page = pages[p].getObjectHandle();
      const QPDFObjectHandle::Rectangle media = pages[p].getMediaBox().getArrayAsRectangle();
      const double height = media.ury - media.lly;
      if (boxes) {
        page.replaceKey("/TrimBox", pdf_rectangle(trim, height));
        page.replaceKey("/BleedBox", pdf_rectangle(bleed, height));
      }
      for (const PdfNote& note : notes) {
        if (note.page != static_cast<int>(p)) continue;
        QPDFObjectHandle annotation = QPDFObjectHandle::newDictionary();
        annotation.replaceKey("/Type", QPDFObjectHandle::newName("/Annot"));
        annotation.replaceKey("/Subtype", QPDFObjectHandle::newName("/Text"));
        // Over the whole caption band, with an empty appearance: a reader
        // shows no icon (which would cover the text or the next panel) and
        // the whole note where the pointer rests on the shortened one, and
        // lists it with the document's comments.
        annotation.replaceKey("/Rect", pdf_rectangle(note.box, height));
        annotation.replaceKey("/Contents", QPDFObjectHandle::newUnicodeString(note.text));
        annotation.replaceKey("/Name", QPDFObjectHandle::newName("/Comment"));
        annotation.replaceKey("/Open", QPDFObjectHandle::newBool(false));
        QPDFObjectHandle empty = QPDFObjectHandle::newStream(&document, "");
        QPDFObjectHandle form = empty.getDict();
        form.replaceKey("/Type", QPDFObjectHandle::newName("/XObject"));
        form.replaceKey("/Subtype", QPDFObjectHandle::newName("/Form"));
        form.replaceKey("/BBox", QPDFObjectHandle::newFromRectangle(
                                     QPDFObjectHandle::Rectangle(0, 0, note.box.w, note.box.h)));
        QPDFObjectHandle appearance = QPDFObjectHandle::newDictionary();
        appearance.replaceKey("/N", empty);
        annotation.replaceKey("/AP", appearance);
        annotation.replaceKey("/P", page);
        QPDFObjectHandle annots = page.getKey("/Annots");
        if (!annots.isArray()) {
          annots = QPDFObjectHandle::newArray();
          page.replaceKey("/Annots", annots);
        }
        annots.appendItem(document.makeIndirectObject(annotation));
      }
    }
    // The drawings: each page of theirs a form XObject named in the page's
    // resources, drawn by a content stream after Cairo's (whose graphics
    // state is saved and restored around it, so the drawings start from
    // the page's own coordinates).
    std::vector<std::unique_ptr<QPDF>> sources;  // read until the book is written
    std::map<std::size_t, std::string> placing;
    for (const PdfDrawing& drawing : drawings) {
      const auto p = static_cast<std::size_t>(drawing.page);
      if (drawing.page < 0 || p >= pages.size())
        throw std::runtime_error("a drawing on a page the document does not have");
      sources.push_back(std::make_unique<QPDF>());
      QPDFObjectHandle contents, resources;
      if (!read_drawing(*sources.back(), drawing.pdf, drawing.box.w, drawing.box.h, {}, contents,
                        resources))
        throw std::runtime_error("a drawing is not a one-page PDF of its box");
      if (!resources.isIndirect()) resources = sources.back()->makeIndirectObject(resources);
      QPDFObjectHandle form = document.copyForeignObject(contents);
      QPDFObjectHandle form_dict = form.getDict();
      form_dict.replaceKey("/Type", QPDFObjectHandle::newName("/XObject"));
      form_dict.replaceKey("/Subtype", QPDFObjectHandle::newName("/Form"));
      form_dict.replaceKey("/BBox", QPDFObjectHandle::newFromRectangle(QPDFObjectHandle::Rectangle(
                                        0, 0, drawing.box.w, drawing.box.h)));
      form_dict.replaceKey("/Resources", document.copyForeignObject(resources));
      // The page's own resources (inherited ones copied onto it first).
      QPDFObjectHandle page_resources = pages[p].getAttribute("/Resources", true);
      if (!page_resources.isDictionary()) {
        page_resources = QPDFObjectHandle::newDictionary();
        pages[p].getObjectHandle().replaceKey("/Resources", page_resources);
      }
      QPDFObjectHandle xobjects = page_resources.getKey("/XObject");
      if (!xobjects.isDictionary()) {
        xobjects = QPDFObjectHandle::newDictionary();
        page_resources.replaceKey("/XObject", xobjects);
      }
      int suffix = 1;
      const std::string name = page_resources.getUniqueResourceName("/Drawing", suffix);
      xobjects.replaceKey(name, form);
      const QPDFObjectHandle::Rectangle media = pages[p].getMediaBox().getArrayAsRectangle();
      const double height = media.ury - media.lly;
      placing[p] +=
          str_cat("q 1 0 0 1 ", pdf_number(drawing.box.x), " ",
                  pdf_number(height - drawing.box.y - drawing.box.h), " cm ", name, " Do Q\n");
    }
    for (const auto& [p, content] : placing) {
      pages[p].addPageContents(QPDFObjectHandle::newStream(&document, "q\n"), true);
      pages[p].addPageContents(QPDFObjectHandle::newStream(&document, "Q\n" + content), false);
    }
    QPDFWriter writer(document);
    writer.setOutputMemory();
    // The /ID from a digest of the contents: same input, same bytes.
    writer.setDeterministicID(true);
    writer.write();
    const std::shared_ptr<Buffer> bytes = writer.getBufferSharedPointer();
    return {reinterpret_cast<const char*>(bytes->getBuffer()), bytes->getSize()};
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError({source, 0, 0}, str_cat("finishing the PDF: ", e.what()));
  }
}

}  // namespace dyncomic
