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
             {"convert", "a.vol", "--filter", "median7"},
             {"convert", "a.vol", "--filter", "gaussian:0"},
             {"convert", "a.vol", "--filter"},
             {"convert", "a.vol", "--frame", "-1"},
             {"convert", "a.vol", "--average-frames", "0"},
         })
        EXPECT_THROW(parseCommandLine(args), UsageError) << args.back();
}

TEST(CliOptions, CropTakesSixInclusiveVoxelIndices)
{
    EXPECT_FALSE(parseCommandLine({"convert", "a.mha"}).pipeline.crop.has_value());
    const auto options = parseCommandLine({"convert", "a.mha", "--crop", "10,100,0,79,5,5"});
    ASSERT_TRUE(options.pipeline.crop.has_value());
    EXPECT_EQ(*options.pipeline.crop, (fp::CropBox{{10, 0, 5}, {100, 79, 5}}));
}

TEST(CliOptions, BadCropsAreUsageErrorsNamingTheProblem)
{
    auto message = [](const std::string& value) -> std::string {
        try {
            parseCommandLine({"convert", "a.mha", "--crop", value});
        } catch (const UsageError& e) {
            return e.what();
        }
        return "<no error>";
    };
    EXPECT_EQ(message("1,2,3,4,5"), "--crop: expected X0,X1,Y0,Y1,Z0,Z1 (six voxel indices), got \"1,2,3,4,5\"");
    EXPECT_EQ(message("1,2,3,4,5,6,7"), "--crop: expected X0,X1,Y0,Y1,Z0,Z1 (six voxel indices), got \"1,2,3,4,5,6,7\"");
    EXPECT_EQ(message("0,9,8,2,0,9"), "--crop: the y range 8..2 is reversed");
    EXPECT_NE(message("0,9,-1,2,0,9").find("expected an integer 0..1048576, got \"-1\""), std::string::npos);
    EXPECT_NE(message("0,9,,2,0,9").find("expected an integer"), std::string::npos);
    EXPECT_NE(message("0,9,1.5,2,0,9").find("expected an integer"), std::string::npos);
    EXPECT_THROW(parseCommandLine({"convert", "a.mha", "--crop"}), UsageError);
    EXPECT_THROW(parseCommandLine({"info", "a.mha", "--crop", "0,1,0,1,0,1"}), UsageError);
}

TEST(CliOptions, ScissorsTakeAnAxisAPolygonAndAnOptionalKeep)
{
    EXPECT_TRUE(parseCommandLine({"convert", "a.mha"}).pipeline.scissors.empty());
    const auto options = parseCommandLine({"convert", "a.mha", "--scissors", "z:10,10;60.5,10;60,50", "--scissors",
                                           "x:0,0;5,0;5,5;0,5:keep", "--scissors", "y:1,1;9,1;9,9;:remove"});
    ASSERT_EQ(options.pipeline.scissors.size(), 3u);
    const fp::ScissorsCut& z = options.pipeline.scissors[0];
    EXPECT_EQ(z.axis, 2);
    EXPECT_TRUE(z.remove_inside);
    EXPECT_EQ(z.polygon, (std::vector<std::array<double, 2>>{{10, 10}, {60.5, 10}, {60, 50}}));
    EXPECT_EQ(options.pipeline.scissors[1].axis, 0);
    EXPECT_FALSE(options.pipeline.scissors[1].remove_inside);
    EXPECT_EQ(options.pipeline.scissors[1].polygon.size(), 4u);
    EXPECT_EQ(options.pipeline.scissors[2].axis, 1);
    EXPECT_TRUE(options.pipeline.scissors[2].remove_inside);
    EXPECT_EQ(options.pipeline.scissors[2].polygon.size(), 3u);  // a trailing ';' is allowed
}

TEST(CliOptions, BadScissorsAreUsageErrorsNamingTheProblem)
{
    auto message = [](const std::string& value) -> std::string {
        try {
            parseCommandLine({"convert", "a.mha", "--scissors", value});
        } catch (const UsageError& e) {
            return e.what();
        }
        return "<no error>";
    };
    for (const char* bad : {"10,10;60,10;60,50", "w:10,10;60,10;60,50", "z:10,10;60;60,50", "z:10,10,3;6,1;6,5",
                            "zz:1,1;5,1;5,5", "z:1,1;5,1;5,5:keep:x"})
        EXPECT_EQ(message(bad).rfind("--scissors: expected AXIS:U1,V1;U2,V2;U3,V3[;...][:keep]", 0), 0u) << bad;
    EXPECT_NE(message("z:1,1;5,1;5,5:inside").find("the last part must be keep"), std::string::npos);
    EXPECT_NE(message("z:1,1;5,x;5,5").find("expected a number, got \"x\""), std::string::npos);
    EXPECT_NE(message("z:1,1;5,1").find("--scissors: "), std::string::npos);
    EXPECT_NE(message("z:1,1;5,1").find("3"), std::string::npos) << message("z:1,1;5,1");  // at least 3 vertices
    EXPECT_NE(message("z:0,0;1,1;2,2").find("--scissors: "), std::string::npos);   // no area
    EXPECT_NE(message("z:0,0;1e9,0;0,1").find("--scissors: "), std::string::npos);  // beyond ±1e7
    EXPECT_NE(message("z:0,0;1e9,0;0,1"), "<no error>");
    EXPECT_NE(message("z:0,0;1,1;2,2"), "<no error>");
    EXPECT_THROW(parseCommandLine({"convert", "a.mha", "--scissors"}), UsageError);
    EXPECT_THROW(parseCommandLine({"info", "a.mha", "--scissors", "z:1,1;5,1;5,5"}), UsageError);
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
    EXPECT_EQ(fp::cli::defaultOutputPath("scans/ct-head/"), "ct-head.stl");
    EXPECT_EQ(fp::cli::defaultOutputPath("enhanced.DCM"), "enhanced.stl");
    EXPECT_EQ(fp::cli::defaultOutputPath("noext"), "noext.stl");
}

