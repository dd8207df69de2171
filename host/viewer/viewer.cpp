#include "viewer/viewer.h"

#include "core/error.h"
#include "core/ms_since.h"
#include "viewer/display_image.h"
#include "viewer/glfw_window.h"
#include "viewer/orbit_camera.h"
#include "viewer/presenter.h"
#include "viewer/swapchain.h"
#include "scene/settings_schema.h"
#include "viewer/view_controls.h"
#include "viewer/view_script.h"
#include "vk/check.h"
#include "vk/context.h"

#include <GLFW/glfw3.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>

namespace fg::viewer {
namespace {

// The default window: the scene's resolution, scaled down (aspect kept) to fit this, so that
// lavapipe refines a view in about a second.
constexpr uint32_t kDefaultMaxWidth = 640, kDefaultMaxHeight = 480;
// Script actions that wait for the window system give up after this many loop iterations.
constexpr int kWaitIterations = 200;

struct Level {
    render::Quality quality;
    bool half = false; // rendered at half resolution, shown enlarged
};

std::vector<Level> levels_of(const render::Quality& q) {
    render::Quality cheap = q;
    cheap.spp = 1;
    cheap.diffuse_rays = std::min(q.diffuse_rays, 4u);
    cheap.specular_rays = std::min(q.specular_rays, 4u);
    cheap.skin_rays = std::min(q.skin_rays, 4u);
    std::vector<Level> levels{{cheap, true}};
    if (q.spp > 1) {
        render::Quality one = q;
        one.spp = 1;
        levels.push_back({one, false});
    }
    levels.push_back({q, false});
    return levels;
}

class Viewer {
public:
    Viewer(const ViewOptions& options, std::FILE* out, std::FILE* err);
    void run();

private:
    static Viewer& of(GLFWwindow* w) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }
    void key(int key, int mods);
    void drag(double dx, double dy, bool pan);
    void step_script();
    render::Renderer& renderer_for(const render::Quality& q);
    void render_level();
    void take_screenshot();
    void update_title();

    const ViewOptions& options_;
    std::FILE* out_;
    std::FILE* err_;
    scene::Scene scene_;
    std::unique_ptr<GlfwWindow> window_;
    std::unique_ptr<render::RenderSetup> setup_;
    std::unique_ptr<vk::Context> ctx_;
    std::unique_ptr<Swapchain> swapchain_;
    std::unique_ptr<Presenter> presenter_;
    std::shared_ptr<render::GpuScene> gpu_scene_; // before renderers_: they share it
    std::vector<std::pair<render::Quality, std::unique_ptr<render::Renderer>>> renderers_;
    // The script's `timing`: when the last key was pressed, until its first image is shown.
    bool timing_ = false;
    std::optional<std::chrono::steady_clock::time_point> key_time_;

    OrbitCamera camera_;
    ViewControls controls_;
    std::vector<Level> levels_;
    std::size_t next_level_ = 0; // the level to render next; levels_.size(): refined
    render::Frame shown_;        // the last frame rendered
    render::CameraDesc shown_camera_;
    bool has_frame_ = false, needs_present_ = false, swapchain_stale_ = true;
    unsigned pending_ = kNothing;
    int screenshots_ = 0;
    double cursor_x_ = 0, cursor_y_ = 0;

