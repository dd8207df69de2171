// check_writable and AtomicFile: bad output paths fail up front with the path in the message,
// an uncommitted write leaves nothing, a committed one replaces the target.
#include "core/error.h"
#include "image/atomic_file.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

namespace fg::test {
namespace {

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return {};
}

std::string contents(const std::filesystem::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), {}};
}

TEST(AtomicFile, CheckWritableNamesThePathAndTheProblem) {
    ScratchDir dir;
    EXPECT_NO_THROW(image::check_writable(dir / "new.exr"));
    EXPECT_TRUE(dir.entries().empty()); // the probe is gone
    EXPECT_NE(message_of([&] { image::check_writable(dir / "nope/x.exr"); }).find("x.exr: cannot write: directory"),
              std::string::npos);
    std::filesystem::create_directory(dir / "d.exr");
    EXPECT_NE(message_of([&] { image::check_writable(dir / "d.exr"); }).find("d.exr: cannot write: it is a directory"),
              std::string::npos);
    std::ofstream(dir / "file") << "x";
    EXPECT_NE(message_of([&] { image::check_writable(dir / "file/x.exr"); }).find("is not a directory"),
              std::string::npos);
    EXPECT_NE(message_of([] { image::check_writable("/dev/null"); }).find("not a regular file"), std::string::npos);
    EXPECT_THROW(image::check_writable(""), InputError);
    // /proc refuses new files even to root, where permission bits would not.
    EXPECT_NE(message_of([] { image::check_writable("/proc/furgather-test.exr"); }).find("cannot create files"),
              std::string::npos);
}

TEST(AtomicFile, OnlyACommitReplacesTheTarget) {
    ScratchDir dir;
    std::ofstream(dir / "out.txt") << "old";
    {
        image::AtomicFile f(dir / "out.txt");
        std::ofstream(f.temp_path()) << "half-writ";
        EXPECT_EQ(dir.entries().size(), 2u);
        // No commit: as if the write had thrown.
    }
    EXPECT_EQ(contents(dir / "out.txt"), "old");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
    {
        image::AtomicFile f(dir / "out.txt");
        std::ofstream(f.temp_path()) << "new";
        f.commit();
    }
    EXPECT_EQ(contents(dir / "out.txt"), "new");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

} // namespace
} // namespace fg::test
