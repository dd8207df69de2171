#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace fg::cli {

// `furgather render [SCENE] -o OUT.exr [--preview OUT.png] [overrides]`. Returns the exit code;
// throws fg::UsageError / InputError / DeviceError for main() to report.
int render_command(const std::vector<std::string>& args, std::FILE* out, std::FILE* err);

// The usage text of `furgather render --help` (the settings listed from the settings table).
std::string render_usage();

} // namespace fg::cli
