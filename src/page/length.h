// Lengths with units and page sizes, as the command line and the layout
// files write them.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace dyncomic {

// Points per unit: 1 pt = 1/72 in (PostScript, the unit of PageGeometry),
// 1 in = 25.4 mm exactly, CSS px = 1/96 in.
inline constexpr double kPointsPerInch = 72.0;
inline constexpr double kPointsPerMillimetre = kPointsPerInch / 25.4;
inline constexpr double kPointsPerPixel = kPointsPerInch / 96.0;

// "297mm", "29.7cm", "11in", "612pt", "24px" (a number, optional blanks, a
// unit; units in any case) in points; std::nullopt for anything else, a bare
// number included: "210" could mean millimetres as well as points. Negative,
// infinite and NaN lengths are refused.
std::optional<double> parse_length(std::string_view text);

// What is wrong with `text` as a length, for a message that names where it
// came from: "'12qq' is no length (expected a number with a unit: mm, cm, in,
// pt, px, such as 210mm or 8.5in)".
std::string length_problem(std::string_view text);

// "12.5 pt": a length in points as messages write it (six significant digits).
std::string points_text(double points);

struct PageSize {
  double width = 0, height = 0;  // points
};

// A page size by name, portrait, in any case: ISO 216 A3–A6, B4, B5; Letter,
// Legal, Tabloid; "Comic" (US comic book trim, 6 5/8 × 10 1/4 in). A suffix
// "-landscape" swaps the sides ("A4-landscape"). std::nullopt when unknown.
std::optional<PageSize> named_page_size(std::string_view name);

// A page size "WIDTHxHEIGHT" with a unit on each side ("210mmx297mm",
// "8.5in x 11in") or a name (named_page_size). Both sides must be positive.
// Throws RequestError("page_size") quoting `text` and saying what was
// expected; readers of files report its message at the text's location.
PageSize parse_page_size(std::string_view text);

}  // namespace dyncomic
