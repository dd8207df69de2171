#pragma once
// Bounds-checked little-endian reads from a file's bytes for the binary groom readers: every
// read names its byte offset, so a truncated file fails with "<file>: byte 1204: ..." instead of
// reading past the end.
#include "core/error.h"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>

namespace fg::scene {

static_assert(std::endian::native == std::endian::little,
              "the groom readers copy little-endian words directly");

class ByteReader {
public:
    ByteReader(std::span<const std::byte> bytes, std::string source)
        : bytes_(bytes), source_(std::move(source)) {}

    std::size_t size() const { return bytes_.size(); }
    const std::string& source() const { return source_; }

    // Throws "<source>: byte <offset>: <problem>".
    [[noreturn]] void fail(uint64_t offset, const std::string& problem) const {
        throw InputError(source_ + ": byte " + std::to_string(offset) + ": " + problem);
    }

    // `count` bytes at `offset` must lie inside the file; `what` names them in the error.
    void require(uint64_t offset, uint64_t count, const char* what) const {
        if (offset > bytes_.size() || count > bytes_.size() - offset)
            fail(offset, std::string(what) + " needs " + std::to_string(count) +
                             " bytes but the file ends at byte " + std::to_string(bytes_.size()));
    }

    template <class T> T read(uint64_t offset, const char* what) const {
        require(offset, sizeof(T), what);
        T v;
        std::memcpy(&v, bytes_.data() + offset, sizeof(T));
        return v;
    }

    const std::byte* at(uint64_t offset) const { return bytes_.data() + offset; }

private:
    std::span<const std::byte> bytes_;
    std::string source_;
};

} // namespace fg::scene
