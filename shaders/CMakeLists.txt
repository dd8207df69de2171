# Every GLSL program of the project. Product programs (one per pass) are embedded in
# furgather_core; TEST programs exercise shaders/lib from GoogleTest and are embedded in the
# test binary only.

# --- runtime tests ---
furgather_shader(NAME test_runtime SOURCE tests/runtime.comp TEST)

# --- environment (shaders/lib/environment.glsl) ---
furgather_shader(NAME test_environment_eval SOURCE tests/environment_eval.comp TEST)
furgather_shader(NAME test_environment_eval_specialized SOURCE tests/environment_eval.comp
                 DEFINES FG_TEST_SPECIALIZED TEST)

furgather_shader_targets()
