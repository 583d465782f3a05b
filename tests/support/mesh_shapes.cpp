#include "support/mesh_shapes.h"

#include <cmath>

namespace fp::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::array<float, 3> at(const std::array<double, 3>& c, double x, double y, double z)
{
    return {static_cast<float>(c[0] + x), static_cast<float>(c[1] + y), static_cast<float>(c[2] + z)};
}

}  // namespace

TriangleMesh uvSphere(double radius, std::array<double, 3> centre, int rings, int segments)
{
    TriangleMesh mesh;
    mesh.vertices.push_back(at(centre, 0, 0, radius));
    for (int i = 1; i < rings; ++i) {
        const double theta = kPi * i / rings;
        for (int j = 0; j < segments; ++j) {
            const double phi = 2.0 * kPi * j / segments;
            mesh.vertices.push_back(at(centre, radius * std::sin(theta) * std::cos(phi),
                                       radius * std::sin(theta) * std::sin(phi), radius * std::cos(theta)));
        }
    }
    mesh.vertices.push_back(at(centre, 0, 0, -radius));
    const auto ring = [&](int i, int j) { return static_cast<uint32_t>(1 + (i - 1) * segments + (j % segments)); };
    const auto bottom = static_cast<uint32_t>(mesh.vertices.size() - 1);
    for (int j = 0; j < segments; ++j) {
        mesh.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
        for (int i = 1; i + 1 < rings; ++i) {
            mesh.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
            mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
        }
        mesh.triangles.push_back({bottom, ring(rings - 1, j + 1), ring(rings - 1, j)});
    }
    return mesh;
}

TriangleMesh uvTorus(double major_radius, double minor_radius, std::array<double, 3> centre, int nu, int nv)
{
    TriangleMesh mesh;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double u = 2.0 * kPi * i / nu;
            const double v = 2.0 * kPi * j / nv;
            const double w = major_radius + minor_radius * std::cos(v);
            mesh.vertices.push_back(at(centre, w * std::cos(u), w * std::sin(u), minor_radius * std::sin(v)));
        }
    const auto index = [&](int i, int j) { return static_cast<uint32_t>((i % nu) * nv + (j % nv)); };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            mesh.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
            mesh.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
        }
    return mesh;
}

TriangleMesh box(std::array<double, 3> lo, std::array<double, 3> hi)
{
    TriangleMesh mesh;
    for (int i = 0; i < 8; ++i)
        mesh.vertices.push_back({static_cast<float>(i & 1 ? hi[0] : lo[0]), static_cast<float>(i & 2 ? hi[1] : lo[1]),
                                 static_cast<float>(i & 4 ? hi[2] : lo[2])});
    // Each face as two triangles, counter-clockwise from outside (vertex bit 0: x, 1: y, 2: z).
    mesh.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                      {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    return mesh;
}

void appendMesh(TriangleMesh& a, const TriangleMesh& b)
{
    const auto offset = static_cast<uint32_t>(a.vertices.size());
    a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (const auto& t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

}  // namespace fp::test
