// A snapshot's picture as JSON: the `scene` of every node in
// `dyncomic tree --json FILE --scenes`, and what a page that draws comics in
// a browser reads. The schema is docs/scene-format.md; it is the Scene2D
// itself, every coordinate a whole number of picture units, so writing and
// reading it back loses nothing.
#pragma once

#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "dyncomic/snapshot/scene2d.h"

namespace dyncomic {

// `scene` as a JSON object; `joint_names[j]` names joint j in trajectories.
nlohmann::ordered_json scene_json(const Scene2D& scene, std::span<const std::string> joint_names);

// The Scene2D of a scene_json object, trajectories' joints looked up in
// `joint_names` (-1 when absent). Throws RequestError ("scene") when the
// object does not follow the schema.
Scene2D scene_from_json(const nlohmann::json& json, std::span<const std::string> joint_names);

// The number a BodySide has in the JSON: 0 centre, 1 left, 2 right.
int side_number(BodySide side);

}  // namespace dyncomic
