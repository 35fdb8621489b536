// Reading joint-position arrays: NumPy .npy files and .npz archives of them.
//
// The arrays motion-synthesis work keeps (HumanML3D, KIT-ML, the outputs of
// text-to-motion models): shape (frames, joints, 3), float32 or float64, C
// order, world positions without rotations. The .npy header is parsed by
// xtensor's xnpy, the .npz archive opened by libzip; the sizes both declare
// are checked against the bytes present before anything is allocated.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace dyncomic {

// An .npy file, or the array of an .npz, may hold at most this many bytes of
// data: 64 Mi joint positions as float64 (the limit forward_kinematics.h sets
// on poses), far beyond a 20-minute capture of a 22-joint skeleton (63 MB).
inline constexpr std::size_t kMaxArrayBytes = (std::size_t{64} << 20) * 3 * sizeof(double);
// An .npz entry larger than kCompressionCheckBytes that inflates more than
// this many times is refused as a zip bomb: float positions compress to
// about half (a still pose a few times better), a bomb's zeros a thousand times.
inline constexpr double kMaxCompressionRatio = 100;
inline constexpr std::size_t kCompressionCheckBytes = std::size_t{1} << 20;

struct JointArray {
  std::string name;  // the array's name in its .npz ("" for an .npy)
  std::size_t frames = 0, joints = 0;
  std::vector<double> values;  // frames × joints × 3: values[(f * joints + j) * 3 + axis]
};

// Reads the (frames, joints, 3) array of .npy bytes. Throws InputError
// (`file_name` only: binary files have no lines) for anything else: not an
// .npy, a truncated one, another shape or type, Fortran order, values that
// are not finite or beyond 1e9. Extra bytes after the array are a warning.
JointArray read_npy(std::string_view bytes, const std::string& file_name,
                    std::vector<std::string>* warnings = nullptr);
// The same for a file ("-": standard input).
JointArray read_npy_file(const std::string& path, std::vector<std::string>* warnings = nullptr);

// The array named `array` ("walk" or "walk.npy") of the .npz at `path`, or
// where `array` is "", the first one of shape (frames, joints, 3). Throws
// InputError for a broken archive, an entry over the limits above or a bad
// array; RequestError ("array") when the archive holds no such array.
JointArray read_npz_file(const std::string& path, const std::string& array = "",
                         std::vector<std::string>* warnings = nullptr);

}  // namespace dyncomic