    std::vector<ScriptAction> script_;
    std::size_t script_at_ = 0;
    int waited_ = 0;
};

Viewer::Viewer(const ViewOptions& options, std::FILE* out, std::FILE* err)
    : options_(options), out_(out), err_(err),
      scene_(session::scene_with_overrides(options.scene, options.overrides)),
      camera_(render::camera_for_frame(scene_, scene_.camera.first_frame)) {
    if (options.script) script_ = load_script(*options.script);
    uint32_t width = options.width, height = options.height;
    if (width == 0) {
        const glm::uvec2 r = scene_.camera.resolution;
        const double s = std::min({1.0, double(kDefaultMaxWidth) / r.x, double(kDefaultMaxHeight) / r.y});
        width = std::max(1u, uint32_t(r.x * s + 0.5));
        height = std::max(1u, uint32_t(r.y * s + 0.5));
    }
    // The display first: without one the viewer fails in milliseconds, before loading assets.
    window_ = std::make_unique<GlfwWindow>(width, height, "furgather view");
    std::fprintf(err_, "furgather: loading and preparing the scene\n");
    setup_ = session::prepare_render(scene_, options.mode, err_);

    vk::ContextOptions co;
    co.validation = options.validation;
    co.print_device = true;
    co.instance_extensions = GlfwWindow::required_instance_extensions();
    co.device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    co.queue_family_filter = &GlfwWindow::can_present;
    ctx_ = std::make_unique<vk::Context>(co);
    swapchain_ = std::make_unique<Swapchain>(*ctx_, window_->create_surface(ctx_->instance()));
    presenter_ = std::make_unique<Presenter>(*ctx_, *swapchain_);
    levels_ = levels_of(setup_->quality);

    GLFWwindow* win = window_->handle();
    glfwSetWindowUserPointer(win, this);
    glfwSetKeyCallback(win, [](GLFWwindow* w, int k, int, int action, int mods) {
        if (action == GLFW_PRESS || action == GLFW_REPEAT) of(w).key(k, mods);
    });
    glfwSetCursorPosCallback(win, [](GLFWwindow* w, double x, double y) {
        Viewer& v = of(w);
        const bool left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        const bool right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                           glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
        const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                           glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
        if (left || right) v.drag(x - v.cursor_x_, y - v.cursor_y_, right || shift);
        v.cursor_x_ = x;
        v.cursor_y_ = y;
    });
    glfwSetScrollCallback(win, [](GLFWwindow* w, double, double dy) {
        of(w).camera_.zoom(dy);
        of(w).pending_ |= kCamera;
    });
    glfwSetFramebufferSizeCallback(win, [](GLFWwindow* w, int, int) { of(w).swapchain_stale_ = true; });
    glfwSetWindowRefreshCallback(win, [](GLFWwindow* w) { of(w).needs_present_ = true; });
}

void Viewer::key(int k, int mods) {
    std::string note;
    pending_ |= handle_key(k, mods, scene_, controls_, note);
    if (timing_) key_time_ = std::chrono::steady_clock::now();
    if (!note.empty()) std::fprintf(err_, "furgather: %s\n", note.c_str());
}

void Viewer::drag(double dx, double dy, bool pan) {
    if (pan) camera_.pan(dx, dy);
    else camera_.orbit(dx, dy);
    pending_ |= kCamera;
}

render::Renderer& Viewer::renderer_for(const render::Quality& q) {
    for (auto& [quality, r] : renderers_)
        if (quality == q) return *r;
    // The scene's device data is built once (the first level) and kept across every settings
    // change; a renderer only adds pipelines and frame buffers for its quality and materials.
    if (!gpu_scene_) gpu_scene_ = std::make_shared<render::GpuScene>(*ctx_, setup_->scene);
    renderers_.emplace_back(q, std::make_unique<render::Renderer>(*ctx_, gpu_scene_, setup_->scene, q));
    return *renderers_.back().second;
}

void Viewer::render_level() {
    const Level& level = levels_[next_level_];
    const VkExtent2D e = swapchain_->extent();
    const uint32_t w = level.half ? std::max(1u, (e.width + 1) / 2) : e.width;
    const uint32_t h = level.half ? std::max(1u, (e.height + 1) / 2) : e.height;
    shown_camera_ = camera_.desc(w, h);
    shown_ = renderer_for(level.quality).render(shown_camera_, scene_.camera.first_frame);
    has_frame_ = true;
    needs_present_ = true;
    ++next_level_;
}

void Viewer::take_screenshot() {
    // Always the full settings at the window's size, whatever level is on screen.
    while (next_level_ < levels_.size()) render_level();
    if (ctx_->validation_message_count() > 0)
        throw DeviceError(std::to_string(ctx_->validation_message_count()) +
                          " Vulkan validation message(s) (see above)");
    ++screenshots_;
    const std::string base = options_.screenshot.string() + "-" + std::to_string(screenshots_);
    const std::filesystem::path exr = base + ".exr", png = base + ".png";
    session::write_frame_files(shown_, exr, png, scene_, options_.mode, *ctx_,
                           scene_.camera.first_frame, err_);
    std::fprintf(err_, "furgather: wrote %s and %s; the scene JSON of this view follows on stdout\n",
                 exr.c_str(), png.c_str());
    std::fprintf(out_, "%s\n", view_json(scene_, shown_camera_).c_str());
    std::fflush(out_);
}

void Viewer::update_title() {
    std::string title = "furgather view: " + settings_line(scene_, controls_);
    if (controls_.shown == Shown::CachePoints && has_frame_)
        title += " | heat map top " + std::to_string(max_cache_points(shown_)) + " points";
    title += next_level_ < levels_.size() ? " | refining " + std::to_string(next_level_) + "/" +
                                                std::to_string(levels_.size())
                                          : " | refined";
    window_->set_title(title);
}

void Viewer::step_script() {
    if (script_at_ >= script_.size()) return;
    const ScriptAction& a = script_[script_at_];
    GLFWwindow* win = window_->handle();
    bool done = true;
    switch (a.op) {
    case ScriptOp::Key: key(a.key, a.mods); break;
    case ScriptOp::Drag: drag(a.a, a.b, a.right); break;
    case ScriptOp::Scroll:
        camera_.zoom(a.a);
        pending_ |= kCamera;
        break;
    case ScriptOp::Resize: {
        if (waited_ == 0) glfwSetWindowSize(win, int(a.a), int(a.b));
        int w = 0, h = 0;
        glfwGetFramebufferSize(win, &w, &h);
        done = (w == int(a.a) && h == int(a.b)) || waited_ >= kWaitIterations;
        if (!done) glfwWaitEventsTimeout(0.01);
        break;
    }
    case ScriptOp::Iconify:
    case ScriptOp::Restore: {
        const bool iconify = a.op == ScriptOp::Iconify;
        if (waited_ == 0) iconify ? glfwIconifyWindow(win) : glfwRestoreWindow(win);
        done = (glfwGetWindowAttrib(win, GLFW_ICONIFIED) != 0) == iconify;
        if (!done && waited_ >= kWaitIterations) {
            std::fprintf(err_, "furgather: script: the window system did not %s the window "
                               "(no window manager?); going on\n", iconify ? "iconify" : "restore");
            done = true;
        }
        if (!done) glfwWaitEventsTimeout(0.01);
        break;
    }
    case ScriptOp::Refined:
        done = next_level_ == levels_.size() && !needs_present_ && pending_ == kNothing &&
               !swapchain_stale_;
        break;
    case ScriptOp::Frames: done = waited_ >= int(a.a); break;
    case ScriptOp::Close: glfwSetWindowShouldClose(win, GLFW_TRUE); break;
    case ScriptOp::Timing: timing_ = true; break;
    }
    if (done) {
        ++script_at_;
        waited_ = 0;
    } else {
        ++waited_;
    }
}

void Viewer::run() {
    update_title();
    while (!window_->should_close()) {
        glfwPollEvents();
        step_script();
        if (window_->should_close()) break;

        const unsigned pending = std::exchange(pending_, kNothing);
        if (pending & kClose) break;
        if (pending & kHelp) std::fputs(view_keys().c_str(), err_);
        if (pending & kResetCamera) camera_.reset();
        if (pending & kSettings) {
            session::apply_settings(scene_, options_.mode, *setup_);
            FG_VK_CHECK(vkDeviceWaitIdle(ctx_->device()));
            renderers_.clear();
            levels_ = levels_of(setup_->quality);
        }
        if (pending & (kSettings | kCamera)) next_level_ = 0;
        if (pending & (kSettings | kCamera | kDisplay)) update_title();
        if (pending & kDisplay) needs_present_ = true;

        uint32_t fw = 0, fh = 0;
        window_->framebuffer_size(fw, fh);
        if (fw == 0 || fh == 0) { // minimized: no swapchain until there is something to show
            glfwWaitEventsTimeout(0.05);
            continue;
        }
        if (swapchain_stale_ || !swapchain_->valid() || swapchain_->extent().width != fw ||
            swapchain_->extent().height != fh) {
            const VkExtent2D before = swapchain_->extent();
            if (!swapchain_->recreate(fw, fh)) {
                glfwWaitEventsTimeout(0.05);
                continue;
            }
            swapchain_stale_ = false;
            needs_present_ = has_frame_;
            const VkExtent2D now = swapchain_->extent();
            if (now.width != before.width || now.height != before.height) next_level_ = 0;
        }

        if (pending & kScreenshot) take_screenshot();
        if (next_level_ < levels_.size()) {
            render_level();
            update_title();
        }
        if (needs_present_ && has_frame_) {
            const VkExtent2D e = swapchain_->extent();
            if (presenter_->present(display_pixels(shown_, controls_.shown, e.width, e.height,
                                                   swapchain_->bgra()))) {
                needs_present_ = false;
                if (key_time_) {
                    std::fprintf(err_, "furgather: script: first image %.1f ms after the key\n",
                                 ms_since(*key_time_));
                    key_time_.reset();
                }
            }
            else
                swapchain_stale_ = true; // recreate and show it again
        } else if (script_at_ >= script_.size()) {
            glfwWaitEventsTimeout(0.1); // refined and shown: sleep until something happens
        }
    }
    FG_VK_CHECK(vkDeviceWaitIdle(ctx_->device()));
}

} // namespace

