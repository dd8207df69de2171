#include "scene/scene_json.h"

#include "core/error.h"
#include "scene/children_json.h"
#include "scene/closest_name.h"
#include "scene/file_bytes.h"
#include "scene/json_fields.h"
#include "scene/procedural_skin.h"
#include "scene/render_limits.h"
#include "scene/scene_assets.h"
#include "scene/settings_json.h"
#include "scene/transform.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fg::scene {
namespace {

constexpr std::size_t kMaxSkins = 256;
constexpr std::size_t kMaxGrooms = 256;
constexpr std::size_t kMaxCameraKeys = 100000;
constexpr int64_t kMaxFrame = 1'000'000;

glm::mat4 parse_transform(const JsonValue& v) {
    const JsonObject t(v, {"translate", "rotate", "scale", "matrix"});
    if (t.has("matrix")) {
        if (t.has("translate") || t.has("rotate") || t.has("scale"))
            t.fail("matrix", "give either matrix or translate/rotate/scale, not both");
        const JsonValue rows = t.get("matrix");
        rows.array_size(4, 4);
        glm::mat4 m(1.0f);
        for (int r = 0; r < 4; ++r) {
            const JsonValue row = rows.element(static_cast<std::size_t>(r));
            row.array_size(4, 4);
            for (int c = 0; c < 4; ++c)
                m[c][r] = static_cast<float>(row.element(static_cast<std::size_t>(c)).number());
        }
        if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
            rows.element(3).fail("the last row must be [0, 0, 0, 1] (an affine transform)");
        const float det = glm::determinant(glm::mat3(m));
        if (!std::isfinite(det) || std::fabs(det) < 1e-30f) rows.fail("is singular");
        return m;
    }
    glm::vec3 scale(1.0f);
    if (auto s = t.find("scale")) {
        if (s->is_number()) scale = glm::vec3(static_cast<float>(s->number()));
        else scale = s->vec3();
        if (scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f) s->fail("must not be zero");
    }
    return trs_matrix(t.vec3("translate", glm::vec3(0.0f)), t.vec3("rotate", glm::vec3(0.0f)),
                      scale);
}

Camera parse_camera(const JsonValue& v) {
    const JsonObject c(v, {"eye", "target", "up", "fov", "resolution", "frames", "keyframes", "orbit"});
    Camera cam;
    cam.fov_degrees = static_cast<float>(c.number("fov", 40.0, {0, 180, true, true}));
    if (auto r = c.find("resolution")) {
        r->array_size(2, 2);
        cam.resolution = {static_cast<uint32_t>(r->element(0).integer(1, kMaxResolution)),
                          static_cast<uint32_t>(r->element(1).integer(1, kMaxResolution))};
    }
    if (auto up = c.find("up")) cam.up = up->unit_vec3();
    if (auto f = c.find("frames")) {
        f->array_size(2, 2);
        cam.first_frame = static_cast<int>(f->element(0).integer(-kMaxFrame, kMaxFrame));
        cam.last_frame = static_cast<int>(f->element(1).integer(-kMaxFrame, kMaxFrame));
        if (cam.last_frame < cam.first_frame) f->fail("the last frame comes before the first");
    }
    if (c.has("keyframes") && c.has("orbit")) c.fail("orbit", "give keyframes or orbit, not both");
    if (auto k = c.find("keyframes")) {
        if (c.has("eye") || c.has("target"))
            c.fail(c.has("eye") ? "eye" : "target",
                   "a keyframed camera takes its eye and target from the keyframes");
        const std::size_t n = k->array_size(1, kMaxCameraKeys);
        cam.motion = CameraMotion::Keyframes;
        for (std::size_t i = 0; i < n; ++i) {
            const JsonObject key(k->element(i), {"frame", "eye", "target"});
            CameraKey ck;
            ck.frame = key.get("frame").number({-1e6, 1e6});
            ck.eye = key.get("eye").vec3();
            ck.target = key.get("target").vec3();
            if (!cam.keys.empty() && !(ck.frame > cam.keys.back().frame))
                key.fail("frame", "keyframes must be in strictly increasing frame order");
            if (ck.eye == ck.target) key.fail("target", "must differ from eye");
            cam.keys.push_back(ck);
        }
        cam.eye = cam.keys.front().eye;
        cam.target = cam.keys.front().target;
    } else {
        cam.eye = c.get("eye").vec3();
        cam.target = c.get("target").vec3();
        if (cam.eye == cam.target) c.fail("target", "must differ from eye");
    }
    const glm::vec3 view = glm::normalize(cam.target - cam.eye);
    if (std::fabs(glm::dot(view, cam.up)) > 0.9999f)
        c.fail("up", "is parallel to the view direction");
    if (auto o = c.find("orbit")) {
        const JsonObject orbit(*o, {"center", "axis", "degrees_per_frame"});
        cam.motion = CameraMotion::Orbit;
        cam.orbit.center = orbit.vec3("center", cam.target);
        if (auto a = orbit.find("axis")) cam.orbit.axis = a->unit_vec3();
        cam.orbit.degrees_per_frame =
            static_cast<float>(orbit.get("degrees_per_frame").number({-360, 360}));
    }
    return cam;
}

SkinSpec parse_skin(const JsonValue& v, std::size_t index, const std::filesystem::path& base) {
    const JsonObject s(v, {"name", "obj", "sphere", "plane", "transform"});
    SkinSpec skin;
    skin.name = s.string("name", "skin" + std::to_string(index));
    if (skin.name.empty()) s.fail("name", "must not be empty");
    const int shapes = int(s.has("obj")) + int(s.has("sphere")) + int(s.has("plane"));
    if (shapes != 1) s.fail("needs exactly one of obj, sphere, plane");
    if (auto obj = s.find("obj")) {
        skin.shape = SkinShape::Obj;
        skin.path = resolve_path(*obj, base);
    } else if (s.has("sphere")) {
        const JsonObject sp = s.object("sphere", {"center", "radius", "subdivisions"});
        skin.shape = SkinShape::Sphere;
        skin.center = sp.vec3("center", glm::vec3(0.0f));
        skin.radius = static_cast<float>(sp.number("radius", 1.0, kPositive));
        skin.subdivisions = static_cast<int>(sp.integer("subdivisions", 5, 0, kMaxSphereSubdivisions));
    } else {
        const JsonObject pl = s.object("plane", {"center", "size", "subdivisions"});
        skin.shape = SkinShape::Plane;
        skin.center = pl.vec3("center", glm::vec3(0.0f));
        if (auto sz = pl.find("size")) skin.size = sz->vec2(kPositive);
        skin.subdivisions = static_cast<int>(pl.integer("subdivisions", 16, 1, kMaxPlaneSubdivisions));
    }
    if (auto t = s.find("transform")) skin.transform = parse_transform(*t);
    return skin;
}

GrowParams parse_procedural(const JsonObject& p) {
    GrowParams g;
    if (p.has("count") == p.has("density")) p.fail("give exactly one of count and density");
    g.count = static_cast<uint32_t>(p.integer("count", 0, 1, kMaxProceduralStrands));
    g.density = p.number("density", 0.0, kPositive);
    g.length = static_cast<float>(p.get("length").number(kPositive));
    g.length_variation = static_cast<float>(p.number("length_variation", 0.0, kUnit));
    g.points = static_cast<uint32_t>(p.integer("points", 16, 2, kMaxProceduralPoints));
    if (p.has("curl")) {
        const JsonObject curl = p.object("curl", {"radius", "turns"});
        g.curl_radius = static_cast<float>(curl.number("radius", 0.0, kNonNegative));
        g.curl_turns = static_cast<float>(curl.number("turns", 0.0, {0, 1000}));
    }
    g.gravity = static_cast<float>(p.number("gravity", 0.0, {0, 100}));
    if (p.has("clump")) {
        const JsonObject clump = p.object("clump", {"count", "strength"});
        g.clump_count = static_cast<uint32_t>(clump.integer("count", 0, 0, kMaxClumps));
        g.clump_strength = static_cast<float>(clump.number("strength", 0.0, kUnit));
    }
    return g;
}

GroomSpec parse_groom(const JsonValue& v, std::size_t index, const std::filesystem::path& base,
                      const std::vector<SkinSpec>& skins) {
    const JsonObject g(v, {"name", "tfx", "hair", "procedural", "skin", "transform", "radius", "seed",
                             "children", "fit_to_skin"});
    GroomSpec groom;
    groom.name = g.string("name", "groom" + std::to_string(index));
    if (groom.name.empty()) g.fail("name", "must not be empty");
    const int kinds = int(g.has("tfx")) + int(g.has("hair")) + int(g.has("procedural"));
    if (kinds != 1) g.fail("needs exactly one of tfx, hair, procedural");
    groom.seed = static_cast<uint64_t>(g.integer("seed", 1, 0, std::numeric_limits<uint32_t>::max()));
    if (auto t = g.find("tfx")) {
        groom.kind = GroomKind::Tfx;
        groom.path = resolve_path(*t, base);
    } else if (auto h = g.find("hair")) {
        groom.kind = GroomKind::Hair;
        groom.path = resolve_path(*h, base);
    } else {
        groom.kind = GroomKind::Procedural;
        groom.grow = parse_procedural(g.object("procedural", {"count", "density", "length",
                                                              "length_variation", "points", "curl",
                                                              "gravity", "clump"}));
        groom.grow.seed = groom.seed;
    }
    if (auto s = g.find("skin")) {
        if (!s->is_null()) {
            const std::string name = s->string();
            auto it = std::find_if(skins.begin(), skins.end(),
                                   [&](const SkinSpec& k) { return k.name == name; });
            if (it == skins.end()) {
                std::vector<std::string_view> names;
                for (const SkinSpec& k : skins) names.push_back(k.name);
                s->fail(skins.empty() ? "the scene has no skins"
                                      : unknown_name_message("skin '" + name + "'", name, names));
            }
            groom.skin = static_cast<std::size_t>(it - skins.begin());
        }
    } else if (!skins.empty()) {
        groom.skin = 0;
    }
    if (groom.kind == GroomKind::Procedural && !groom.skin)
        g.fail("skin", "a procedural groom needs a skin to grow on");
    groom.fit_to_skin = g.boolean("fit_to_skin", true);
    if (auto t = g.find("transform")) {
        if (groom.kind == GroomKind::Procedural)
            t->fail("a procedural groom grows on its (transformed) skin; transform the skin");
        groom.transform = parse_transform(*t);
    }
    if (g.has("radius")) {
        const JsonObject r = g.object("radius", {"root", "tip"});
        groom.root_radius = static_cast<float>(r.get("root").number(kNonNegative));
        groom.tip_radius = static_cast<float>(r.number("tip", *groom.root_radius, kNonNegative));
    }
    if (groom.kind == GroomKind::Procedural) {
        // Procedural default radii: a fiftieth of the length at the root, a quarter of that at
        // the tip (visible fur at typical framings; set "radius" for anything else).
        groom.grow.root_radius = groom.root_radius.value_or(0.02f * groom.grow.length);
        groom.grow.tip_radius = groom.tip_radius.value_or(0.25f * groom.grow.root_radius);
    }
    if (auto c = g.find("children")) {
        groom.children = parse_children(*c);
        groom.has_children_block = true;
        if (groom.children.mode == ChildMode::Interpolated && !groom.skin)
            c->fail("interpolated children scatter their roots over the skin: the groom needs one");
    }
    return groom;
}

} // namespace

