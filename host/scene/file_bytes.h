#pragma once
// Whole-file reads for the loaders, with the one error message every loader uses for a file
// that cannot be read, and a size cap so a device file or a huge file is refused, not slurped.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fg::scene {

// Larger files than this are refused (the biggest real asset is a few MiB).
inline constexpr std::uintmax_t kMaxAssetBytes = std::uintmax_t{1} << 31;

// Throws InputError "<path>: cannot read: <reason>" when the file is missing or unreadable.
std::vector<std::byte> read_file_bytes(const std::filesystem::path& path);
std::string read_file_text(const std::filesystem::path& path);

} // namespace fg::scene
