#pragma once
#include <cstdio>

namespace fg::cli {

// `furgather devices`: every Vulkan device with the limits that shape furgather's buffers, and
// which one a plain run would pick. Returns the exit code.
int devices_command(std::FILE* out);

} // namespace fg::cli
