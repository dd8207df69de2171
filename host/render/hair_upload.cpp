// upload_hair (scene_upload.h): HairArrays -> the per-point and per-strand texel buffers.
#include "render/scene_upload.h"
#include "bindings.h"
#include "render_layout.h"
#include "scene/groom.h"
#include "scene/mesh.h"

namespace fg::render {

std::vector<BoundTexels> upload_hair(vk::Context& ctx, const HairArrays& h) {
    std::vector<BoundTexels> out;
    auto add = [&](uint32_t binding, const auto& v, const char* name) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        out.push_back({binding, vk::TexelBuffer::create(ctx, std::span<const T>(v),
                                                        gpu::texel_format(binding), name)});
    };
    add(gpu::kBindingHairPoints, h.points, "hair points");
    add(gpu::kBindingHairFrames, h.frames, "hair frames");
    add(gpu::kBindingHairTangents, h.tangents, "hair tangents");
    add(gpu::kBindingPointStrand, h.point_strand, "point strand");
    add(gpu::kBindingStrands, h.strands, "strands");
    add(gpu::kBindingStrandNormals, h.strand_normals, "strand normals");
    return out;
}

} // namespace fg::render

namespace fg::render {

vk::TexelBuffer upload_skin_normals(vk::Context& ctx, const scene::Mesh& skin,
                                    std::span<const float> coverage) {
    std::vector<glm::vec4> texels;
    texels.reserve(skin.triangles.size() * 4);
    for (const glm::uvec3& t : skin.triangles) {
        const glm::vec3 a = skin.positions[t.x], b = skin.positions[t.y], c = skin.positions[t.z];
        const glm::vec3 g = glm::cross(b - a, c - a);
        const float gl = glm::length(g);
        const glm::vec3 ng = gl > 0.0f ? g / gl : glm::vec3(0.0f, 1.0f, 0.0f);
        for (uint32_t v : {t.x, t.y, t.z}) {
            glm::vec3 n = v < skin.normals.size() ? skin.normals[v] : ng;
            if (!(glm::length(n) > 0.0f)) n = ng;
            texels.emplace_back(n, v < coverage.size() ? coverage[v] : 1.0f);
        }
        texels.emplace_back(ng, 0.0f);
    }
    return vk::TexelBuffer::create(ctx, std::span<const glm::vec4>(texels),
                                   gpu::texel_format(gpu::kBindingSkinNormals), "skin normals");
}

scene::Groom groom_of(const HairArrays& hair) {
    scene::Groom g;
    g.source = "hair arrays";
    g.points.reserve(hair.points.size());
    g.radii.reserve(hair.points.size());
    for (const glm::vec4& p : hair.points) {
        g.points.emplace_back(p);
        g.radii.push_back(p.w);
    }
    g.strand_offsets = hair.strand_offsets;
    return g;
}

} // namespace fg::render
