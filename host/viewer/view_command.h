#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace fg::viewer {

// `furgather view [SCENE] [options]`. Returns the exit code; throws fg::UsageError /
// InputError / DeviceError for main() to report. Without a display: InputError (exit 2).
int view_command(const std::vector<std::string>& args, std::FILE* out, std::FILE* err);

// The usage text of `furgather view --help`, with the key list.
std::string view_usage();

} // namespace fg::viewer
