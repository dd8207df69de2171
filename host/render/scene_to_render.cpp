#include "render/scene_to_render.h"

#include "scene/camera_motion.h"

#include <glm/gtc/constants.hpp>

namespace fg::render {

HairArrays hair_arrays(const scene::PreparedHair& p) {
    HairArrays h;
    const scene::Groom& g = p.hair;
    const std::size_t n = g.points.size();
    h.points.resize(n);
    h.frames.resize(n);
    h.tangents.resize(n);
    h.point_strand.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        h.points[i] = glm::vec4(g.points[i], g.radii[i]);
        h.frames[i] = glm::vec4(p.frame_x[i], p.arc[i]);
        h.tangents[i] = glm::vec4(p.tangents[i], p.heights[i]);
    }
    const std::size_t strands = g.strand_count();
    h.strands.resize(strands);
    h.strand_normals.resize(strands);
    for (std::size_t s = 0; s < strands; ++s) {
        const uint32_t first = g.strand_offsets[s], count = g.strand_offsets[s + 1] - first;
        for (uint32_t i = first; i < first + count; ++i) h.point_strand[i] = uint32_t(s);
        h.strands[s] = {first, count, p.seeds[s], 0u};
        h.strand_normals[s] = glm::vec4(p.occlusion_normals[s], p.lengths[s]);
    }
    h.strand_offsets = g.strand_offsets;
    if (h.strand_offsets.empty()) h.strand_offsets.push_back(0);
    return h;
}

namespace {

scene::Mesh merge_skins(const std::vector<scene::Mesh>& meshes) {
    scene::Mesh out;
    out.source = meshes.size() == 1 ? meshes[0].source : "skins";
    for (const scene::Mesh& m : meshes) {
        const uint32_t base = uint32_t(out.positions.size());
        out.positions.insert(out.positions.end(), m.positions.begin(), m.positions.end());
        out.normals.insert(out.normals.end(), m.normals.begin(), m.normals.end());
        out.normals.resize(out.positions.size(), glm::vec3(0.0f));
        for (const glm::uvec3& t : m.triangles) out.triangles.push_back(t + base);
        out.dropped_triangles += m.dropped_triangles;
    }
    return out;
}

image::Environment environment_of(const scene::Environment& e) {
    switch (e.kind) {
    case scene::EnvironmentKind::Constant: return image::constant_environment(e.color, e.intensity);
    case scene::EnvironmentKind::File:
        return image::load_environment(e.path, e.intensity, e.rotation_degrees);
    case scene::EnvironmentKind::Sky: break;
    }
    return image::sky_environment({}, e.intensity);
}

} // namespace

std::unique_ptr<RenderSetup> make_render_setup(const scene::Scene& s, const std::vector<bvh::Bvh>* skin_bvhs) {
    auto setup = std::make_unique<RenderSetup>();
    const scene::PreparedHair prepared = scene::prepare_hair(s, {}, skin_bvhs);
    setup->hair = hair_arrays(prepared);
    setup->prep = prepared.stats;
    setup->layer_thickness = prepared.layer_thickness;
    setup->skin = merge_skins(s.meshes);
    for (const scene::Mesh& m : s.meshes) setup->scene.skin_parts.push_back(uint32_t(m.triangles.size()));
    setup->environment = environment_of(s.environment);

    RenderScene& r = setup->scene;
    r.hair = &setup->hair;
    r.skin = setup->skin.triangles.empty() ? nullptr : &setup->skin;
    r.environment = &setup->environment;
    set_render_settings(s, *setup);
    return setup;
}

void set_render_settings(const scene::Scene& s, RenderSetup& setup) {
    RenderScene& r = setup.scene;
    r.skin_albedo = s.skin_material.albedo;
    const scene::HairMaterial& m = s.hair;
    HairMaterial& hm = r.hair_material;
    hm.kd = m.kd;
    hm.ks = m.ks;
    hm.diffuse_th_min = glm::radians(m.diffuse_theta_min);
    hm.diffuse_th_max = glm::radians(m.diffuse_theta_max);
    hm.specular_half_width = glm::radians(m.specular_half_width);
    hm.specular_shift = glm::radians(m.specular_shift);
    hm.diffuse_importance = m.diffuse_importance;
    hm.specular_importance = m.specular_importance;
    hm.model = m.model == scene::LobeModel::KajiyaKay ? LobeModel::KajiyaKay : LobeModel::ConeShell;
    hm.kk_exponent = m.kajiya_kay_exponent;
    r.occlusion.mode = s.occlusion.mode == scene::OcclusionMode::None ? OcclusionMode::None
                       : s.occlusion.mode == scene::OcclusionMode::Raytraced
                           ? OcclusionMode::Raytraced
                           : OcclusionMode::Volumetric;
    r.occlusion.density = s.occlusion.density;
    r.occlusion.density_auto = s.occlusion.density_auto;
    r.occlusion.density_scale = s.occlusion.density_scale;
    r.occlusion.layer_grid = s.occlusion.layer == scene::LayerKind::Grid;
    r.occlusion.skin = s.occlusion.skin;
    r.occlusion.near_distance = s.occlusion.near_distance;
    r.occlusion.layer_thickness = setup.layer_thickness;

    Quality& q = setup.quality;
    q.spp = s.render.spp;
    q.diffuse_rays = s.render.diffuse_rays;
    q.specular_rays = s.render.specular_rays;
    q.use_cache = s.render.cache;
    q.cull_rays = s.render.cull_rays;
    q.cache.diffuse_density_px = s.render.diffuse_density;
    q.cache.specular_density_px = s.render.specular_density;
    q.cache.min_points = float(s.render.min_points);
    q.cache.max_points = float(s.render.max_points);
}

CameraDesc camera_for_frame(const scene::Scene& s, int frame) {
    const scene::CameraPose pose = scene::camera_at(s.camera, double(frame));
    CameraDesc c;
    c.eye = pose.eye;
    c.target = pose.target;
    c.up = pose.up;
    c.fov_y_degrees = s.camera.fov_degrees;
    c.width = s.camera.resolution.x;
    c.height = s.camera.resolution.y;
    return c;
}

} // namespace fg::render
