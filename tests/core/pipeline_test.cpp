#include "core/pipeline.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include "core/error.h"
#include "core/mesh/marching_tetrahedra.h"
#include "core/io/stl.h"
#include "support/mask_shapes.h"
#include "support/test_support.h"

namespace {

// A bright hollow ball (the "fetus", with a dark enclosed cavity), a smaller bright block (maternal tissue),
// and bright specks (debris), in dark fluid.
fp::Volume scene()
{
    fp::Volume volume;
    volume.dims = {40, 36, 32};
    volume.spacing = {0.5, 0.5, 0.6};
    volume.voxels.assign(static_cast<size_t>(volume.voxelCount()), 20);
    for (int64_t z = 0; z < 32; ++z)
        for (int64_t y = 0; y < 36; ++y)
            for (int64_t x = 0; x < 40; ++x) {
                const double dx = x - 16, dy = y - 18, dz = z - 16;
                const double r2 = dx * dx + dy * dy + dz * dz;
                uint8_t v = 20;
                if (r2 <= 100.0) v = r2 <= 9.0 ? 25 : 180;  // ball of radius 10 with a cavity of radius 3
                if (x >= 32 && y >= 2 && y < 8 && z >= 2 && z < 8) v = 170;  // maternal block 8x6x6
                if (x == 2 && y % 6 == 0 && z % 6 == 0) v = 200;              // specks
                volume.voxels[volume.index(x, y, z)] = v;
            }
    return volume;
}

TEST(Pipeline, SegmentationKeepsTheFetusAndFillsItsCavity)
{
    fp::PipelineOptions options;
    options.threshold = 100;
    const fp::SegmentationResult result = fp::segmentPrintMask(scene(), options);
    EXPECT_EQ(result.threshold, 100);
    EXPECT_FALSE(result.threshold_was_suggested);
    EXPECT_GE(result.components.component_count, 3);
    EXPECT_GT(result.cavity_voxels_filled, 100);
    EXPECT_EQ(result.mask.at(16, 18, 16), 1);  // cavity centre filled
    EXPECT_EQ(result.mask.at(34, 4, 4), 0);    // maternal block discarded
    EXPECT_EQ(result.mask.at(2, 0, 0), 0);     // speck discarded
}

TEST(Pipeline, CropBoxAppliesBeforeTheComponentsSoTheBoxedPiecePrints)
{
    fp::PipelineOptions options;
    options.threshold = 100;
    options.crop = fp::CropBox{{28, 0, 0}, {39, 12, 12}};  // around the maternal block only
    const fp::SegmentationResult result = fp::segmentPrintMask(scene(), options);
    EXPECT_EQ(result.components.kept_voxels, 8 * 6 * 6);
    EXPECT_EQ(result.mask.at(34, 4, 4), 1);
    EXPECT_EQ(result.mask.at(16, 18, 16), 0);
    EXPECT_GT(result.region_removed_voxels, 4000);  // the ball and the specks
}

TEST(Pipeline, ScissorsCutAlongZRemovesHalfTheBallThroughTheDepth)
{
    fp::PipelineOptions options;
    options.threshold = 100;
    const fp::SegmentationResult whole = fp::segmentPrintMask(scene(), options);
    options.scissors.push_back({2, {{-1, -1}, {16.5, -1}, {16.5, 40}, {-1, 40}}, true});  // x <= 16 removed
    const fp::SegmentationResult cut = fp::segmentPrintMask(scene(), options);
    for (int64_t z = 0; z < 32; ++z)
        for (int64_t y = 0; y < 36; ++y)
            for (int64_t x = 0; x <= 16; ++x) ASSERT_EQ(cut.mask.at(x, y, z), 0);
    EXPECT_EQ(cut.mask.at(20, 18, 16), 1);
    EXPECT_LT(cut.components.kept_voxels, whole.components.kept_voxels * 2 / 3);
    EXPECT_EQ(cut.cavity_voxels_filled, 0);  // the cut opened the cavity
}

TEST(Pipeline, CropThatLeavesNothingIsAClearError)
{
    fp::PipelineOptions options;
    options.threshold = 100;
    options.crop = fp::CropBox{{36, 20, 20}, {39, 30, 30}};  // fluid only
    try {
        fp::segmentPrintMask(scene(), options);
        FAIL() << "expected an error";
    } catch (const fp::Error& e) {
        EXPECT_EQ(e.field(), "crop");
        EXPECT_NE(e.reason().find("nothing at or above the threshold 100"), std::string::npos) << e.what();
    }
    options.crop = fp::CropBox{{0, 0, 0}, {40, 35, 31}};
    try {
        fp::segmentPrintMask(scene(), options);
        FAIL() << "expected an error";
    } catch (const fp::Error& e) {
        EXPECT_EQ(e.field(), "crop");
        EXPECT_NE(e.reason().find("x indices are 0..39"), std::string::npos) << e.what();
    }
}

TEST(Pipeline, SuggestedThresholdSeparatesFluidFromTissue)
{
    const fp::SegmentationResult result = fp::segmentPrintMask(scene(), {});
    EXPECT_TRUE(result.threshold_was_suggested);
    EXPECT_GT(result.threshold, 25);
    EXPECT_LE(result.threshold, 170);
}

TEST(Pipeline, ThresholdAboveEveryVoxelIsAClearError)
{
    fp::PipelineOptions options;
    options.threshold = 255;
    try {
        fp::segmentPrintMask(scene(), options);
        FAIL() << "expected an error";
    } catch (const fp::Error& error) {
        EXPECT_EQ(error.field(), "threshold");
        EXPECT_NE(std::string(error.what()).find("lower threshold"), std::string::npos);
    }
}

TEST(Pipeline, BuildsAPrintableMeshAndExportsIt)
{
    fp::PipelineOptions options;
    options.threshold = 100;
    const fp::PrintMesh result = fp::buildPrintMesh(scene(), options);
    EXPECT_TRUE(result.check.printable()) << result.check.problems();
    EXPECT_EQ(result.check.shell_count, 1);
    EXPECT_EQ(result.extractor, "cpu");
    EXPECT_GE(result.timings.size(), 5u);
    fp::test::TempDir dir;
    const fp::MeshCheck file_check = fp::exportPrintableStl(dir / "fetus.stl", result.mesh, "test");
    EXPECT_TRUE(file_check.printable());
    EXPECT_EQ(file_check.triangle_count, static_cast<int64_t>(result.mesh.triangles.size()));
    EXPECT_EQ(file_check.vertex_count, result.check.vertex_count);
}

TEST(Pipeline, DiagonallyTouchingPiecesStillGiveOneShellUnderTwentySix)
{
    fp::Volume volume;
    volume.dims = {8, 8, 8};
    volume.voxels.assign(512, 0);
    for (int64_t i = 1; i < 7; ++i) volume.voxels[volume.index(i, 7 - i, 3)] = 255;  // anti-diagonal staircase
    fp::PipelineOptions options;
    options.threshold = 128;
    options.connectivity = fp::Connectivity::TwentySix;
    options.smoothing.method = fp::SmoothingMethod::None;
    const fp::PrintMesh result = fp::buildPrintMesh(volume, options);
    EXPECT_EQ(result.check.shell_count, 1);
    EXPECT_TRUE(result.check.printable()) << result.check.problems();
    EXPECT_GT(result.segmentation.surface_split_voxels, 0);
}

TEST(Pipeline, ExportRefusesAnOpenMeshAndKeepsTheExistingFile)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "fetus.stl", std::string_view("good"));
    fp::TriangleMesh open;
    open.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    open.triangles = {{0, 1, 2}};
    EXPECT_THROW(fp::exportPrintableStl(dir / "fetus.stl", open, ""), fp::MeshCheckError);
    const auto bytes = fp::test::readFile(dir / "fetus.stl");
    EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "good");
    EXPECT_THROW(fp::exportPrintableStl(dir / "empty.stl", {}, ""), fp::MeshCheckError);
    EXPECT_FALSE(std::filesystem::exists(dir / "empty.stl"));
}

