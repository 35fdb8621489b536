#include "dyncomic/catalog/library.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <csv.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "dyncomic/common/ascii.h"
#include "dyncomic/common/str_cat.h"
#include "dyncomic/motion/motion_format.h"

namespace dyncomic {
namespace fs = std::filesystem;

namespace {

// The extensions the motion readers take (motion/motion_format.h); a folder
// contributes only files named so.
constexpr std::array<std::string_view, 8> kMotionExtensions = {".bvh", ".fbx", ".gltf", ".glb",
                                                               ".dae", ".npy", ".npz",  ".json"};

// A manifest larger than this is not a list of motions (a million rows of a
// few hundred bytes); refusing it keeps a wrong file from filling memory.
constexpr std::uintmax_t kMaxManifestBytes = 256u << 20;

// How much of a .json found in a folder is read to tell poses (what
// `dyncomic poses --format json` writes, whose "positions" follow a short
// list of joints) from any other JSON, such as an annotation without its
// motion.
constexpr std::size_t kJsonSniffBytes = 256u << 10;

bool looks_like_poses_json(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(kJsonSniffBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head.find("\"positions\"") != std::string::npos;
}

bool is_motion_extension(const std::string& extension) {
  const std::string lower = ascii_lower(extension);
  return std::find(kMotionExtensions.begin(), kMotionExtensions.end(), lower) !=
         kMotionExtensions.end();
}

CatalogEntry entry_of(const fs::path& file, const std::string& folder) {
  CatalogEntry entry;
  entry.path = file.string();
  entry.name = file.stem().string();
  entry.folder = folder;
  entry.where = {entry.path, 0, 0};
  return entry;
}

// The motion files below `root`, in natural order of their paths below it.
std::vector<CatalogEntry> folder_motions(const fs::path& root) {
  std::vector<fs::path> files;
  std::error_code error;
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, error);
  if (error)
    throw InputError({root.string(), 0, 0}, str_cat("cannot read the folder: ", error.message()));
  for (; it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (error) break;
    if (it->is_regular_file(error) && is_motion_extension(it->path().extension().string()))
      files.push_back(it->path());
  }
  if (error)
    throw InputError({root.string(), 0, 0}, str_cat("cannot read the folder: ", error.message()));
  // Stems (with their folder) of the files that are not .json: a .json
  // beside one of them is its annotation.
  std::set<fs::path> motion_stems;
  for (const fs::path& file : files)
    if (ascii_lower(file.extension().string()) != ".json")
      motion_stems.insert(fs::path(file).replace_extension());
  std::vector<std::pair<std::string, fs::path>> named;
  for (const fs::path& file : files) {
    if (ascii_lower(file.extension().string()) == ".json" &&
        (motion_stems.contains(fs::path(file).replace_extension()) || !looks_like_poses_json(file)))
      continue;
    named.emplace_back(file.lexically_relative(root).generic_string(), file);
  }
  std::sort(named.begin(), named.end(),
            [](const auto& a, const auto& b) { return natural_less(a.first, b.first); });
  // Sections by folder name the folder as given ("data", "data/sub"), not its whole path.
  fs::path name = root.lexically_normal();
  if (name.filename().empty()) name = name.parent_path();
  name = name.filename();
  if (name.empty() || name == "." || name == "..")
    name = fs::absolute(root).lexically_normal().filename();
  std::vector<CatalogEntry> entries;
  for (const auto& [relative, file] : named)
    entries.push_back(entry_of(
        file, (name / fs::path(relative).parent_path()).lexically_normal().generic_string()));
  for (CatalogEntry& entry : entries)
    if (entry.folder.ends_with('/')) entry.folder.pop_back();
  return entries;
}

// What libcsv hands over, row by row, with the line each row starts on.
struct CsvRows {
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;
  std::vector<std::string> row;
  int line = 1;  // the line being fed
};

void on_field(void* field, std::size_t length, void* data) {
  auto& rows = *static_cast<CsvRows*>(data);
  if (rows.row.empty()) rows.lines.push_back(rows.line);
  rows.row.emplace_back(static_cast<const char*>(field), length);
}

void on_row(int, void* data) {
  auto& rows = *static_cast<CsvRows*>(data);
  rows.rows.push_back(std::move(rows.row));
  rows.row.clear();
}

CsvRows parse_csv(const std::string& text, const std::string& file) {
  csv_parser parser;
  if (csv_init(&parser, CSV_STRICT | CSV_STRICT_FINI | CSV_EMPTY_IS_NULL) != 0)
    throw std::bad_alloc();
  CsvRows rows;
  std::size_t at = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;  // a UTF-8 byte order mark
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    end = end == std::string::npos ? text.size() : end + 1;
    const std::size_t length = end - at;
    if (csv_parse(&parser, text.data() + at, length, on_field, on_row, &rows) != length) {
      const std::string message = csv_strerror(csv_error(&parser));
      csv_free(&parser);
      throw InputError({file, rows.line, 0}, str_cat("malformed CSV: ", message));
    }
    at = end;
    ++rows.line;
  }
  --rows.line;
  if (csv_fini(&parser, on_field, on_row, &rows) != 0) {
    const std::string message = csv_strerror(csv_error(&parser));
    csv_free(&parser);
    throw InputError({file, std::max(rows.line, 1), 0},
                     str_cat("malformed CSV: ", message, " (a quote left open?)"));
  }
  csv_free(&parser);
  return rows;
}

std::string trimmed(std::string text) {
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  while (!text.empty() && space(static_cast<unsigned char>(text.back()))) text.pop_back();
  std::size_t start = 0;
  while (start < text.size() && space(static_cast<unsigned char>(text[start]))) ++start;
  return text.substr(start);
}

}  // namespace

