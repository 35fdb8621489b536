#include "dyncomic/common/version.h"

namespace dyncomic {

std::string_view version() { return DYNCOMIC_VERSION; }

}  // namespace dyncomic