std::string view_json(const scene::Scene& sc, const render::CameraDesc& c) {
    auto vec = [](glm::vec3 v) { return nlohmann::json::array({double(v.x), double(v.y), double(v.z)}); };
    nlohmann::json j;
    j["camera"] = {{"eye", vec(c.eye)},
                   {"target", vec(c.target)},
                   {"up", vec(c.up)},
                   {"fov", double(c.fov_y_degrees)},
                   {"resolution", {c.width, c.height}}};
    // Every scene-file setting the viewer can change (those with a flag), from the settings
    // table; one a rule refuses as the scene stands (density_scale with a number density) is
    // left out, so the paste reads back.
    for (const scene::Setting& s : scene::settings()) {
        if (s.flag.empty() || s.key.empty() || !s.ref) continue;
        if (s.refuse && !s.refuse(sc, scene::Via::Json).empty()) continue;
        j[std::string(s.section)][std::string(s.key)] = scene::report_value(s, sc);
    }
    return j.dump();
}

int run_viewer(const ViewOptions& options, std::FILE* out, std::FILE* err) {
    {
        Viewer viewer(options, out, err);
        viewer.run();
    }
    // Messages while the window, swapchain and context were torn down count too.
    if (vk::process_validation_message_count() > 0)
        throw DeviceError(std::to_string(vk::process_validation_message_count()) +
                          " Vulkan validation message(s) (see above)");
    return 0;
}

} // namespace fg::viewer
