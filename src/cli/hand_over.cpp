#include "dyncomic/cli/hand_over.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

#include "dyncomic/motion/assimp_reader.h"

namespace dyncomic {
namespace cli {
namespace {

namespace fs = std::filesystem;

int kept_argc = 0;
char** kept_argv = nullptr;

}  // namespace

bool front_runs(std::string_view command) {
  return command == "info" || command == "poses" || command == "tree";
}

void keep_command_line(int argc, char** argv) {
  kept_argc = argc;
  kept_argv = argv;
}

void hand_over() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  std::vector<fs::path> tried;
  if (!error) {
    const fs::path dir = exe.parent_path();
    tried = {(dir / DYNCOMIC_FULL_FROM_BIN / "dyncomic-full").lexically_normal(),
             dir / "dyncomic-full"};
  }
  std::vector<char*> args(kept_argv, kept_argv + kept_argc);
  args.push_back(nullptr);
  int reason = ENOENT;
  for (const fs::path& full : tried) {
    ::execv(full.c_str(), args.data());
    reason = errno;  // only returns when it failed
  }
  std::cerr << "dyncomic: cannot run dyncomic-full, which draws and reads FBX, glTF and Collada"
            << " (" << std::strerror(reason) << "; looked for";
  for (const fs::path& full : tried) std::cerr << " " << full.string();
  std::cerr << "); reinstall dyncomic\n";
  std::exit(1);
}

}  // namespace cli

// The front reads no scene file: its Assimp reader is the hand-over, so the
// motion stage's load_motion, which calls read_scene_file for FBX, glTF
// and Collada, links here without the archive's Assimp reader (nor
// libassimp). Nothing has been written when a motion is read, so the whole
// command starts over cleanly.
SceneMotion read_scene_file(const std::string&, const SceneReadOptions&,
                            std::vector<std::string>*) {
  cli::hand_over();
}

}  // namespace dyncomic
