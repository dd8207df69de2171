// A camera sample's visibility record (render_layout.h: view depth bits in the high word, the
// primitive in the low word) and what its primitive is. Apart from render_common.glsl so that a
// pass that binds no frame data (skin_list.comp) reads records with the same functions. Needs
// render_layout.h and GL_EXT_shader_explicit_arithmetic_types_int64.
#ifndef FG_VISIBILITY_RECORD_GLSL
#define FG_VISIBILITY_RECORD_GLSL

const uint64_t kEmptyRecord = 0xffffffffffffffffUL;

uint64_t make_record(float depth, uint primitive) {
    return (uint64_t(floatBitsToUint(depth)) << 32) | uint64_t(primitive);
}
float record_depth(uvec2 r) { return uintBitsToFloat(r.y); } // r = (low, high) words
uint record_primitive(uvec2 r) { return r.x; }
bool primitive_is_hair(uint p) { return p != kPrimitiveNone && (p & kPrimitiveSkinBit) == 0u; }
bool primitive_is_skin(uint p) { return p != kPrimitiveNone && (p & kPrimitiveSkinBit) != 0u; }

#endif
