// End to end: --size-mm and --cut-plane on the bundled sample, the file checked as PrusaSlicer sees it and sliced.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include "core/io/stl.h"
#include "core/mesh/mesh_check.h"
#include "support/test_support.h"

namespace {

using RunResult = fp::test::CommandResult;

RunResult shell(const std::string& command) { return fp::test::runCommand(command); }

std::string quoted(const std::filesystem::path& path) { return fp::test::shellQuoted(path); }

std::filesystem::path sample() { return fp::test::sourceDir() / "data" / "sample-fetus.mha"; }

RunResult convert(const std::string& arguments)
{
    return shell(std::string(FETALPRINT_CLI_PATH) + " convert " + quoted(sample()) + " --backend cpu " + arguments);
}

double infoValue(const std::string& info, const std::string& key)
{
    std::smatch match;
    if (!std::regex_search(info, match, std::regex(key + " = +([-0-9.e]+)"))) return NAN;
    return std::stod(match[1]);
}

// A keepsake cut: the coronal plane behind the face, keeping the face side; printed 80 mm long.
TEST(CliPrintEndToEnd, FlatBaseAtEightyMillimetresIsOnePrintablePartThatSlices)
{
    if (std::system("command -v prusa-slicer >/dev/null 2>&1") != 0)
        FAIL() << "prusa-slicer is not installed (scripts/setup.sh installs it)";
    fp::test::TempDir dir;
    const auto out = dir / "keepsake.stl";
    const RunResult r = convert("--size-mm 80 --cut-plane 75,80,60,0,-1,0 -o " + quoted(out));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("base: flat cut"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("base on z = 0 facing down"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("print summary: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("support: "), std::string::npos) << r.output;

    const fp::TriangleMesh mesh = fp::weldByPosition(fp::readStl(out));
    const fp::MeshCheck check = fp::checkMesh(mesh);
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(check.min[2], 0.0f);
    EXPECT_NEAR(std::max({check.max[0] - check.min[0], check.max[1] - check.min[1], check.max[2] - check.min[2]}),
                80.0, 1e-3);

    const RunResult info = shell("prusa-slicer --info " + quoted(out));
    ASSERT_EQ(info.exit_code, 0) << info.output;
    EXPECT_NE(info.output.find("manifold = yes"), std::string::npos) << info.output;
    EXPECT_TRUE(std::regex_search(info.output, std::regex("number_of_parts = +1\\n"))) << info.output;
    const double longest = std::max({infoValue(info.output, "size_x"), infoValue(info.output, "size_y"),
                                     infoValue(info.output, "size_z")});
    EXPECT_NEAR(longest, 80.0, 1e-3) << info.output;
    EXPECT_NEAR(infoValue(info.output, "min_z"), 0.0, 1e-6) << info.output;

    // Coarse layers keep the slice quick; what matters is that the slicer takes the file as it is.
    const auto gcode = dir / "keepsake.gcode";
    const RunResult slice = shell("prusa-slicer --export-gcode --layer-height 0.3 --first-layer-height 0.3 --output " +
                                  quoted(gcode) + " " + quoted(out));
    ASSERT_EQ(slice.exit_code, 0) << slice.output;
    ASSERT_TRUE(std::filesystem::exists(gcode)) << slice.output;
    EXPECT_GT(std::filesystem::file_size(gcode), 10000u);
}

TEST(CliPrintEndToEnd, SizeAloneScalesAndStandsTheModelOnTheBed)
{
    fp::test::TempDir dir;
    const auto out = dir / "small.stl";
    const RunResult r = convert("--size-mm 50 -q -o " + quoted(out));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("lowest point on z = 0"), std::string::npos) << r.output;
    const fp::MeshCheck check = fp::checkMesh(fp::weldByPosition(fp::readStl(out)));
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_NEAR(check.max[2] - check.min[2], 50.0, 1e-3);  // the sample is longest along z
    EXPECT_EQ(check.min[2], 0.0f);
    EXPECT_NEAR(check.min[0] + check.max[0], 0.0, 1e-3);
}

TEST(CliPrintEndToEnd, APlaneThatMissesIsAnInputErrorAndWritesNothing)
{
    fp::test::TempDir dir;
    const auto out = dir / "none.stl";
    const RunResult r = convert("--cut-plane 0,0,500,0,0,1 -q -o " + quoted(out));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("cut plane"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("keeps nothing"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_EQ(convert("--cut-plane 1,2,3 -q -o " + quoted(out)).exit_code, 2);
}

}  // namespace
