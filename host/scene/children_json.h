#pragma once
// The `children` block of a groom in the scene file (docs/scene-format.md): child strands
// generated from the guides at load time (child_strands.h).
#include "scene/child_params.h"
#include "scene/json_fields.h"

namespace fg::scene {

// `value` is the groom's "children" object; every field range-checked, errors name the field.
ChildParams parse_children(const JsonValue& value);

} // namespace fg::scene
