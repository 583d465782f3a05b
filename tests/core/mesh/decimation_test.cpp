#include "core/mesh/decimation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/marching_tetrahedra.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/quadric_collapse.h"
#include "core/mesh/smoothing.h"
#include "core/mesh/vertex_rings.h"
#include "core/parallel_for.h"
#include "core/segmentation/connected_components.h"
#include "support/blobby_mask.h"
#include "support/mask_shapes.h"
#include "support/mesh_shapes.h"
#include "support/mesh_distance.h"

namespace {

constexpr double kVoxelMm = 0.5;  // a typical fetal scan after scan conversion
constexpr double kBoundMm = fp::kDefaultDecimationErrorMm;

struct Sample {
    std::string name;
    fp::TriangleMesh mesh;
};

// The pipeline's surface: largest component, marching tetrahedra, default smoothing, in millimetres.
fp::TriangleMesh surfaceOf(fp::BinaryMask mask)
{
    fp::keepLargestComponent(mask, fp::Connectivity::Six);
    fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(mask);
    fp::smoothMesh(mesh, fp::defaultSmoothing(fp::SmoothingMethod::Laplacian));
    for (auto& v : mesh.vertices)
        for (float& c : v) c *= static_cast<float>(kVoxelMm);
    return mesh;
}

const std::vector<Sample>& samples()
{
    static const std::vector<Sample> all = [] {
        std::vector<Sample> s;
        s.push_back({"sphere", surfaceOf(fp::test::sphereMask(32, 12.0))});
        s.push_back({"torus", surfaceOf(fp::test::torusMask(36, 11.0, 5.0))});
        for (uint64_t seed : {3u, 11u}) s.push_back({"blobby " + std::to_string(seed), surfaceOf(fp::test::blobbyMask(40, seed))});
        return s;
    }();
    return all;
}

// Every decimated triangle faces the way the original surface faces at the nearest point to its centroid.
int64_t flippedTriangles(const fp::TriangleMesh& original, const fp::TriangleMesh& decimated)
{
    const fp::test::TriangleGrid grid(original);
    int64_t flipped = 0;
    for (uint32_t t = 0; t < decimated.triangles.size(); ++t) {
        fp::test::Point centroid{0, 0, 0};
        for (const uint32_t v : decimated.triangles[t])
            for (int k = 0; k < 3; ++k) centroid[k] += decimated.vertices[v][k] / 3.0;
        const auto hit = grid.nearest(centroid);
        const auto n0 = fp::test::triangleNormal(original, hit.triangle);
        const auto n1 = fp::test::triangleNormal(decimated, t);
        const double d = n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2];
        if (d <= 0.0) ++flipped;
    }
    return flipped;
}

void expectSafeDecimation(fp::DecimationMethod method, bool must_reduce)
{
    for (const Sample& sample : samples()) {
        const fp::MeshCheck before = fp::checkMesh(sample.mesh);
        ASSERT_TRUE(before.printable()) << sample.name << ": " << before.problems();
        const auto input = static_cast<int64_t>(sample.mesh.triangles.size());
        for (const double fraction : {0.5, 0.2}) {
            SCOPED_TRACE(sample.name + " to " + std::to_string(fraction) + " via " + fp::decimationMethodName(method));
            const int64_t target = static_cast<int64_t>(fraction * static_cast<double>(input));
            fp::DecimationReport report;
            const fp::TriangleMesh out = fp::decimateMesh(sample.mesh, {target, kBoundMm, method}, report);
            const fp::MeshCheck after = fp::checkMesh(out);
            EXPECT_TRUE(after.printable()) << after.problems();
            EXPECT_EQ(after.shell_count, 1);
            EXPECT_EQ(after.euler_characteristic, before.euler_characteristic);  // genus kept
            EXPECT_EQ(report.output_triangles, static_cast<int64_t>(out.triangles.size()));
            if (report.output_triangles < input) {
                EXPECT_EQ(report.check.mesh_fingerprint, fp::meshFingerprint(out));  // the check of this result
                EXPECT_EQ(report.check.triangle_count, report.output_triangles);
            }
            EXPECT_EQ(report.target_reached, report.output_triangles <= target);
            if (!report.target_reached) {
                EXPECT_FALSE(report.reason.empty());
            }
            if (must_reduce && fraction == 0.5) {
                EXPECT_TRUE(report.target_reached) << report.reason;
            }
            EXPECT_EQ(flippedTriangles(sample.mesh, out), 0);
            const double hausdorff = fp::test::hausdorffDistance(sample.mesh, out);
            EXPECT_LE(hausdorff, kBoundMm) << report.output_triangles << " of " << input << " triangles";
        }
    }
}

