#include "dyncomic/catalog/tree_cache.h"

#include <array>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <xxhash.h>

#include <nlohmann/json.hpp>

#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"
#include "dyncomic/common/version.h"

namespace dyncomic {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kCacheFormat = "dyncomic-tree-cache";
constexpr std::string_view kRowsCacheFormat = "dyncomic-rows-cache";

// The options that change the poses a load gives, as text: part of the key.
std::string options_text(const LoadOptions& o) {
  std::ostringstream out;
  out << "up=" << (o.up ? static_cast<int>(*o.up) : -1)
      << ";first=" << (o.first_frame ? *o.first_frame : -1)
      << ";last=" << (o.last_frame ? *o.last_frame : -1) << ";space=" << static_cast<int>(o.space)
      << ";format=" << static_cast<int>(o.format) << ";fps=";
  if (o.fps) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", *o.fps);
    out << text;
  }
  out << ";animation=" << o.animation.size() << ':' << o.animation
      << ";skeleton=" << o.skeleton.size() << ':' << o.skeleton << ";array=" << o.array.size()
      << ':' << o.array;
  return out.str();
}

}  // namespace

namespace {

std::string hex_digest(XXH128_hash_t hash) {
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016llx%016llx", static_cast<unsigned long long>(hash.high64),
                static_cast<unsigned long long>(hash.low64));
  return hex;
}

}  // namespace

std::string tree_cache_key(std::string_view file_bytes, const LoadOptions& options,
                           bool right_to_left) {
  XXH3_state_t* state = XXH3_createState();
  if (state == nullptr) throw std::bad_alloc();
  XXH3_128bits_reset(state);
  const std::string head = str_cat(kCacheFormat, "\n", version(), "\n", options_text(options),
                                   right_to_left ? ";right-to-left" : "", "\n");
  XXH3_128bits_update(state, head.data(), head.size());
  XXH3_128bits_update(state, file_bytes.data(), file_bytes.size());
  const XXH128_hash_t hash = XXH3_128bits_digest(state);
  XXH3_freeState(state);
  return hex_digest(hash);
}

std::string content_digest(std::string_view bytes) {
  return hex_digest(XXH3_128bits(bytes.data(), bytes.size()));
}

std::string rows_cache_key(const std::string& tree_key, std::string_view drawing) {
  return content_digest(str_cat("dyncomic-rows\n", tree_key, "\n", drawing));
}

fs::path rows_cache_path(const fs::path& dir, const std::string& key) {
  return dir / (key + ".pdf");
}

namespace {

// The whole of the file at `path` in one read of its size; nullopt when it
// cannot be read.
std::optional<std::string> whole_file(const fs::path& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return std::nullopt;
  std::string bytes;
  struct stat status {};
  if (::fstat(::fileno(file), &status) == 0 && S_ISREG(status.st_mode))
    bytes.resize(static_cast<std::size_t>(status.st_size));
  std::size_t size = std::fread(bytes.data(), 1, bytes.size(), file);
  // A file that grew meanwhile, or one without a size (a pipe): the rest.
  char more[65536];
  for (std::size_t n; !std::ferror(file) && (n = std::fread(more, 1, sizeof more, file)) > 0;) {
    bytes.resize(size);
    bytes.append(more, n);
    size += n;
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) return std::nullopt;
  bytes.resize(size);
  return bytes;
}

}  // namespace

std::string read_file_bytes(const std::string& path) {
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw InputError({path, 0, 0}, "cannot open the file");
  probe.close();
  std::optional<std::string> bytes = whole_file(path);
  if (!bytes) throw InputError({path, 0, 0}, "cannot read the file");
  return std::move(*bytes);
}

fs::path tree_cache_path(const fs::path& dir, const std::string& key) {
  return dir / (key + ".json");
}

