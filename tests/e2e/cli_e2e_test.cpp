// End to end: the command-line program on the bundled sample, real files and bad inputs, checked as an
// outsider would (exit codes, messages, the STL as PrusaSlicer sees it).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include "core/mesh_check.h"
#include "core/stl.h"
#include "core/volume_reader.h"
#include "support/test_support.h"

namespace {

struct RunResult {
    int exit_code = -1;
    std::string output;  // stdout and stderr together
};

RunResult run(const std::string& arguments)
{
    const std::string command = std::string(FETALPRINT_CLI_PATH) + " " + arguments + " 2>&1";
    RunResult result;
    std::FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return result;
    std::array<char, 4096> buffer{};
    size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

std::filesystem::path sample() { return fp::test::sourceDir() / "data" / "sample-fetus.mha"; }

TEST(CliEndToEnd, ConvertsTheBundledSampleToOneClosedShell)
{
    fp::test::TempDir dir;
    const auto out = dir / "fetus.stl";
    const RunResult r = run("convert " + quoted(sample()) + " -o " + quoted(out));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("suggested by Otsu"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("wrote "), std::string::npos);
    EXPECT_NE(r.output.find("components:"), std::string::npos);
    const fp::MeshCheck check = fp::checkMesh(fp::weldByPosition(fp::readStl(out)));
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(check.shell_count, 1);
    EXPECT_EQ(check.euler_characteristic % 2, 0);
}

TEST(CliEndToEnd, PrusaSlicerSeesOneManifoldPartWithNothingRepaired)
{
    if (std::system("command -v prusa-slicer >/dev/null 2>&1") != 0)
        FAIL() << "prusa-slicer is not installed (scripts/setup.sh installs it)";
    fp::test::TempDir dir;
    const auto out = dir / "fetus.stl";
    ASSERT_EQ(run("convert " + quoted(sample()) + " -q -o " + quoted(out)).exit_code, 0);
    std::string info;
    std::FILE* pipe = ::popen(("prusa-slicer --info " + quoted(out) + " 2>/dev/null").c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::array<char, 4096> buffer{};
    size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) info.append(buffer.data(), n);
    ::pclose(pipe);
    EXPECT_NE(info.find("manifold = yes"), std::string::npos) << info;
    EXPECT_TRUE(std::regex_search(info, std::regex("number_of_parts = +1\\n"))) << info;
    for (const char* repaired : {"degenerate_facets", "edges_fixed", "facets_removed", "facets_added",
                                 "facets_reversed", "backwards_edges"}) {
        const std::regex nonzero(std::string(repaired) + " = +[1-9]");
        EXPECT_FALSE(std::regex_search(info, nonzero)) << info;
    }
}

TEST(CliEndToEnd, InfoPrintsGeometryAndSuggestedThreshold)
{
    const RunResult r = run("info " + quoted(sample()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("dimensions:"), std::string::npos);
    EXPECT_NE(r.output.find("suggested threshold"), std::string::npos);
    EXPECT_NE(r.output.find("p50="), std::string::npos);
}

TEST(CliEndToEnd, ExitCodesDistinguishUsageInputAndOutputErrors)
{
    fp::test::TempDir dir;
    EXPECT_EQ(run("convert").exit_code, 2);
    EXPECT_EQ(run("convert " + quoted(sample()) + " -t 999").exit_code, 2);
    const RunResult missing = run("convert " + quoted(dir / "nope.mha"));
    EXPECT_EQ(missing.exit_code, 3) << missing.output;
    EXPECT_NE(missing.output.find("nope.mha"), std::string::npos);
    const RunResult no_folder = run("convert " + quoted(sample()) + " -q -o " + quoted(dir / "no" / "x.stl"));
    EXPECT_EQ(no_folder.exit_code, 4) << no_folder.output;
    EXPECT_NE(no_folder.output.find("does not exist"), std::string::npos);
}

TEST(CliEndToEnd, ThresholdAboveEveryVoxelSaysSoAndWritesNothing)
{
    fp::test::TempDir dir;
    const RunResult r = run("convert " + quoted(sample()) + " -q -t 255 -o " + quoted(dir / "x.stl"));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("threshold"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir / "x.stl"));
}

TEST(CliEndToEnd, RealVolumesConvert)
{
    FP_REQUIRE_SHARED_DATA();
    const auto data = fp::test::sharedDataDir();
    fp::test::TempDir dir;
    for (const auto& [file, threshold] : std::vector<std::pair<std::string, std::string>>{
             {"us-spine-phantom/SpinePhantomFreehandReconstructed.mha", "auto"},
             {"ct-tooth/tooth.nhdr", "auto"},
             {"mri-head-small/someones_anatomy.nii.gz", "auto"},
             {"ct-headsq/headsq.nhdr", "auto"}}) {
        const auto out = dir / (std::filesystem::path(file).stem().string() + ".stl");
        const RunResult r = run("convert " + quoted(data / file) + " -t " + threshold + " -o " + quoted(out));
        EXPECT_EQ(r.exit_code, 0) << file << "\n" << r.output;
        if (r.exit_code == 0) EXPECT_TRUE(fp::checkMesh(fp::weldByPosition(fp::readStl(out))).printable()) << file;
    }
}

}  // namespace