TEST(Decimation, QuadricCollapseStaysPrintableWithinTheErrorBound)
{
    expectSafeDecimation(fp::DecimationMethod::Quadric, true);
}

// meshoptimizer 0.18 has no link condition: on these samples its result fails the checks (a non-manifold edge, a
// triangle against the surface) and the wrapper returns the input with the reason; whatever it returns must pass.
TEST(Decimation, MeshoptimizerResultIsOnlyKeptWhenItPassesTheSameChecks)
{
    expectSafeDecimation(fp::DecimationMethod::Meshoptimizer, false);
}

TEST(Decimation, ErrorBoundStopsSimplificationAndSaysSo)
{
    const fp::TriangleMesh& mesh = samples()[0].mesh;
    fp::DecimationReport report;
    const fp::TriangleMesh out = fp::decimateMesh(mesh, {4, kBoundMm, fp::DecimationMethod::Quadric}, report);
    EXPECT_FALSE(report.target_reached);
    EXPECT_NE(report.reason.find("error bound"), std::string::npos) << report.reason;
    EXPECT_GT(out.triangles.size(), 4u);
    EXPECT_LE(report.error_estimate, kBoundMm);
    EXPECT_LE(fp::test::hausdorffDistance(mesh, out), kBoundMm);
}

TEST(Decimation, LooseBoundReachesATinyTargetOnASphere)
{
    const fp::TriangleMesh& mesh = samples()[0].mesh;
    fp::DecimationReport report;
    const fp::TriangleMesh out = fp::decimateMesh(mesh, {200, 5.0, fp::DecimationMethod::Quadric}, report);
    EXPECT_TRUE(report.target_reached) << report.reason;
    EXPECT_LE(out.triangles.size(), 200u);
    const fp::MeshCheck check = fp::checkMesh(out);
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(flippedTriangles(mesh, out), 0);
}

TEST(Decimation, MeshUnderTheTargetIsReturnedUnchanged)
{
    const fp::TriangleMesh& mesh = samples()[1].mesh;
    fp::DecimationReport report;
    const fp::TriangleMesh out =
        fp::decimateMesh(mesh, {static_cast<int64_t>(mesh.triangles.size()), kBoundMm, fp::DecimationMethod::Quadric}, report);
    EXPECT_TRUE(report.target_reached);
    EXPECT_EQ(out.vertices, mesh.vertices);
    EXPECT_EQ(out.triangles, mesh.triangles);
}

TEST(Decimation, IsDeterministic)
{
    const fp::TriangleMesh& mesh = samples()[2].mesh;
    const fp::DecimationOptions options{static_cast<int64_t>(mesh.triangles.size() / 3), kBoundMm,
                                        fp::DecimationMethod::Quadric};
    fp::DecimationReport first_report, second_report;
    const fp::TriangleMesh first = fp::decimateMesh(mesh, options, first_report);
    const fp::TriangleMesh second = fp::decimateMesh(mesh, options, second_report);
    EXPECT_EQ(first.vertices, second.vertices);
    EXPECT_EQ(first.triangles, second.triangles);
}

