#pragma once
// Everything the renderer consumes, as described by a scene file (docs/scene-format.md) and,
// after load_scene_assets, with its meshes and grooms loaded, transformed and checked.
// Angles are stored in degrees as written; lengths in scene units. The settings' defaults are the
// default member initializers below, the only ones: settings_schema.h describes each setting
// (key, flag, range, doc) and reads its default from here.
#include "scene/child_params.h"
#include "scene/groom.h"
#include "scene/groom_builder.h"
#include "scene/mesh.h"
#include "scene/procedural_groom.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fg::scene {

inline constexpr int kSceneFormatVersion = 1;

struct CameraKey {
    double frame = 0;
    glm::vec3 eye{0.0f}, target{0.0f};
};

// Orbit: eye and target turn about the line through `center` along `axis` by
// degrees_per_frame * (frame - first_frame), right-handed.
struct CameraOrbit {
    glm::vec3 center{0.0f};
    glm::vec3 axis{0.0f, 1.0f, 0.0f}; // unit
    float degrees_per_frame = 0;
};

enum class CameraMotion { Still, Keyframes, Orbit };

struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f}; // unit
    float fov_degrees = 40;         // vertical, in (0, 180)
    glm::uvec2 resolution{640, 480};
    int first_frame = 1, last_frame = 1;
    CameraMotion motion = CameraMotion::Still;
    std::vector<CameraKey> keys; // Keyframes: frames strictly increasing, linear in between
    CameraOrbit orbit;
};

enum class SkinShape { Obj, Sphere, Plane };

struct SkinSpec {
    std::string name;
    SkinShape shape = SkinShape::Obj;
    std::filesystem::path path;      // Obj: resolved against the scene file's folder
    glm::vec3 center{0.0f};          // Sphere, Plane
    float radius = 1;                // Sphere
    glm::vec2 size{1.0f, 1.0f};      // Plane: x by z
    int subdivisions = 4;            // Sphere: icosphere levels; Plane: squares per side
    glm::mat4 transform{1.0f};       // object to world
};

enum class GroomKind { Tfx, Hair, Procedural };

struct GroomSpec {
    std::string name;
    GroomKind kind = GroomKind::Tfx;
    std::filesystem::path path;        // Tfx, Hair
    GrowParams grow;                   // Procedural (seed and radii included)
    std::optional<std::size_t> skin;   // index into Scene::skins: grows on / projects roots to
    std::optional<glm::mat4> transform; // Tfx, Hair; unset: the skin's transform (shared frame)
    std::optional<float> root_radius, tip_radius; // unset: the file's, or derived (see docs)
    uint64_t seed = 1;                 // procedural growth and per-strand sample seeds
    ChildParams children;              // count 0: no children block (the guides only)
    bool has_children_block = false;   // the file gave one (--children applies to these)
    bool fit_to_skin = true;           // strand prep moves roots onto the skin (prep/skin_fit.h)
};

enum class LobeModel { ConeShell, KajiyaKay };

struct HairMaterial {
    glm::vec3 kd{0.35f, 0.22f, 0.12f};
    glm::vec3 ks{0.25f, 0.25f, 0.25f};
    LobeModel model = LobeModel::ConeShell;
    float diffuse_theta_min = 0;      // degrees from the tangent, 0 <= min <= max <= 180
    float diffuse_theta_max = 180;
    bool diffuse_importance = true;
    float specular_half_width = 10;   // degrees, [0, 90]; centred on the mirror cone
    float specular_shift = 0;         // degrees, [-90, 90]; longitudinal shift of that cone
    bool specular_importance = false;
    float kajiya_kay_exponent = 40;   // cos^n specular of the kajiya-kay model, n in [0, 1e4]
};

struct SkinMaterial {
    glm::vec3 albedo{0.5f, 0.4f, 0.35f};
};

enum class OcclusionMode { Volumetric, Raytraced, None };
enum class OcclusionNormal { Skin, RootTangent, Fixed };
// The auto layer's shape: a grid in space (render/occlusion_grid.h), or each strand's column of
// its root's neighbourhood (render/occlusion_density.h).
enum class LayerKind { Grid, Column };

struct Occlusion {
    OcclusionMode mode = OcclusionMode::Volumetric;
    // The layer's density: from the groom by default (density "auto", render/occlusion_density.h),
    // its optical depth scaled by density_scale; or hand-set, `density` being the whole layer's
    // optical depth along N_O (density_auto false).
    bool density_auto = true;
    float density_scale = 1;
    float density = 2;
    LayerKind layer = LayerKind::Grid;  // the auto density's shape
    std::optional<float> thickness;     // layer thickness, scene units; unset: derived
    // The hybrid: volumetric gather rays trace the hair BVH over this many layer thicknesses
    // from the shading point, the layer covering only the path beyond (0: off, layer only).
    float near_distance = 0;
    OcclusionNormal normal = OcclusionNormal::Skin;
    glm::vec3 fixed_normal{0.0f, 1.0f, 0.0f}; // Fixed: unit
    bool skin = true;                   // trace gather rays against the skin BVH
};

enum class EnvironmentKind { File, Sky, Constant };

struct Environment {
    EnvironmentKind kind = EnvironmentKind::Sky;
    std::filesystem::path path;        // File: lat-long .exr or .hdr, resolved
    glm::vec3 color{1.0f};             // Constant
    float intensity = 1;
    float rotation_degrees = 0;        // about +y
};

struct RenderSettings {
    uint32_t spp = 4;
    uint32_t diffuse_rays = 50;
    uint32_t specular_rays = 30;
    float diffuse_density = 2;  // pixels of screen length per diffuse cache point
    float specular_density = 2; // ... per specular cache point
    uint32_t min_points = 2;    // cache points per strand, clamp of n (docs/model.md 1.6)
    uint32_t max_points = 64;
    bool cache = true;
    // Skip the skin traversal of gather rays the culling masks prove miss it (the same image):
    // the command line's --cull-rays only, not a scene file field.
    bool cull_rays = false;
};

struct Scene {
    std::string source;                 // the scene file (or "built-in furball"), for messages
    std::filesystem::path base_dir;     // relative paths resolve against it
    Camera camera;
    std::vector<SkinSpec> skins;
    std::vector<GroomSpec> grooms;
    HairMaterial hair;
    SkinMaterial skin_material;
    Occlusion occlusion;
    Environment environment;
    RenderSettings render;

    // Filled by load_scene_assets(): one mesh per skin, one groom per groom spec.
    bool assets_loaded = false;
    std::vector<Mesh> meshes;
    std::vector<Groom> groom_data;
    std::vector<StrandDrops> groom_drops;
    std::vector<Groom> child_data;      // one per groom spec: its children (maybe none)
    std::vector<ChildStats> child_stats;
    std::vector<std::string> warnings; // "bear.tfx: dropped 12 strands (single point)"
};

} // namespace fg::scene
