// .npy and .npz joint-position arrays (see npy_reader.h).
#include "dyncomic/motion/npy_reader.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
#include <memory>
#include <streambuf>

#include <xtensor/xnpy.hpp>
#include <zip.h>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/input_file.h"

namespace dyncomic {
namespace {

// Positions beyond this many file units are corruption (as in the BVH reader).
constexpr double kMaxAbsValue = 1e9;
// The .npy preamble: the magic string "\x93NUMPY" and two version bytes,
// then the header length (2 bytes little-endian in version 1, 4 in 2 and 3).
constexpr std::size_t kMagicBytes = 8;
// What we read of an .npz entry to judge its shape before reading it whole.
constexpr std::size_t kHeaderProbeBytes = 4096;

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw InputError({file, 0, 0}, message);
}

// An istream over bytes in memory, for xnpy's header functions.
struct ByteBuffer : std::streambuf {
  ByteBuffer(const char* data, std::size_t size) {
    char* begin = const_cast<char*>(data);
    setg(begin, begin, begin + size);
  }
};

std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string text = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + (shape.size() == 1 ? ",)" : ")");
}

// Whether the header text has what xnpy's parse_header takes for granted: a
// `{...}` dictionary once the trailing newline and the spaces are gone, and
// a value after 'shape':. That parser reads the last character of those
// strings without looking whether there is one (undefined behaviour on a
// header of only spaces, or `{'descr':'<f4','fortran_order':False,'shape':}`).
bool has_dictionary_and_shape(std::string_view header) {
  std::string text;
  for (const char c : header.substr(0, header.empty() ? 0 : header.size() - 1))
    if (c != ' ') text += c;
  if (text.size() < 2 || text.front() != '{' || text.back() != '}') return false;
  const std::size_t shape = text.find("'shape'");
  if (shape == std::string::npos) return false;
  std::string_view value = std::string_view(text).substr(shape, text.size() - 1 - shape);
  if (value.ends_with(',')) value.remove_suffix(1);
  const std::size_t colon = value.find(':');
  return colon != std::string_view::npos && colon + 1 < value.size();
}

// What the header of an .npy says, checked against the bytes present.
struct NpyLayout {
  std::size_t data_offset = 0;
  std::vector<std::size_t> shape;
  std::size_t word = 0;  // 4 or 8
  bool big_endian = false;
  std::size_t data_bytes = 0;
};

// Parses the preamble and header (xnpy) and checks them; `available` is how
// many bytes the whole file holds (may exceed bytes.size() for an .npz probe).
NpyLayout read_layout(std::string_view bytes, std::size_t available, const std::string& file) {
  if (bytes.size() < kMagicBytes + 2)
    fail(file, "not a NumPy .npy file: " + byte_size_text(bytes.size()) + " is too short");
  ByteBuffer buffer(bytes.data(), bytes.size());
  std::istream stream(&buffer);
  unsigned char major = 0, minor = 0;
  try {
    xt::detail::read_magic(stream, &major, &minor);
  } catch (const std::exception&) {
    fail(file, "not a NumPy .npy file (no \\x93NUMPY magic string at its start)");
  }
  const auto byte = [&](std::size_t i) {
    return static_cast<std::size_t>(static_cast<unsigned char>(bytes[i]));
  };
  std::size_t header_length = 0, length_bytes = 0;
  if (major == 1) {
    length_bytes = 2;
    header_length = byte(8) | byte(9) << 8;
  } else if (major == 2 || major == 3) {
    length_bytes = 4;
    if (bytes.size() < kMagicBytes + 4) fail(file, "truncated: the .npy header is cut short");
    header_length = byte(8) | byte(9) << 8 | byte(10) << 16 | byte(11) << 24;
  } else {
    fail(file, "NumPy .npy format version " + std::to_string(major) + "." + std::to_string(minor) +
                   " is not one this reader knows (1.0, 2.0, 3.0)");
  }
  const std::size_t data_offset = kMagicBytes + length_bytes + header_length;
  if (header_length == 0 || data_offset > bytes.size())
    fail(file, "truncated: the .npy header is cut short");
  const std::string header(bytes.substr(kMagicBytes + length_bytes, header_length));
  NpyLayout layout;
  layout.data_offset = data_offset;
  std::string descr;
  bool fortran_order = false;
  if (!has_dictionary_and_shape(header))
    fail(file, "the .npy header is not a dictionary with a shape");
  try {
    xt::detail::parse_header(header, descr, &fortran_order, layout.shape);
  } catch (const std::exception& e) {
    fail(file, std::string("the .npy header cannot be read: ") + e.what());
  }
  if (descr.size() != 3 || descr[1] != 'f' || (descr[2] != '4' && descr[2] != '8') ||
      (descr[0] != '<' && descr[0] != '>' && descr[0] != '='))
    fail(file, "the array holds '" + descr + "' values; expected float32 or float64");
  layout.word = descr[2] == '4' ? 4 : 8;
  layout.big_endian =
      descr[0] == '>' || (descr[0] == '=' && std::endian::native == std::endian::big);
  if (fortran_order)
    fail(file, "the array is in Fortran order; expected C order (numpy.ascontiguousarray)");
  const auto& shape = layout.shape;
  if (shape.size() != 3 || shape[2] != 3 || shape[0] == 0 || shape[1] == 0) {
    fail(file, "the array has shape " + shape_text(shape) +
                   "; expected (frames, joints, 3) joint positions with at least one frame");
  }
  // frames × joints × 3 × word, without overflow.
  if (shape[1] > kMaxArrayBytes || shape[0] > kMaxArrayBytes / (shape[1] * 3 * layout.word)) {
    fail(file, "too large: an array of shape " + shape_text(shape) + " exceeds the limit of " +
                   byte_size_text(kMaxArrayBytes));
  }
  layout.data_bytes = shape[0] * shape[1] * 3 * layout.word;
  if (available < data_offset || available - data_offset < layout.data_bytes) {
    fail(file, "truncated: shape " + shape_text(shape) + " needs " +
                   byte_size_text(layout.data_bytes) + " of data, the file holds " +
                   byte_size_text(available > data_offset ? available - data_offset : 0));
  }
  return layout;
}

