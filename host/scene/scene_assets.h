#pragma once
// Loads what a parsed scene description refers to: skin meshes (OBJ files or procedural
// shapes, transformed to world space), grooms (TressFX, .hair or grown on their skin, with
// their radii), and checks that an environment file exists. Dropped triangles and strands
// become Scene::warnings.
#include "scene/scene.h"

namespace fg::scene {

// Throws InputError naming the scene file and the field whose file is missing or bad (errors
// inside a referenced file name that file and its line or byte offset).
void load_scene_assets(Scene& scene);

// Before the renderer allocates anything: the shading cache's smallest pool for the loaded
// guides and children (every strand in the frame, render_limits.h) against the storage-buffer
// budget. Throws InputError naming the children block and the largest count that fits.
// `cache` false (reference mode): nothing to check. Needs load_scene_assets() first.
void check_cache_budget(const Scene& scene, bool cache, bool specular);

// 1234567 -> "1,234,567" (messages).
std::string with_commas(uint64_t v);

// Radius defaults for a groom whose scene entry has no "radius" and whose file has no absolute
// radii (TressFX): the root radius is this fraction of the mean strand length, the tip radius a
// quarter of the root's.
inline constexpr float kDefaultRootRadiusPerLength = 0.02f;
inline constexpr float kDefaultTipPerRootRadius = 0.25f;

} // namespace fg::scene
