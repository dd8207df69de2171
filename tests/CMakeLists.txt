# One GoogleTest program, furgather_tests, run by ctest with every test pinned to Mesa's
# lavapipe and the Khronos validation layer on: a validation message fails the test.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB FURGATHER_LAVAPIPE_ICD "/usr/share/vulkan/icd.d/lvp_icd.*.json")
if(NOT FURGATHER_LAVAPIPE_ICD)
    message(FATAL_ERROR "lavapipe's ICD manifest is missing: run tools/install-deps")
endif()
list(GET FURGATHER_LAVAPIPE_ICD 0 FURGATHER_LAVAPIPE_ICD)

add_executable(furgather_tests
    image/compare_mask_test.cpp
    image/image_mean_test.cpp
    render/render_fixture.cpp
    render/analytic_render_test.cpp
    render/cache_render_test.cpp
    render/strand_order_test.cpp
    render/render_cli_test.cpp
    viewer/view_cli_test.cpp
    render/coherence_render_test.cpp
    render/reference_render_test.cpp
    render/occlusion_mode_test.cpp
    render/skin_shading_test.cpp
    render/fur_coverage_test.cpp
    render/layer_known_answer_test.cpp
    render/layer_calibration_test.cpp
    render/loop_budget_test.cpp
    render/gpu_scene_test.cpp
    render/auto_layer_threads_test.cpp
    render/grid_march_test.cpp
    render/pipeline_cache_test.cpp
    render/ray_cull_test.cpp
    render/submission_split_test.cpp
    test_main.cpp
    gpu.cpp
    cli_test.cpp
    scene/tfx_reader_test.cpp
    scene/hair_format_test.cpp
    scene/procedural_groom_test.cpp
    scene/scene_json_test.cpp
    scene/overrides_test.cpp
    scene/settings_doc_test.cpp
    scene/settings_schema_test.cpp
    scene/camera_motion_test.cpp
    scene/strand_prep_test.cpp
    scene/skin_fit_test.cpp
    scene/skin_clearance_test.cpp
    scene/child_strands_test.cpp
    scene/inspect_cli_test.cpp
    vk/runtime_test.cpp
    vk/validation_test.cpp
    scene/obj_reader_test.cpp
    bvh/bvh_test_scenes.cpp
    bvh/ambiguity.cpp
    bvh/gpu_queries.cpp
    bvh/bvh_build_test.cpp
    bvh/intersect_test.cpp
    bvh/traverse_test.cpp
    bvh/gpu_traversal_test.cpp
    bvh/bounding_ball_test.cpp
    bvh/interior_ball_test.cpp
    model/raised_triangular_test.cpp
    model/cone_shell_test.cpp
    model/lobe_integral_test.cpp
    model/frame_test.cpp
    model/strand_samples_test.cpp
    image/atomic_file_test.cpp
    image/exr_test.cpp
    image/hdr_test.cpp
    image/png_test.cpp
    image/environment_test.cpp
    image/environment_gpu_test.cpp
    image/compare_test.cpp
    image/flip_test.cpp
    golden/golden_cases.cpp
    golden/golden_test.cpp
    golden/determinism_test.cpp
    golden/planted_bug_test.cpp
)
target_link_libraries(furgather_tests PRIVATE furgather_core furgather_warnings GTest::gtest)
# The image tests read back what furgather wrote with the libraries themselves.
target_link_libraries(furgather_tests PRIVATE OpenEXR::OpenEXR PNG::PNG)
target_include_directories(furgather_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(furgather_tests PRIVATE
    FURGATHER_EXE="$<TARGET_FILE:furgather>"
    FURGATHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FURGATHER_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
    FURGATHER_GOLDEN_FAILURE_DIR="${PROJECT_BINARY_DIR}/golden-failures")
add_dependencies(furgather_tests furgather)
furgather_embed_shaders(furgather_tests TEST)

# The environment every test runs in; also what README's single-test command sets.
set(FURGATHER_TEST_ENV
    "VK_DRIVER_FILES=${FURGATHER_LAVAPIPE_ICD}"
    "VK_ICD_FILENAMES=${FURGATHER_LAVAPIPE_ICD}"
    "FURGATHER_DEVICE="
    "FURGATHER_PIPELINE_CACHE=off"
    "XDG_RUNTIME_DIR=/tmp")
gtest_discover_tests(furgather_tests DISCOVERY_MODE PRE_TEST)
# gtest_discover_tests flattens a list-valued ENVIRONMENT (CMake 3.25): only the first variable
# would survive, and the properties after it would be lost. This script runs after the
# discovered tests are added (TEST_INCLUDE_FILES run in order) and sets the properties whole.
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/furgather_tests_properties.cmake" CONTENT
    "set_tests_properties(\${furgather_tests_TESTS} PROPERTIES ENVIRONMENT \"${FURGATHER_TEST_ENV}\" TIMEOUT 600)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
    "${CMAKE_CURRENT_BINARY_DIR}/furgather_tests_properties.cmake")

