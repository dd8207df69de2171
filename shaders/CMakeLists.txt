# Every GLSL program of the project. Product programs (one per pass) are embedded in
# furgather_core; TEST programs exercise shaders/lib from GoogleTest and are embedded in the
# test binary only.

# --- runtime tests ---
furgather_shader(NAME test_runtime SOURCE tests/runtime.comp TEST)

furgather_shader_targets()
