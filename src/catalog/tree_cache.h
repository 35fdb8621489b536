// The tree cache: a motion's snapshot tree with every node's picture, kept
// on disk as plain files named by a key of the motion's content, so that a
// catalog of a library reads each motion and builds its tree (§5) once.
//
// An entry is one JSON object: format ("dyncomic-tree-cache"), version (the
// library's), key, file (the motion's file name, for people) and tree: what
// `dyncomic tree --json FILE --scenes` writes (tree/tree_json.h). Entries
// are written to a temporary file in the cache folder and renamed into
// place, so a reader sees a whole entry or none, and runs that fill the
// same folder at once (a cluster's jobs) only ever replace an entry by an
// equal one. An entry that does not parse, or whose format, version or key
// is not this one's, is rebuilt, never trusted.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "dyncomic/motion/load.h"

namespace dyncomic {

// The key of a motion's entry: XXH3-128 (libxxhash) of the file's bytes,
// the reader options that change its poses, the reading direction its
// snapshots were made for (TreeOptions::right_to_left) and the library
// version, as 32 lowercase hex digits. A changed byte, option, direction or
// version gives a new key. Left to right adds nothing to the key, so that
// the entries `dyncomic tree --cache` makes (left to right: it has no
// layout) are the ones a left-to-right catalog looks up.
std::string tree_cache_key(std::string_view file_bytes, const LoadOptions& options,
                           bool right_to_left = false);

// The whole content of a motion file, for its key. Throws InputError at
// the file when it cannot be read.
std::string read_file_bytes(const std::string& path);

// Where an entry lives: DIR/KEY.json.
std::filesystem::path tree_cache_path(const std::filesystem::path& dir, const std::string& key);

// An entry's text: the envelope around `tree_json` (snapshot_tree_json with scenes).
std::string tree_cache_entry(const std::string& key, const std::string& file_name,
                             const std::string& tree_json);

// The tree (the entry's `tree` object) of the entry for `key` in `dir`,
// nullopt when there is none or it is not a whole entry of this key and
// version (it is then rebuilt and overwritten by whoever needs it).
std::optional<nlohmann::json> read_tree_cache(const std::filesystem::path& dir,
                                              const std::string& key);

// Writes `entry` (tree_cache_entry) for `key` into `dir` (made when absent)
// atomically (write_cache_file). Returns false when the folder cannot be
// written (a cache is an aid: the caller goes on without it).
bool write_tree_cache(const std::filesystem::path& dir, const std::string& key,
                      const std::string& entry);

// The key of a motion's rows as drawn (catalog_motion.h's rows drawing):
// XXH3-128 of the key of the tree they show (tree_cache_key, which holds
// the library version) and `drawing`, the text of everything else the
// drawing and its plan depend on (the template, the rows' geometry), as 32
// lowercase hex digits. Its entry lives at DIR/KEY.pdf.
std::string rows_cache_key(const std::string& tree_key, std::string_view drawing);
std::filesystem::path rows_cache_path(const std::filesystem::path& dir, const std::string& key);

// What a rows entry holds: one line of JSON of what the book needs of the
// motion besides the drawing (its frames and plan), and the drawing.
struct RowsCacheEntry {
  std::string facts;  // no line break
  std::string pdf;
};

// A rows entry's bytes: the line `dyncomic-rows-cache VERSION KEY SIZE
// DIGEST`, then the body, `facts`, a line break and the PDF; SIZE and DIGEST
// (content_digest) are the body's.
std::string rows_cache_entry(const std::string& key, const RowsCacheEntry& entry);

// The rows entry for `key` in `dir`; nullopt when there is none or it is
// not a whole entry of this key and version (its size and digest checked),
// when it is drawn again and overwritten.
std::optional<RowsCacheEntry> read_rows_cache(const std::filesystem::path& dir,
                                              const std::string& key);

// Writes the rows entry for `key` into `dir` (write_cache_file).
bool write_rows_cache(const std::filesystem::path& dir, const std::string& key,
                      const RowsCacheEntry& entry);

// XXH3-128 of `bytes` as 32 lowercase hex digits.
std::string content_digest(std::string_view bytes);

// The bytes of the cache file `file`; nullopt when it cannot be read.
std::optional<std::string> read_cache_file(const std::filesystem::path& file);

// Writes `bytes` as `file` (its folder made when absent) atomically: a
// temporary file beside it (`.NAME....tmp`), then a rename. Returns false,
// and leaves no temporary file, when the folder cannot be written.
bool write_cache_file(const std::filesystem::path& file, std::string_view bytes);

// Temporaries of entries older than this were left by a writer that died
// (killed, or interrupted while writing one): a writer needs well under a
// second for an entry, so an hour leaves every live writer alone, on this
// machine or on another sharing the folder.
inline constexpr std::chrono::minutes kStaleCacheTemporaryAge{60};

// Removes the temporaries in `dir` (write_cache_file's `.NAME....tmp` files)
// last written more than kStaleCacheTemporaryAge before `now`; returns how
// many. Nothing else in the folder is touched, and a folder that cannot be
// read is left alone.
int remove_stale_cache_temporaries(
    const std::filesystem::path& dir,
    std::filesystem::file_time_type now = std::filesystem::file_time_type::clock::now());

}  // namespace dyncomic