# BVH benchmarks: built by default, never run by ctest (docs/benchmarks.md has the commands).
add_executable(furgather_bench_bvh bench/bench_bvh.cpp bench/bench_scenes.cpp)
target_link_libraries(furgather_bench_bvh PRIVATE furgather_core furgather_warnings)
target_include_directories(furgather_bench_bvh PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(furgather_bench_bvh PRIVATE FURGATHER_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
furgather_embed_shaders(furgather_bench_bvh TEST)
# Strand points under their skin, fit_to_skin off and on (docs/benchmarks.md).
add_executable(furgather_bench_skin_fit bench/bench_skin_fit.cpp)
target_link_libraries(furgather_bench_skin_fit PRIVATE furgather_core furgather_warnings)
# The default furball's auto layer on the host: bake, hair BVH, calibration (docs/benchmarks.md).
add_executable(furgather_bench_auto_layer bench/bench_auto_layer.cpp)
target_link_libraries(furgather_bench_auto_layer PRIVATE furgather_core furgather_warnings)
# The bar to measure against, only where Debian's libembree-dev is installed.
find_package(embree 3 QUIET)
if(embree_FOUND)
    add_executable(furgather_bench_embree bench/bench_embree.cpp bench/bench_scenes.cpp)
    target_link_libraries(furgather_bench_embree PRIVATE furgather_core furgather_warnings embree)
    target_include_directories(furgather_bench_embree PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_compile_definitions(furgather_bench_embree PRIVATE
        FURGATHER_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
endif()

# The stress suite (tests/stress, issue 6): fuzzed scenes, scale and precision, corrupt inputs,
# GPU float against the double references. Its own program, so the ordinary tests stay quick to
# run by hand; ctest runs it with the rest as the test "stress", label stress, within
# a budget of about 4 minutes on 2 cores (docs/renderer.md, "Numerical stability").
add_executable(furgather_stress_tests
    stress/scene_fuzzer.cpp
    stress/frame_checks.cpp
    stress/render_fuzz_test.cpp
    stress/scale_test.cpp
    stress/occlusion_precision_test.cpp
    stress/lobe_precision_test.cpp
    stress/environment_stress_test.cpp
    render/render_fixture.cpp
    gpu.cpp
    test_main.cpp
)
target_link_libraries(furgather_stress_tests PRIVATE furgather_core furgather_warnings GTest::gtest)
target_include_directories(furgather_stress_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
furgather_embed_shaders(furgather_stress_tests TEST)
# One ctest entry for the whole program (run one test with --gtest_filter): gtest_discover_tests
# splits a list-valued ENVIRONMENT into name/value pairs (CMake 3.25), which would keep only
# the first variable and drop TIMEOUT and LABELS.
add_test(NAME stress COMMAND furgather_stress_tests)
set_tests_properties(stress PROPERTIES ENVIRONMENT "${FURGATHER_TEST_ENV}" TIMEOUT 600 LABELS stress)

# The farm test (issue 17, tools/farm): starts a real single-node Slurm on localhost (munged,
# slurmctld, slurmd from tools/install-deps; needs root), renders 8 frames as a job array,
# cancels a task and resumes; every frame must equal one process's to the bit. About a minute.
add_test(NAME farm COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/farm/farm_test.sh" "$<TARGET_FILE:furgather>")
set_tests_properties(farm PROPERTIES ENVIRONMENT "${FURGATHER_TEST_ENV}" TIMEOUT 400 LABELS farm)

# The host's layers (host/CMakeLists.txt, furgather_layer): every #include within the links its
# layer declares, no cycle. The fixtures show the check fails on an upward include and a cycle.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(FURGATHER_CHECK_LAYERS "${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py")
add_test(NAME layers COMMAND Python3::Interpreter "${FURGATHER_CHECK_LAYERS}"
         "${PROJECT_SOURCE_DIR}/host" "${PROJECT_BINARY_DIR}/host_layers.txt")
set(expect_upward "low/low.h:3: layer low includes high/.*include graph has a cycle: high -> low -> high")
set(expect_cycle "the layers' links form a cycle: a -> b -> a")
foreach(fixture upward cycle)
    set(dir "${CMAKE_CURRENT_SOURCE_DIR}/layers/fixtures/${fixture}")
    add_test(NAME layers_fixture_${fixture} COMMAND Python3::Interpreter "${FURGATHER_CHECK_LAYERS}"
             "${dir}/host" "${dir}/layers.txt")
    set_tests_properties(layers_fixture_${fixture} PROPERTIES
                         PASS_REGULAR_EXPRESSION "${expect_${fixture}}")
endforeach()
