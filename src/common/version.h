// The version of the library, as the command line and document metadata show it.
#pragma once

#include <string_view>

namespace dyncomic {

// "0.1.0": the project's version (CMakeLists.txt).
std::string_view version();

}  // namespace dyncomic
