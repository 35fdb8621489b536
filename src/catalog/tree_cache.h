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
// atomically: a temporary file in `dir`, then a rename. Returns false, and
// leaves no temporary file, when the folder cannot be written (a cache is
// an aid: the caller goes on without it).
bool write_tree_cache(const std::filesystem::path& dir, const std::string& key,
                      const std::string& entry);

// Temporaries of entries older than this were left by a writer that died
// (killed, or interrupted while writing one): a writer needs well under a
// second for an entry, so an hour leaves every live writer alone, on this
// machine or on another sharing the folder.
inline constexpr std::chrono::minutes kStaleCacheTemporaryAge{60};

// Removes the temporaries in `dir` (write_tree_cache's `.KEY....tmp` files)
// last written more than kStaleCacheTemporaryAge before `now`; returns how
// many. Nothing else in the folder is touched, and a folder that cannot be
// read is left alone.
int remove_stale_cache_temporaries(
    const std::filesystem::path& dir,
    std::filesystem::file_time_type now = std::filesystem::file_time_type::clock::now());

}  // namespace dyncomic
