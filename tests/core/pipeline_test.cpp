#include "core/pipeline.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>

#include "core/error.h"
#include "core/mesh/marching_tetrahedra.h"
#include "core/io/stl.h"
#include "core/io/volume_reader.h"
#include "core/parallel_for.h"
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
    EXPECT_EQ(result.surface.extractor, "cpu");
    std::vector<fp::Stage> ran;
    for (const fp::StageTiming& t : result.timings) ran.push_back(t.stage);
    EXPECT_EQ(ran, (std::vector<fp::Stage>{fp::Stage::Threshold, fp::Stage::Components, fp::Stage::Cavities,
                                           fp::Stage::Surface, fp::Stage::Smoothing, fp::Stage::Check}));
    EXPECT_TRUE(result.segmentation.mask.data.empty()) << "the mask is released once the surface exists";
    fp::test::TempDir dir;
    const fp::ExportReport report = fp::exportPrintableStl(dir / "fetus.stl", result.mesh, "test");
    const fp::MeshCheck& file_check = report.check;
    ASSERT_EQ(report.timings.size(), 2u);
    EXPECT_EQ(report.timings[0].stage, fp::Stage::Write);
    EXPECT_EQ(report.timings[1].stage, fp::Stage::Verify);
    EXPECT_TRUE(file_check.printable());
    EXPECT_EQ(file_check.triangle_count, static_cast<int64_t>(result.mesh.triangles.size()));
    EXPECT_EQ(file_check.vertex_count, result.check.vertex_count);
}

TEST(Pipeline, MeshingAKeptSegmentationGivesTheSameMeshWithoutSegmentingAgain)
{
    fp::PipelineOptions options;
    options.threshold = 100;
    const fp::Volume volume = scene();
    const fp::PrintMesh full = fp::buildPrintMesh(volume, options);
    const fp::SegmentationResult segmentation = fp::segmentPrintMask(volume, options);
    const fp::PrintMesh reused = fp::meshPrintMask(volume, segmentation, options);
    EXPECT_EQ(reused.mesh.vertices, full.mesh.vertices);
    EXPECT_EQ(reused.mesh.triangles, full.mesh.triangles);
    EXPECT_EQ(reused.segmentation.components.kept_voxels, full.segmentation.components.kept_voxels);
    EXPECT_EQ(reused.segmentation.threshold, 100);
    EXPECT_FALSE(fp::ranStage(reused.timings, fp::Stage::Threshold));
    EXPECT_FALSE(fp::ranStage(reused.timings, fp::Stage::Components));
    EXPECT_FALSE(fp::ranStage(reused.timings, fp::Stage::Cavities));
    EXPECT_TRUE(fp::ranStage(reused.timings, fp::Stage::Surface));
    EXPECT_TRUE(fp::ranStage(reused.timings, fp::Stage::Check));
    EXPECT_EQ(segmentation.mask.countSet(), full.segmentation.components.kept_voxels +
                                                full.segmentation.cavity_voxels_filled);
}

// Issue 9 (peak memory): the command line's call frees the voxels once the mask exists, before the surface is
// made, and gives the same mesh as the call that leaves the volume alone.
TEST(Pipeline, FreeingTheVoxelsGivesTheSameMeshAndFreesThemBeforeTheSurface)
{
    fp::PipelineOptions options;
    options.threshold = 100;
    const fp::Volume kept = scene();
    const fp::PrintMesh reference = fp::buildPrintMesh(kept, options);
    fp::Volume volume = scene();
    bool voxels_present_at_surface = true;
    bool saw_surface = false;
    const fp::Progress progress{[&](std::string_view stage, double) {
        if (stage == fp::stageName(fp::Stage::Surface) && !saw_surface) {
            saw_surface = true;
            voxels_present_at_surface = !volume.voxels.empty();
        }
    }};
    const fp::PrintMesh result = fp::buildPrintMeshFreeingVoxels(volume, options, progress);
    ASSERT_TRUE(saw_surface);
    EXPECT_FALSE(voxels_present_at_surface);
    EXPECT_TRUE(volume.voxels.empty());
    EXPECT_EQ(volume.voxels.capacity(), 0u);
    EXPECT_EQ(volume.dims, kept.dims);
    EXPECT_EQ(volume.spacing, kept.spacing);
    EXPECT_EQ(result.mesh.vertices, reference.mesh.vertices);
    EXPECT_EQ(result.mesh.triangles, reference.mesh.triangles);
    EXPECT_EQ(result.segmentation.components.kept_voxels, reference.segmentation.components.kept_voxels);
}

