#include "gl/gpu_marching_tetrahedra.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>

#include "support/blobby_mask.h"
#include "core/mesh/marching_tetrahedra.h"
#include "core/mesh/mesh_check.h"
#include "gl/gl_error.h"
#include "gl_test_context.h"
#include "mesh_compare.h"
#include "support/mask_shapes.h"
#ifdef FETALPRINT_HAVE_PHANTOM
#include "core/pipeline.h"
#include "phantom/fetal_phantom.h"
#endif

namespace {

using fp::test::sameMesh;
using fp::test::sameStlBytes;

class GpuMarchingTetrahedraTest : public fp::test::GlTest {
protected:
    // GPU and CPU meshes of mask, asserted identical (arrays and STL bytes); returns the GPU mesh.
    fp::TriangleMesh expectMatchesCpu(const fp::BinaryMask& mask, fp::GpuMarchingTetrahedra* gpu = nullptr)
    {
        const fp::TriangleMesh cpu_mesh = fp::extractMarchingTetrahedra(mask);
        fp::TriangleMesh gpu_mesh = (gpu != nullptr ? *gpu : extractor()).extract(mask);
        EXPECT_TRUE(sameMesh(gpu_mesh, cpu_mesh));
        EXPECT_TRUE(sameStlBytes(gpu_mesh, cpu_mesh));
        EXPECT_EQ(gl().GetError(), static_cast<GLenum>(GL_NO_ERROR));
        return gpu_mesh;
    }
};

TEST_F(GpuMarchingTetrahedraTest, SingleVoxelMatchesCpu)
{
    fp::BinaryMask mask({1, 1, 1});
    mask.data[0] = 1;
    const fp::TriangleMesh mesh = expectMatchesCpu(mask);
    EXPECT_EQ(mesh.vertices.size(), 14u);
    EXPECT_EQ(mesh.triangles.size(), 24u);
}

TEST_F(GpuMarchingTetrahedraTest, EmptyMasksGiveEmptyMeshes)
{
    EXPECT_TRUE(expectMatchesCpu(fp::BinaryMask({5, 4, 3})).empty());
    EXPECT_TRUE(extractor().extract(fp::BinaryMask({0, 4, 3})).empty());
}

TEST_F(GpuMarchingTetrahedraTest, SphereMatchesCpu)
{
    const fp::TriangleMesh mesh = expectMatchesCpu(fp::test::sphereMask(41, 15.5));
    EXPECT_TRUE(fp::checkMesh(mesh).printable());
}

TEST_F(GpuMarchingTetrahedraTest, TorusMatchesCpu)
{
    const fp::TriangleMesh mesh = expectMatchesCpu(fp::test::torusMask(45, 13.0, 5.5));
    EXPECT_EQ(fp::checkMesh(mesh).euler_characteristic, 0);
}

TEST_F(GpuMarchingTetrahedraTest, FullMaskTouchingAllBordersMatchesCpu)
{
    fp::BinaryMask mask({13, 7, 9});
    std::fill(mask.data.begin(), mask.data.end(), uint8_t{1});
    expectMatchesCpu(mask);
}

TEST_F(GpuMarchingTetrahedraTest, MasksTouchingEachBorderMatchCpu)
{
    // A slab of voxels against each of the six faces in turn, and all eight corners set.
    const std::array<int64_t, 3> dims{11, 6, 9};
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            fp::BinaryMask mask(dims);
            for (int64_t z = 0; z < dims[2]; ++z)
                for (int64_t y = 0; y < dims[1]; ++y)
                    for (int64_t x = 0; x < dims[0]; ++x) {
                        const int64_t c[3] = {x, y, z};
                        if (c[axis] == (side == 0 ? 0 : dims[axis] - 1) || (x + y + z) % 5 == 0) mask.set(x, y, z, 1);
                    }
            SCOPED_TRACE("axis " + std::to_string(axis) + " side " + std::to_string(side));
            expectMatchesCpu(mask);
        }
    fp::BinaryMask corners(dims);
    for (int c = 0; c < 8; ++c)
        corners.set(c & 1 ? dims[0] - 1 : 0, c & 2 ? dims[1] - 1 : 0, c & 4 ? dims[2] - 1 : 0, 1);
    expectMatchesCpu(corners);
}

TEST_F(GpuMarchingTetrahedraTest, TwoHundredRandomOddSizedMasksMatchCpu)
{
    uint64_t state = 12345;
    auto next = [&state](int64_t lo, int64_t hi) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return lo + static_cast<int64_t>((state >> 33) % static_cast<uint64_t>(hi - lo + 1));
    };
    for (int i = 0; i < 200; ++i) {
        // Sizes 1..23 per axis: cell counts that are never a multiple of the 256-wide work groups or 1024-value
        // scan blocks by design, and thin 1-voxel masks among them.
        const std::array<int64_t, 3> dims{next(1, 23), next(1, 23), next(1, 23)};
        const double fill = static_cast<double>(next(5, 95)) / 100.0;
        SCOPED_TRACE("mask " + std::to_string(i) + ": " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) +
                     "x" + std::to_string(dims[2]) + " fill " + std::to_string(fill));
        expectMatchesCpu(fp::test::randomMask(dims, fill, static_cast<uint64_t>(i) + 1));
        if (HasFailure()) break;
    }
}

