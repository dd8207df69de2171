# furgather_core: everything but main(), linked by the tool and by the tests.
add_library(furgather_core STATIC
    vk/check.cpp
    vk/context.cpp
    vk/buffer.cpp
    vk/one_shot.cpp
    vk/pipeline.cpp
    vk/command_batch.cpp
    vk/spirv_registry.cpp
    cli/devices_command.cpp
    model/cone_shell_ref.cpp
    model/raised_triangular_ref.cpp
    model/kajiya_kay_ref.cpp
    model/frame_ref.cpp
    model/strand_samples_ref.cpp
    scene/obj_reader.cpp
    bvh/bvh_build.cpp
    bvh/triangle_bvh.cpp
    bvh/segment_bvh.cpp
    bvh/ray_triangle.cpp
    bvh/ray_round_cone.cpp
    bvh/ray_offset.cpp
    bvh/closest_point_triangle.cpp
    bvh/closest_point.cpp
    bvh/brute_force.cpp
    bvh/traverse.cpp
    bvh/bvh_stats.cpp
    bvh/bvh_pack.cpp
    bvh/gpu_bvh.cpp
    bvh/direction_mask.cpp
    cli/inspect_command.cpp
    cli/render_stats.cpp
    cli/render_command.cpp
    cli/render_flow.cpp
    cli/diff_command.cpp
    scene/file_bytes.cpp
    scene/groom_builder.cpp
    scene/tfx_reader.cpp
    scene/hair_reader.cpp
    scene/hair_writer.cpp
    scene/stable_math.cpp
    scene/procedural_skin.cpp
    scene/procedural_groom.cpp
    scene/transform.cpp
    scene/closest_name.cpp
    scene/json_fields.cpp
    scene/scene_json.cpp
    scene/scene_assets.cpp
    scene/camera_motion.cpp
    scene/overrides.cpp
    scene/default_scene.cpp
    scene/catmull_rom.cpp
    scene/strand_prep.cpp
    "${CMAKE_CURRENT_BINARY_DIR}/furball_json.cpp"
    image/image.cpp
    image/atomic_file.cpp
    image/exr_writer.cpp
    image/exr_reader.cpp
    image/hdr_reader.cpp
    image/tone_map.cpp
    image/png_writer.cpp
    image/environment.cpp
    image/environment_radiance.cpp
    image/gpu_environment.cpp
    image/compare.cpp
    image/flip.cpp
    image/diff_images.cpp
    model/volumetric_occlusion_ref.cpp
    render/camera.cpp
    render/cache_plan.cpp
    render/resource_table.cpp
    render/pass.cpp
    render/pass_bindings.cpp
    render/hair_upload.cpp
    render/ray_cull.cpp
    render/fur_coverage.cpp
    render/visibility_pass.cpp
    render/request_pass.cpp
    render/compact_pass.cpp
    render/gather_pass.cpp
    render/reference_pass.cpp
    render/skin_shade_pass.cpp
    render/resolve_pass.cpp
    render/renderer.cpp
    render/frame_image.cpp
    render/scene_to_render.cpp
)
target_include_directories(furgather_core PUBLIC
    "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/shaders/shared")
target_link_libraries(furgather_core PUBLIC Vulkan::Vulkan glm::glm PRIVATE furgather_warnings)
target_link_libraries(furgather_core PRIVATE OpenEXR::OpenEXR PNG::PNG)
# The skin culling masks are built on host threads (render/ray_cull.cpp).
find_package(Threads REQUIRED)
target_link_libraries(furgather_core PRIVATE Threads::Threads)
target_compile_definitions(furgather_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE
    FURGATHER_VERSION="${PROJECT_VERSION}")
furgather_embed_shaders(furgather_core PRODUCT)
# The procedural groom must give the same bytes on every machine: no fused multiply-adds.
set_source_files_properties(scene/procedural_groom.cpp scene/stable_math.cpp
    PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_link_libraries(furgather_core PUBLIC nlohmann_json::nlohmann_json)
# The built-in furball (scene/default_scene.h) is scenes/furball.json embedded as text; editing
# the file re-runs CMake.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenes/furball.json")
file(READ "${PROJECT_SOURCE_DIR}/scenes/furball.json" FURGATHER_FURBALL_JSON)
configure_file(scene/furball_json.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/furball_json.cpp" @ONLY)

# furgather view: the only code that opens a display, in its own library so that the batch
# renderer (furgather_core) never links GLFW. Without GLFW the command says so and exits 2.
set(FURGATHER_VIEWER_SOURCES viewer/view_command.cpp)
if(glfw3_FOUND)
    list(APPEND FURGATHER_VIEWER_SOURCES viewer/glfw_window.cpp viewer/swapchain.cpp
        viewer/presenter.cpp viewer/orbit_camera.cpp viewer/view_controls.cpp
        viewer/display_image.cpp viewer/view_script.cpp viewer/viewer.cpp)
endif()
add_library(furgather_viewer STATIC ${FURGATHER_VIEWER_SOURCES})
target_link_libraries(furgather_viewer PUBLIC furgather_core PRIVATE furgather_warnings)
if(glfw3_FOUND)
    target_link_libraries(furgather_viewer PRIVATE glfw)
    target_compile_definitions(furgather_viewer PRIVATE FURGATHER_HAVE_GLFW)
endif()

add_executable(furgather cli/main.cpp)
target_link_libraries(furgather PRIVATE furgather_core furgather_viewer furgather_warnings)
