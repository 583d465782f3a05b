#include "cli/cli_options.h"

#include <gtest/gtest.h>

namespace {

using fp::cli::parseCommandLine;
using fp::cli::UsageError;

TEST(CliOptions, ConvertDefaultsFollowTheThesis)
{
    const auto options = parseCommandLine({"convert", "scan.mha"});
    EXPECT_EQ(options.command, fp::cli::Command::Convert);
    EXPECT_EQ(options.input, "scan.mha");
    EXPECT_FALSE(options.pipeline.threshold.has_value());
    EXPECT_EQ(options.pipeline.connectivity, fp::Connectivity::Six);
    EXPECT_TRUE(options.pipeline.fill_cavities);
    EXPECT_EQ(options.pipeline.smoothing.method, fp::SmoothingMethod::Laplacian);
    EXPECT_EQ(options.pipeline.smoothing.iterations, 40);
    EXPECT_FALSE(options.output.has_value());
}

TEST(CliOptions, ParsesEveryConvertOption)
{
    const auto options = parseCommandLine({"convert", "a.nrrd", "-t", "90", "--connectivity", "26",
                                           "--no-fill-cavities", "--smoothing", "taubin", "--iterations", "12",
                                           "--lambda", "0.4", "--mu", "-0.45", "-o", "out.stl", "-q"});
    EXPECT_EQ(options.pipeline.threshold, 90);
    EXPECT_EQ(options.pipeline.connectivity, fp::Connectivity::TwentySix);
    EXPECT_FALSE(options.pipeline.fill_cavities);
    EXPECT_EQ(options.pipeline.smoothing.method, fp::SmoothingMethod::Taubin);
    EXPECT_EQ(options.pipeline.smoothing.iterations, 12);
    EXPECT_DOUBLE_EQ(options.pipeline.smoothing.lambda, 0.4);
    EXPECT_DOUBLE_EQ(options.pipeline.smoothing.mu, -0.45);
    EXPECT_EQ(*options.output, "out.stl");
    EXPECT_TRUE(options.quiet);
}

TEST(CliOptions, TaubinDefaultsAreFiftyPairs)
{
    const auto options = parseCommandLine({"convert", "a.mha", "--smoothing", "taubin"});
    EXPECT_EQ(options.pipeline.smoothing.iterations, 50);
    EXPECT_DOUBLE_EQ(options.pipeline.smoothing.lambda, 0.5);
    EXPECT_DOUBLE_EQ(options.pipeline.smoothing.mu, -0.53);
}

TEST(CliOptions, RawDimsAndSpacing)
{
    const auto options = parseCommandLine({"info", "a.raw", "--raw-dims", "10", "20", "30", "--raw-spacing", "0.5",
                                           "0.5", "1"});
    ASSERT_TRUE(options.read.raw_dims.has_value());
    EXPECT_EQ((*options.read.raw_dims)[2], 30);
    EXPECT_DOUBLE_EQ(options.read.raw_spacing[2], 1.0);
}

TEST(CliOptions, BadValuesAreUsageErrors)
{
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"convert"},
             {"convert", "a.mha", "-t", "256"},
             {"convert", "a.mha", "-t", "12x"},
             {"convert", "a.mha", "--connectivity", "8"},
             {"convert", "a.mha", "--smoothing", "gauss"},
             {"convert", "a.mha", "--mu", "-0.6"},
             {"convert", "a.mha", "--smoothing", "taubin", "--mu", "-0.4"},
             {"convert", "a.mha", "--lambda", "0"},
             {"convert", "a.mha", "--raw-dims", "1", "2"},
             {"convert", "a.mha", "--raw-spacing", "1", "0", "1"},
             {"convert", "a.mha", "b.mha"},
             {"convert", "a.mha", "--frobnicate"},
             {"info", "a.mha", "-o", "x.stl"},
             {"render", "a.mha"},
         })
        EXPECT_THROW(parseCommandLine(args), UsageError) << args.back();
}

TEST(CliOptions, BackendDefaultsToAutoAndParsesEachChoice)
{
    EXPECT_EQ(parseCommandLine({"convert", "a.mha"}).backend, fp::cli::SurfaceBackend::Auto);
    EXPECT_EQ(parseCommandLine({"convert", "a.mha", "--backend", "cpu"}).backend, fp::cli::SurfaceBackend::Cpu);
    EXPECT_EQ(parseCommandLine({"convert", "a.mha", "--backend", "gpu"}).backend, fp::cli::SurfaceBackend::Gpu);
    EXPECT_THROW(parseCommandLine({"convert", "a.mha", "--backend", "cuda"}), UsageError);
}

TEST(CliOptions, ThreadsDefaultsToEveryCoreAndIsBounded)
{
    EXPECT_EQ(parseCommandLine({"convert", "a.mha"}).threads, 0);
    EXPECT_EQ(parseCommandLine({"convert", "a.mha", "--threads", "1"}).threads, 1);
    EXPECT_THROW(parseCommandLine({"convert", "a.mha", "--threads", "0"}), UsageError);
    EXPECT_THROW(parseCommandLine({"convert", "a.mha", "--threads", "two"}), UsageError);
}

TEST(CliOptions, DefaultOutputReplacesVolumeExtensions)
{
    EXPECT_EQ(fp::cli::defaultOutputPath("/data/scan.nii.gz"), "scan.stl");
    EXPECT_EQ(fp::cli::defaultOutputPath("dir/Fetus.MHA"), "Fetus.stl");
    EXPECT_EQ(fp::cli::defaultOutputPath("x.vol"), "x.stl");
    EXPECT_EQ(fp::cli::defaultOutputPath("noext"), "noext.stl");
}

}  // namespace

namespace {

TEST(CliOptions, PrintSizeAndCutPlane)
{
    const auto plain = parseCommandLine({"convert", "a.mha"});
    EXPECT_FALSE(plain.pipeline.print_size_mm.has_value());
    EXPECT_FALSE(plain.pipeline.cut_plane.has_value());
    const auto options = parseCommandLine({"convert", "a.mha", "--size-mm", "80", "--cut-plane", "1,-2.5,3e1,0,0,-1"});
    EXPECT_EQ(options.pipeline.print_size_mm, 80.0);
    ASSERT_TRUE(options.pipeline.cut_plane.has_value());
    EXPECT_EQ(options.pipeline.cut_plane->point, (std::array<double, 3>{1, -2.5, 30}));
    EXPECT_EQ(options.pipeline.cut_plane->normal, (std::array<double, 3>{0, 0, -1}));
}

TEST(CliOptions, BadPrintSizeOrCutPlaneAreUsageErrors)
{
    for (const char* size : {"0", "-5", "abc", "1e9", "nan"})
        EXPECT_THROW(parseCommandLine({"convert", "a.mha", "--size-mm", size}), UsageError) << size;
    for (const char* plane : {"1,2,3,0,0", "1,2,3,0,0,1,7", "1,2,3,0,0,0", "1,2,,0,0,1", "a,b,c,d,e,f", ""})
        EXPECT_THROW(parseCommandLine({"convert", "a.mha", "--cut-plane", plane}), UsageError) << plane;
    EXPECT_THROW(parseCommandLine({"convert", "a.mha", "--cut-plane"}), UsageError);
}

}  // namespace
