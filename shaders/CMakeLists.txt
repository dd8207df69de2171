# Every GLSL program of the project. Product programs (one per pass) are embedded in
# furgather_core; TEST programs exercise shaders/lib from GoogleTest and are embedded in the
# test binary only.

# --- the render passes (render_layout.h lists them in order) ---
furgather_shader(NAME visibility_skin SOURCE passes/visibility_skin.comp)
furgather_shader(NAME skin_tiles SOURCE passes/skin_tiles.comp)
furgather_shader(NAME visibility_hair SOURCE passes/visibility_hair.comp)
furgather_shader(NAME request SOURCE passes/request.comp)
furgather_shader(NAME compact SOURCE passes/compact.comp)
furgather_shader(NAME gather SOURCE passes/gather.comp)
furgather_shader(NAME reference_gather SOURCE passes/reference_gather.comp)
furgather_shader(NAME skin_list SOURCE passes/skin_list.comp)
furgather_shader(NAME skin_shade SOURCE passes/skin_shade.comp)
furgather_shader(NAME resolve SOURCE passes/resolve.comp)

# --- golden images (tests/golden): a planted bug the comparison must catch ---
furgather_shader(NAME test_gather_planted_specular_sign SOURCE passes/gather.comp
                 DEFINES FG_PLANTED_BUG_SPECULAR_SIGN TEST)

# --- runtime tests ---
furgather_shader(NAME test_runtime SOURCE tests/runtime.comp TEST)

# --- environment (shaders/lib/environment.glsl) ---
furgather_shader(NAME test_environment_eval SOURCE tests/environment_eval.comp TEST)
furgather_shader(NAME test_environment_eval_specialized SOURCE tests/environment_eval.comp
                 DEFINES FG_TEST_SPECIALIZED TEST)

# --- BVH traversal (shaders/lib/bvh_skin.glsl, bvh_hair.glsl) ---
furgather_shader(NAME test_bvh_skin SOURCE tests/bvh_skin.comp TEST)
furgather_shader(NAME test_bvh_hair SOURCE tests/bvh_hair.comp TEST)
furgather_shader(NAME test_bvh_bench_skin SOURCE tests/bvh_bench.comp TEST)
furgather_shader(NAME test_bvh_bench_hair SOURCE tests/bvh_bench.comp DEFINES BENCH_HAIR TEST)

# --- hair lobes (shaders/lib/cone_shell.glsl, raised_triangular.glsl, kajiya_kay.glsl,
#     frame.glsl, strand_samples.glsl) ---
furgather_shader(NAME test_lobe_eval SOURCE tests/lobe_eval.comp TEST)
furgather_shader(NAME test_lobe_eval_compact SOURCE tests/lobe_eval.comp DEFINES LOBE_EVAL_COMPACT=1 TEST)
furgather_shader(NAME test_lobe_math_eval SOURCE tests/lobe_math_eval.comp TEST)
furgather_shader(NAME test_frame_eval SOURCE tests/frame_eval.comp TEST)
furgather_shader(NAME test_strand_samples_eval SOURCE tests/strand_samples_eval.comp TEST)

# --- volumetric occlusion (shaders/lib/volumetric_occlusion.glsl) ---
furgather_shader(NAME test_occlusion_eval SOURCE tests/occlusion_eval.comp TEST)
furgather_shader(NAME test_layer_eval SOURCE tests/layer_eval.comp TEST)
furgather_shader(NAME test_layer_grid_eval SOURCE tests/layer_grid_eval.comp TEST)

furgather_shader_targets()
