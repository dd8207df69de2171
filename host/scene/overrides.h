#pragma once
// Command-line overrides of a scene's render settings (`--spp 16`, `--cache off`, ...), checked
// against the same limits as the scene file.
#include "scene/scene.h"

#include <span>
#include <string_view>

namespace fg::scene {

// Keys: spp, diffuse-rays, specular-rays, diffuse-density, specular-density, min-points,
// max-points, cache (on|off), occlusion (volumetric|raytraced|none), lobes
// (cone-shell|kajiya-kay), resolution (WxH). Throws InputError "--spp: must be an integer in
// [1, 65536], got 'x'" (and suggests the nearest key for an unknown one).
void apply_override(Scene& scene, std::string_view key, std::string_view value);

// Every key apply_override takes, for the CLI's usage text.
std::span<const std::string_view> override_keys();

} // namespace fg::scene
