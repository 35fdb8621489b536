// Where the command finds the shipped layouts, templates, fonts and example
// motion, and the other things the library leaves to its caller.
#pragma once

#include <cstdint>
#include <optional>

#include "dyncomic/layout/data_dirs.h"

namespace dyncomic::cli {

// The data folders searched, in order: $DYNCOMIC_DATA_DIR when set (a
// studio's own collection), ../share/dyncomic beside the executable (an
// installed or unpacked copy, wherever it was moved), and, for the binary
// in its build tree only, the source tree it was built from. Worked out once.
const DataDirs& data_dirs();

// $SOURCE_DATE_EPOCH as a document date (seconds since 1970, UTC) when set
// to a whole number of 0 or more; nullopt otherwise.
std::optional<std::int64_t> source_date_epoch();

}  // namespace dyncomic::cli
