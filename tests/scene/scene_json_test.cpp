// The scene file: every documented field is read, defaults apply, and mistakes give errors
// naming the file and the JSON path.
#include "prep/child_strands.h"
#include "scene/default_scene.h"
#include "scene/hair_writer.h"
#include "scene/scene_json.h"
#include "scene_test_util.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <fstream>
#include <iterator>

namespace fg::test {
namespace {

using namespace fg::scene;

Scene describe(const std::string& json) { return parse_scene_description(json, "/scenes", "s.json"); }

// A minimal valid scene with `extra` fields spliced in at the top level.
std::string minimal(const std::string& extra = "") {
    return R"({"furgather_scene": 1, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]})" +
           (extra.empty() ? std::string() : ", " + extra) + "}";
}

::testing::AssertionResult bad(const std::string& json, std::initializer_list<std::string> parts) {
    return throws_input_error([&] { describe(json); }, parts);
}

const char* kEveryField = R"({
  "furgather_scene": 1,
  "description": "all fields",
  "camera": {"eye": [1, 2, 3], "target": [0, 1, 0], "up": [0, 0, 2], "fov": 30,
             "resolution": [800, 600], "frames": [5, 20],
             "orbit": {"center": [0, 0, 1], "axis": [0, 2, 0], "degrees_per_frame": 3}},
  "skins": [
    {"name": "body", "obj": "meshes/body.obj",
     "transform": {"translate": [1, 0, 0], "rotate": [0, 90, 0], "scale": 2}},
    {"name": "ball", "sphere": {"center": [0, 5, 0], "radius": 0.5, "subdivisions": 3}},
    {"name": "floor", "plane": {"center": [0, -1, 0], "size": [10, 20], "subdivisions": 4},
     "transform": {"matrix": [[1, 0, 0, 0], [0, 1, 0, 2], [0, 0, 1, 0], [0, 0, 0, 1]]}}
  ],
  "grooms": [
    {"name": "fur", "tfx": "/abs/fur.tfx", "skin": "body", "radius": {"root": 0.1, "tip": 0.02},
     "transform": {"scale": [1, 2, 3]}, "seed": 9},
    {"name": "strands", "hair": "x.hair", "skin": null, "fit_to_skin": false},
    {"name": "fuzz", "skin": "ball", "seed": 77,
     "procedural": {"count": 1000, "length": 0.2, "length_variation": 0.1, "points": 9,
                    "curl": {"radius": 0.01, "turns": 3}, "gravity": 0.5,
                    "clump": {"count": 10, "strength": 0.25}}},
    {"name": "moss", "skin": "floor", "procedural": {"density": 50, "length": 0.05}}
  ],
  "hair_material": {"kd": [0.1, 0.2, 0.3], "ks": [0.4, 0.5, 0.6], "model": "kajiya-kay",
                    "diffuse": {"theta_min": 10, "theta_max": 170, "importance": false},
                    "specular": {"half_width": 20, "shift": -5, "importance": true, "exponent": 80}},
  "skin_material": {"albedo": [0.7, 0.6, 0.5]},
  "occlusion": {"mode": "raytraced", "density": 5, "thickness": 0.3,
                "normal_override": [0, 3, 4], "skin": false},
  "environment": {"type": "file", "path": "env/sky.HDR", "intensity": 2.5, "rotation": 90},
  "render": {"spp": 16, "diffuse_rays": 64, "specular_rays": 0, "diffuse_density": 3.5,
             "specular_density": 1.5, "min_points": 4, "max_points": 128, "cache": false}
})";