// Issue 9: the same STL bytes for any thread count (every parallel stage owns fixed ranges, merges in order).
TEST(Pipeline, SameStlBytesForOneTwoAndThreeThreads)
{
    const fp::Volume volume = fp::readVolume(fp::test::sourceDir() / "data" / "sample-fetus.mha");
    fp::test::TempDir dir;
    std::vector<std::vector<uint8_t>> files;
    for (const int threads : {1, 2, 3}) {
        fp::setThreadLimit(threads);
        fp::PipelineOptions options;
        options.threshold = 60;
        const fp::PrintMesh result = fp::buildPrintMesh(volume, options);
        const auto path = dir / ("t" + std::to_string(threads) + ".stl");
        fp::exportPrintableStl(path, result.mesh, "determinism");
        files.push_back(fp::test::readFile(path));
    }
    fp::setThreadLimit(0);
    ASSERT_GT(files[0].size(), 84u);
    EXPECT_TRUE(files[0] == files[1]) << "1 and 2 threads wrote different bytes";
    EXPECT_TRUE(files[0] == files[2]) << "1 and 3 threads wrote different bytes";
}

TEST(Pipeline, OnlyMaskChangingOptionsMakeASegmentationStale)
{
    fp::PipelineOptions a;
    a.threshold = 60;
    fp::PipelineOptions b = a;
    b.smoothing = fp::defaultSmoothing(fp::SmoothingMethod::Taubin);
    EXPECT_TRUE(fp::sameSegmentationInputs(a, b)) << "smoothing does not change the mask";
    b.threshold = 61;
    EXPECT_FALSE(fp::sameSegmentationInputs(a, b));
    b = a;
    b.connectivity = fp::Connectivity::TwentySix;
    EXPECT_FALSE(fp::sameSegmentationInputs(a, b));
    b = a;
    b.fill_cavities = false;
    EXPECT_FALSE(fp::sameSegmentationInputs(a, b));
    b = a;
    b.threshold.reset();
    EXPECT_FALSE(fp::sameSegmentationInputs(a, b)) << "a suggested threshold is not a fixed one";
    b = a;
    b.crop = fp::CropBox{{0, 0, 0}, {5, 5, 5}};
    EXPECT_FALSE(fp::sameSegmentationInputs(a, b)) << "a crop box changes the mask";
    b = a;
    b.scissors.push_back(fp::ScissorsCut{});
    EXPECT_FALSE(fp::sameSegmentationInputs(a, b)) << "a scissors cut changes the mask";
}

TEST(Pipeline, ExtractorReportsWhatRanAndUsesThePrecomputedHistogram)
{
    fp::PipelineOptions options;
    options.threshold = 100;
    const fp::Volume volume = scene();
    fp::Histogram histogram = fp::computeHistogram(volume);
    const fp::SegmentationResult with_histogram = fp::segmentPrintMask(volume, options, {}, &histogram);
    EXPECT_EQ(with_histogram.mask.data, fp::segmentPrintMask(volume, options).mask.data);
    int calls = 0;
    const fp::SurfaceExtractor extractor = [&calls](const fp::BinaryMask& mask, const fp::Progress& progress,
                                                    fp::SurfaceReport& report) {
        ++calls;
        report.extractor = "gpu";
        report.renderer = "test";
        return fp::extractMarchingTetrahedra(mask, progress);
    };
    const fp::PrintMesh result = fp::meshPrintMask(volume, with_histogram, options, {}, extractor);
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(result.surface.extractor, "gpu");
    EXPECT_EQ(result.surface.renderer, "test");
}

TEST(Pipeline, DecimatesToMaxTrianglesBeforeTheCheckAndTimesIt)
{
    fp::PipelineOptions options;
    options.threshold = 100;
    options.max_triangles = 0;
    const fp::PrintMesh full = fp::buildPrintMesh(scene(), options);
    options.max_triangles = static_cast<int64_t>(full.mesh.triangles.size() / 2);
    const fp::PrintMesh half = fp::buildPrintMesh(scene(), options);
    EXPECT_EQ(full.decimation.input_triangles, 0);  // did not run
    EXPECT_EQ(half.decimation.input_triangles, static_cast<int64_t>(full.mesh.triangles.size()));
    EXPECT_TRUE(half.decimation.target_reached) << half.decimation.reason;
    EXPECT_LE(static_cast<int64_t>(half.mesh.triangles.size()), options.max_triangles);
    EXPECT_EQ(half.check.triangle_count, static_cast<int64_t>(half.mesh.triangles.size()));  // checked after
    EXPECT_TRUE(half.check.printable()) << half.check.problems();
    const auto decimate = std::find_if(half.timings.begin(), half.timings.end(),
                                       [](const fp::StageTiming& t) { return t.stage == fp::Stage::Decimate; });
    ASSERT_NE(decimate, half.timings.end());
    EXPECT_EQ(std::next(decimate)->stage, fp::Stage::Check);
    // The default (the 50 MB STL rule) leaves a mesh this small alone.
    options.max_triangles = -1;
    EXPECT_EQ(fp::buildPrintMesh(scene(), options).mesh.triangles.size(), full.mesh.triangles.size());
}

