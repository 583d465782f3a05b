#include "core/mesh/decimation.h"

#include <meshoptimizer.h>

#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/mesh_check.h"
#include "core/mesh/quadric_collapse.h"
#include "core/mesh/vec3.h"

namespace fp {
namespace {

constexpr Stage kStage = Stage::Decimate;
// meshoptimizer's error is a quadric estimate, not a distance bound: measured up to ~1.03× the target on a
// torus, so it is asked for half the bound.
constexpr double kMeshoptimizerMargin = 0.5;

// Drops vertices no triangle uses, keeping the order of the rest.
TriangleMesh compact(const LargeVector<std::array<float, 3>>& vertices, const std::vector<unsigned int>& indices)
{
    TriangleMesh out;
    std::vector<uint32_t> remap(vertices.size(), UINT32_MAX);
    for (const unsigned int v : indices) remap[v] = 0;
    for (size_t v = 0; v < vertices.size(); ++v) {
        if (remap[v] == UINT32_MAX) continue;
        remap[v] = static_cast<uint32_t>(out.vertices.size());
        out.vertices.push_back(vertices[v]);
    }
    out.triangles.resize(indices.size() / 3);
    for (size_t t = 0; t < out.triangles.size(); ++t)
        for (size_t k = 0; k < 3; ++k) out.triangles[t][k] = remap[indices[3 * t + k]];
    return out;
}

Vec3 toVec(const std::array<float, 3>& p) { return {p[0], p[1], p[2]}; }

// True when every triangle faces the same way as the original surface at each of its corners (meshoptimizer
// keeps vertex positions, so the original area-weighted vertex normal is the surface normal there).
bool facesAgreeWithOriginal(const TriangleMesh& original, const std::vector<unsigned int>& indices)
{
    std::vector<Vec3> normals(original.vertices.size(), Vec3{0, 0, 0});
    for (const auto& t : original.triangles) {
        const Vec3 n = cross(sub(toVec(original.vertices[t[1]]), toVec(original.vertices[t[0]])),
                             sub(toVec(original.vertices[t[2]]), toVec(original.vertices[t[0]])));
        for (const uint32_t v : t)
            for (int k = 0; k < 3; ++k) normals[v][k] += n[k];
    }
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const Vec3 p0 = toVec(original.vertices[indices[t]]);
        const Vec3 n = cross(sub(toVec(original.vertices[indices[t + 1]]), p0), sub(toVec(original.vertices[indices[t + 2]]), p0));
        for (size_t k = 0; k < 3; ++k)
            if (!(dot(n, normals[indices[t + k]]) > 0.0)) return false;
    }
    return true;
}

TriangleMesh decimateWithMeshoptimizer(const TriangleMesh& mesh, const DecimationOptions& options,
                                       DecimationReport& report, const Progress& progress)
{
    progress.report(kStage, 0.0);
    std::vector<unsigned int> indices(mesh.triangles.size() * 3);
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
        for (size_t k = 0; k < 3; ++k) indices[3 * t + k] = mesh.triangles[t][k];
    const float* positions = mesh.vertices.front().data();
    const float scale = meshopt_simplifyScale(positions, mesh.vertices.size(), sizeof(mesh.vertices[0]));
    std::vector<unsigned int> simplified(indices.size());
    float relative_error = 0.0f;
    const size_t count = meshopt_simplify(simplified.data(), indices.data(), indices.size(), positions,
                                          mesh.vertices.size(), sizeof(mesh.vertices[0]),
                                          static_cast<size_t>(options.target_triangles) * 3,
                                          static_cast<float>(kMeshoptimizerMargin * options.max_error / scale), 0, &relative_error);
    simplified.resize(count);
    progress.report(kStage, 0.8);
    TriangleMesh out = compact(mesh.vertices, simplified);
    report.error_estimate = static_cast<double>(relative_error) * scale;
    const MeshCheck check = checkMesh(out);
    std::string problem;
    if (!check.printable()) problem = check.problems();
    else if (!facesAgreeWithOriginal(mesh, simplified)) problem = "a triangle turned against the original surface";
    progress.report(kStage, 1.0);
    if (!problem.empty()) {
        report.output_triangles = report.input_triangles;
        report.error_estimate = 0.0;
        report.reason = "meshoptimizer's result failed the safety check (" + problem + "); the mesh was kept as it was";
        return mesh;
    }
    report.output_triangles = static_cast<int64_t>(out.triangles.size());
    report.check = check;
    return out;
}

}  // namespace

const char* decimationMethodName(DecimationMethod method)
{
    return method == DecimationMethod::Quadric ? "quadric" : "meshoptimizer";
}

TriangleMesh decimateMesh(TriangleMesh mesh, const DecimationOptions& options, DecimationReport& report,
                          const Progress& progress, VertexRings rings)
{
    assert(options.target_triangles >= 4 && options.max_error > 0.0);
    report = {};
    report.input_triangles = static_cast<int64_t>(mesh.triangles.size());
    report.output_triangles = report.input_triangles;
    if (report.input_triangles <= options.target_triangles) {
        report.target_reached = true;
        return mesh;
    }
    TriangleMesh out;
    if (options.method == DecimationMethod::Meshoptimizer) {
        out = decimateWithMeshoptimizer(mesh, options, report, progress);
    } else {
        // The collapses work on `mesh` itself; the collapser is gone before the check: the check's memory takes
        // its place.
        QuadricCollapse collapse;
        try {
            collapse = collapseQuadrics(mesh, options.target_triangles, options.max_error, progress, std::move(rings));
        } catch (const std::invalid_argument&) {  // a vertex in more triangles than it handles; mesh unchanged
            report.reason = "a vertex is in more than " + std::to_string(kMaxCollapseValence) +
                            " triangles, more than the edge collapse handles; the mesh was kept as it was";
            return mesh;
        }
        out = std::move(collapse.mesh);
        report.output_triangles = static_cast<int64_t>(out.triangles.size());
        report.partitions = collapse.partitions;
        report.error_estimate = collapse.worst_error;
        progress.report(kStage, 1.0);
        // The invariants keep the mesh printable; this guard keeps a bug from ever costing the user the print.
        const MeshCheck check = checkMesh(out);
        if (!check.printable()) {
            report.output_triangles = report.input_triangles;
            report.error_estimate = 0.0;
            report.reason = "decimation broke the mesh (" + check.problems() + "); the mesh was kept as it was";
            restoreCollapsedInput(mesh, collapse);
            return mesh;
        }
        report.check = check;
    }
    report.target_reached = report.output_triangles <= options.target_triangles;
    if (!report.target_reached && report.reason.empty()) {
        char bound[32];
        std::snprintf(bound, sizeof bound, "%.3g", options.max_error);
        report.reason = std::string("the error bound of ") + bound + " stops simplification at " +
                        std::to_string(report.output_triangles) + " triangles";
    }
    return out;
}

}  // namespace fp