TEST(SceneJson, EveryDocumentedFieldIsRead) {
    const Scene s = describe(kEveryField);
    EXPECT_EQ(s.source, "s.json");
    const Camera& c = s.camera;
    EXPECT_EQ(c.eye, glm::vec3(1, 2, 3));
    EXPECT_EQ(c.target, glm::vec3(0, 1, 0));
    EXPECT_EQ(c.up, glm::vec3(0, 0, 1)); // normalized
    EXPECT_EQ(c.fov_degrees, 30.0f);
    EXPECT_EQ(c.resolution, glm::uvec2(800, 600));
    EXPECT_EQ(c.first_frame, 5);
    EXPECT_EQ(c.last_frame, 20);
    EXPECT_EQ(c.motion, CameraMotion::Orbit);
    EXPECT_EQ(c.orbit.center, glm::vec3(0, 0, 1));
    EXPECT_EQ(c.orbit.axis, glm::vec3(0, 1, 0));
    EXPECT_EQ(c.orbit.degrees_per_frame, 3.0f);

    ASSERT_EQ(s.skins.size(), 3u);
    EXPECT_EQ(s.skins[0].shape, SkinShape::Obj);
    EXPECT_EQ(s.skins[0].path, std::filesystem::path("/scenes/meshes/body.obj"));
    const glm::vec4 moved = s.skins[0].transform * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(moved.x, 1.0f, 1e-6f); // scale 2, rotate 90 about y: +x -> -z, then +1 in x
    EXPECT_NEAR(moved.z, -2.0f, 1e-6f);
    EXPECT_EQ(s.skins[1].shape, SkinShape::Sphere);
    EXPECT_EQ(s.skins[1].center, glm::vec3(0, 5, 0));
    EXPECT_EQ(s.skins[1].radius, 0.5f);
    EXPECT_EQ(s.skins[1].subdivisions, 3);
    EXPECT_EQ(s.skins[2].shape, SkinShape::Plane);
    EXPECT_EQ(s.skins[2].size, glm::vec2(10, 20));
    EXPECT_EQ(s.skins[2].subdivisions, 4);
    EXPECT_EQ(s.skins[2].transform[3], glm::vec4(0, 2, 0, 1)); // rows as written: y += 2

    ASSERT_EQ(s.grooms.size(), 4u);
    const GroomSpec& fur = s.grooms[0];
    EXPECT_EQ(fur.kind, GroomKind::Tfx);
    EXPECT_EQ(fur.path, std::filesystem::path("/abs/fur.tfx"));
    EXPECT_EQ(fur.skin, std::optional<std::size_t>(0));
    EXPECT_EQ(*fur.root_radius, 0.1f);
    EXPECT_EQ(*fur.tip_radius, 0.02f);
    EXPECT_EQ((*fur.transform)[2][2], 3.0f);
    EXPECT_EQ(fur.seed, 9u);
    EXPECT_EQ(s.grooms[1].kind, GroomKind::Hair);
    EXPECT_FALSE(s.grooms[1].skin.has_value());
    EXPECT_FALSE(s.grooms[1].fit_to_skin);
    EXPECT_TRUE(s.grooms[0].fit_to_skin);
    EXPECT_EQ(s.grooms[1].path, std::filesystem::path("/scenes/x.hair"));
    const GrowParams& g = s.grooms[2].grow;
    EXPECT_EQ(s.grooms[2].kind, GroomKind::Procedural);
    EXPECT_EQ(s.grooms[2].skin, std::optional<std::size_t>(1));
    EXPECT_EQ(g.seed, 77u);
    EXPECT_EQ(g.count, 1000u);
    EXPECT_EQ(g.length, 0.2f);
    EXPECT_EQ(g.length_variation, 0.1f);
    EXPECT_EQ(g.points, 9u);
    EXPECT_EQ(g.curl_radius, 0.01f);
    EXPECT_EQ(g.curl_turns, 3.0f);
    EXPECT_EQ(g.gravity, 0.5f);
    EXPECT_EQ(g.clump_count, 10u);
    EXPECT_EQ(g.clump_strength, 0.25f);
    EXPECT_EQ(s.grooms[3].grow.density, 50.0);
    EXPECT_EQ(s.grooms[3].grow.count, 0u);

    const HairMaterial& h = s.hair;
    EXPECT_EQ(h.kd, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(h.ks, glm::vec3(0.4f, 0.5f, 0.6f));
    EXPECT_EQ(h.model, LobeModel::KajiyaKay);
    EXPECT_EQ(h.diffuse_theta_min, 10.0f);
    EXPECT_EQ(h.diffuse_theta_max, 170.0f);
    EXPECT_FALSE(h.diffuse_importance);
    EXPECT_EQ(h.specular_half_width, 20.0f);
    EXPECT_EQ(h.specular_shift, -5.0f);
    EXPECT_TRUE(h.specular_importance);
    EXPECT_EQ(h.kajiya_kay_exponent, 80.0f);
    EXPECT_EQ(s.skin_material.albedo, glm::vec3(0.7f, 0.6f, 0.5f));

    EXPECT_EQ(s.occlusion.mode, OcclusionMode::Raytraced);
    EXPECT_EQ(s.occlusion.density, 5.0f);
    EXPECT_EQ(s.occlusion.thickness, std::optional<float>(0.3f));
    EXPECT_EQ(s.occlusion.normal, OcclusionNormal::Fixed);
    EXPECT_NEAR(s.occlusion.fixed_normal.y, 0.6f, 1e-7f);
    EXPECT_NEAR(s.occlusion.fixed_normal.z, 0.8f, 1e-7f);
    EXPECT_FALSE(s.occlusion.skin);

    EXPECT_EQ(s.environment.kind, EnvironmentKind::File);
    EXPECT_EQ(s.environment.path, std::filesystem::path("/scenes/env/sky.HDR"));
    EXPECT_EQ(s.environment.intensity, 2.5f);
    EXPECT_EQ(s.environment.rotation_degrees, 90.0f);

    const RenderSettings& r = s.render;
    EXPECT_EQ(r.spp, 16u);
    EXPECT_EQ(r.diffuse_rays, 64u);
    EXPECT_EQ(r.specular_rays, 0u);
    EXPECT_EQ(r.diffuse_density, 3.5f);
    EXPECT_EQ(r.specular_density, 1.5f);
    EXPECT_EQ(r.min_points, 4u);
    EXPECT_EQ(r.max_points, 128u);
    EXPECT_FALSE(r.cache);
}

TEST(SceneJson, DefaultsApplyToEverythingLeftOut) {
    const Scene s = describe(minimal());
    const Scene d; // the documented defaults are the struct's initializers
    EXPECT_EQ(s.camera.up, glm::vec3(0, 1, 0));
    EXPECT_EQ(s.camera.fov_degrees, 40.0f);
    EXPECT_EQ(s.camera.resolution, glm::uvec2(640, 480));
    EXPECT_EQ(s.camera.first_frame, 1);
    EXPECT_EQ(s.camera.last_frame, 1);
    EXPECT_EQ(s.camera.motion, CameraMotion::Still);
    EXPECT_TRUE(s.skins.empty());
    EXPECT_TRUE(s.grooms.empty());
    EXPECT_EQ(s.hair.model, LobeModel::ConeShell);
    EXPECT_EQ(s.hair.diffuse_theta_min, 0.0f);
    EXPECT_EQ(s.hair.diffuse_theta_max, 180.0f);
    EXPECT_TRUE(s.hair.diffuse_importance);
    EXPECT_FALSE(s.hair.specular_importance);
    EXPECT_EQ(s.hair.kd, d.hair.kd);
    EXPECT_EQ(s.occlusion.mode, OcclusionMode::Volumetric);
    EXPECT_FALSE(s.occlusion.thickness.has_value());
    EXPECT_EQ(s.occlusion.normal, OcclusionNormal::Skin);
    EXPECT_TRUE(s.occlusion.skin);
    EXPECT_EQ(s.environment.kind, EnvironmentKind::Sky);
    EXPECT_EQ(s.environment.intensity, 1.0f);
    EXPECT_EQ(s.render.spp, 4u);
    EXPECT_EQ(s.render.diffuse_rays, 50u);
    EXPECT_EQ(s.render.specular_rays, 30u);
    EXPECT_TRUE(s.render.cache);

    // Inside objects too: a groom with only its source gets the first skin, seed 1, no radius.
    const Scene g = describe(minimal(R"("skins": [{"sphere": {}}], "grooms": [{"procedural": {"count": 5, "length": 2}}])"));
    EXPECT_EQ(g.skins[0].name, "skin0");
    EXPECT_EQ(g.skins[0].radius, 1.0f);
    EXPECT_EQ(g.skins[0].subdivisions, 5);
    EXPECT_EQ(g.grooms[0].name, "groom0");
    EXPECT_EQ(g.grooms[0].skin, std::optional<std::size_t>(0));
    EXPECT_EQ(g.grooms[0].seed, 1u);
    EXPECT_TRUE(g.grooms[0].fit_to_skin);
    EXPECT_EQ(g.grooms[0].grow.points, 16u);
    EXPECT_EQ(g.grooms[0].grow.root_radius, 0.04f); // 2% of the length
    EXPECT_EQ(g.grooms[0].grow.tip_radius, 0.01f);
}

TEST(SceneJson, UnknownFieldsSuggestTheClosestName) {
    EXPECT_TRUE(bad(R"({"furgather_scene": 1, "camera": {"eye": [0,0,5], "target": [0,0,0], "fvo": 30}})",
                    {"s.json: camera.fvo: unknown field; did you mean 'fov'?"}));
    EXPECT_TRUE(bad(minimal(R"("rendr": {})"), {"s.json: rendr: unknown field; did you mean 'render'?"}));
    EXPECT_TRUE(bad(minimal(R"("render": {"diffuse_ray": 3})"),
                    {"render.diffuse_ray: unknown field; did you mean 'diffuse_rays'?"}));
    EXPECT_TRUE(bad(minimal(R"("skins": [{"sphere": {"radius": 1}}], "grooms": [{"procedural": {"count": 1, "length": 1, "curl": {"turn": 2}}}])"),
                    {"grooms[0].procedural.curl.turn: unknown field; did you mean 'turns'?"}));
    // Nothing close: the known names are listed.
    EXPECT_TRUE(bad(minimal(R"("zzzzzzzz": 1)"), {"zzzzzzzz: unknown field (known: furgather_scene, description, camera"}));
    // Bad choices suggest too.
    EXPECT_TRUE(bad(minimal(R"("occlusion": {"mode": "volumetirc"})"),
                    {"occlusion.mode: must be one of 'volumetric', 'raytraced', 'none', got 'volumetirc'; did you mean 'volumetric'?"}));
}

TEST(SceneJson, WrongTypesAndRangesNameThePath) {
    EXPECT_TRUE(bad(minimal(R"("render": {"spp": "four"})"), {"s.json: render.spp: must be an integer, got a string"}));
    EXPECT_TRUE(bad(minimal(R"("render": {"diffuse_rays": -1})"), {"render.diffuse_rays: must be in [0, 4096], got -1"}));
    EXPECT_TRUE(bad(minimal(R"("render": {"spp": 2.5})"), {"render.spp: must be an integer, got 2.5"}));
    EXPECT_TRUE(bad(minimal(R"("render": {"min_points": 8, "max_points": 4})"), {"render.min_points: must not exceed max_points"}));
    EXPECT_TRUE(bad(minimal(R"("render": {"diffuse_density": 0})"), {"render.diffuse_density: must be in (0, 100000], got 0"}));
    EXPECT_TRUE(bad(minimal(R"("render": {"cache": 1})"), {"render.cache: must be true or false, got a number"}));
    EXPECT_TRUE(bad(minimal(R"("skins": [{"sphere": {}}], "grooms": [{"procedural": {"count": 5, "length": 2}, "fit_to_skin": "yes"}])"),
                    {"grooms[0].fit_to_skin: must be true or false, got a string"}));
    EXPECT_TRUE(bad(R"({"furgather_scene": 1, "camera": {"eye": [0,0,5], "target": [0,0,0], "fov": 0}})",
                    {"camera.fov: must be in (0, 180), got 0"}));
    EXPECT_TRUE(bad(R"({"furgather_scene": 1, "camera": {"eye": [0,0,5], "target": [0,0,0], "resolution": [16385, 10]}})",
                    {"camera.resolution[0]: must be in [1, 16384], got 16385"}));
    EXPECT_TRUE(bad(R"({"furgather_scene": 1, "camera": {"eye": [0,0,5], "target": [0,0,0], "resolution": [0, 10]}})",
                    {"camera.resolution[0]: must be in [1, 16384], got 0"}));
    EXPECT_TRUE(bad(R"({"furgather_scene": 1, "camera": {"eye": [0,0], "target": [0,0,0]}})",
                    {"camera.eye: must have 3 elements, got 2"}));
    EXPECT_TRUE(bad(R"({"furgather_scene": 1, "camera": {"eye": [0,0,5], "target": [0,0,5]}})",
                    {"camera.target: must differ from eye"}));
    EXPECT_TRUE(bad(R"({"furgather_scene": 1, "camera": {"eye": [0,5,0], "target": [0,0,0]}})",
                    {"camera.up: is parallel to the view direction"}));
    EXPECT_TRUE(bad(minimal(R"("hair_material": {"diffuse": {"theta_min": 100, "theta_max": 50}})"),
                    {"hair_material.diffuse.theta_min: must not exceed theta_max"}));
    EXPECT_TRUE(bad(minimal(R"("hair_material": {"kd": [0.5, 1.5, 0]})"), {"hair_material.kd[1]: must be in [0, 1], got 1.5"}));
    EXPECT_TRUE(bad(minimal(R"("hair_material": {"specular": {"half_width": 91}})"), {"hair_material.specular.half_width"}));
    EXPECT_TRUE(bad(minimal(R"("occlusion": {"thickness": -1})"), {"occlusion.thickness: must be in (0, "}));
    EXPECT_TRUE(bad(minimal(R"("occlusion": {"normal_override": [0, 0, 0]})"), {"occlusion.normal_override: must be a non-zero vector"}));
    EXPECT_TRUE(bad(minimal(R"("environment": {"type": "file", "path": "sky.png"})"), {"environment.path: must be a lat-long .exr or Radiance .hdr"}));
    EXPECT_TRUE(bad(minimal(R"("environment": {"type": "sky", "path": "sky.hdr"})"), {"environment.path: only an environment of type 'file'"}));
    EXPECT_TRUE(bad(minimal(R"("environment": {"type": "file"})"), {"environment.path: missing (required)"}));
    // JSON has no NaN; the nearest a file gets is a number too large for a double.
    EXPECT_TRUE(bad(minimal(R"("render": {"diffuse_density": 1e400})"), {"s.json"}));
    EXPECT_TRUE(bad(minimal(R"("render": {"diffuse_density": NaN})"), {"s.json: line 1"}));
    EXPECT_TRUE(bad(minimal(R"("render": [])"), {"render: must be an object, got an array"}));
}

TEST(SceneJson, OcclusionAndEnvironmentForms) {
    const Scene a = describe(minimal(R"("occlusion": {"thickness": "auto", "normal_override": "from_root_tangent"},
                                         "environment": {"type": "constant", "color": [2, 1, 0.5]})"));
    EXPECT_FALSE(a.occlusion.thickness.has_value());
    EXPECT_EQ(a.occlusion.normal, OcclusionNormal::RootTangent);
    EXPECT_EQ(a.environment.kind, EnvironmentKind::Constant);
    EXPECT_EQ(a.environment.color, glm::vec3(2, 1, 0.5f));
    EXPECT_TRUE(bad(minimal(R"("occlusion": {"thickness": "automatic"})"), {"occlusion.thickness: must be one of 'auto'"}));
    EXPECT_TRUE(bad(minimal(R"("occlusion": {"normal_override": "from_root"})"),
                    {"occlusion.normal_override: must be one of 'from_root_tangent', got 'from_root'"}));
    EXPECT_TRUE(bad(minimal(R"("environment": {"type": "sky", "color": [1, 1, 1]})"), {"environment.color: only an environment of type 'constant'"}));
}

TEST(SceneJson, DensityIsAutoByDefaultANumberOverridesIt) {
    const Scene d = describe(minimal(""));
    EXPECT_TRUE(d.occlusion.density_auto);
    EXPECT_EQ(d.occlusion.density_scale, 1.0f);
    const Scene a = describe(minimal(R"("occlusion": {"density": "auto", "density_scale": 0.5})"));
    EXPECT_TRUE(a.occlusion.density_auto);
    EXPECT_EQ(a.occlusion.density_scale, 0.5f);
    const Scene n = describe(minimal(R"("occlusion": {"density": 1.5})"));
    EXPECT_FALSE(n.occlusion.density_auto);
    EXPECT_EQ(n.occlusion.density, 1.5f);
    EXPECT_TRUE(bad(minimal(R"("occlusion": {"density": "automatic"})"), {"occlusion.density: must be one of 'auto'"}));
    EXPECT_TRUE(bad(minimal(R"("occlusion": {"density": 2, "density_scale": 2})"),
                    {"occlusion.density_scale: scales the auto density only"}));
    EXPECT_TRUE(bad(minimal(R"("occlusion": {"density_scale": -1})"), {"occlusion.density_scale: must be in [0, "}));
    EXPECT_TRUE(bad(minimal(R"("occlusion": {"density": -1})"), {"occlusion.density: must be in [0, "}));
}

TEST(SceneJson, NearDistanceIsOffByDefault) {
    EXPECT_EQ(describe(minimal("")).occlusion.near_distance, 0.0f);
    EXPECT_EQ(describe(minimal(R"("occlusion": {"near_distance": 0.5})")).occlusion.near_distance, 0.5f);
    EXPECT_TRUE(bad(minimal(R"("occlusion": {"near_distance": -0.1})"), {"occlusion.near_distance: must be in [0, "}));
    EXPECT_TRUE(bad(minimal(R"("occlusion": {"near_distance": "far"})"), {"occlusion.near_distance"}));
}

TEST(SceneJson, SkinsAndGroomsAreCheckedAgainstEachOther) {
    EXPECT_TRUE(bad(minimal(R"("grooms": [{"procedural": {"count": 5, "length": 1}}])"),
                    {"grooms[0].skin: a procedural groom needs a skin"}));
    EXPECT_TRUE(bad(minimal(R"("skins": [{"name": "body", "sphere": {}}], "grooms": [{"skin": "bdy", "tfx": "a.tfx"}])"),
                    {"grooms[0].skin: unknown skin 'bdy'; did you mean 'body'?"}));
    EXPECT_TRUE(bad(minimal(R"("skins": [{"name": "a", "sphere": {}}, {"name": "a", "plane": {}}])"),
                    {"skins[1]: the name 'a' is used twice"}));
    EXPECT_TRUE(bad(minimal(R"("skins": [{"sphere": {}, "obj": "x.obj"}])"), {"skins[0]: needs exactly one of obj, sphere, plane"}));
    EXPECT_TRUE(bad(minimal(R"("grooms": [{}])"), {"grooms[0]: needs exactly one of tfx, hair, procedural"}));
    EXPECT_TRUE(bad(minimal(R"("skins": [{"sphere": {}}], "grooms": [{"procedural": {"count": 5, "density": 3, "length": 1}}])"),
                    {"grooms[0].procedural: give exactly one of count and density"}));
    EXPECT_TRUE(bad(minimal(R"("skins": [{"sphere": {}}], "grooms": [{"procedural": {"count": 5, "length": 1}, "transform": {}}])"),
                    {"grooms[0].transform: a procedural groom grows on its"}));
    EXPECT_TRUE(bad(minimal(R"("skins": [{"sphere": {}, "transform": {"scale": 0}}])"), {"skins[0].transform.scale: must not be zero"}));
    EXPECT_TRUE(bad(minimal(R"("skins": [{"sphere": {}, "transform": {"matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[1,0,0,1]]}}])"),
                    {"skins[0].transform.matrix[3]: the last row must be [0, 0, 0, 1]"}));
    EXPECT_TRUE(bad(minimal(R"("skins": [{"sphere": {"subdivisions": 9}}])"), {"skins[0].sphere.subdivisions: must be in [0, 8], got 9"}));
    EXPECT_TRUE(bad(minimal(R"("grooms": [{"tfx": ""}])"), {"grooms[0].tfx: must be a file path"}));
}

