// End to end on real DICOM (../shared/data/dicom): the CT phantom's skull becomes one clean printable shell, and
// the command line says what the DICOM reader did.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/io/stl.h"
#include "core/io/volume_reader.h"
#include "core/mesh/mesh_check.h"
#include "core/pipeline.h"
#include "support/dicom_writer.h"
#include "support/test_support.h"
#include "support/zip_writer.h"

namespace {

using RunResult = fp::test::CommandResult;

// The command-line program with these arguments.
RunResult run(const std::string& arguments) { return fp::test::runCommand(std::string(FETALPRINT_CLI_PATH) + " " + arguments); }

std::string quoted(const std::filesystem::path& path) { return fp::test::shellQuoted(path); }

int16_t ramp(int c, int r, int k) { return static_cast<int16_t>(100 * k + 10 * r + c); }

std::vector<std::array<double, 3>> axial(int count, double step)
{
    std::vector<std::array<double, 3>> positions;
    for (int k = 0; k < count; ++k) positions.push_back({0.0, 0.0, step * k});
    return positions;
}

std::filesystem::path ctSeries() { return fp::test::sharedDataDir() / "dicom" / "ct-head-phantom-axial"; }

// Every 4 x 4 in-plane block becomes its brightest voxel: thin bone survives, the test stays a few seconds.
fp::Volume shrinkInPlane(const fp::Volume& volume, int64_t factor)
{
    fp::Volume out = volume;
    out.dims = {volume.dims[0] / factor, volume.dims[1] / factor, volume.dims[2]};
    out.spacing = {volume.spacing[0] * factor, volume.spacing[1] * factor, volume.spacing[2]};
    out.voxels.assign(static_cast<size_t>(out.voxelCount()), 0);
    for (int64_t z = 0; z < out.dims[2]; ++z) {
        for (int64_t y = 0; y < out.dims[1]; ++y) {
            for (int64_t x = 0; x < out.dims[0]; ++x) {
                uint8_t v = 0;
                for (int64_t dy = 0; dy < factor; ++dy) {
                    for (int64_t dx = 0; dx < factor; ++dx) v = std::max(v, volume.at(x * factor + dx, y * factor + dy, z));
                }
                out.voxels[out.index(x, y, z)] = v;
            }
        }
    }
    return out;
}

TEST(DicomEndToEnd, CtPhantomSkullConvertsToOneCleanShell)
{
    FP_REQUIRE_SHARED_DATA();
    const fp::Volume ct = shrinkInPlane(fp::readVolume(ctSeries()), 4);
    fp::PipelineOptions options;
    // Bone: 300 HU and above (the phantom's shell is about 700 HU; the head holder and table are below).
    options.threshold = static_cast<int>(std::lround((300.0 - ct.mapping.offset) * ct.mapping.scale));
    const fp::PrintMesh result = fp::buildPrintMesh(ct, options);
    EXPECT_TRUE(result.check.printable()) << result.check.problems();
    EXPECT_EQ(result.check.shell_count, 1);
    // The skull, not a fragment: head-sized across, in the LPS frame the reader keeps.
    std::array<float, 3> low{1e9f, 1e9f, 1e9f};
    std::array<float, 3> high{-1e9f, -1e9f, -1e9f};
    for (const auto& v : result.mesh.vertices) {
        for (int a = 0; a < 3; ++a) {
            low[a] = std::min(low[a], v[a]);
            high[a] = std::max(high[a], v[a]);
        }
    }
    EXPECT_GT(high[0] - low[0], 100.0f);
    EXPECT_GT(high[1] - low[1], 100.0f);
    EXPECT_GT(result.check.volume_mm3, 50e3);  // a shell of bone, well over 50 cm3
}

TEST(DicomEndToEnd, InfoOnAFolderSaysWhatTheReaderDid)
{
    FP_REQUIRE_SHARED_DATA();
    const RunResult info = run("info " + quoted(ctSeries()) + " -q");
    EXPECT_EQ(info.exit_code, 0) << info.output;
    const std::string& output = info.output;
    for (const char* line : {"reader: DICOM folder: series 201 \"STD BRAIN 5MM\" (CT), 28 slices",
                             "reader: transfer syntax: Explicit VR Little Endian (1.2.840.10008.1.2.1)",
                             "reader: slice spacing 5 mm, from ImagePositionPatient",
                             "reader: rescale: value = 1 * stored + -1024", "dimensions: 512 x 512 x 28 voxels"})
        EXPECT_NE(output.find(line), std::string::npos) << line << "\n" << output;
}

TEST(DicomEndToEnd, InfoListsTheSeriesAndSeriesChoosesOne)
{
    fp::test::TempDir dir;
    fp::test::DicomTestImage image;
    image.series_uid = "1.2.826.0.1.3680043.9.7777.5";
    image.series_number = 5;
    fp::test::writeDicomSeries(dir / "exam", image, axial(4, 2.0), ramp);
    image.series_uid = "1.2.826.0.1.3680043.9.7777.6";
    image.series_number = 6;
    fp::test::TempDir other;
    fp::test::writeDicomSeries(other.path(), image, axial(3, 1.0), ramp);
    for (const auto& entry : std::filesystem::directory_iterator(other.path()))
        std::filesystem::copy_file(entry.path(), dir / "exam" / ("b-" + entry.path().filename().string()));

    const RunResult info = run("info " + quoted(dir / "exam"));
    ASSERT_EQ(info.exit_code, 0) << info.output;
    for (const char* line : {"series: 2 to choose from with --series N (or --series UID):\n",
                             "  [0] (read) series 5 (CT), 4 slices, UID 1.2.826.0.1.3680043.9.7777.5\n",
                             "  [1] series 6 (CT), 3 slices, UID 1.2.826.0.1.3680043.9.7777.6\n",
                             "dimensions: 5 x 6 x 4 voxels"})
        EXPECT_NE(info.output.find(line), std::string::npos) << line << "\n" << info.output;
    for (const std::string choice : {"1", "1.2.826.0.1.3680043.9.7777.6"}) {
        const RunResult chosen = run("info " + quoted(dir / "exam") + " --series " + choice);
        ASSERT_EQ(chosen.exit_code, 0) << chosen.output;
        EXPECT_NE(chosen.output.find("  [1] (read) series 6"), std::string::npos) << chosen.output;
        EXPECT_NE(chosen.output.find("dimensions: 5 x 6 x 3 voxels"), std::string::npos) << chosen.output;
    }
    const RunResult bad = run("convert " + quoted(dir / "exam") + " --series 2 -o " + quoted(dir / "out.stl"));
    EXPECT_EQ(bad.exit_code, 3) << bad.output;
    EXPECT_NE(bad.output.find("series: there is no series 2; there are 2 series: [0] series 5 (CT), 4 slices"),
              std::string::npos)
        << bad.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.stl"));
    const RunResult single = run("info " + quoted(other.path()) + " --series 0 --volume 0");
    ASSERT_EQ(single.exit_code, 0) << single.output;
    EXPECT_NE(single.output.find("note: --series: the input holds one series; nothing to choose"), std::string::npos)
        << single.output;
    EXPECT_NE(single.output.find("note: --volume: the input holds one volume; nothing to choose"), std::string::npos)
        << single.output;
}

int16_t ball(int c, int r, int k)
{
    const int d = (c - 8) * (c - 8) + (r - 8) * (r - 8) + (k - 8) * (k - 8);
    return static_cast<int16_t>(d < 30 ? 1000 : 0);
}

TEST(DicomEndToEnd, ZipOfASeriesConvertsLikeItsFolder)
{
    fp::test::TempDir dir;
    fp::test::DicomTestImage image;
    image.rows = 16;
    image.columns = 16;
    fp::test::writeDicomSeries(dir / "exam", image, axial(16, 0.5), ball);
    std::vector<fp::test::ZipMember> members{{"DICOMDIR.txt", {'x'}}};
    for (const auto& entry : std::filesystem::directory_iterator(dir / "exam"))
        members.push_back({"DICOM/ST1/" + entry.path().filename().string(), fp::test::readFile(entry.path())});
    fp::test::writeZip(dir / "exam.3dv", members);
    const RunResult folder = run("convert " + quoted(dir / "exam") + " -t 128 -o " + quoted(dir / "folder.stl"));
    ASSERT_EQ(folder.exit_code, 0) << folder.output;
    const RunResult zip = run("convert " + quoted(dir / "exam.3dv") + " -t 128 -o " + quoted(dir / "zip.stl"));
    ASSERT_EQ(zip.exit_code, 0) << zip.output;
    EXPECT_NE(zip.output.find("reader: ZIP archive: 16 DICOM files read in memory"), std::string::npos) << zip.output;
    EXPECT_NE(zip.output.find("reader: DICOM ZIP archive: series 1 (CT), 16 slices"), std::string::npos) << zip.output;
    const fp::TriangleMesh a = fp::readStl(dir / "folder.stl");
    const fp::TriangleMesh b = fp::readStl(dir / "zip.stl");
    EXPECT_GT(a.triangles.size(), 100u);
    EXPECT_EQ(a.vertices, b.vertices);
    EXPECT_EQ(a.triangles, b.triangles);
}

}  // namespace
