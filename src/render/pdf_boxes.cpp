#include "dyncomic/render/pdf_boxes.h"

#include <exception>
#include <memory>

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

}  // namespace

std::string finish_pdf(const std::string& pdf, const Rect& trim, const Rect& bleed,
                       const std::vector<PdfNote>& notes, const std::string& source) {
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
