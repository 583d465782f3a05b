#include "core/mesh/smoothing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/mesh/marching_tetrahedra.h"
#include "core/mesh/mesh_check.h"
#include "core/parallel_for.h"
#include "support/mask_shapes.h"

namespace {

double meanRadius(const fp::TriangleMesh& mesh, double centre)
{
    double sum = 0.0;
    for (const auto& v : mesh.vertices)
        sum += std::sqrt((v[0] - centre) * (v[0] - centre) + (v[1] - centre) * (v[1] - centre) +
                         (v[2] - centre) * (v[2] - centre));
    return sum / static_cast<double>(mesh.vertices.size());
}

const fp::TriangleMesh& sphereMesh()
{
    static const fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::sphereMask(24, 9.0));
    return mesh;
}

TEST(Smoothing, LaplacianShrinksASphereMonotonically)
{
    const double centre = 11.5;
    double previous = meanRadius(sphereMesh(), centre);
    for (int iterations : {5, 10, 20, 40, 80}) {
        fp::TriangleMesh mesh = sphereMesh();
        fp::smoothMesh(mesh, {fp::SmoothingMethod::Laplacian, iterations, 0.5, -0.53});
        const double radius = meanRadius(mesh, centre);
        EXPECT_LT(radius, previous) << iterations << " iterations";
        previous = radius;
    }
}

TEST(Smoothing, TaubinShrinksMuchLessThanLaplacian)
{
    const double centre = 11.5;
    const double before = meanRadius(sphereMesh(), centre);
    fp::TriangleMesh laplacian = sphereMesh();
    fp::smoothMesh(laplacian, fp::defaultSmoothing(fp::SmoothingMethod::Laplacian));
    fp::TriangleMesh taubin = sphereMesh();
    fp::smoothMesh(taubin, fp::defaultSmoothing(fp::SmoothingMethod::Taubin));
    const double laplacian_loss = before - meanRadius(laplacian, centre);
    const double taubin_loss = std::abs(before - meanRadius(taubin, centre));
    EXPECT_GT(laplacian_loss, 0.0);
    EXPECT_LT(taubin_loss, 0.25 * laplacian_loss);
}

TEST(Smoothing, SmoothingReducesTheStaircase)
{
    // Radius spread around the mean measures the voxel staircase; smoothing must reduce it.
    auto spread = [](const fp::TriangleMesh& mesh) {
        const double centre = 11.5;
        const double mean = meanRadius(mesh, centre);
        double sum = 0.0;
        for (const auto& v : mesh.vertices) {
            const double r = std::sqrt((v[0] - centre) * (v[0] - centre) + (v[1] - centre) * (v[1] - centre) +
                                       (v[2] - centre) * (v[2] - centre));
            sum += (r - mean) * (r - mean);
        }
        return std::sqrt(sum / static_cast<double>(mesh.vertices.size()));
    };
    fp::TriangleMesh mesh = sphereMesh();
    fp::smoothMesh(mesh, fp::defaultSmoothing(fp::SmoothingMethod::Taubin));
    EXPECT_LT(spread(mesh), 0.5 * spread(sphereMesh()));
}

TEST(Smoothing, NoneLeavesTheMeshUntouched)
{
    fp::TriangleMesh mesh = sphereMesh();
    fp::smoothMesh(mesh, fp::defaultSmoothing(fp::SmoothingMethod::None));
    EXPECT_EQ(mesh.vertices, sphereMesh().vertices);
}

TEST(Smoothing, ThinPartsStayPrintableAfterHeavySmoothing)
{
    // A one-voxel rod and a one-voxel plate collapse under long Laplacian smoothing; the safety pass must
    // keep the float32 mesh free of degenerate triangles and coincident vertices.
    fp::BinaryMask mask({24, 12, 12});
    for (int64_t x = 2; x < 22; ++x) mask.set(x, 6, 6, 1);
    for (int64_t y = 2; y < 10; ++y)
        for (int64_t z = 2; z < 10; ++z) mask.set(3, y, z, 1);
    fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(mask);
    const fp::SmoothingReport report = fp::smoothMesh(mesh, {fp::SmoothingMethod::Laplacian, 200, 1.0, -0.53});
    const fp::MeshCheck check = fp::checkMesh(fp::weldByPosition(mesh));
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(check.vertex_count, static_cast<int64_t>(mesh.vertices.size()));
    EXPECT_GT(report.vertices_restored, 0);
}

