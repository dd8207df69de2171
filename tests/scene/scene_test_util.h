#pragma once
// Helpers for the scene tests: expected InputErrors, temporary files, synthetic groom files.
#include "core/error.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>


namespace fg::test {

// Passes when `f` throws fg::InputError whose message contains every one of `parts`.
inline ::testing::AssertionResult throws_input_error(const std::function<void()>& f,
                                                     std::initializer_list<std::string> parts) {
    try {
        f();
    } catch (const InputError& e) {
        const std::string what = e.what();
        for (const std::string& p : parts)
            if (what.find(p) == std::string::npos)
                return ::testing::AssertionFailure() << "message '" << what << "' lacks '" << p << "'";
        return ::testing::AssertionSuccess() << what;
    } catch (const std::exception& e) {
        return ::testing::AssertionFailure() << "threw another exception: " << e.what();
    }
    return ::testing::AssertionFailure() << "did not throw";
}

inline void write_file(const std::filesystem::path& p, const void* data, std::size_t n) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
}
inline void write_file(const std::filesystem::path& p, const std::string& text) {
    write_file(p, text.data(), text.size());
}

inline std::filesystem::path shared_data() { return FURGATHER_SHARED_DATA; }
inline std::filesystem::path source_dir() { return FURGATHER_SOURCE_DIR; }

// Little-endian byte building for synthetic binary files.
class Bytes {
public:
    template <class T> Bytes& put(const T& v) {
        const std::size_t at = data_.size();
        data_.resize(at + sizeof(T));
        std::memcpy(data_.data() + at, &v, sizeof(T));
        return *this;
    }
    template <class T> void set(std::size_t at, const T& v) {
        if (data_.size() < at + sizeof(T)) data_.resize(at + sizeof(T));
        std::memcpy(data_.data() + at, &v, sizeof(T));
    }
    void pad_to(std::size_t n) {
        if (data_.size() < n) data_.resize(n, std::byte{0});
    }
    std::vector<std::byte>& data() { return data_; }
    std::size_t size() const { return data_.size(); }

private:
    std::vector<std::byte> data_;
};

} // namespace fg::test

