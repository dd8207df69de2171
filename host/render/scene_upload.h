#pragma once
// Static scene data on the device that the renderer itself lays out: the hair arrays and the
// skin's shading normals, each tagged with the binding it is read at. (The BVHs come from
// bvh/gpu_bvh.h, the environment from image/gpu_environment.h.)
#include "render/render_input.h"
#include "scene/groom.h"
#include "vk/buffer.h"

#include <cstdint>
#include <span>
#include <vector>

namespace fg::render {

struct BoundTexels {
    uint32_t binding;
    vk::TexelBuffer texels;
};

std::vector<BoundTexels> upload_hair(vk::Context& ctx, const HairArrays& hair);

// Per triangle 4 RGBA32F texels: the three vertex normals, each with its vertex's fur coverage
// in w (fur_coverage.h; 1 where `coverage` has no entry), and the geometric normal.
vk::TexelBuffer upload_skin_normals(vk::Context& ctx, const scene::Mesh& skin,
                                    std::span<const float> coverage);

// The groom a hair BVH is built from, recovered from the arrays.
scene::Groom groom_of(const HairArrays& hair);

} // namespace fg::render
