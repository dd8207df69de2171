# The host in layers: one static library per directory, fg_<dir>. A layer links, and
# may #include, only the layers it names after LINKS (no cycle, nothing upward): the `layers`
# test (tests/layers/check_layers.py) reads the list CMake writes below and fails on any
# #include outside it. From the bottom: core; vk, model, scene; bvh, image; prep; render;
# session (what `render` and `view` share); cli and viewer, side by side; app (main).
set_property(GLOBAL PROPERTY FURGATHER_LAYER_LINES "")
function(furgather_layer name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
    if(ARG_SOURCES)
        add_library(fg_${name} STATIC ${ARG_SOURCES})
        set(scope PUBLIC)
        target_link_libraries(fg_${name} PRIVATE furgather_warnings)
    else()
        add_library(fg_${name} INTERFACE)
        set(scope INTERFACE)
    endif()
    foreach(l IN LISTS ARG_LINKS)
        target_link_libraries(fg_${name} ${scope} fg_${l})
    endforeach()
    string(JOIN " " links ${ARG_LINKS})
    set_property(GLOBAL APPEND PROPERTY FURGATHER_LAYER_LINES "${name}: ${links}")
endfunction()

# core: error types; the include roots and definitions every layer shares.
furgather_layer(core)
target_include_directories(fg_core INTERFACE
    "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/shaders/shared")
target_link_libraries(fg_core INTERFACE glm::glm)
target_compile_definitions(fg_core INTERFACE GLM_FORCE_DEPTH_ZERO_TO_ONE
    FURGATHER_VERSION="${PROJECT_VERSION}")

furgather_layer(vk LINKS core SOURCES
    vk/check.cpp
    vk/context.cpp
    vk/buffer.cpp
    vk/one_shot.cpp
    vk/pipeline.cpp
    vk/command_batch.cpp
    vk/spirv_registry.cpp
)
target_link_libraries(fg_vk PUBLIC Vulkan::Vulkan)
# The product's SPIR-V registry beside its reader (vk/spirv_registry.cpp).
furgather_embed_shaders(fg_vk PRODUCT)

furgather_layer(model LINKS core SOURCES
    model/cone_shell_ref.cpp
    model/raised_triangular_ref.cpp
    model/kajiya_kay_ref.cpp
    model/frame_ref.cpp
    model/strand_samples_ref.cpp
    model/volumetric_occlusion_ref.cpp
)

furgather_layer(scene LINKS core SOURCES
    scene/obj_reader.cpp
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
    scene/settings_schema.cpp
    scene/settings_json.cpp
    scene/overrides.cpp
    scene/default_scene.cpp
    scene/catmull_rom.cpp
    scene/children_json.cpp
    "${CMAKE_CURRENT_BINARY_DIR}/furball_json.cpp"
)
target_link_libraries(fg_scene PUBLIC nlohmann_json::nlohmann_json)
# The procedural groom must give the same bytes on every machine: no fused multiply-adds.
set_source_files_properties(scene/procedural_groom.cpp scene/stable_math.cpp
    PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The built-in furball (scene/default_scene.h) is scenes/furball.json embedded as text; editing
# the file re-runs CMake.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenes/furball.json")
file(READ "${PROJECT_SOURCE_DIR}/scenes/furball.json" FURGATHER_FURBALL_JSON)
configure_file(scene/furball_json.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/furball_json.cpp" @ONLY)

furgather_layer(bvh LINKS core scene vk SOURCES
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
    bvh/bounding_ball.cpp
    bvh/interior_ball.cpp
)

furgather_layer(image LINKS core vk SOURCES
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
    image/image_mean.cpp
)
target_link_libraries(fg_image PRIVATE OpenEXR::OpenEXR PNG::PNG)

furgather_layer(prep LINKS core scene bvh model SOURCES
    prep/strand_prep.cpp
    prep/skin_clearance.cpp
    prep/skin_fit.cpp
    prep/child_strands.cpp
)
# Children must give the same bytes on every machine, as the procedural groom: no fused multiply-adds.
set_source_files_properties(prep/child_strands.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

furgather_layer(render LINKS core vk scene bvh image prep SOURCES
    render/camera.cpp
    render/cache_plan.cpp
    render/strand_order.cpp
    render/resource_table.cpp
    render/pass.cpp
    render/pipeline_library.cpp
    render/pipeline_cache.cpp
    render/pass_bindings.cpp
    render/hair_upload.cpp
    render/ray_cull.cpp
    render/fur_coverage.cpp
    render/occlusion_density.cpp
    render/occlusion_grid.cpp
    render/layer_calibration.cpp
    render/visibility_pass.cpp
    render/request_pass.cpp
    render/compact_pass.cpp
    render/gather_pass.cpp
    render/reference_pass.cpp
    render/skin_list_pass.cpp
    render/skin_shade_pass.cpp
    render/resolve_pass.cpp
    render/gpu_scene.cpp
    render/renderer.cpp
    render/frame_image.cpp
    render/scene_to_render.cpp
)
# The skin culling masks are built on host threads (render/ray_cull.cpp).
find_package(Threads REQUIRED)
target_link_libraries(fg_render PRIVATE Threads::Threads)

furgather_layer(session LINKS core vk scene bvh image prep render SOURCES
    session/render_flow.cpp
    session/command_flags.cpp
)

furgather_layer(cli LINKS core vk scene bvh image prep render session SOURCES
    cli/devices_command.cpp
    cli/inspect_command.cpp
    cli/render_stats.cpp
    cli/render_command.cpp
    cli/diff_command.cpp
)

# furgather_core: everything but the viewer and main(), for the tests and benchmarks.
add_library(furgather_core INTERFACE)
target_link_libraries(furgather_core INTERFACE fg_cli)

# viewer: `furgather view`, the only code that opens a display, so that the batch renderer never
# links GLFW. Without GLFW the command says so and exits 2.
set(FURGATHER_VIEWER_SOURCES viewer/view_command.cpp)
if(glfw3_FOUND)
    list(APPEND FURGATHER_VIEWER_SOURCES viewer/glfw_window.cpp viewer/swapchain.cpp
        viewer/presenter.cpp viewer/orbit_camera.cpp viewer/view_controls.cpp
        viewer/display_image.cpp viewer/view_script.cpp viewer/viewer.cpp)
endif()
furgather_layer(viewer LINKS core vk scene image render session SOURCES ${FURGATHER_VIEWER_SOURCES})
if(glfw3_FOUND)
    target_link_libraries(fg_viewer PRIVATE glfw)
    target_compile_definitions(fg_viewer PRIVATE FURGATHER_HAVE_GLFW)
endif()

# app: main(), routing to the commands of cli/ and viewer/.
furgather_layer(app LINKS core cli viewer)
add_executable(furgather app/main.cpp)
target_link_libraries(furgather PRIVATE fg_app furgather_warnings)

# The layers and their links, one line each, for the `layers` test.
get_property(FURGATHER_LAYER_LINES GLOBAL PROPERTY FURGATHER_LAYER_LINES)
list(JOIN FURGATHER_LAYER_LINES "\n" FURGATHER_LAYER_TEXT)
file(GENERATE OUTPUT "${PROJECT_BINARY_DIR}/host_layers.txt" CONTENT "${FURGATHER_LAYER_TEXT}\n")