bool natural_less(std::string_view a, std::string_view b) {
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && digit(a[ie])) ++ie;
      while (je < b.size() && digit(b[je])) ++je;
      // Compare the numbers without their leading zeros: by length, then digits.
      std::size_t is = i, js = j;
      while (is + 1 < ie && a[is] == '0') ++is;
      while (js + 1 < je && b[js] == '0') ++js;
      const std::string_view x = a.substr(is, ie - is), y = b.substr(js, je - js);
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = ie;
      j = je;
      continue;
    }
    const char x = static_cast<char>(std::tolower(static_cast<unsigned char>(a[i])));
    const char y = static_cast<char>(std::tolower(static_cast<unsigned char>(b[j])));
    if (x != y) return x < y;
    ++i;
    ++j;
  }
  if ((a.size() - i) != (b.size() - j)) return a.size() - i < b.size() - j;
  return a < b;
}

std::vector<CatalogEntry> collect_motion_files(std::span<const std::string> paths) {
  std::vector<CatalogEntry> entries;
  for (const std::string& path : paths) {
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (fs::is_directory(status)) {
      std::vector<CatalogEntry> found = folder_motions(path);
      std::move(found.begin(), found.end(), std::back_inserter(entries));
    } else if (fs::exists(status)) {
      const fs::path parent = fs::absolute(path).lexically_normal().parent_path();
      entries.push_back(entry_of(path, parent.filename().generic_string()));
    } else {
      throw InputError({path, 0, 0}, "no such file or folder");
    }
  }
  return entries;
}

std::vector<CatalogEntry> read_manifest(const std::string& csv_path) {
  std::error_code error;
  const std::uintmax_t size = fs::file_size(csv_path, error);
  if (error)
    throw InputError({csv_path, 0, 0}, str_cat("cannot read the manifest: ", error.message()));
  if (size > kMaxManifestBytes)
    throw InputError({csv_path, 0, 0},
                     str_cat("is ", std::to_string(size), " bytes; a manifest holds at most ",
                             std::to_string(kMaxManifestBytes), " bytes"));
  std::ifstream in(csv_path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError({csv_path, 0, 0}, "cannot read the manifest");
  const CsvRows csv = parse_csv(text.str(), csv_path);
  if (csv.rows.empty()) throw InputError({csv_path, 0, 0}, "is empty: no header row, no motions");
  const std::vector<std::string>& header = csv.rows.front();
  const int header_line = csv.lines.front();
  std::map<std::string, std::size_t> column;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string name = ascii_lower(trimmed(header[c]));
    if (name.empty())
      throw InputError({csv_path, header_line, 0},
                       str_cat("column ", std::to_string(c + 1), " has no name"));
    if (!column.emplace(name, c).second)
      throw InputError({csv_path, header_line, 0}, str_cat("column '", name, "' named twice"));
  }
  if (!column.contains("path"))
    throw InputError({csv_path, header_line, 0},
                     "the header row names no 'path' column (the motion files, relative to the "
                     "manifest)");
  if (csv.rows.size() == 1)
    throw InputError({csv_path, header_line, 0}, "lists no motions: only a header row");
  const fs::path base = fs::path(csv_path).parent_path();
  std::vector<CatalogEntry> entries;
  for (std::size_t r = 1; r < csv.rows.size(); ++r) {
    const std::vector<std::string>& row = csv.rows[r];
    const SourceLocation where{csv_path, csv.lines[r], 0};
    if (row.size() > header.size())
      throw InputError(where,
                       str_cat("has ", std::to_string(row.size()), " fields; the header names ",
                               std::to_string(header.size()), " columns"));
    const auto field = [&](std::size_t c) { return c < row.size() ? trimmed(row[c]) : ""; };
    const std::string path = field(column.at("path"));
    if (path.empty()) throw InputError(where, "the path is empty");
    const fs::path file = fs::path(path).is_absolute() ? fs::path(path) : base / path;
    CatalogEntry entry =
        entry_of(file.lexically_normal(), fs::path(path).parent_path().generic_string());
    entry.where = where;
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string name = ascii_lower(trimmed(header[c]));
      std::string value = field(c);
      if (name == "path") continue;
      if (name == "title")
        entry.title = std::move(value);
      else if (name == "description")
        entry.description = std::move(value);
      else if (name == "tags")
        entry.tags = std::move(value);
      else
        entry.columns.emplace_back(trimmed(header[c]), std::move(value));
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace dyncomic