// The caller's rings (smoothing's, in the pipeline) give the same result as rings built by the collapse; rings
// that do not fit the mesh (another mesh's) are ignored.
TEST(Decimation, GivenRingsGiveTheSameResult)
{
    const fp::TriangleMesh& mesh = samples()[2].mesh;
    const fp::DecimationOptions options{static_cast<int64_t>(mesh.triangles.size() / 3), kBoundMm,
                                        fp::DecimationMethod::Quadric};
    fp::DecimationReport built_report, given_report, other_report;
    const fp::TriangleMesh built = fp::decimateMesh(mesh, options, built_report);
    const fp::TriangleMesh given = fp::decimateMesh(mesh, options, given_report, {}, fp::buildVertexRings(mesh));
    const fp::TriangleMesh other =
        fp::decimateMesh(mesh, options, other_report, {}, fp::buildVertexRings(samples()[0].mesh));
    EXPECT_LT(built.triangles.size(), mesh.triangles.size());
    EXPECT_EQ(given.vertices, built.vertices);
    EXPECT_EQ(given.triangles, built.triangles);
    EXPECT_EQ(other.vertices, built.vertices);
    EXPECT_EQ(other.triangles, built.triangles);
}

// Decimates mesh to 1 / divisor of its triangles on one thread and on two, and expects the same bytes.
struct OnOneAndTwoThreads {
    fp::TriangleMesh one;
    fp::DecimationReport one_report;
};

OnOneAndTwoThreads expectSameOnOneAndTwoThreads(const fp::TriangleMesh& mesh, int64_t divisor)
{
    const fp::DecimationOptions options{static_cast<int64_t>(mesh.triangles.size()) / divisor, kBoundMm,
                                        fp::DecimationMethod::Quadric};
    OnOneAndTwoThreads result;
    fp::DecimationReport two_report;
    fp::setThreadLimit(1);
    result.one = fp::decimateMesh(mesh, options, result.one_report);
    fp::setThreadLimit(2);
    const fp::TriangleMesh two = fp::decimateMesh(mesh, options, two_report);
    fp::setThreadLimit(0);
    EXPECT_LT(result.one.triangles.size(), mesh.triangles.size());
    EXPECT_EQ(result.one.vertices, two.vertices);
    EXPECT_EQ(result.one.triangles, two.triangles);
    EXPECT_EQ(result.one_report.error_estimate, two_report.error_estimate);
    return result;
}

TEST(Decimation, SameResultForOneAndTwoThreads)
{
    expectSameOnOneAndTwoThreads(samples()[3].mesh, 5);
}

// A mesh of some 100 k vertices is walked in partitions on all cores first: the same result on one thread and on
// two, as printable and as close as the serial walk's.
TEST(Decimation, PartitionsWalkedInParallelGiveTheSameResultOnAnyThreadCount)
{
    const fp::TriangleMesh mesh = surfaceOf(fp::test::blobbyMask(96, 5));
    ASSERT_GT(mesh.vertices.size(), 8u * 4096u);
    const auto [one, one_report] = expectSameOnOneAndTwoThreads(mesh, 2);
    EXPECT_EQ(one_report.partitions, 8);
    EXPECT_TRUE(one_report.target_reached) << one_report.reason;
    const fp::MeshCheck before = fp::checkMesh(mesh);
    const fp::MeshCheck after = fp::checkMesh(one);
    EXPECT_TRUE(after.printable()) << after.problems();
    EXPECT_EQ(after.shell_count, before.shell_count);
    EXPECT_EQ(after.euler_characteristic, before.euler_characteristic);
    EXPECT_EQ(flippedTriangles(mesh, one), 0);
    EXPECT_LE(fp::test::hausdorffDistance(mesh, one), kBoundMm);
}

