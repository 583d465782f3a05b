// fetalprint-phantom, run as a program: what it writes, what it prints, how it fails.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "core/io/metaimage_reader.h"
#include "support/test_support.h"

namespace {

using ToolRun = fp::test::CommandResult;

ToolRun runTool(const std::string& arguments)
{
    return fp::test::runCommand(std::string(FETALPRINT_PHANTOM_TOOL_PATH) + " " + arguments);
}

TEST(PhantomTool, WritesVolumeAndTruthAndSaysSo)
{
    const fp::test::TempDir dir;
    const auto volume_path = dir / "p.mha";
    const auto truth_path = dir / "t.mha";
    const ToolRun run = runTool("--size 33 --seed 9 -o " + volume_path.string() + " --truth " + truth_path.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("wrote " + volume_path.string()), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("wrote " + truth_path.string()), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("suggested threshold"), std::string::npos) << run.output;
    const fp::Volume volume = fp::readMetaImage(volume_path);
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{33, 33, 33}));
    const fp::Volume truth = fp::readMetaImage(truth_path);
    EXPECT_EQ(truth.dims, volume.dims);
    EXPECT_NE(std::find(truth.voxels.begin(), truth.voxels.end(), 1), truth.voxels.end());
}

TEST(PhantomTool, RawWritesUncompressedVoxels)
{
    const fp::test::TempDir dir;
    const ToolRun run = runTool("--size 16 --raw -o " + (dir / "r.mha").string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const auto bytes = fp::test::readFile(dir / "r.mha");
    const std::string text(bytes.begin(), bytes.end());
    EXPECT_NE(text.find("CompressedData = False\n"), std::string::npos);
    EXPECT_GT(bytes.size(), 16u * 16u * 16u);
}

TEST(PhantomTool, UsageErrorsExitTwoWithOneLine)
{
    for (const char* arguments : {"", "--size 4 -o x.mha", "--size ten -o x.mha", "--seed -1 -o x.mha",
                                  "--bogus -o x.mha", "-o"}) {
        SCOPED_TRACE(arguments);
        const ToolRun run = runTool(arguments);
        EXPECT_EQ(run.exit_code, 2);
        EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
        EXPECT_EQ(run.output.rfind("fetalprint-phantom: ", 0), 0u) << run.output;
    }
}

TEST(PhantomTool, OutputErrorExitsFourNamingTheFile)
{
    const fp::test::TempDir dir;
    const auto path = dir / "missing-folder" / "p.mha";
    const ToolRun run = runTool("--size 16 -o " + path.string());
    EXPECT_EQ(run.exit_code, 4);
    EXPECT_NE(run.output.find(path.string()), std::string::npos) << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
}

}  // namespace
