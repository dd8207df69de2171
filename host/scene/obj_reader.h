#pragma once
// Wavefront OBJ skin meshes: `v`, `vn` and `f` (v, v/vt, v//vn, v/vt/vn, negative indices,
// polygons fan-triangulated); every other statement is ignored. A corner's (position, normal)
// pair is one mesh vertex, so split normals stay split. Where a corner has no usable `vn`, its
// vertex gets the area-weighted normal of the kept triangles around its position.
//
// Syntax errors are fg::InputError "file:line: problem". Triangles with non-finite coordinates,
// out-of-range indices or zero area (after the transform) are dropped and counted in
// Mesh::dropped_triangles for the caller to warn about. parse_obj is a pure function of its
// bytes: no input crashes it, hangs it or makes it allocate more than a small multiple of the
// text's size.
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace fg::scene {

// `transform` takes the file's coordinates to world space; normals go through its inverse
// transpose, and a mirroring transform flips the winding so counter-clockwise stays outside.
Mesh parse_obj(std::string_view text, const std::string& source_name, const glm::mat4& transform);

Mesh load_obj(const std::filesystem::path& path, const glm::mat4& transform = glm::mat4(1));

} // namespace fg::scene