// Partitions drop the edges they leave waiting; a serial walk that goes on past where they stopped costs those
// edges again. To a target the error bound stops first, it does: the same result on one thread and on two, printable
// and within the bound. Near the input's size the serial walk ends first and costs nothing again.
TEST(Decimation, EdgesThePartitionsLeftAreCostedAgainWhenTheSerialWalkNeedsThem)
{
    const fp::TriangleMesh mesh = surfaceOf(fp::test::blobbyMask(96, 5));
    const auto input = static_cast<int64_t>(mesh.triangles.size());
    std::vector<fp::QuadricCollapse> results;
    for (const int threads : {1, 2}) {
        fp::setThreadLimit(threads);
        fp::TriangleMesh work = mesh;
        results.push_back(fp::collapseQuadrics(work, input / 50, kBoundMm, {}));
    }
    fp::setThreadLimit(0);
    const fp::QuadricCollapse& one = results[0];
    EXPECT_EQ(one.partitions, 8);
    EXPECT_GT(one.recosted_edges, 0);
    EXPECT_EQ(results[1].recosted_edges, one.recosted_edges);
    EXPECT_EQ(results[1].mesh.vertices, one.mesh.vertices);
    EXPECT_EQ(results[1].mesh.triangles, one.mesh.triangles);
    EXPECT_LT(static_cast<int64_t>(one.mesh.triangles.size()), input / 4);
    const fp::MeshCheck after = fp::checkMesh(one.mesh);
    EXPECT_TRUE(after.printable()) << after.problems();
    EXPECT_EQ(after.euler_characteristic, fp::checkMesh(mesh).euler_characteristic);
    EXPECT_EQ(flippedTriangles(mesh, one.mesh), 0);
    EXPECT_LE(fp::test::hausdorffDistance(mesh, one.mesh), kBoundMm);

    fp::TriangleMesh work = mesh;
    const fp::QuadricCollapse near = fp::collapseQuadrics(work, input * 9 / 10, kBoundMm, {});
    EXPECT_EQ(near.partitions, 8);
    EXPECT_EQ(near.recosted_edges, 0);
    EXPECT_LE(static_cast<int64_t>(near.mesh.triangles.size()), input * 9 / 10);
}

// Cancelled while collapsing (after the set-up's reports): the next report throws, and every report was the
// decimation stage's.
TEST(Decimation, CancelledWhileCollapsingStopsAtTheNextReport)
{
    std::atomic<bool> cancel{false};
    int reports = 0;
    bool other_stage = false;
    const fp::Progress progress{[&](std::string_view stage, double) {
                                    other_stage = other_stage || stage != fp::stageName(fp::Stage::Decimate);
                                    if (++reports == 4) cancel = true;
                                },
                                &cancel};
    fp::DecimationReport report;
    const fp::TriangleMesh& mesh = samples()[2].mesh;
    EXPECT_THROW(fp::decimateMesh(mesh, {4, 5.0, fp::DecimationMethod::Quadric}, report, progress), fp::CancelledError);
    EXPECT_EQ(reports, 4);
    EXPECT_FALSE(other_stage);
}

TEST(Decimation, HonoursCancellation)
{
    std::atomic<bool> cancel{true};
    const fp::Progress progress{{}, &cancel};
    fp::DecimationReport report;
    EXPECT_THROW(fp::decimateMesh(samples()[0].mesh, {100, kBoundMm, fp::DecimationMethod::Quadric}, report, progress),
                 fp::CancelledError);
}

// The collapses work on the caller's mesh in place; their logs put it back bit for bit (decimateMesh()'s fallback
// when its check refuses a result): on a small mesh (the serial walk alone) and on one walked in partitions.
TEST(Decimation, CollapsesInPlaceAreUndoneBitForBit)
{
    const fp::TriangleMesh partitioned = surfaceOf(fp::test::blobbyMask(96, 5));
    for (const fp::TriangleMesh* original : {&samples()[2].mesh, &partitioned}) {
        fp::TriangleMesh mesh = *original;
        const auto target = static_cast<int64_t>(mesh.triangles.size() / 2);
        fp::QuadricCollapse collapse = fp::collapseQuadrics(mesh, target, kBoundMm, {});
        EXPECT_LE(static_cast<int64_t>(collapse.mesh.triangles.size()), target);
        EXPECT_EQ(collapse.partitions, original == &partitioned ? 8 : 1);
        size_t logged = 0;
        for (const fp::CollapseLog& log : collapse.logs) logged += log.collapses.size();
        EXPECT_EQ(logged, (original->triangles.size() - collapse.mesh.triangles.size()) / 2);  // two per collapse
        EXPECT_NE(mesh.vertices, original->vertices);  // changed in place
        EXPECT_NE(mesh.triangles, original->triangles);
        fp::restoreCollapsedInput(mesh, collapse);
        EXPECT_EQ(mesh.vertices, original->vertices);
        EXPECT_EQ(mesh.triangles, original->triangles);
    }
}