TEST(Pipeline, ExportRefusesCoincidentFloatVertices)
{
    // A closed indexed mesh in which two distinct, opposite vertices land on the same float32 position:
    // fine in memory, pinched (non-manifold) once a slicer welds the STL by position.
    fp::BinaryMask voxel({1, 1, 1});
    voxel.data[0] = 1;
    fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(voxel);
    ASSERT_TRUE(fp::checkMesh(mesh).printable());
    size_t opposite = 0;
    for (size_t v = 1; v < mesh.vertices.size(); ++v)
        if (mesh.vertices[v][0] == -mesh.vertices[0][0] && mesh.vertices[v][1] == -mesh.vertices[0][1] &&
            mesh.vertices[v][2] == -mesh.vertices[0][2])
            opposite = v;
    ASSERT_NE(opposite, 0u);
    mesh.vertices[opposite] = mesh.vertices[0];
    EXPECT_EQ(fp::checkMesh(mesh).boundary_edges, 0);
    fp::test::TempDir dir;
    EXPECT_THROW(fp::exportPrintableStl(dir / "m.stl", mesh, ""), fp::MeshCheckError);
    EXPECT_FALSE(std::filesystem::exists(dir / "m.stl"));
}

// A closed sphere surface of about 750 000 triangles (a 37 MB STL).
const fp::TriangleMesh& largeMesh()
{
    static const fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::sphereMask(200, 95.0));
    return mesh;
}

// Forks a child that exports largeMesh() over an existing fetus.stl and SIGKILLs itself when `stage` first
// reports at least `fraction`: no destructor, no cleanup, as when the power goes or the user kills the program.
void expectKillDuringExportLeavesTheOldFile(const char* stage, double fraction)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "fetus.stl", std::string_view("good"));
    const fp::TriangleMesh& mesh = largeMesh();
    ASSERT_GT(mesh.triangles.size(), 500000u);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        const fp::Progress progress{[&](std::string_view s, double f) {
                                        if (s == stage && f >= fraction) ::raise(SIGKILL);
                                    },
                                    nullptr};
        try {
            fp::exportPrintableStl(dir / "fetus.stl", mesh, "killed", progress);
        } catch (...) {
        }
        ::_exit(0);  // reached only if the stage never reported: the parent sees a normal exit and fails
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child was not killed mid-export";
    const auto bytes = fp::test::readFile(dir / "fetus.stl");
    EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "good");
    int entries = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        ++entries;
        EXPECT_EQ(entry.path().filename(), "fetus.stl") << "left behind";
    }
    EXPECT_EQ(entries, 1);
}

TEST(Pipeline, ProcessKilledHalfwayThroughWritingALargeExportLeavesNoTraceAndTheOldFile)
{
    expectKillDuringExportLeavesTheOldFile("write", 0.5);
}

TEST(Pipeline, ProcessKilledWhileVerifyingALargeExportLeavesNoTraceAndTheOldFile)
{
    expectKillDuringExportLeavesTheOldFile("verify", 0.0);
}

}  // namespace