TEST(Smoothing, SafetyPassEndsWhenTheInputItselfIsDegenerate)
{
    // Found by fuzz_nifti: with a spacing too fine for float32 every x coordinate is the same, so zero-area
    // triangles and coincident vertices stay marked however far smoothing is pulled back. The pass must give
    // up with the unsmoothed positions (for the mesh check to refuse), not loop forever.
    fp::BinaryMask voxel({1, 1, 1});
    voxel.data[0] = 1;
    fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(voxel);
    for (auto& v : mesh.vertices) v[0] = 10.0f;
    const fp::TriangleMesh input = mesh;
    const fp::SmoothingReport report = fp::smoothMesh(mesh, fp::defaultSmoothing(fp::SmoothingMethod::Laplacian));
    EXPECT_GT(report.safety_rounds, 64);
    EXPECT_EQ(mesh.vertices, input.vertices);
}

TEST(Smoothing, ParsesMethodNames)
{
    fp::SmoothingMethod method{};
    EXPECT_TRUE(fp::parseSmoothingMethod("taubin", method));
    EXPECT_EQ(method, fp::SmoothingMethod::Taubin);
    EXPECT_FALSE(fp::parseSmoothingMethod("gaussian", method));
    EXPECT_STREQ(fp::smoothingMethodName(fp::SmoothingMethod::Laplacian), "laplacian");
    EXPECT_EQ(fp::defaultSmoothing(fp::SmoothingMethod::Taubin).iterations, 50);
    EXPECT_EQ(fp::defaultSmoothing(fp::SmoothingMethod::Laplacian).iterations, 40);
}

// Laplacian smoothing as smoothing.h documents it, serial and plain: float32 Jacobi sweeps, each vertex moved
// toward the mean of its one-ring (the vertex after it in each incident triangle, in triangle order).
fp::LargeVector<std::array<float, 3>> referenceLaplacian(const fp::TriangleMesh& mesh, int iterations, float lambda)
{
    std::vector<std::vector<uint32_t>> ring(mesh.vertices.size());
    for (const auto& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) ring[t[i]].push_back(t[(i + 1) % 3]);
    fp::LargeVector<std::array<float, 3>> in = mesh.vertices;
    fp::LargeVector<std::array<float, 3>> out(in.size());
    for (int step = 0; step < iterations; ++step) {
        for (size_t v = 0; v < in.size(); ++v) {
            std::array<float, 3> sum{0, 0, 0};
            for (uint32_t n : ring[v])
                for (int a = 0; a < 3; ++a) sum[a] += in[n][a];
            const float inv = 1.0f / static_cast<float>(ring[v].size());
            for (int a = 0; a < 3; ++a) out[v][a] = in[v][a] + lambda * (sum[a] * inv - in[v][a]);
        }
        std::swap(in, out);
    }
    return in;
}

TEST(Smoothing, LaplacianIsAJacobiSweepOfTheNeighbourMean)
{
    // A mesh large enough that each sweep runs split over threads; a few gentle steps leave the safety pass
    // nothing to do, so the result is the sweeps' alone and must match the serial reference bit for bit.
    const fp::TriangleMesh input = fp::extractMarchingTetrahedra(fp::test::sphereMask(90, 40.0));
    ASSERT_GT(input.vertices.size(), 70000u);
    // The sweeps group vertices by valence, with fixed-count loops for 3 to 8 neighbours and one for the rest:
    // the sphere has vertices in the rest as well as in the fixed groups.
    std::vector<int> valence(input.vertices.size(), 0);
    for (const auto& t : input.triangles)
        for (const uint32_t v : t) ++valence[v];
    EXPECT_GT(std::count_if(valence.begin(), valence.end(), [](int n) { return n > 8; }), 0);
    EXPECT_GT(std::count_if(valence.begin(), valence.end(), [](int n) { return n < 6; }), 0);
    fp::TriangleMesh mesh = input;
    const fp::SmoothingReport report = fp::smoothMesh(mesh, {fp::SmoothingMethod::Laplacian, 3, 0.5, -0.53});
    ASSERT_EQ(report.vertices_restored, 0);
    EXPECT_EQ(mesh.vertices, referenceLaplacian(input, 3, 0.5f));
}