TEST(Pipeline, CutPlaneAndPrintSizePutTheMeshInThePrintersFrame)
{
    fp::PipelineOptions options;
    options.threshold = 100;
    const fp::PrintMesh plain = fp::buildPrintMesh(scene(), options);
    EXPECT_FALSE(plain.print.frame.printer_frame);
    EXPECT_FALSE(plain.print.base.has_value());
    const double cz = 0.5 * (plain.check.min[2] + plain.check.max[2]);
    const double cx = 0.5 * (plain.check.min[0] + plain.check.max[0]);
    // Halfway down the ball, keeping its lower half: a dome after the frame turns it base down.
    options.cut_plane = fp::CutPlane{{cx, 0, cz}, {0, 0, -1}};
    options.print_size_mm = 30.0;
    const fp::PrintMesh cut = fp::buildPrintMesh(scene(), options);
    EXPECT_TRUE(cut.check.printable()) << cut.check.problems();
    ASSERT_TRUE(cut.print.base.has_value());
    const double radius = 0.5 * (plain.check.max[0] - plain.check.min[0]);
    EXPECT_NEAR(cut.print.base->area_mm2, 3.14159265 * radius * radius, 0.1 * 3.14159265 * radius * radius);
    EXPECT_EQ(cut.check.min[2], 0.0f);
    EXPECT_NEAR(std::max({cut.check.max[0] - cut.check.min[0], cut.check.max[1] - cut.check.min[1],
                          cut.check.max[2] - cut.check.min[2]}), 30.0, 1e-3);
    // Half the ball (an ellipsoid: the z spacing is coarser) stands half its height, scaled.
    EXPECT_NEAR(cut.check.max[2], cut.print.frame.scale * 0.5 * (plain.check.max[2] - plain.check.min[2]), 0.3);
    EXPECT_EQ(cut.print.overhang.triangles, 0);
    EXPECT_NEAR(cut.print.summary.volume_cm3, cut.check.volume_mm3 / 1000.0, 1e-6);
    bool saw_cut = false, saw_frame = false;
    for (const auto& t : cut.timings) {
        saw_cut = saw_cut || t.stage == fp::Stage::Cut;
        saw_frame = saw_frame || t.stage == fp::Stage::Frame;
    }
    EXPECT_TRUE(saw_cut);
    EXPECT_TRUE(saw_frame);
    // A plane beside the ball misses it: a clear error naming the cut plane.
    options.cut_plane = fp::CutPlane{{cx, 0, plain.check.max[2] + 1.0}, {0, 0, -1}};
    try {
        fp::buildPrintMesh(scene(), options);
        ADD_FAILURE() << "a plane above the model cut nothing";
    } catch (const fp::Error& error) {
        EXPECT_EQ(error.field(), "cut plane");
    }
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

TEST(Pipeline, ExportReportsTheCheckOfTheFileAsASlicerWeldsIt)
{
    const fp::TriangleMesh& mesh = largeMesh();
    fp::test::TempDir dir;
    const fp::MeshCheck check = fp::exportPrintableStl(dir / "fetus.stl", mesh, "test").check;
    const fp::MeshCheck slicer = fp::checkMesh(fp::weldByPosition(fp::readStl(dir / "fetus.stl")));
    EXPECT_EQ(check.summary(), slicer.summary());
    EXPECT_EQ(check.vertex_count, slicer.vertex_count);
    EXPECT_EQ(check.edge_count, slicer.edge_count);
    EXPECT_EQ(check.volume_mm3, slicer.volume_mm3);
    EXPECT_EQ(check.area_mm2, slicer.area_mm2);
}

// Issue 9: the check stage's result is the file's check when the file holds exactly that mesh; a check whose
// fingerprint is not the mesh's (a stale one) is never reused. The area is marked to tell which was returned.
TEST(Pipeline, ExportReusesTheCheckOfTheSameMeshOnly)
{
    fp::BinaryMask voxel({2, 2, 2});
    voxel.data[0] = 1;
    const fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(voxel);
    const fp::MeshCheck real = fp::checkMesh(mesh);
    ASSERT_TRUE(real.printable());
    fp::test::TempDir dir;
    fp::MeshCheck marked = real;
    marked.area_mm2 = 12345.0;
    EXPECT_EQ(fp::exportPrintableStl(dir / "a.stl", mesh, "", {}, &marked).check.area_mm2, 12345.0);
    marked.mesh_fingerprint ^= 1;  // a check of some other mesh
    EXPECT_EQ(fp::exportPrintableStl(dir / "b.stl", mesh, "", {}, &marked).check.area_mm2, real.area_mm2);
    EXPECT_EQ(fp::test::readFile(dir / "a.stl"), fp::test::readFile(dir / "b.stl"));
}

TEST(Pipeline, ExportWeldsTheFileWhenAnUnusedVertexSharesAPosition)
{
    // The shortcut (the file's weld is the mesh itself) does not apply; the file is welded and checked, and is fine.
    fp::BinaryMask voxel({1, 1, 1});
    voxel.data[0] = 1;
    fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(voxel);
    mesh.vertices.push_back(mesh.vertices[0]);
    fp::test::TempDir dir;
    const fp::MeshCheck check = fp::exportPrintableStl(dir / "m.stl", mesh, "").check;
    EXPECT_TRUE(check.printable());
    EXPECT_EQ(check.vertex_count, static_cast<int64_t>(mesh.vertices.size()) - 1);
}

}  // namespace
