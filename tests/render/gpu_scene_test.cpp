// The renderer's lifetimes (render/gpu_scene.h): renderers for other settings share one
// GpuScene and its pipelines, and render exactly what a renderer with a scene of its own does.
#include "image/environment.h"
#include "render/render_fixture.h"
#include "scene/procedural_groom.h"
#include "scene/procedural_skin.h"

#include <cstring>
#include <memory>

namespace fg::test {
namespace {

class SharedGpuScene : public GpuTest {};

bool same_bits(const render::Frame& a, const render::Frame& b) {
    return a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(gpu::PixelOut)) == 0;
}

TEST_F(SharedGpuScene, OtherSettingsReuseTheSceneAndItsPipelinesAndRenderTheSame) {
    const scene::Mesh ball = scene::make_sphere({3.0f, 0.0f, 0.0f}, 0.5f, 3); // off the origin
    scene::GrowParams grow;
    grow.count = 600;
    grow.length = 0.2f;
    grow.points = 6;
    auto t = make_test_scene(scene::grow_groom(ball, grow), ball,
                             image::constant_environment({1.0f, 1.0f, 1.0f}), 0.2f);
    t->quality.spp = 1;
    t->quality.diffuse_rays = 4;
    t->quality.specular_rays = 4;
    const render::CameraDesc cam = look_at({3.0f, 0.0f, 2.2f}, {3.0f, 0.0f, 0.0f}, 40.0f, 32, 32);

    auto shared = std::make_shared<render::GpuScene>(ctx(), t->scene);
    render::Frame first;
    {
        render::Renderer r(ctx(), shared, t->scene, t->quality);
        first = r.render(cam);
    }
    const std::size_t pipelines = shared->pipelines().size();
    EXPECT_GT(pipelines, 0u);

    // Other ray counts: uniforms, not specialization constants, so no new pipeline.
    render::Quality more = t->quality;
    more.diffuse_rays = 8;
    more.specular_rays = 8;
    render::Renderer shared_more(ctx(), shared, t->scene, more);
    EXPECT_EQ(shared->pipelines().size(), pipelines);
    render::Renderer own_more(ctx(), t->scene, more);
    EXPECT_TRUE(same_bits(shared_more.render(cam), own_more.render(cam)));

    // Ray-traced occlusion builds the hair BVH into the shared scene and new pipelines.
    render::RenderScene traced = t->scene;
    traced.occlusion.mode = render::OcclusionMode::Raytraced;
    render::Renderer shared_rt(ctx(), shared, traced, t->quality);
    EXPECT_GT(shared->pipelines().size(), pipelines);
    render::Renderer own_rt(ctx(), traced, t->quality);
    EXPECT_TRUE(same_bits(shared_rt.render(cam), own_rt.render(cam)));

    // Back to the first settings: the first image again, to the bit.
    render::Renderer again(ctx(), shared, t->scene, t->quality);
    EXPECT_TRUE(same_bits(again.render(cam), first));
}

} // namespace
} // namespace fg::test
