// A motion library: the motion files a catalog shows (§6.1's motion
// database browser, one motion per row), named on the command line as files
// and folders or listed in a manifest CSV.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dyncomic/common/error.h"

namespace dyncomic {

// One motion of the library and what is said about it.
struct CatalogEntry {
  std::string path;  // the motion file, as it is opened
  std::string name;  // its file name without folder and extension
  // Its folder for --group-by folder: the folder named and the folders below
  // it ("data", "data/walks"); a file named: its folder's name; a manifest
  // row: the folder part of its path.
  std::string folder;
  std::string title;  // the manifest's title; "" where none is given (the name is shown)
  std::string description, tags;
  // Every other column of the manifest, in its order: header, value.
  std::vector<std::pair<std::string, std::string>> columns;
  SourceLocation where;  // the manifest row it came from ({path} for a file or folder named)

  // What the catalog calls the motion: the title, else the name.
  const std::string& display_title() const { return title.empty() ? name : title; }
};

// Whether `a` comes before `b` in natural order: runs of digits compare as
// numbers ("walk_2" before "walk_10"), the rest byte by byte, case folded
// (ties broken by the exact bytes, so the order is total).
bool natural_less(std::string_view a, std::string_view b);

// The motion files of `paths`, in order: a file is taken as named (whatever
// its extension); a folder contributes every file below it (recursively,
// symbolic links to folders not followed) whose extension one of the motion
// readers takes (motion/motion_format.h: .bvh, .fbx, .gltf, .glb, .dae,
// .npy, .npz, .json), in natural order of their paths below it. A .json that
// has a motion file of another format beside it with the same stem is that
// motion's annotation (a sidecar, as motion capture sets ship them), not a
// motion, and is left out; so is a .json whose first 256 KiB hold no
// "positions" key (not poses JSON: an annotation whose motion is missing). Throws InputError at a
// path that does not exist.
std::vector<CatalogEntry> collect_motion_files(std::span<const std::string> paths);

// The manifest at `csv_path` (RFC 4180 CSV, read by libcsv): a header row
// naming the columns, `path` required (a motion file, relative to the
// manifest's folder unless absolute), `title`, `description` and `tags`
// optional, any others kept in CatalogEntry::columns; one motion per row.
// Throws InputError at FILE:LINE for a file that cannot be read, a header
// without `path` or with a column named twice, a row with more fields than
// the header, an empty path, malformed quoting; at FILE for a manifest
// without rows.
std::vector<CatalogEntry> read_manifest(const std::string& csv_path);

}  // namespace dyncomic
