#pragma once
// Helpers shared by all test executables: scratch folders, byte files, the shared real-data folder.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace fp::test {

/// A fresh, empty folder under the system temp dir, removed with its contents on destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }
    std::filesystem::path operator/(std::string_view name) const { return m_path / name; }

private:
    std::filesystem::path m_path;
};

/// Writes bytes (or text) to a file, replacing it. Aborts the test binary on failure.
void writeFile(const std::filesystem::path& path, std::string_view bytes);
void writeFile(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);
/// Reads a whole file.
std::vector<uint8_t> readFile(const std::filesystem::path& path);

/// ../shared/data next to the project, or empty when that folder is absent.
std::filesystem::path sharedDataDir();
/// The project's source folder (for data/).
std::filesystem::path sourceDir();

/// What a command line printed (stdout and stderr together) and its exit code (-1: killed or not run).
struct CommandResult {
    int exit_code = -1;
    std::string output;
};
/// Runs a command line through /bin/sh, stderr merged into stdout, and waits for it.
CommandResult runCommand(const std::string& command_line);
/// path in single quotes for a shell command line (paths here hold no quote).
std::string shellQuoted(const std::filesystem::path& path);

/// The field of the fp::InputError that f() throws, "<no error>" when it returns, "<other exception>" otherwise.
template <class F>
std::string inputErrorField(F&& f)
{
    try {
        f();
    } catch (const fp::InputError& e) {
        return e.field();
    } catch (...) {
        return "<other exception>";
    }
    return "<no error>";
}

}  // namespace fp::test

/// Skips the current test, with a message, when ../shared/data is absent.
#define FP_REQUIRE_SHARED_DATA()                                                              \
    do {                                                                                      \
        if (fp::test::sharedDataDir().empty())                                                \
            GTEST_SKIP() << "../shared/data is absent; real-volume checks skipped";           \
    } while (0)
