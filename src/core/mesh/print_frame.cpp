#include "core/mesh/print_frame.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "core/error.h"
#include "core/parallel_for.h"

namespace fp {
namespace {

using Vec3 = std::array<double, 3>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kBaseToleranceMm = 0.05;

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 rotate(const std::array<double, 9>& r, const Vec3& p)
{
    return {r[0] * p[0] + r[1] * p[1] + r[2] * p[2], r[3] * p[0] + r[4] * p[1] + r[5] * p[2],
            r[6] * p[0] + r[7] * p[1] + r[8] * p[2]};
}

// The rotation taking unit vector n to +z: R = I + V + V^2 / (1 + n.z), V the cross-product matrix of n × z
// (Rodrigues); a half turn about x for n = -z.
std::array<double, 9> rotationToZ(const Vec3& n)
{
    const double c = n[2];
    if (c < -1.0 + 1e-12) return {1, 0, 0, 0, -1, 0, 0, 0, -1};
    const Vec3 v{n[1], -n[0], 0.0};  // n × (0, 0, 1)
    const std::array<double, 9> m{0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0};
    std::array<double, 9> r{1, 0, 0, 0, 1, 0, 0, 0, 1};
    const double f = 1.0 / (1.0 + c);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double square = 0.0;
            for (int k = 0; k < 3; ++k) square += m[i * 3 + k] * m[k * 3 + j];
            r[i * 3 + j] += m[i * 3 + j] + square * f;
        }
    return r;
}

void checkPositive(const std::optional<double>& value, const char* what)
{
    if (value && !(std::isfinite(*value) && *value > 0.0))
        throw Error("", "print size", std::string(what) + " must be a positive number");
}

}  // namespace

Vec3 PrintFrame::apply(const Vec3& p) const
{
    const Vec3 r = rotate(rotation, p);
    return {scale * r[0] + translation[0], scale * r[1] + translation[1], scale * r[2] + translation[2]};
}

Vec3 PrintFrame::unapply(const Vec3& p) const
{
    const Vec3 q{(p[0] - translation[0]) / scale, (p[1] - translation[1]) / scale, (p[2] - translation[2]) / scale};
    const auto& r = rotation;  // orthonormal: the inverse is the transpose
    return {r[0] * q[0] + r[3] * q[1] + r[6] * q[2], r[1] * q[0] + r[4] * q[1] + r[7] * q[2],
            r[2] * q[0] + r[5] * q[1] + r[8] * q[2]};
}

PrintFrame computePrintFrame(const TriangleMesh& mesh, const PrintFrameOptions& options)
{
    checkPositive(options.size_mm, "the size in mm");
    checkPositive(options.scale_percent, "the scale in %");
    if (options.size_mm && options.scale_percent) throw Error("", "print size", "give a size in mm or a scale in %, not both");
    PrintFrame frame;
    if (options.base) {
        Vec3 n = options.base->normal;
        const double length = std::sqrt(dot(n, n));
        if (!(length > 0.0 && std::isfinite(length))) throw Error("", "cut plane", "the normal is zero or not finite");
        for (double& c : n) c /= length;
        frame.rotation = rotationToZ(n);
    }
    // The rotated bounding box, each thread's part merged after: min and max do not depend on the order.
    Vec3 lo{INFINITY, INFINITY, INFINITY};
    Vec3 hi{-INFINITY, -INFINITY, -INFINITY};
    std::mutex merge;
    parallelFor(static_cast<int64_t>(mesh.vertices.size()), [&](int64_t first, int64_t last) {
        Vec3 part_lo{INFINITY, INFINITY, INFINITY};
        Vec3 part_hi{-INFINITY, -INFINITY, -INFINITY};
        for (auto i = static_cast<size_t>(first); i < static_cast<size_t>(last); ++i) {
            const auto& v = mesh.vertices[i];
            const Vec3 r = rotate(frame.rotation, {v[0], v[1], v[2]});
            for (int k = 0; k < 3; ++k) {
                part_lo[k] = std::min(part_lo[k], r[k]);
                part_hi[k] = std::max(part_hi[k], r[k]);
            }
        }
        const std::lock_guard lock(merge);
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], part_lo[k]);
            hi[k] = std::max(hi[k], part_hi[k]);
        }
    });
    if (mesh.vertices.empty()) lo = hi = Vec3{0, 0, 0};
    const double longest = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    if (options.size_mm && longest > 0.0) frame.scale = *options.size_mm / longest;
    if (options.scale_percent) frame.scale = *options.scale_percent / 100.0;
    frame.printer_frame = options.base || options.size_mm || options.scale_percent;
    if (frame.printer_frame) {
        const double base_z = options.base ? rotate(frame.rotation, options.base->point)[2] : lo[2];
        frame.translation = {-frame.scale * 0.5 * (lo[0] + hi[0]), -frame.scale * 0.5 * (lo[1] + hi[1]),
                             -frame.scale * base_z};
    }
    for (int k = 0; k < 3; ++k) frame.size_mm[k] = frame.scale * (hi[k] - lo[k]);
    return frame;
}

void applyPrintFrame(TriangleMesh& mesh, const PrintFrame& frame)
{
    if (!frame.printer_frame) return;
    parallelFor(static_cast<int64_t>(mesh.vertices.size()), [&](int64_t first, int64_t last) {
        for (auto i = static_cast<size_t>(first); i < static_cast<size_t>(last); ++i) {
            auto& v = mesh.vertices[i];
            const Vec3 p = frame.apply({v[0], v[1], v[2]});
            v = {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(std::max(0.0, p[2]))};
        }
    });
}

OverhangReport measureOverhang(const TriangleMesh& mesh, double overhang_angle_deg)
{
    OverhangReport report;
    const double limit = -std::sin(overhang_angle_deg * kPi / 180.0);
    Vec3 weighted{0, 0, 0};
    for (const auto& t : mesh.triangles) {
        const auto& a = mesh.vertices[t[0]];
        const auto& b = mesh.vertices[t[1]];
        const auto& c = mesh.vertices[t[2]];
        if (std::max({a[2], b[2], c[2]}) <= kBaseToleranceMm) continue;
        const Vec3 u{double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
        const Vec3 w{double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
        const Vec3 n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
        const double twice = std::sqrt(dot(n, n));
        if (!(twice > 0.0) || n[2] / twice >= limit) continue;
        const double area = 0.5 * twice;
        report.area_mm2 += area;
        ++report.triangles;
        for (int k = 0; k < 3; ++k) weighted[k] += area * (double(a[k]) + b[k] + c[k]) / 3.0;
    }
    if (report.area_mm2 > 0.0)
        for (int k = 0; k < 3; ++k) report.centroid_mm[k] = weighted[k] / report.area_mm2;
    return report;
}

}  // namespace fp