TEST(SceneJson, VersionSyntaxAndDuplicates) {
    EXPECT_TRUE(bad(R"({"camera": {"eye": [0,0,5], "target": [0,0,0]}})", {"s.json: furgather_scene: missing"}));
    EXPECT_TRUE(bad(R"({"furgather_scene": 2, "camera": {"eye": [0,0,5], "target": [0,0,0]}})",
                    {"furgather_scene: version 2 is newer than this furgather reads (1)"}));
    EXPECT_TRUE(bad("{\"furgather_scene\": 1,\n \"camera\": {,}}", {"s.json: line 2, column"}));
    EXPECT_TRUE(bad("", {"s.json: line 1, column 1"}));
    EXPECT_TRUE(bad(R"({"furgather_scene": 1, "camera": {"eye": [0,0,5], "target": [0,0,0], "fov": 30, "fov": 40}})",
                    {"s.json: the key 'fov' appears twice"}));
    EXPECT_TRUE(bad("[1, 2]", {"s.json: (top level): must be an object"}));
    EXPECT_TRUE(bad(R"({"furgather_scene": 1})", {"s.json: camera: missing (required)"}));
}

TEST(SceneJson, KeyframedCamera) {
    const Scene s = describe(R"({"furgather_scene": 1, "camera": {"frames": [1, 3], "keyframes": [
        {"frame": 1, "eye": [0, 0, 5], "target": [0, 0, 0]},
        {"frame": 3, "eye": [4, 0, 5], "target": [2, 0, 0]}]}})");
    EXPECT_EQ(s.camera.motion, CameraMotion::Keyframes);
    ASSERT_EQ(s.camera.keys.size(), 2u);
    EXPECT_EQ(s.camera.eye, glm::vec3(0, 0, 5));
    EXPECT_TRUE(bad(R"({"furgather_scene": 1, "camera": {"keyframes": [
        {"frame": 2, "eye": [0, 0, 5], "target": [0, 0, 0]}, {"frame": 2, "eye": [1, 0, 5], "target": [0, 0, 0]}]}})",
                    {"camera.keyframes[1].frame: keyframes must be in strictly increasing frame order"}));
    EXPECT_TRUE(bad(R"({"furgather_scene": 1, "camera": {"eye": [0,0,1], "keyframes": [
        {"frame": 2, "eye": [0, 0, 5], "target": [0, 0, 0]}]}})", {"camera.eye: a keyframed camera"}));
    EXPECT_TRUE(bad(R"({"furgather_scene": 1, "camera": {"eye": [0,0,5], "target": [0,0,0], "frames": [3, 1]}})",
                    {"camera.frames: the last frame comes before the first"}));
}