TEST(Smoothing, SafetyPassLeavesNoCollapsedFoldedOrCoincidentTriangle)
{
    // The guarantees of smoothing.h, checked triangle by triangle against the unsmoothed mesh.
    fp::BinaryMask mask({24, 12, 12});
    for (int64_t x = 2; x < 22; ++x) mask.set(x, 6, 6, 1);
    for (int64_t y = 2; y < 10; ++y)
        for (int64_t z = 2; z < 10; ++z) mask.set(3, y, z, 1);
    const fp::TriangleMesh input = fp::extractMarchingTetrahedra(mask);
    fp::TriangleMesh mesh = input;
    const fp::SmoothingReport report = fp::smoothMesh(mesh, {fp::SmoothingMethod::Laplacian, 200, 1.0, -0.53});
    ASSERT_GT(report.vertices_restored, 0);
    using Vec = std::array<double, 3>;
    auto normals = [](const fp::TriangleMesh& m) {
        std::vector<Vec> n(m.triangles.size());
        std::vector<Vec> at_vertex(m.vertices.size(), Vec{0, 0, 0});
        for (size_t f = 0; f < m.triangles.size(); ++f) {
            const auto& p = m.vertices[m.triangles[f][0]];
            const auto& q = m.vertices[m.triangles[f][1]];
            const auto& r = m.vertices[m.triangles[f][2]];
            const double u[3] = {double(q[0]) - p[0], double(q[1]) - p[1], double(q[2]) - p[2]};
            const double w[3] = {double(r[0]) - p[0], double(r[1]) - p[1], double(r[2]) - p[2]};
            n[f] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
            for (uint32_t v : m.triangles[f])
                for (int a = 0; a < 3; ++a) at_vertex[v][a] += n[f][a];
        }
        std::vector<std::pair<double, double>> area_and_fold(m.triangles.size());
        for (size_t f = 0; f < m.triangles.size(); ++f) {
            Vec around{0, 0, 0};
            for (uint32_t v : m.triangles[f])
                for (int a = 0; a < 3; ++a) around[a] += at_vertex[v][a] - n[f][a];
            area_and_fold[f] = {n[f][0] * n[f][0] + n[f][1] * n[f][1] + n[f][2] * n[f][2],
                                n[f][0] * around[0] + n[f][1] * around[1] + n[f][2] * around[2]};
        }
        return area_and_fold;
    };
    const auto before = normals(input);
    const auto after = normals(mesh);
    for (size_t f = 0; f < after.size(); ++f) {
        EXPECT_GT(after[f].first, 1e-6 * before[f].first) << "collapsed triangle " << f;
        if (before[f].second > 0.0) {
            EXPECT_GT(after[f].second, 0.0) << "folded triangle " << f;
        }
    }
    std::vector<char> coincident;
    EXPECT_EQ(fp::markCoincidentVertices(mesh.vertices, coincident), 0);
}

TEST(Smoothing, TaubinGivesTheSameBytesForOneAndThreeThreads)
{
    const fp::TriangleMesh input = fp::extractMarchingTetrahedra(fp::test::sphereMask(90, 40.0));
    fp::TriangleMesh first = input;
    fp::TriangleMesh second = input;
    fp::setThreadLimit(1);
    fp::smoothMesh(first, fp::defaultSmoothing(fp::SmoothingMethod::Taubin));
    fp::setThreadLimit(3);
    fp::smoothMesh(second, fp::defaultSmoothing(fp::SmoothingMethod::Taubin));
    fp::setThreadLimit(0);
    ASSERT_EQ(first.vertices.size(), second.vertices.size());
    EXPECT_EQ(std::memcmp(first.vertices.data(), second.vertices.data(), first.vertices.size() * 12), 0);
    EXPECT_NE(first.vertices, input.vertices);
}

// Smoothing hands over the rings it built, which are the smoothed mesh's (the topology is unchanged).
TEST(Smoothing, HandsOverTheRingsOfTheSmoothedMesh)
{
    fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::sphereMask(30, 11.0));
    fp::VertexRings rings;
    fp::smoothMesh(mesh, fp::defaultSmoothing(fp::SmoothingMethod::Laplacian), {}, &rings);
    const fp::VertexRings fresh = fp::buildVertexRings(mesh);
    EXPECT_TRUE(std::equal(rings.start.begin(), rings.start.end(), fresh.start.begin(), fresh.start.end()));
    EXPECT_TRUE(std::equal(rings.corners.begin(), rings.corners.end(), fresh.corners.begin(), fresh.corners.end()));
    fp::VertexRings none;
    fp::smoothMesh(mesh, fp::defaultSmoothing(fp::SmoothingMethod::None), {}, &none);
    EXPECT_TRUE(none.start.empty());
}

}  // namespace
