// End to end: the command-line program on the bundled sample, real files and bad inputs, checked as an
// outsider would (exit codes, messages, the STL as PrusaSlicer sees it).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "core/mesh/mesh_check.h"
#include "core/pipeline.h"
#include "core/io/metaimage_writer.h"
#include "core/io/stl.h"
#include "core/io/volume_reader.h"
#include "support/kretz_writer.h"
#include "support/test_support.h"
#include "support/zip_writer.h"

namespace {

using RunResult = fp::test::CommandResult;
using fp::test::runCommand;

// The command-line program with these arguments.
RunResult run(const std::string& arguments) { return runCommand(std::string(FETALPRINT_CLI_PATH) + " " + arguments); }

std::string quoted(const std::filesystem::path& path) { return fp::test::shellQuoted(path); }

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
    EXPECT_NE(r.output.find("memory to convert: about "), std::string::npos);
}

// The peak resident memory (bytes) of the command-line program run with these arguments (output discarded), from
// wait4(); -1 when it could not be run or did not exit 0. The kernel counts into it what the child held when it
// exec'd, a fork of this process (posix_spawn's shared address space would count this process's own peak), so the
// caller keeps its own memory small: it never holds the volume.
int64_t peakResidentBytes(const std::vector<std::string>& arguments)
{
    std::vector<std::string> words{FETALPRINT_CLI_PATH};
    words.insert(words.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        ::dup2(null, 2);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    int status = 0;
    struct rusage usage{};
    if (::wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
    return int64_t{usage.ru_maxrss} * 1024;  // KiB
}

// Issue 9: `info` says how much memory the conversion will need; the conversion as run must need about that. On
// the 300³ phantom (1.23 M triangles, decimated to the 50 MB default: the peak is decimation's) and on a 160³ one
// (0.32 M, not decimated: smoothing's).
TEST(CliEndToEnd, InfoSaysTheMemoryTheConversionNeeds)
{
#ifdef FETALPRINT_SANITIZED_BUILD
    GTEST_SKIP() << "the sanitizers' shadow memory and quarantine are not the program's memory; the release build "
                    "runs this test";
#else
    for (const int size : {300, 160}) {
        SCOPED_TRACE(size);
        fp::test::TempDir dir;
        const auto volume = dir / "phantom.mha";
        const RunResult made = runCommand(std::string(FETALPRINT_PHANTOM_TOOL_PATH) + " --raw --size " +
                                          std::to_string(size) + " -o " + quoted(volume));
        ASSERT_EQ(made.exit_code, 0) << made.output;
        const RunResult info = run("info " + quoted(volume));
        ASSERT_EQ(info.exit_code, 0) << info.output;
        std::smatch said;
        const std::regex estimate_line("memory to convert: about ([0-9]+) MB at the peak, in (decimation|smoothing)");
        ASSERT_TRUE(std::regex_search(info.output, said, estimate_line)) << info.output;
        const double estimate = std::stod(said[1].str()) * 1e6;
        EXPECT_EQ(said[2].str(), size == 300 ? "decimation" : "smoothing");
        const int64_t peak = peakResidentBytes({"convert", volume.string(), "-q", "-o", (dir / "out.stl").string()});
        ASSERT_GT(peak, 0) << "the conversion failed";
        EXPECT_NEAR(estimate, static_cast<double>(peak), 0.2 * static_cast<double>(peak))
            << "info said " << said[1] << " MB; the conversion's peak was " << peak / 1000000 << " MB";
    }
#endif
}

// Issue 9: libOSMesa, and libLLVM under it, cost a process about 0.1 s and 50 MB just to load. The command line
// opens it only when it makes an OSMesa context, so a conversion on the CPU never loads it.
TEST(CliEndToEnd, StartsWithoutLoadingOsMesaOrLlvm)
{
    const RunResult r = runCommand("LD_TRACE_LOADED_OBJECTS=1 " + quoted(FETALPRINT_CLI_PATH));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_NE(r.output.find("libc.so"), std::string::npos) << "the dynamic loader listed nothing:\n" << r.output;
    EXPECT_EQ(r.output.find("libOSMesa"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("libLLVM"), std::string::npos) << r.output;
}

// Likewise GDCM, whose DICOM dictionary and libraries cost every process ~25 ms and ~13 MB at start: the core opens
// its DICOM module (libfetalprint_dicom.so) on the first DICOM file, so the command line does not link it...
TEST(CliEndToEnd, StartsWithoutLoadingTheDicomToolkit)
{
    const RunResult r = runCommand("LD_TRACE_LOADED_OBJECTS=1 " + quoted(FETALPRINT_CLI_PATH));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_NE(r.output.find("libc.so"), std::string::npos) << "the dynamic loader listed nothing:\n" << r.output;
    EXPECT_EQ(r.output.find("libgdcm"), std::string::npos) << r.output;
}

// ...and still reads DICOM through the module.
TEST(CliEndToEnd, ReadsDicomThroughItsModule)
{
    const RunResult r = run("info " + quoted(std::filesystem::path(FETALPRINT_SOURCE_DIR) / "fuzz/corpus/dicom/enhanced-mr"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("reader: enhanced multi-frame (Enhanced MR Image Storage): 2 frames"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("dimensions: 4 x 3 x 2 voxels"), std::string::npos) << r.output;
}

#ifdef FETALPRINT_CLI_HAS_GL
// ...and --backend gpu still finds it (OSMesa on a machine without a GPU, EGL on one with).
TEST(CliEndToEnd, GpuBackendOpensItsContextOnDemand)
{
    fp::test::TempDir dir;
    const auto output = dir / "gpu-backend.stl";
    const RunResult r = run("convert " + quoted(sample()) + " --backend gpu -o " + quoted(output));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("surface extraction: gpu ("), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("using the CPU reference"), std::string::npos) << r.output;
    EXPECT_TRUE(fp::checkMesh(fp::weldByPosition(fp::readStl(output))).printable());
}
#endif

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
        if (r.exit_code == 0) {
            EXPECT_TRUE(fp::checkMesh(fp::weldByPosition(fp::readStl(out))).printable()) << file;
        }
    }
}

// A uint8 .mha of the given dims: 20 everywhere, 200 in a centred ball of a third of the smallest size.
std::filesystem::path writeBallMha(const std::filesystem::path& path, std::array<int64_t, 3> dims, bool blank = false)
{
    fp::Volume volume;
    volume.dims = dims;
    volume.voxels.assign(static_cast<size_t>(volume.voxelCount()), blank ? 0 : 20);
    const double radius = std::min({dims[0], dims[1], dims[2]}) / 3.0;
    for (int64_t z = 0; z < dims[2]; ++z)
        for (int64_t y = 0; y < dims[1]; ++y)
            for (int64_t x = 0; x < dims[0]; ++x) {
                const double dx = x - dims[0] / 2.0, dy = y - dims[1] / 2.0, dz = z - dims[2] / 2.0;
                if (!blank && dx * dx + dy * dy + dz * dz <= radius * radius) volume.voxels[volume.index(x, y, z)] = 200;
            }
    fp::writeMetaImage(path, volume, false);
    return path;
}

// The same ball as a float32 .mha with the given spacing line; NaN in the first voxels when nan_count > 0.
std::filesystem::path writeFloatBallMha(const std::filesystem::path& path, const std::string& spacing, int nan_count)
{
    const std::filesystem::path uint8_path = path.string() + ".uint8.mha";
    const fp::Volume ball = fp::readVolume(writeBallMha(uint8_path, {24, 24, 24}));
    std::vector<float> values(ball.voxels.begin(), ball.voxels.end());
    for (int i = 0; i < nan_count; ++i) values[static_cast<size_t>(i)] = std::nanf("");
    std::string bytes = "NDims = 3\nDimSize = 24 24 24\nElementSpacing = " + spacing +
                        "\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n";
    const size_t header = bytes.size();
    bytes.resize(header + 4 * values.size());
    std::memcpy(bytes.data() + header, values.data(), 4 * values.size());
    fp::test::writeFile(path, bytes);
    return path;
}

void expectRefused(const RunResult& r, const std::filesystem::path& out, const std::string& message)
{
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

std::array<std::array<double, 2>, 3> boundsOf(const fp::TriangleMesh& mesh)
{
    std::array<std::array<double, 2>, 3> bounds;
    for (auto& b : bounds) b = {1e30, -1e30};
    for (const auto& v : mesh.vertices)
        for (int a = 0; a < 3; ++a) bounds[a] = {std::min(bounds[a][0], double{v[a]}), std::max(bounds[a][1], double{v[a]})};
    return bounds;
}

TEST(CliEndToEnd, CropKeepsThePrintInsideTheBoxAndStillOneShell)
{
    fp::test::TempDir dir;
    const auto whole_out = dir / "whole.stl";
    const auto cropped_out = dir / "cropped.stl";
    ASSERT_EQ(run("convert " + quoted(sample()) + " -q -o " + quoted(whole_out)).exit_code, 0);
    const RunResult r = run("convert " + quoted(sample()) + " --crop 10,117,16,111,24,100 -o " + quoted(cropped_out));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("crop: x 10\\.\\.117, y 16\\.\\.111, z 24\\.\\.100; [1-9][0-9]* voxels")))
        << r.output;
    const fp::TriangleMesh cropped = fp::readStl(cropped_out);
    const fp::MeshCheck check = fp::checkMesh(fp::weldByPosition(cropped));
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(check.shell_count, 1);

    // The sample's grid: identity direction, voxel i spans [i, i + 1] * spacing.
    const fp::Volume volume = fp::readVolume(sample());
    const std::array<int64_t, 3> first{10, 16, 24};
    const std::array<int64_t, 3> last{117, 111, 100};
    const auto inside = boundsOf(cropped);
    const auto outside = boundsOf(fp::readStl(whole_out));
    bool crop_cut_something = false;
    for (int a = 0; a < 3; ++a) {
        const double lo = volume.origin[a] + (static_cast<double>(first[a]) - 0.5) * volume.spacing[a];
        const double hi = volume.origin[a] + (static_cast<double>(last[a]) + 0.5) * volume.spacing[a];
        EXPECT_GE(inside[a][0], lo - 1e-3) << "axis " << a;
        EXPECT_LE(inside[a][1], hi + 1e-3) << "axis " << a;
        crop_cut_something |= outside[a][0] < lo - volume.spacing[a] || outside[a][1] > hi + volume.spacing[a];
    }
    EXPECT_TRUE(crop_cut_something) << "the uncropped print must reach beyond the box, or this test proves nothing";
}

// Two balls that touch: a big one (radius 7) centred at x = 12 and a small one (radius 4) at x = 22, in 34 x 24 x 24.
fp::Volume twoBalls()
{
    fp::Volume volume;
    volume.dims = {34, 24, 24};
    volume.spacing = {0.5, 0.5, 0.5};
    volume.voxels.assign(static_cast<size_t>(volume.voxelCount()), 20);
    for (int64_t z = 0; z < 24; ++z)
        for (int64_t y = 0; y < 24; ++y)
            for (int64_t x = 0; x < 34; ++x) {
                const auto inside = [&](double cx, double r) {
                    return (x - cx) * (x - cx) + (y - 12.0) * (y - 12.0) + (z - 12.0) * (z - 12.0) <= r * r;
                };
                if (inside(12.0, 7.0) || inside(22.0, 4.0)) volume.voxels[volume.index(x, y, z)] = 200;
            }
    return volume;
}

TEST(CliEndToEnd, ScissorsRemoveWhatTheCoreRemovesThroughTheWholeDepth)
{
    fp::test::TempDir dir;
    const fp::Volume volume = twoBalls();
    fp::writeMetaImage(dir / "balls.mha", volume, false);
    // Along z, in (x, y): a box over x 18.5..40 (every y) holds the small ball and the big ball's x >= 19 cap.
    const std::string polygon = "18.5,-5;40,-5;40,30;18.5,30";
    const RunResult whole = run("convert " + quoted(dir / "balls.mha") + " -t 100 -o " + quoted(dir / "whole.stl"));
    ASSERT_EQ(whole.exit_code, 0) << whole.output;
    const RunResult cut = run("convert " + quoted(dir / "balls.mha") + " -t 100 --scissors 'z:" + polygon + "' -o " +
                              quoted(dir / "cut.stl"));
    ASSERT_EQ(cut.exit_code, 0) << cut.output;
    EXPECT_TRUE(std::regex_search(cut.output, std::regex("scissors: 1 cut \\(along z, 4 points, inside removed\\); "
                                                         "[1-9][0-9]* voxels at or above the threshold cut away")))
        << cut.output;
    const RunResult keep = run("convert " + quoted(dir / "balls.mha") + " -t 100 --scissors 'z:" + polygon +
                               ":keep' -o " + quoted(dir / "keep.stl"));
    ASSERT_EQ(keep.exit_code, 0) << keep.output;

    // What the core gives with the same cut (the app's scissors make exactly this ScissorsCut).
    fp::ScissorsCut scissors;
    scissors.axis = 2;
    scissors.polygon = {{18.5, -5}, {40, -5}, {40, 30}, {18.5, 30}};
    for (const bool remove_inside : {true, false}) {
        SCOPED_TRACE(remove_inside);
        scissors.remove_inside = remove_inside;
        fp::PipelineOptions options;
        options.threshold = 100;
        options.scissors = {scissors};
        const fp::TriangleMesh core = fp::buildPrintMesh(volume, options).mesh;
        const fp::TriangleMesh cli = fp::readStl(dir / (remove_inside ? "cut.stl" : "keep.stl"));
        const fp::MeshCheck check = fp::checkMesh(fp::weldByPosition(cli));
        EXPECT_TRUE(check.printable()) << check.problems();
        EXPECT_EQ(check.shell_count, 1);
        EXPECT_EQ(cli.triangles.size(), core.triangles.size());
        const auto a = boundsOf(cli);
        const auto b = boundsOf(core);
        for (int axis = 0; axis < 3; ++axis)
            for (int end = 0; end < 2; ++end) EXPECT_NEAR(a[axis][end], b[axis][end], 1e-4) << axis << " " << end;
    }
    // Voxel x spans [x - 0.5, x + 0.5] * 0.5 mm: removed from x = 19 on, kept only from there.
    EXPECT_GT(boundsOf(fp::readStl(dir / "whole.stl"))[0][1], 25.0 * 0.5);
    EXPECT_LE(boundsOf(fp::readStl(dir / "cut.stl"))[0][1], 18.5 * 0.5 + 1e-3);
    EXPECT_GE(boundsOf(fp::readStl(dir / "keep.stl"))[0][0], 18.5 * 0.5 - 1e-3);
    const RunResult bad = run("convert " + quoted(dir / "balls.mha") + " --scissors 'z:1,1;2,2;3,3'");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("--scissors: "), std::string::npos) << bad.output;
}

TEST(CliEndToEnd, CropOutsideTheVolumeNamesTheAxisAndWritesNothing)
{
    fp::test::TempDir dir;
    expectRefused(run("convert " + quoted(sample()) + " -q --crop 0,127,0,128,0,127 -o " + quoted(dir / "x.stl")),
                  dir / "x.stl", "crop: the y range 0..128 reaches outside the volume, whose y indices are 0..127");
    const RunResult usage = run("convert " + quoted(sample()) + " --crop 5,1,0,1,0,1");
    EXPECT_EQ(usage.exit_code, 2) << usage.output;
    EXPECT_NE(usage.output.find("--crop: the x range 5..1 is reversed"), std::string::npos) << usage.output;
}

TEST(CliEndToEnd, BlankVolumeSaysSoAndWritesNothing)
{
    fp::test::TempDir dir;
    const auto in = writeBallMha(dir / "blank.mha", {16, 16, 16}, true);
    expectRefused(run("convert " + quoted(in) + " -q -o " + quoted(dir / "x.stl")), dir / "x.stl",
                  "volume: every voxel is 0: the volume is blank");
}

TEST(CliEndToEnd, ThresholdKeepingEverythingAsksToRaiseIt)
{
    fp::test::TempDir dir;
    expectRefused(run("convert " + quoted(sample()) + " -q -t 0 -o " + quoted(dir / "x.stl")), dir / "x.stl",
                  "threshold: every voxel is at or above the threshold 0, so the print would be a solid block");
}

TEST(CliEndToEnd, SingleSliceIsRefused)
{
    fp::test::TempDir dir;
    const auto in = writeBallMha(dir / "slice.mha", {32, 32, 1});
    expectRefused(run("convert " + quoted(in) + " -q -t 100 -o " + quoted(dir / "x.stl")), dir / "x.stl",
                  "dimensions: 32 x 32 x 1 voxels is one voxel thick along z");
}

TEST(CliEndToEnd, NanFloatsAreNotedAndTheRestPrints)
{
    fp::test::TempDir dir;
    const auto in = writeFloatBallMha(dir / "nan.mha", "0.5 0.5 0.5", 5);
    const RunResult r = run("convert " + quoted(in) + " -o " + quoted(dir / "x.stl"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("note: 5 NaN or infinite samples were read as 0 (no data)"), std::string::npos) << r.output;
    EXPECT_TRUE(fp::checkMesh(fp::weldByPosition(fp::readStl(dir / "x.stl"))).printable());
}

TEST(CliEndToEnd, ZeroSpacingNamesTheHeaderField)
{
    fp::test::TempDir dir;
    const auto in = writeFloatBallMha(dir / "zero.mha", "0.5 0 0.5", 0);
    expectRefused(run("convert " + quoted(in) + " -q -o " + quoted(dir / "x.stl")), dir / "x.stl",
                  "ElementSpacing: the y spacing is zero");
}

TEST(CliEndToEnd, NegativeSpacingPrintsOutward)
{
    fp::test::TempDir dir;
    const auto in = writeFloatBallMha(dir / "negative.mha", "0.5 -0.5 0.5", 0);
    const RunResult r = run("convert " + quoted(in) + " -q -o " + quoted(dir / "x.stl"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const fp::MeshCheck check = fp::checkMesh(fp::weldByPosition(fp::readStl(dir / "x.stl")));
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_GT(check.volume_mm3, 0.0);
}

TEST(CliEndToEnd, SpacingTooFineForAnStlEndsAtOnceWithAMessage)
{
    // Found by fuzz_nifti: this header hung the program (the print-safety pass never ended).
    fp::test::TempDir dir;
    const auto in = fp::test::sourceDir() / "tests" / "data" / "regressions" / "nifti-spacing-too-fine.nii";
    expectRefused(run("convert " + quoted(in) + " -q -o " + quoted(dir / "x.stl")), dir / "x.stl",
                  "spacing: the x spacing of 5.42101e-20 mm is too fine to print");
}

TEST(CliEndToEnd, CtrlCDuringAConversionStopsItAndWritesNothing)
{
    fp::test::TempDir dir;
    const std::string input = sample().string();
    const std::string output = (dir / "x.stl").string();
    int out[2];
    ASSERT_EQ(::pipe(out), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::dup2(out[1], 1);
        ::dup2(out[1], 2);
        ::close(out[0]);
        ::close(out[1]);
        ::execl(FETALPRINT_CLI_PATH, FETALPRINT_CLI_PATH, "convert", input.c_str(), "-o", output.c_str(),
                static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(out[1]);
    // Interrupt once the first stage after reading is reported, as a user pressing Ctrl-C would.
    std::string text;
    bool interrupted = false;
    std::array<char, 4096> buffer{};
    for (ssize_t n = 0; (n = ::read(out[0], buffer.data(), buffer.size())) > 0;) {
        text.append(buffer.data(), static_cast<size_t>(n));
        if (!interrupted && text.find("  threshold") != std::string::npos) {
            ::kill(child, SIGINT);
            interrupted = true;
        }
    }
    ::close(out[0]);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(interrupted) << text;
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << text;
    EXPECT_NE(text.find("cancelled; nothing was written"), std::string::npos) << text;
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// ---- Voluson 4D files, ZIP containers, speckle filter ----

// A Cartesian 4D .vol: 40³ voxels at 0.5 mm, a bright ball (radius 12 voxels) that moves along x frame by frame.
std::filesystem::path writeFourDVol(const std::filesystem::path& path, int frames)
{
    std::vector<std::vector<uint8_t>> all;
    for (int f = 0; f < frames; ++f) {
        std::vector<uint8_t> voxels(40 * 40 * 40);
        for (int z = 0; z < 40; ++z)
            for (int y = 0; y < 40; ++y)
                for (int x = 0; x < 40; ++x)
                    voxels[(z * 40 + y) * 40 + x] = std::hypot(x - 18 - f, y - 20, z - 20) < 12 ? 200 : 20;
        all.push_back(std::move(voxels));
    }
    std::vector<fp::test::KretzItem> items = fp::test::kretzCartesianItems({40, 40, 40}, 0.5, all[0]);
    fp::test::addKretzFrames(items, all);
    fp::test::writeKretz(path, items);
    return path;
}

TEST(CliEndToEnd, InfoListsTheFramesOfAFourDFile)
{
    fp::test::TempDir dir;
    const auto in = writeFourDVol(dir / "cine.vol", 3);
    const RunResult r = run("info " + quoted(in));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("frames: 3 volumes in the file (4D): 0 1 2"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("note: using frame 0 of 3 (0..2; choose with --frame N"), std::string::npos) << r.output;
}

TEST(CliEndToEnd, ConvertUsesTheChosenFrameOrAveragesFrames)
{
    fp::test::TempDir dir;
    const auto in = writeFourDVol(dir / "cine.vol", 3);
    const RunResult picked = run("convert " + quoted(in) + " -q --frame 2 -t 100 -o " + quoted(dir / "f2.stl"));
    ASSERT_EQ(picked.exit_code, 0) << picked.output;
    EXPECT_NE(picked.output.find("note: using frame 2 of 3"), std::string::npos) << picked.output;
    const RunResult first = run("convert " + quoted(in) + " -q -t 100 -o " + quoted(dir / "f0.stl"));
    ASSERT_EQ(first.exit_code, 0) << first.output;
    // The ball moved 2 voxels (1 mm) along x between frames 0 and 2.
    auto minX = [](const fp::TriangleMesh& mesh) {
        float lo = 1e9f;
        for (const auto& v : mesh.vertices) lo = std::min(lo, v[0]);
        return lo;
    };
    EXPECT_NEAR(minX(fp::readStl(dir / "f2.stl")) - minX(fp::readStl(dir / "f0.stl")), 1.0, 0.3);
    const RunResult averaged = run("convert " + quoted(in) + " -q --average-frames 3 -t 100 -o " + quoted(dir / "a.stl"));
    ASSERT_EQ(averaged.exit_code, 0) << averaged.output;
    EXPECT_NE(averaged.output.find("note: frames 0..2 of 3 averaged"), std::string::npos) << averaged.output;
    expectRefused(run("convert " + quoted(in) + " -q --frame 3 -o " + quoted(dir / "x.stl")), dir / "x.stl",
                  "D600,0001 (4D frames): frame 3 asked for, but the file holds 3 frames (0..2)");
}

TEST(CliEndToEnd, ZipContainersOpenTheirVolOrSayWhatTheyHold)
{
    fp::test::TempDir dir;
    fp::test::writeZip(dir / "scan.4dv", {{"scan.vol", fp::test::readFile(writeFourDVol(dir / "inner.vol", 2))}});
    const RunResult r = run("convert " + quoted(dir / "scan.4dv") + " -q -t 100 -o " + quoted(dir / "x.stl"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("note: using frame 0 of 2"), std::string::npos) << r.output;
    std::vector<uint8_t> dicom(200, 0);
    std::copy_n("DICM", 4, dicom.begin() + 128);
    fp::test::writeZip(dir / "exam.3dv", {{"IM0001", dicom}});
    // DICOM files inside are read as a folder of them (DicomEndToEnd); a broken one is named by its entry.
    expectRefused(run("convert " + quoted(dir / "exam.3dv") + " -q -o " + quoted(dir / "y.stl")), dir / "y.stl",
                  "exam.3dv (IM0001): TransferSyntaxUID (0002,0010): is missing");
}

TEST(CliEndToEnd, FilterRunsBeforeThePipelineAndIsTimedAsItsOwnStage)
{
    fp::test::TempDir dir;
    const RunResult r = run("convert " + quoted(sample()) + " --filter median3 -o " + quoted(dir / "x.stl"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("filter: median3"), std::string::npos) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("stages:\n  read +[0-9.]+ s\n  filter +[0-9.]+ s\n"))) << r.output;
    const RunResult plain = run("convert " + quoted(sample()) + " -o " + quoted(dir / "y.stl"));
    ASSERT_EQ(plain.exit_code, 0) << plain.output;
    EXPECT_EQ(plain.output.find("filter: "), std::string::npos) << plain.output;
    EXPECT_EQ(run("convert " + quoted(sample()) + " --filter median4").exit_code, 2);
}

std::string prusaInfo(const std::filesystem::path& path)
{
    std::string info;
    std::FILE* pipe = ::popen(("prusa-slicer --info " + quoted(path) + " 2>/dev/null").c_str(), "r");
    if (pipe == nullptr) return info;
    std::array<char, 4096> buffer{};
    size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) info.append(buffer.data(), n);
    ::pclose(pipe);
    return info;
}

long facetsIn(const std::string& info)
{
    std::smatch match;
    return std::regex_search(info, match, std::regex("number_of_facets = +([0-9]+)")) ? std::stol(match[1]) : -1;
}

// --max-triangles on the sample (222 776 triangles undecimated), written as STL and as 3MF: PrusaSlicer reads
// both as one manifold part with at most that many facets.
TEST(CliEndToEnd, MaxTrianglesGivesOneManifoldPartInStlAnd3mf)
{
    if (std::system("command -v prusa-slicer >/dev/null 2>&1") != 0)
        FAIL() << "prusa-slicer is not installed (scripts/setup.sh installs it)";
    fp::test::TempDir dir;
    for (const char* name : {"fetus.stl", "fetus.3mf"}) {
        SCOPED_TRACE(name);
        const auto out = dir / name;
        const RunResult r = run("convert " + quoted(sample()) + " --max-triangles 200000 -o " + quoted(out));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_TRUE(std::regex_search(r.output, std::regex("decimation: [0-9]+ -> [0-9]+ triangles"))) << r.output;
        const std::string info = prusaInfo(out);
        EXPECT_NE(info.find("manifold = yes"), std::string::npos) << info;
        EXPECT_TRUE(std::regex_search(info, std::regex("number_of_parts = +1\\n"))) << info;
        EXPECT_GT(facetsIn(info), 100000) << info;
        EXPECT_LE(facetsIn(info), 200000) << info;
        for (const char* repaired : {"degenerate_facets", "edges_fixed", "facets_removed", "facets_added",
                                     "facets_reversed", "backwards_edges"})
            EXPECT_FALSE(std::regex_search(info, std::regex(std::string(repaired) + " = +[1-9]"))) << info;
    }
    // The 3MF is a zip package, not an STL with another name.
    const std::vector<uint8_t> head = fp::test::readFile(dir / "fetus.3mf");
    ASSERT_GE(head.size(), 4u);
    EXPECT_EQ(std::string(head.begin(), head.begin() + 4), std::string("PK\x03\x04", 4));
}

TEST(CliEndToEnd, NoDecimateKeepsEveryTriangle)
{
    fp::test::TempDir dir;
    const auto out = dir / "all.stl";
    const RunResult r = run("convert " + quoted(sample()) + " --no-decimate -o " + quoted(out));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("decimation: off"), std::string::npos) << r.output;
    const RunResult decimated = run("convert " + quoted(sample()) + " --max-triangles 100000 -o " + quoted(dir / "d.stl"));
    ASSERT_EQ(decimated.exit_code, 0) << decimated.output;
    EXPECT_GT(fp::readStl(out).triangles.size(), fp::readStl(dir / "d.stl").triangles.size());
}

}  // namespace