TEST(SceneJson, MissingAssetFilesNameTheSceneFieldAndThePath) {
    const std::string json = minimal(R"("skins": [{"obj": "nope/body.obj"}])");
    EXPECT_TRUE(throws_input_error([&] { parse_scene(json, "/tmp/fg_nowhere", "m.json"); },
                                   {"m.json: skins[0].obj: /tmp/fg_nowhere/nope/body.obj: cannot read: no such file"}));
    const std::string groom = minimal(R"("grooms": [{"hair": "g.hair"}])");
    EXPECT_TRUE(throws_input_error([&] { parse_scene(groom, "/tmp/fg_nowhere", "m.json"); },
                                   {"m.json: grooms[0].hair: /tmp/fg_nowhere/g.hair: cannot read"}));
    const std::string env = minimal(R"("environment": {"type": "file", "path": "e.exr"})");
    EXPECT_TRUE(throws_input_error([&] { parse_scene(env, "/tmp/fg_nowhere", "m.json"); },
                                   {"m.json: environment.path: cannot read '/tmp/fg_nowhere/e.exr'"}));
    EXPECT_TRUE(throws_input_error([] { load_scene("/tmp/fg_nowhere/x.json"); }, {"/tmp/fg_nowhere/x.json: cannot read"}));
    // The description alone opens no asset file.
    const ScratchDir dir;
    write_file(dir / "d.json", json);
    const Scene d = load_scene_description(dir / "d.json");
    EXPECT_FALSE(d.assets_loaded);
    EXPECT_EQ(d.skins[0].path, dir / "nope/body.obj");
    EXPECT_TRUE(throws_input_error([&] { load_scene(dir / "d.json"); }, {"d.json: skins[0].obj"}));
}