// Cancelled in the middle of the collapses, the caller's mesh is put back before the error leaves.
TEST(Decimation, CancelledCollapsesLeaveTheInputAsItWas)
{
    std::atomic<bool> cancel{false};
    int reports = 0;
    const fp::Progress progress{[&](std::string_view, double) {
                                    if (++reports == 4) cancel = true;
                                },
                                &cancel};
    const fp::TriangleMesh& original = samples()[2].mesh;
    fp::TriangleMesh mesh = original;
    EXPECT_THROW(fp::collapseQuadrics(mesh, 4, 5.0, progress), fp::CancelledError);
    EXPECT_EQ(reports, 4);
    EXPECT_EQ(mesh.vertices, original.vertices);
    EXPECT_EQ(mesh.triangles, original.triangles);
}

// The edge collapse keeps each vertex's triangle count in 16 bits: a vertex in more triangles than that is refused
// up front, with the mesh kept and the reason given, and one in exactly as many is collapsed around.
TEST(Decimation, AVertexInMoreTrianglesThanTheCollapseHandlesKeepsTheMeshAndSaysWhy)
{
    const fp::TriangleMesh original = fp::test::uvSphere(10.0, {0, 0, 0}, 2, 70000);  // poles in 70,000 triangles
    fp::DecimationReport report;
    const fp::TriangleMesh out = fp::decimateMesh(original, {1000, 5.0, fp::DecimationMethod::Quadric}, report);
    EXPECT_FALSE(report.target_reached);
    EXPECT_NE(report.reason.find("more than 65535 triangles"), std::string::npos) << report.reason;
    EXPECT_EQ(report.output_triangles, report.input_triangles);
    EXPECT_EQ(out.vertices, original.vertices);
    EXPECT_EQ(out.triangles, original.triangles);
    fp::TriangleMesh mesh = original;
    EXPECT_THROW(fp::collapseQuadrics(mesh, 1000, 5.0, {}), std::invalid_argument);
    EXPECT_EQ(mesh.vertices, original.vertices);
    EXPECT_EQ(mesh.triangles, original.triangles);
}

TEST(Decimation, AVertexInAsManyTrianglesAsTheCollapseHandlesIsCollapsedAround)
{
    const fp::TriangleMesh original = fp::test::uvSphere(10.0, {0, 0, 0}, 2, int(fp::kMaxCollapseValence));
    const auto target = static_cast<int64_t>(original.triangles.size()) - 20;
    fp::DecimationReport report;
    const fp::TriangleMesh out = fp::decimateMesh(original, {target, 5.0, fp::DecimationMethod::Quadric}, report);
    EXPECT_TRUE(report.target_reached) << report.reason;
    EXPECT_LE(static_cast<int64_t>(out.triangles.size()), target);
    const fp::MeshCheck check = fp::checkMesh(out);
    EXPECT_TRUE(check.printable()) << check.problems();
}

TEST(Decimation, DistanceMeasureSeesAKnownShift)
{
    fp::TriangleMesh shifted = samples()[0].mesh;
    for (auto& v : shifted.vertices) v[0] += 0.1f;
    const double measured = fp::test::hausdorffDistance(samples()[0].mesh, shifted);
    EXPECT_GT(measured, 0.09);  // the measure is not blind: a sphere shifted by 0.1 mm is about 0.1 mm away
    EXPECT_LE(measured, 0.1 + 1e-4);
}

TEST(Decimation, StlSizeArithmetic)
{
    EXPECT_EQ(fp::stlFileBytes(1000), 84 + 50 * 1000);
    EXPECT_EQ(fp::stlTrianglesForBytes(fp::stlFileBytes(1000)), 1000);
    EXPECT_EQ(fp::stlTrianglesForBytes(fp::stlFileBytes(1000) - 1), 999);
    EXPECT_EQ(fp::stlTrianglesForBytes(50), 0);
}

}  // namespace