Scene parse_scene_description(std::string_view json, const std::filesystem::path& base_dir,
                              const std::string& source_name) {
    const nlohmann::json doc = parse_json_document(json, source_name);
    const JsonObject root(JsonValue(doc, "", source_name),
                          {"furgather_scene", "description", "camera", "skins", "grooms",
                           "hair_material", "skin_material", "occlusion", "environment", "render"});
    if (!root.has("furgather_scene"))
        root.fail("furgather_scene", "missing: a scene file starts with \"furgather_scene\": 1 "
                                     "(the format version)");
    const int64_t version = root.get("furgather_scene").integer(1, std::numeric_limits<int32_t>::max());
    if (version != kSceneFormatVersion)
        root.fail("furgather_scene", "version " + std::to_string(version) +
                                         " is newer than this furgather reads (" +
                                         std::to_string(kSceneFormatVersion) + ")");
    if (auto d = root.find("description")) d->string();

    Scene scene;
    scene.source = source_name;
    scene.base_dir = base_dir;
    scene.camera = parse_camera(root.get("camera"));
    if (auto skins = root.find("skins")) {
        const std::size_t n = skins->array_size(0, kMaxSkins);
        for (std::size_t i = 0; i < n; ++i) {
            scene.skins.push_back(parse_skin(skins->element(i), i, base_dir));
            for (std::size_t j = 0; j < i; ++j)
                if (scene.skins[j].name == scene.skins[i].name)
                    skins->element(i).fail("the name '" + scene.skins[i].name + "' is used twice");
        }
    }
    if (auto grooms = root.find("grooms")) {
        const std::size_t n = grooms->array_size(0, kMaxGrooms);
        for (std::size_t i = 0; i < n; ++i)
            scene.grooms.push_back(parse_groom(grooms->element(i), i, base_dir, scene.skins));
    }
    // The settings sections by the settings table; the structure above is read by hand.
    for (std::string_view section : kSettingsSections)
        if (auto v = root.find(section)) read_settings_section(*v, section, scene, base_dir);
    return scene;
}

Scene parse_scene(std::string_view json, const std::filesystem::path& base_dir,
                  const std::string& source_name) {
    Scene scene = parse_scene_description(json, base_dir, source_name);
    load_scene_assets(scene);
    return scene;
}

Scene load_scene(const std::filesystem::path& path) {
    Scene scene = load_scene_description(path);
    load_scene_assets(scene);
    return scene;
}

Scene load_scene_description(const std::filesystem::path& path) {
    const std::string text = read_file_text(path);
    return parse_scene_description(text, path.parent_path(), path.string());
}

} // namespace fg::scene