TEST(SceneJson, GroomsLoadTransformedAndWithTheirRadii) {
    const ScratchDir dir;
    // A .hair file with two strands, loaded with a scale-2 transform and with a radius override.
    Groom g;
    g.strand_offsets = {0, 2, 5};
    g.points = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {1, 2, 0}};
    g.radii = {0.1f, 0.1f, 0.2f, 0.2f, 0.2f};
    write_file(dir / "g.hair", [&] {
        std::string s;
        const auto b = scene::serialize_hair(g);
        s.assign(reinterpret_cast<const char*>(b.data()), b.size());
        return s;
    }());
    const Scene s = parse_scene(minimal(R"("grooms": [{"hair": "g.hair", "transform": {"scale": 2}},
        {"hair": "g.hair", "radius": {"root": 0.5, "tip": 0.1}}])"), dir, "g.json");
    ASSERT_EQ(s.groom_data.size(), 2u);
    EXPECT_EQ(s.groom_data[0].points[4], glm::vec3(2, 4, 0));
    EXPECT_NEAR(s.groom_data[0].radii[0], 0.2f, 1e-6f); // file radius x the transform's scale
    // Override: linear in arc length from root to tip (strand 1 has arc fractions 0, 1/2, 1).
    EXPECT_NEAR(s.groom_data[1].radii[2], 0.5f, 1e-6f);
    EXPECT_NEAR(s.groom_data[1].radii[3], 0.3f, 1e-6f);
    EXPECT_NEAR(s.groom_data[1].radii[4], 0.1f, 1e-6f);
    EXPECT_TRUE(s.warnings.empty());
}

