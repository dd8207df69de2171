// Layout of tests/runtime.comp, the program that proves the Vulkan runtime: storage buffers,
// texel buffers, push constants and specialization constants reach the shader as the host meant.
#ifndef FG_RUNTIME_TEST_LAYOUT_H
#define FG_RUNTIME_TEST_LAYOUT_H
#include "host_device.h"

FG_BEGIN_NAMESPACE

FG_CONST uint kRuntimeTestGroupSize = 64;
FG_CONST uint kRuntimeTestBindingInput = 0;  // storage buffer of float
FG_CONST uint kRuntimeTestBindingTexels = 1; // uniform texel buffer, RGBA32F
FG_CONST uint kRuntimeTestBindingOutput = 2; // storage buffer of RuntimeTestOut

struct RuntimeTestPush {
    float scale;
    uint count;
};
FG_CHECK_SIZE(RuntimeTestPush, 8);

struct RuntimeTestOut {
    float scaled;   // input[i] * push.scale + spec constant OFFSET
    vec4 texel;     // texelFetch(texels, i)
    uint invocation;
};
FG_CHECK_SIZE(RuntimeTestOut, 24);
FG_CHECK_OFFSET(RuntimeTestOut, texel, 4);

FG_END_NAMESPACE
#endif
