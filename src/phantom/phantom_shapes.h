#pragma once
// The solids the phantom scene is drawn with: ellipsoids and round cones, each with its bounding box.
#include <algorithm>
#include <array>
#include <cmath>

namespace fp::phantom {

struct Vec3 {
    double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline Vec3 normalized(Vec3 a) { return (1.0 / std::sqrt(dot(a, a))) * a; }

struct Box {
    Vec3 lo, hi;
};

/// Solid ellipsoid: sum over i of (dot(p - center, axis[i]) / radii[i])² <= 1, axes orthonormal.
struct Ellipsoid {
    Vec3 center;
    std::array<double, 3> radii{1, 1, 1};
    std::array<Vec3, 3> axes{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};

    /// Inside value: < 1 inside, 1 on the surface.
    double level(Vec3 p) const
    {
        const Vec3 d = p - center;
        double sum = 0;
        for (int i = 0; i < 3; ++i) {
            const double t = dot(d, axes[i]) / radii[i];
            sum += t * t;
        }
        return sum;
    }
    bool contains(Vec3 p) const { return level(p) <= 1.0; }
    Box bounds() const
    {
        // Half-extent along world axis w: sqrt(sum_i (radii_i * axes_i[w])²).
        const auto half = [&](double Vec3::*w) {
            double sum = 0;
            for (int i = 0; i < 3; ++i) sum += (radii[i] * (axes[i].*w)) * (radii[i] * (axes[i].*w));
            return std::sqrt(sum);
        };
        const Vec3 h{half(&Vec3::x), half(&Vec3::y), half(&Vec3::z)};
        return {center - h, center + h};
    }
};

/// An axis-aligned ellipsoid.
inline Ellipsoid ellipsoid(Vec3 center, double rx, double ry, double rz) { return {center, {rx, ry, rz}}; }

/// An ellipsoid whose first axis points along `along` (radius r_along) and whose second lies in the plane
/// of `along` and `toward` (radius r_toward); the third radius is r_third.
inline Ellipsoid orientedEllipsoid(Vec3 center, Vec3 along, Vec3 toward, double r_along, double r_toward,
                                   double r_third)
{
    const Vec3 a = normalized(along);
    const Vec3 c = normalized(cross(a, toward));
    const Vec3 b = cross(c, a);
    return {center, {r_along, r_toward, r_third}, {a, b, c}};
}

/// A tapered capsule from a (radius ra) to b (radius rb); the radius varies linearly along the segment.
struct RoundCone {
    Vec3 a, b;
    double ra = 1, rb = 1;

    bool contains(Vec3 p) const
    {
        const Vec3 ab = b - a;
        const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
        const Vec3 d = p - (a + t * ab);
        const double r = ra + t * (rb - ra);
        return dot(d, d) <= r * r;
    }
    Box bounds() const
    {
        const double r = std::max(ra, rb);
        return {{std::min(a.x, b.x) - r, std::min(a.y, b.y) - r, std::min(a.z, b.z) - r},
                {std::max(a.x, b.x) + r, std::max(a.y, b.y) + r, std::max(a.z, b.z) + r}};
    }
};

}  // namespace fp::phantom
