// What the explore stage's pages (the explorer, docs/explorer.md, and the
// catalog page, docs/catalog.md) embed of a snapshot tree, and how they are
// put together: one self-contained HTML file each, the data in a
// <script type="application/json"> element, every coordinate a whole
// number of picture units, long lists of them packed as differences.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "dyncomic/layout/comic_template.h"
#include "dyncomic/snapshot/scene2d.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

// The pages' scenes are in whole numbers of this many picture units
// (page_data.cpp says why); the explorer's projections map to them.
inline constexpr double kSceneQuantum = 4;

// `values` as the pages' packed integers: each the difference from the
// value `lag` places earlier (from 0 for the first `lag`), zigzag-coded
// (0, −1, 1, −2, … as 0, 1, 2, 3, …) in base64 digits of five bits each, the
// lowest first, the digit's sixth bit set on all but the last (a source
// map's "base64 VLQ"). A figure's coordinates differ little from their
// neighbours', so most take one or two characters: a third of their JSON
// numbers. The pages' dyncomicUnpack (draw.js) reads them.
std::string packed_ints(std::span<const long> values, int lag);

// The template's colours and widths as the pages draw them (the `look` of
// docs/explorer.md).
nlohmann::ordered_json look_json(const ComicTemplate& look);

// compose/'s panel and row bounds and the screen's panel height and gutter
// (the `rows` of docs/explorer.md): the rules the pages repeat.
nlohmann::ordered_json row_rules_json();

// Every node of `tree` as the pages draw it (docs/explorer.md, `nodes[i]`):
// frames, children, parent, combining complexity, view, aspect and the
// scene `scenes[i]` (the picture of node i), flattened, in whole
// kSceneQuantum units, and packed.
nlohmann::ordered_json tree_nodes_json(const SnapshotTree& tree, std::span<const Scene2D> scenes);

// JSON text made safe inside <script type="application/json">: '<', '>' and
// '&' (and U+2028, U+2029, which some parsers take for line ends) as \u
// escapes, so no text of the data can end the script element.
std::string script_safe_json(std::string_view json);

// Text made safe as HTML character data and attribute values.
std::string html_escaped(std::string_view text);

// JSON as the pages embed it: compact, invalid UTF-8 in strings replaced
// rather than refused (a title is any text), script-safe.
std::string embedded_json(const nlohmann::ordered_json& json);

// `page_template` with each marker (e.g. "@TITLE@") replaced by its text, in
// one pass: what is put in is never searched for markers.
std::string filled_template(std::string_view page_template,
                            std::span<const std::pair<std::string_view, std::string_view>> texts);

}  // namespace dyncomic
