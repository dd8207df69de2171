#pragma once
// Random but valid scenes for the renderer's stress test (render_fuzz_test.cpp): strands of
// any length from 1e-4 to 1e3 units, kinked, with repeated points, lying flat on or piercing
// the skin; degenerate lobe bounds, densities from 0 to 1e6, ray counts from 1 to 1024,
// extreme cache densities, environments with corrupt texels, cameras inside the fur and at
// grazing angles. Every scene comes from (seed, index) alone, so a failure is reproduced by
// its two numbers; describe() lists what was drawn.
#include "image/environment.h"
#include "render/renderer.h"
#include "scene/groom.h"
#include "scene/mesh.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fg::test::stress {

struct FuzzScene {
    uint64_t seed = 0;
    uint32_t index = 0;
    scene::Groom groom;           // as prepared (refined)
    std::optional<scene::Mesh> skin;
    image::Environment environment;
    render::HairArrays hair;
    render::RenderScene scene;
    render::Quality quality;
    // Several views of the one scene (renders are cheap, a Renderer's setup is not).
    std::vector<render::CameraDesc> cameras;
    std::vector<std::string> camera_descriptions;
    std::string description;      // every scene parameter drawn, "key=value" items
    // The strand builder dropped every strand: the scene has no hair (a valid outcome).
    bool all_strands_dropped = false;
};

inline constexpr uint32_t kCamerasPerScene = 4;

// Scene `index` of the sequence `seed`, with kCamerasPerScene cameras. Never throws for a valid draw; the scene it returns is
// self-contained (scene's pointers point into it).
std::unique_ptr<FuzzScene> make_fuzz_scene(uint64_t seed, uint32_t index);

} // namespace fg::test::stress