std::string tree_cache_entry(const std::string& key, const std::string& file_name,
                             const std::string& tree_json) {
  using Json = nlohmann::ordered_json;
  return str_cat("{\n\"format\": ", Json(kCacheFormat).dump(),
                 ",\n\"version\": ", Json(version()).dump(), ",\n\"key\": ", Json(key).dump(),
                 ",\n\"file\": ", Json(file_name).dump(), ",\n\"tree\": ", tree_json, "}\n");
}

std::optional<std::string> read_cache_file(const fs::path& file) { return whole_file(file); }

std::string rows_cache_entry(const std::string& key, const RowsCacheEntry& entry) {
  const std::string body = str_cat(entry.facts, "\n", entry.pdf);
  return str_cat(kRowsCacheFormat, " ", version(), " ", key, " ", std::to_string(body.size()), " ",
                 content_digest(body), "\n", body);
}

std::optional<RowsCacheEntry> read_rows_cache(const fs::path& dir, const std::string& key) {
  const std::optional<std::string> bytes = read_cache_file(rows_cache_path(dir, key));
  if (!bytes) return std::nullopt;
  const std::size_t head = bytes->find('\n');
  if (head == std::string::npos) return std::nullopt;
  const std::string_view body = std::string_view(*bytes).substr(head + 1);
  const std::string expected = str_cat(kRowsCacheFormat, " ", version(), " ", key, " ",
                                       std::to_string(body.size()), " ", content_digest(body));
  if (std::string_view(*bytes).substr(0, head) != expected) return std::nullopt;
  const std::size_t facts = body.find('\n');
  if (facts == std::string_view::npos) return std::nullopt;
  return RowsCacheEntry{std::string(body.substr(0, facts)), std::string(body.substr(facts + 1))};
}

bool write_rows_cache(const fs::path& dir, const std::string& key, const RowsCacheEntry& entry) {
  return write_cache_file(rows_cache_path(dir, key), rows_cache_entry(key, entry));
}

std::optional<nlohmann::json> read_tree_cache(const fs::path& dir, const std::string& key) {
  const std::optional<std::string> text = read_cache_file(tree_cache_path(dir, key));
  if (!text) return std::nullopt;
  nlohmann::json entry = nlohmann::json::parse(*text, nullptr, false);
  if (entry.is_discarded() || !entry.is_object()) return std::nullopt;
  const auto is = [&](const char* field, std::string_view value) {
    const auto it = entry.find(field);
    return it != entry.end() && it->is_string() && it->get<std::string>() == value;
  };
  if (!is("format", kCacheFormat) || !is("version", version()) || !is("key", key))
    return std::nullopt;
  const auto tree = entry.find("tree");
  if (tree == entry.end() || !tree->is_object()) return std::nullopt;
  return std::move(*tree);
}

bool write_cache_file(const fs::path& file, std::string_view bytes) {
  const fs::path dir = file.parent_path();
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) return false;
  // A name no other writer uses: this process and thread, and a counter.
  static std::atomic<unsigned> counter{0};
  const fs::path temporary =
      dir / str_cat(".", file.filename().string(), ".", std::to_string(::getpid()), ".",
                    std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id())), ".",
                    std::to_string(counter.fetch_add(1)), ".tmp");
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      fs::remove(temporary, error);
      return false;
    }
  }
  fs::rename(temporary, file, error);
  if (error) {
    fs::remove(temporary, error);
    return false;
  }
  return true;
}

bool write_tree_cache(const fs::path& dir, const std::string& key, const std::string& entry) {
  return write_cache_file(tree_cache_path(dir, key), entry);
}

int remove_stale_cache_temporaries(const fs::path& dir, fs::file_time_type now) {
  int removed = 0;
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.size() < 5 || name.front() != '.' || !name.ends_with(".tmp")) continue;
    std::error_code status;
    if (!it->is_regular_file(status)) continue;
    const fs::file_time_type written = it->last_write_time(status);
    if (status || now - written < kStaleCacheTemporaryAge) continue;
    if (fs::remove(it->path(), status)) ++removed;
  }
  return removed;
}

}  // namespace dyncomic
