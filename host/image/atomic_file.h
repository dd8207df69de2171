#pragma once
// Output files that are either absent, the old version, or complete: the data goes to a
// temporary file in the target's directory (same file system, so the rename is atomic), and
// only a successful write is renamed over the target. An interrupted or failed write leaves at
// most the temporary, which the destructor removes.
#include <filesystem>

namespace fg::image {

// Throws fg::InputError naming `target` unless a file can be created in its directory and
// renamed onto it: the directory exists and is writable, and the target, if present, is a
// regular file. Call it before a render starts so a bad output path fails in milliseconds.
void check_writable(const std::filesystem::path& target);

class AtomicFile {
public:
    // Runs check_writable and reserves a fresh temporary name next to `target`.
    explicit AtomicFile(const std::filesystem::path& target);
    ~AtomicFile(); // removes the temporary unless committed
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::filesystem::path& temp_path() const { return temp_; }
    const std::filesystem::path& target() const { return target_; }
    // Flushes the temporary to disk and renames it onto the target. Throws fg::InputError
    // naming the target (the temporary is then removed by the destructor).
    void commit();

private:
    std::filesystem::path target_;
    std::filesystem::path temp_;
    bool committed_ = false;
};

} // namespace fg::image