template <typename Float>
double value_at(const char* data, std::size_t index, bool swap) {
  using Bits = std::conditional_t<sizeof(Float) == 4, std::uint32_t, std::uint64_t>;
  Bits bits;
  std::memcpy(&bits, data + index * sizeof(Float), sizeof(Float));
  if (swap) {
    Bits swapped = 0;
    for (std::size_t b = 0; b < sizeof(Float); ++b)
      swapped = (swapped << 8) | ((bits >> (8 * b)) & 0xff);
    bits = swapped;
  }
  return static_cast<double>(std::bit_cast<Float>(bits));
}

JointArray convert(std::string_view bytes, const NpyLayout& layout, const std::string& file,
                   std::vector<std::string>* warnings) {
  JointArray array;
  array.frames = layout.shape[0];
  array.joints = layout.shape[1];
  const std::size_t count = array.frames * array.joints * 3;
  array.values.resize(count);
  const char* data = bytes.data() + layout.data_offset;
  const bool swap = layout.big_endian != (std::endian::native == std::endian::big);
  for (std::size_t i = 0; i < count; ++i) {
    const double value =
        layout.word == 4 ? value_at<float>(data, i, swap) : value_at<double>(data, i, swap);
    if (!std::isfinite(value) || std::abs(value) > kMaxAbsValue) {
      const std::size_t position = i / 3;
      char text[32];
      std::snprintf(text, sizeof text, "%g", value);
      fail(file, "frame " + std::to_string(position / array.joints) + ", joint " +
                     std::to_string(position % array.joints) + ": value out of range: " + text);
    }
    array.values[i] = value;
  }
  const std::size_t rest = bytes.size() - layout.data_offset - layout.data_bytes;
  if (rest > 0 && warnings) {
    warnings->push_back(file + ": warning: " + byte_size_text(rest) +
                        " after the array are ignored");
  }
  return array;
}

// An open .npz archive (libzip), closed on scope exit.
class ZipArchive {
 public:
  ZipArchive(std::string_view bytes, const std::string& file) {
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* source = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
    if (source) archive_ = zip_open_from_source(source, ZIP_RDONLY | ZIP_CHECKCONS, &error);
    if (!archive_) {
      const std::string reason = zip_error_strerror(&error);
      if (source) zip_source_free(source);
      zip_error_fini(&error);
      fail(file, "not a NumPy .npz archive (libzip: " + reason + ")");
    }
    zip_error_fini(&error);
  }
  ~ZipArchive() { zip_discard(archive_); }
  ZipArchive(const ZipArchive&) = delete;
  ZipArchive& operator=(const ZipArchive&) = delete;
  zip_t* get() const { return archive_; }