TEST(SceneJson, DroppedStrandsBecomeWarnings) {
    const ScratchDir dir;
    Groom g;
    g.strand_offsets = {0, 2, 4};
    g.points = {{0, 0, 0}, {0, 1, 0}, {3, 3, 3}, {3, 3, 3}};
    g.radii = {1, 1, 1, 1};
    const auto b = scene::serialize_hair(g);
    write_file(dir / "dup.hair", b.data(), b.size());
    const Scene s = parse_scene(minimal(R"("grooms": [{"hair": "dup.hair"}])"), dir, "w.json");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0], "dup.hair: dropped 1 strand (zero length)");
    EXPECT_EQ(s.groom_drops[0].zero_length, 1u);
}

TEST(SceneFiles, TheShippedScenesLoadWithTheirAssets) {
    // The real assets, through the shipped scene files (paths relative to the scene file).
    struct Case {
        const char* file;
        std::size_t strands;
        std::size_t triangles_at_least;
    } cases[] = {{"bear.json", 48113, 40000}, {"mohawk.json", 2228, 25000}, {"sintel.json", 228, 5000}};
    for (const Case& c : cases) {
        Scene s = load_scene(source_dir() / "scenes" / c.file);
        add_children(s);
        ASSERT_EQ(s.groom_data.size(), 1u) << c.file;
        EXPECT_EQ(s.groom_data[0].strand_count(), c.strands) << c.file;
        // Each renders children by default (a full pelt or head of hair), the guides unchanged.
        EXPECT_GT(s.grooms[0].children.count, 0u) << c.file;
        EXPECT_EQ(s.child_data.at(0).strand_count(), c.strands * s.grooms[0].children.count) << c.file;
        ASSERT_FALSE(s.meshes.empty()) << c.file;
        std::size_t tris = 0;
        for (const auto& m : s.meshes) tris += m.triangles.size();
        EXPECT_GE(tris, c.triangles_at_least) << c.file;
        // The camera looks at the groom: its centre is in front of the eye within the fov.
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const glm::vec3 p : s.groom_data[0].points) lo = glm::min(lo, p), hi = glm::max(hi, p);
        const glm::vec3 to = glm::normalize(0.5f * (lo + hi) - s.camera.eye);
        const glm::vec3 view = glm::normalize(s.camera.target - s.camera.eye);
        EXPECT_GT(glm::dot(to, view), std::cos(glm::radians(s.camera.fov_degrees / 2))) << c.file;
    }
}

TEST(SceneFiles, DefaultSceneIsTheFurballFile) {
    const std::string text = [] {
        std::ifstream in(source_dir() / "scenes/furball.json");
        return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    EXPECT_EQ(default_scene_json(), text);
    const Scene a = parse_scene_description(default_scene_json(), ".", "built-in furball");
    ASSERT_EQ(a.grooms.size(), 1u);
    EXPECT_EQ(a.grooms[0].grow.count, 52000u);
    EXPECT_EQ(a.camera.resolution, glm::uvec2(640, 480));
    EXPECT_EQ(a.render.diffuse_rays, 50u);
    EXPECT_EQ(a.render.specular_rays, 30u);
    EXPECT_EQ(a.skins[0].shape, SkinShape::Sphere);
}

} // namespace
} // namespace fg::test