TEST_F(GpuMarchingTetrahedraTest, ScanSpanningSeveralLevelsMatchesCpu)
{
    // 1101 x 1001 rows of cells (more than 1024^2) need three scan levels of 1024-value blocks.
    expectMatchesCpu(fp::test::randomMask({1, 1100, 1000}, 0.01, 7));
}

TEST_F(GpuMarchingTetrahedraTest, SeveralSlabsEqualOneSlab)
{
    const fp::BinaryMask mask = fp::test::torusMask(33, 10.0, 4.5);
    const fp::TriangleMesh one = extractor().extract(mask);
    EXPECT_EQ(extractor().lastSlabCount(), 1);
    const int64_t layer_cells = 34 * 34;
    // Slabs of 1, 2, 5 and 11 own layers (plus the overlap layer and the scan's trailing zero).
    for (int64_t layers : {1, 2, 5, 11}) {
        fp::GpuMarchingTetrahedra sliced(gl(), {.max_slab_cells = (layers + 1) * layer_cells + 1});
        const fp::TriangleMesh mesh = sliced.extract(mask);
        SCOPED_TRACE("layers per slab " + std::to_string(layers));
        EXPECT_EQ(sliced.lastSlabCount(), static_cast<int>((34 + layers - 1) / layers));
        EXPECT_TRUE(sameMesh(mesh, one));
    }
    expectMatchesCpu(mask);
}

TEST_F(GpuMarchingTetrahedraTest, RandomMasksThroughSeveralSlabsMatchCpu)
{
    for (int i = 0; i < 10; ++i) {
        const std::array<int64_t, 3> dims{5 + i, 17 - i, 9 + 2 * i};
        fp::GpuMarchingTetrahedra sliced(gl(), {.max_slab_cells = (dims[0] + 1) * (dims[1] + 1) * (2 + i % 3) + 1});
        SCOPED_TRACE("mask " + std::to_string(i));
        expectMatchesCpu(fp::test::randomMask(dims, 0.5, 100 + static_cast<uint64_t>(i)), &sliced);
        EXPECT_GT(sliced.lastSlabCount(), 1);
    }
}

TEST_F(GpuMarchingTetrahedraTest, SlabWhoseOutputOverflowsABufferIsHalved)
{
    // The mask and the row counts of the whole volume fit the 48 KiB limit below, so the first plan is one
    // slab; its triangles (about 80 bytes per cell of a dense random mask) do not, so slabs are halved.
    const fp::BinaryMask mask = fp::test::randomMask({20, 20, 40}, 0.5, 3);
    fp::GpuMarchingTetrahedra limited(gl(), {.max_buffer_bytes = 48 * 1024});
    expectMatchesCpu(mask, &limited);
    EXPECT_GT(limited.lastSlabCount(), 4);
}

TEST_F(GpuMarchingTetrahedraTest, SliceTooLargeForOneSlabThrows)
{
    fp::GpuMarchingTetrahedra tiny(gl(), {.max_slab_cells = 100});
    try {
        tiny.extract(fp::test::sphereMask(12, 4.0));
        FAIL() << "expected GlError";
    } catch (const fp::GlError& error) {
        EXPECT_NE(std::string(error.what()).find("does not fit"), std::string::npos) << error.what();
    }
}

TEST_F(GpuMarchingTetrahedraTest, ReportsProgressAndHonoursCancel)
{
    const fp::BinaryMask mask = fp::test::sphereMask(20, 7.0);
    fp::GpuMarchingTetrahedra sliced(gl(), {.max_slab_cells = 21 * 21 * 4 + 1});
    double last = -1.0;
    int reports = 0;
    fp::Progress progress{[&](std::string_view stage, double f) {
        EXPECT_EQ(stage, "surface");
        EXPECT_GE(f, last);
        last = f;
        ++reports;
    }};
    sliced.extract(mask, progress);
    EXPECT_EQ(last, 1.0);
    EXPECT_GT(reports, 3);

    std::atomic<bool> cancel{true};
    EXPECT_THROW(sliced.extract(mask, fp::Progress{{}, &cancel}), fp::CancelledError);
}

// The large realistic case: the 300^3 phantom's printable component when the phantom generator is built,
// else a 200^3 blobby mask.
TEST_F(GpuMarchingTetrahedraTest, LargeRealisticMaskMatchesCpu)
{
#ifdef FETALPRINT_HAVE_PHANTOM
    const fp::Phantom phantom = fp::makeFetalPhantom({.size = 300, .seed = 1});
    fp::PipelineOptions options;
    options.threshold = phantom.suggested_threshold;
    const fp::BinaryMask mask = fp::segmentPrintMask(phantom.volume, options).mask;
#else
    const fp::BinaryMask mask = fp::test::blobbyMask(200);
#endif
    const auto start = std::chrono::steady_clock::now();
    const fp::TriangleMesh mesh = expectMatchesCpu(mask);
    EXPECT_GT(mesh.triangles.size(), 100000u);
    std::printf("large mask %lldx%lldx%lld: %zu vertices, %zu triangles, %d slab(s), %.2f s (CPU + GPU + STL)\n",
                static_cast<long long>(mask.dims[0]), static_cast<long long>(mask.dims[1]),
                static_cast<long long>(mask.dims[2]), mesh.vertices.size(), mesh.triangles.size(),
                extractor().lastSlabCount(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace
