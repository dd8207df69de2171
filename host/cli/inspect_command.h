#pragma once
#include <cstdio>
#include <filesystem>
#include <optional>

namespace fg::cli {

// `furgather inspect [scene.json]`: what a scene loads to (counts, bounds, dropped items, the
// strand preprocessing, BVH statistics, estimated GPU memory per buffer). Without a path, the
// built-in furball. Warnings go to `err` as "warning: ..."; bad input throws InputError.
// Returns the exit code.
int inspect_command(const std::optional<std::filesystem::path>& scene_path, std::FILE* out,
                    std::FILE* err);

} // namespace fg::cli