TEST(CliOptions, FilterIsOffByDefaultAndParsesEachChoice)
{
    EXPECT_EQ(parseCommandLine({"convert", "a.vol"}).filter.kind, fp::SpeckleFilterKind::None);
    EXPECT_EQ(parseCommandLine({"convert", "a.vol", "--filter", "median3"}).filter.kind, fp::SpeckleFilterKind::Median3);
    EXPECT_EQ(parseCommandLine({"convert", "a.vol", "--filter", "median5"}).filter.kind, fp::SpeckleFilterKind::Median5);
    const auto gaussian = parseCommandLine({"convert", "a.vol", "--filter", "gaussian:0.8"}).filter;
    EXPECT_EQ(gaussian.kind, fp::SpeckleFilterKind::Gaussian);
    EXPECT_DOUBLE_EQ(gaussian.sigma_mm, 0.8);
}

TEST(CliOptions, FrameAndAveragedFramesGoToTheReader)
{
    const auto defaults = parseCommandLine({"convert", "a.vol"});
    EXPECT_EQ(defaults.read.frame, 0);
    EXPECT_EQ(defaults.read.average_frames, 1);
    const auto options = parseCommandLine({"convert", "a.vol", "--frame", "7", "--average-frames", "3"});
    EXPECT_EQ(options.read.frame, 7);
    EXPECT_EQ(options.read.average_frames, 3);
    EXPECT_EQ(parseCommandLine({"info", "a.vol", "--frame", "2"}).read.frame, 2);
}

TEST(CliOptions, SeriesByIndexOrUidAndVolumeByIndex)
{
    const auto defaults = parseCommandLine({"convert", "dir"});
    EXPECT_FALSE(defaults.read.series.has_value());
    EXPECT_TRUE(defaults.read.series_uid.empty());
    EXPECT_FALSE(defaults.read.volume.has_value());
    const auto by_index = parseCommandLine({"info", "dir", "--series", "3", "--volume", "1"});
    EXPECT_EQ(by_index.read.series, 3);
    EXPECT_TRUE(by_index.read.series_uid.empty());
    EXPECT_EQ(by_index.read.volume, 1);
    const auto by_uid = parseCommandLine({"convert", "dir", "--series", "1.2.840.113619.2.55.3"});
    EXPECT_FALSE(by_uid.read.series.has_value());
    EXPECT_EQ(by_uid.read.series_uid, "1.2.840.113619.2.55.3");
    for (const char* bad : {"", "-1", "abc", "1.2.x"})
        EXPECT_THROW(parseCommandLine({"convert", "dir", "--series", bad}), UsageError) << bad;
    EXPECT_THROW(parseCommandLine({"convert", "dir", "--volume", "-1"}), UsageError);
    EXPECT_THROW(parseCommandLine({"convert", "dir", "--volume"}), UsageError);
}

}  // namespace

namespace {

TEST(CliOptions, DecimationDefaultsToTheFiftyMegabyteStlAndCanBeSetOrTurnedOff)
{
    EXPECT_EQ(parseCommandLine({"convert", "a.mha"}).pipeline.max_triangles, -1);
    EXPECT_EQ(fp::decimationTarget(-1), fp::stlTrianglesForBytes(50'000'000));
    EXPECT_EQ(parseCommandLine({"convert", "a.mha", "--max-triangles", "200000"}).pipeline.max_triangles, 200000);
    EXPECT_EQ(parseCommandLine({"convert", "a.mha", "--max-triangles", "0"}).pipeline.max_triangles, 0);
    EXPECT_EQ(parseCommandLine({"convert", "a.mha", "--no-decimate"}).pipeline.max_triangles, 0);
    EXPECT_EQ(fp::decimationTarget(0), 0);
    EXPECT_DOUBLE_EQ(parseCommandLine({"convert", "a.mha", "--max-error-mm", "0.1"}).pipeline.max_decimation_error, 0.1);
    EXPECT_THROW(parseCommandLine({"convert", "a.mha", "--max-triangles", "3"}), UsageError);
    EXPECT_THROW(parseCommandLine({"convert", "a.mha", "--max-triangles", "-5"}), UsageError);
    EXPECT_THROW(parseCommandLine({"convert", "a.mha", "--max-error-mm", "0"}), UsageError);
}

TEST(CliOptions, OutputFormatFollowsTheExtension)
{
    EXPECT_EQ(fp::cli::outputFormatFor("baby.3mf"), fp::cli::OutputFormat::Threemf);
    EXPECT_EQ(fp::cli::outputFormatFor("dir.x/BABY.3MF"), fp::cli::OutputFormat::Threemf);
    EXPECT_EQ(fp::cli::outputFormatFor("baby.stl"), fp::cli::OutputFormat::Stl);
    EXPECT_EQ(fp::cli::outputFormatFor("baby"), fp::cli::OutputFormat::Stl);
    EXPECT_EQ(fp::cli::outputFormatFor("baby.3mf.stl"), fp::cli::OutputFormat::Stl);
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
