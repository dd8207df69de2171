#include "image/atomic_file.h"

#include "core/error.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace fg::image {
namespace fs = std::filesystem;

namespace {

fs::path directory_of(const fs::path& target) {
    fs::path dir = target.parent_path();
    return dir.empty() ? fs::path(".") : dir;
}

// A name no other writer (thread or process) uses at the same time.
fs::path temp_name(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    return directory_of(target) / ("." + target.filename().string() + ".tmp." +
                                   std::to_string(getpid()) + "." + std::to_string(counter++));
}

[[noreturn]] void fail(const fs::path& target, const std::string& problem) {
    throw InputError(target.string() + ": cannot write: " + problem);
}

// Creates `path` exclusively; false (errno set) if that fails.
bool create_exclusive(const fs::path& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) return false;
    ::close(fd);
    return true;
}

} // namespace

void check_writable(const fs::path& target) {
    if (target.empty()) throw InputError("output path is empty");
    if (target.filename().empty() || target.filename() == "." || target.filename() == "..")
        fail(target, "the path names a directory, not a file");
    const fs::path dir = directory_of(target);
    std::error_code ec;
    const fs::file_status dir_status = fs::status(dir, ec);
    if (!fs::exists(dir_status)) fail(target, "directory '" + dir.string() + "' does not exist");
    if (!fs::is_directory(dir_status)) fail(target, "'" + dir.string() + "' is not a directory");
    const fs::file_status status = fs::symlink_status(target, ec);
    if (fs::exists(status) && fs::is_directory(fs::status(target, ec)))
        fail(target, "it is a directory");
    // Renaming over a device or socket would replace it: refuse anything but a regular file
    // (or a link, which the rename replaces, not follows).
    if (fs::exists(status) && !fs::is_regular_file(status) && !fs::is_symlink(status))
        fail(target, "it exists and is not a regular file");
    // The only reliable writability test (access() says yes to root, even on a read-only
    // mount): create a file there.
    const fs::path probe = temp_name(target);
    if (!create_exclusive(probe))
        fail(target, "cannot create files in '" + dir.string() + "': " + std::strerror(errno));
    fs::remove(probe, ec);
}

AtomicFile::AtomicFile(const fs::path& target) : target_(target) {
    check_writable(target);
    temp_ = temp_name(target);
    if (!create_exclusive(temp_)) {
        const int err = errno;
        temp_.clear();
        fail(target, std::string("cannot create a temporary file: ") + std::strerror(err));
    }
}

AtomicFile::~AtomicFile() {
    if (committed_ || temp_.empty()) return;
    std::error_code ec;
    fs::remove(temp_, ec);
}

void AtomicFile::commit() {
    // Data on disk before the rename makes it visible: a crash right after the rename must not
    // leave a renamed but empty file.
    const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
        const int err = errno;
        if (fd >= 0) ::close(fd);
        fail(target_, std::string("flushing the temporary file failed: ") + std::strerror(err));
    }
    ::close(fd);
    if (::rename(temp_.c_str(), target_.c_str()) != 0)
        fail(target_, std::string("renaming the finished file into place failed: ") +
                          std::strerror(errno));
    committed_ = true;
}

} // namespace fg::image
