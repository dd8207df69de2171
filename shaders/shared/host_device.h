// Shared by C++ and GLSL: the type aliases that let one header describe a GPU data layout for
// both sides. Storage buffers use the scalar block layout (GL_EXT_scalar_block_layout), so a
// host struct of these types matches the GLSL block with no hand padding; each layout header
// pins that with static_asserts on the host side.
#ifndef FG_HOST_DEVICE_H
#define FG_HOST_DEVICE_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#define FG_BEGIN_NAMESPACE namespace fg::gpu {
#define FG_END_NAMESPACE }
#define FG_CONST constexpr
FG_BEGIN_NAMESPACE
using uint = uint32_t;
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uvec2 = glm::uvec2;
using uvec3 = glm::uvec3;
using uvec4 = glm::uvec4;
using ivec2 = glm::ivec2;
using mat3 = glm::mat3;
using mat4 = glm::mat4;
FG_END_NAMESPACE
#define FG_CHECK_SIZE(T, n) static_assert(sizeof(T) == (n), #T " layout drifted")
#define FG_CHECK_OFFSET(T, m, n) static_assert(offsetof(T, m) == (n), #T "::" #m " layout drifted")
#else
#define FG_BEGIN_NAMESPACE
#define FG_END_NAMESPACE
#define FG_CONST const
#define FG_CHECK_SIZE(T, n)
#define FG_CHECK_OFFSET(T, m, n)
#endif

#endif
