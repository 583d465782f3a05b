#include "core/io/atomic_file.h"

#include <gtest/gtest.h>

#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <thread>
#include <vector>

#include "core/error.h"
#include "support/test_support.h"

namespace {

int entryCount(const std::filesystem::path& dir)
{
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
    return n;
}

std::string contents(const std::filesystem::path& path)
{
    const auto bytes = fp::test::readFile(path);
    return std::string(bytes.begin(), bytes.end());
}

TEST(AtomicFile, CommitReplacesTheTargetInOneStep)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "a.stl", std::string_view("old"));
    {
        fp::AtomicFile file(dir / "a.stl");
        file.write("new", 3);
        file.finishWriting();
        EXPECT_EQ(contents(dir / "a.stl"), "old");  // untouched until commit
        EXPECT_EQ(contents(file.tempPath()), "new"); // the temporary can be read back before commit
        file.commit();
    }
    EXPECT_EQ(contents(dir / "a.stl"), "new");
    EXPECT_EQ(entryCount(dir.path()), 1);
}

// The export's order: the fsync runs on another thread while this one reads the temporary back; the rename
// comes after both.
TEST(AtomicFile, SyncOnAnotherThreadWhileTheTemporaryIsReadBack)
{
    fp::test::TempDir dir;
    {
        fp::AtomicFile file(dir / "a.stl");
        const std::string bytes(1 << 20, 'x');
        file.write(bytes.data(), bytes.size());
        file.finishWriting();
        std::thread sync([&file] { file.sync(); });
        EXPECT_EQ(contents(file.tempPath()), bytes);
        sync.join();
        EXPECT_EQ(entryCount(dir.path()), 0);  // nothing visible before the commit
        file.commit();
    }
    EXPECT_EQ(contents(dir / "a.stl").size(), size_t{1} << 20);
    EXPECT_EQ(entryCount(dir.path()), 1);
}

TEST(AtomicFile, AbandonedWriteLeavesNothing)
{
    fp::test::TempDir dir;
    {
        fp::AtomicFile file(dir / "a.stl");
        file.write("partial", 7);
    }
    EXPECT_EQ(entryCount(dir.path()), 0);
}

TEST(AtomicFile, ProcessKilledMidWriteLeavesNoFileAndKeepsTheOldOne)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "a.stl", std::string_view("good"));
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        fp::AtomicFile file(dir / "a.stl");
        const std::vector<char> block(1 << 20, 'x');
        for (int i = 0; i < 8; ++i) file.write(block.data(), block.size());
        std::fflush(file.stream());
        ::raise(SIGKILL);  // no destructor, no cleanup: as if the power went or the user killed the program
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(contents(dir / "a.stl"), "good");
    EXPECT_EQ(entryCount(dir.path()), 1);  // no temporary left behind
}

TEST(AtomicFile, FileSizeLimitIsAClearErrorAndLeavesNothing)
{
    // The same failure path as a full disk: the write fails, the error names the file, nothing remains.
    fp::test::TempDir dir;
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{4096, 4096};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        try {
            fp::AtomicFile file(dir / "a.stl");
            const std::vector<char> block(1 << 16, 'x');
            file.write(block.data(), block.size());
            file.commit();
        } catch (const fp::OutputError& error) {
            ::_exit(std::string(error.what()).find("a.stl") != std::string::npos ? 42 : 1);
        }
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 42);
    EXPECT_EQ(entryCount(dir.path()), 0);
}

TEST(AtomicFile, FullDiskIsAClearErrorAndKeepsTheOldFile)
{
    fp::test::TempDir dir;
    const auto mount_point = dir / "small";
    std::filesystem::create_directory(mount_point);
    if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=64k") != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (needs root); FileSizeLimit covers the failure path";
    fp::test::writeFile(mount_point / "a.stl", std::string_view("good"));
    bool threw = false;
    try {
        fp::AtomicFile file(mount_point / "a.stl");
        const std::vector<char> block(1 << 16, 'x');
        for (int i = 0; i < 4; ++i) file.write(block.data(), block.size());
        file.commit();
    } catch (const fp::OutputError& error) {
        threw = true;
        EXPECT_NE(std::string(error.what()).find("No space left"), std::string::npos) << error.what();
    }
    EXPECT_TRUE(threw);
    EXPECT_EQ(contents(mount_point / "a.stl"), "good");
    EXPECT_EQ(entryCount(mount_point), 1);
    ::umount(mount_point.c_str());
}

TEST(AtomicFile, UnwritableFolderIsAClearError)
{
    try {
        fp::AtomicFile file("/proc/fetalprint.stl");
        FAIL() << "expected an OutputError";
    } catch (const fp::OutputError& error) {
        EXPECT_NE(std::string(error.what()).find("cannot create a file in /proc"), std::string::npos) << error.what();
    }
}

TEST(AtomicFile, MissingFolderIsAClearError)
{
    fp::test::TempDir dir;
    EXPECT_THROW(fp::AtomicFile(dir / "missing" / "a.stl"), fp::OutputError);
}

}  // namespace
