// The two executables of the command line.
//
// `dyncomic` runs `info`, `poses` and `tree` on the motion formats it reads
// itself (BVH, .npy, .npz, JSON poses) and hands everything else — the
// commands that draw, FBX, glTF and Collada files, --help, --version — to
// `dyncomic-full`, the whole command, by exec with the same arguments. The
// front links neither Assimp nor the rendering libraries (Cairo, Poppler,
// HarfBuzz, qpdf): loading those 70-odd shared libraries took 27–31 ms of
// every run, a third of `info` on a long capture (docs/architecture.md,
// "Two executables").
#pragma once

#include <string_view>

namespace dyncomic::cli {

// The commands the front runs itself.
bool front_runs(std::string_view command);

// Keeps the command line for hand_over (call first thing in main).
void keep_command_line(int argc, char** argv);

// Replaces this process by dyncomic-full with the kept command line:
// beside this executable (the build tree), else in
// DYNCOMIC_FULL_FROM_BIN relative to it (an installed copy). Returns only
// by exiting 1 with a message when it cannot be run.
[[noreturn]] void hand_over();

}  // namespace dyncomic::cli
