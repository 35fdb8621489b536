// Turning byte offsets into line and column numbers.
//
// pugixml and our own tokenizers report byte offsets; users want `file:line:col`.
#pragma once

#include <cstddef>
#include <string_view>

#include "dyncomic/common/error.h"

namespace dyncomic {

// The 1-based line and column of byte `offset` in `text`. Lines end at LF,
// CRLF or a lone CR (all three occur in real BVH files); the column counts
// bytes from the line's start, plus one.
SourceLocation location_at(std::string_view text, std::size_t offset, std::string file);

}  // namespace dyncomic
