// The structure of a glTF 2.0 document, checked before Assimp reads it.
//
// Assimp 5.2's glTF 2.0 reader takes the properties the specification
// requires for granted: a channel without its target, an accessor without
// its componentType or an index past the end of its array make it
// dereference null or read uninitialised memory (found by fuzzing). So the
// document is checked here first, against the glTF 2.0 specification's
// required properties and index ranges (§5, "Properties Reference"), and a
// document that fails is refused with the first property at fault.
#pragma once

#include <string>
#include <string_view>

namespace dyncomic {

// Checks `file_bytes`, a whole .gltf file (JSON) or .glb container (its
// header and first chunk, glTF 2.0 §4.4: magic "glTF", version 2, the file's
// length, a JSON chunk). Throws InputError at `path`: at the line and column
// for JSON that does not parse, else naming the property, e.g.
// "not a valid glTF 2.0 document: animations[0].channels[1]: 'target' is
// missing". Where a property is in range, Assimp may still refuse the file
// (its own error), but not crash on it.
void check_gltf_document(std::string_view file_bytes, const std::string& path);

}  // namespace dyncomic
