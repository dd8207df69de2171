#include "scene/file_bytes.h"

#include "core/error.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace fg::scene {
namespace {

template <class Container> Container read_all(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(path.string() + ": cannot read: " +
                         (std::filesystem::exists(path, ec) ? "not a regular file"
                                                            : "no such file"));
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(path.string() + ": cannot read: " + ec.message());
    if (size > kMaxAssetBytes)
        throw InputError(path.string() + ": cannot read: " + std::to_string(size) +
                         " bytes is more than the " + std::to_string(kMaxAssetBytes) +
                         "-byte limit for an asset");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot read: " + std::strerror(errno));
    Container data(static_cast<std::size_t>(size), typename Container::value_type{});
    in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(size));
    if (static_cast<std::uintmax_t>(in.gcount()) != size)
        throw InputError(path.string() + ": cannot read: short read");
    return data;
}

} // namespace

std::vector<std::byte> read_file_bytes(const std::filesystem::path& path) {
    return read_all<std::vector<std::byte>>(path);
}

std::string read_file_text(const std::filesystem::path& path) {
    return read_all<std::string>(path);
}

} // namespace fg::scene
