#pragma once
// The skin culling masks of the gather rays (shaders/shared/ray_cull_layout.h): per strand and
// arc-length range the direction bins in which a ray from one of its shading points may hit the
// skin (bvh/direction_mask.h), built once per scene on the host and uploaded for
// kBindingRayCull. A static scene upload like the hair arrays.
#include "bvh/direction_mask.h"
#include "render/render_input.h"
#include "scene/mesh.h"
#include "vk/buffer.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace fg::render {

// Every ray origin of strand `strand`'s shading points in arc-length range `range`
// (ray_cull_layout.h, at s >= kRayCullMinS): that part of the centreline, grown by the ray
// origin's offset off it and rounding. No points when there are none (the mask is then full).
bvh::OriginHull ray_cull_origins(const HairArrays& hair, uint32_t strand, uint32_t range);

// kRayCullTexels RGBA32UI texels per strand, 2 per range (bit set: a ray in that bin may hit
// the skin). Spread over up to `threads` host threads (0: the hardware's); the result does not
// depend on it.
std::vector<glm::uvec4> skin_cull_masks(const HairArrays& hair, const scene::Mesh& skin,
                                        unsigned threads = 0);

vk::TexelBuffer upload_ray_cull(vk::Context& ctx, const std::vector<glm::uvec4>& texels);

} // namespace fg::render