 private:
  zip_t* archive_ = nullptr;
};

// Reads up to `limit` bytes of entry `index`.
std::string read_entry(zip_t* archive, zip_uint64_t index, std::size_t limit,
                       const std::string& file, const std::string& name) {
  zip_file_t* entry = zip_fopen_index(archive, index, 0);
  if (!entry) fail(file, "array '" + name + "' cannot be opened: " + zip_strerror(archive));
  std::string bytes(limit, '\0');
  std::size_t got = 0;
  while (got < limit) {
    const zip_int64_t n = zip_fread(entry, bytes.data() + got, limit - got);
    if (n < 0) {
      const std::string reason = zip_file_strerror(entry);
      zip_fclose(entry);
      fail(file, "array '" + name + "' cannot be read: " + reason);
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  zip_fclose(entry);
  bytes.resize(got);
  return bytes;
}

}  // namespace

JointArray read_npy(std::string_view bytes, const std::string& file_name,
                    std::vector<std::string>* warnings) {
  const NpyLayout layout = read_layout(bytes, bytes.size(), file_name);
  return convert(bytes, layout, file_name, warnings);
}

JointArray read_npy_file(const std::string& path, std::vector<std::string>* warnings) {
  const InputFile file(path, kMaxArrayBytes + (std::size_t{1} << 20));
  return read_npy(file.bytes(), path, warnings);
}

JointArray read_npz_file(const std::string& path, const std::string& array,
                         std::vector<std::string>* warnings) {
  const InputFile file(path, kMaxArrayBytes + (std::size_t{1} << 20));
  const ZipArchive archive(file.bytes(), path);
  const zip_int64_t entries = zip_get_num_entries(archive.get(), 0);
  std::string names;
  for (zip_int64_t i = 0; i < entries; ++i) {
    const auto index = static_cast<zip_uint64_t>(i);
    zip_stat_t stat;
    zip_stat_init(&stat);
    if (zip_stat_index(archive.get(), index, 0, &stat) != 0 || !(stat.valid & ZIP_STAT_NAME))
      continue;
    std::string name = stat.name;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".npy") == 0)
      name.resize(name.size() - 4);
    names += (names.empty() ? "" : ", ") + name;
    if (!array.empty() && array != name && array != stat.name) continue;
    const std::string where = path + " (" + name + ")";
    if (!(stat.valid & ZIP_STAT_SIZE) || !(stat.valid & ZIP_STAT_COMP_SIZE))
      fail(where, "the archive does not say how large the array is");
    if (stat.size > kMaxArrayBytes + kHeaderProbeBytes) {
      fail(where, "too large: the array inflates to " + byte_size_text(stat.size) +
                      ", over the limit of " + byte_size_text(kMaxArrayBytes));
    }
    if (stat.size > kCompressionCheckBytes &&
        static_cast<double>(stat.size) >
            kMaxCompressionRatio * static_cast<double>(stat.comp_size)) {
      fail(where, "refused as a zip bomb: " + byte_size_text(stat.comp_size) + " inflate to " +
                      byte_size_text(stat.size) + ", more than " +
                      std::to_string(static_cast<int>(kMaxCompressionRatio)) +
                      " times (no array of positions compresses so well)");
    }
    const auto size = static_cast<std::size_t>(stat.size);
    if (array.empty()) {
      // Judge the shape from the header alone; skip arrays that are no positions.
      const std::string probe =
          read_entry(archive.get(), index, std::min(size, kHeaderProbeBytes), path, name);
      try {
        read_layout(probe, size, where);
      } catch (const InputError&) {
        continue;
      }
    }
    const std::string bytes = read_entry(archive.get(), index, size, path, name);
    if (bytes.size() != size)
      fail(where, "truncated: the array holds " + byte_size_text(bytes.size()) + " of the " +
                      byte_size_text(size) + " the archive declares");
    JointArray result = read_npy(bytes, where, warnings);
    result.name = name;
    return result;
  }
  if (!array.empty()) {
    throw RequestError(
        "array", array,
        path + " holds no such array" + (names.empty() ? "" : " (it holds: " + names + ")"));
  }
  fail(path, names.empty()
                 ? std::string("the archive holds no arrays")
                 : "the archive holds no (frames, joints, 3) array of positions (it holds: " +
                       names + ")");
}

}  // namespace dyncomic
