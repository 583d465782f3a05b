#pragma once
// The solids the phantom scene is drawn with: ellipsoids and round cones, each with an inside test, an
// approximate signed distance (for smooth blending) and a bounding box.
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
    /// Approximate signed distance in mm (exact sign, close to exact near the surface).
    double distance(Vec3 p) const
    {
        const Vec3 d = p - center;
        double k0 = 0, k1 = 0;
        for (int i = 0; i < 3; ++i) {
            const double t = dot(d, axes[i]);
            k0 += (t / radii[i]) * (t / radii[i]);
            k1 += (t / (radii[i] * radii[i])) * (t / (radii[i] * radii[i]));
        }
        if (k1 < 1e-18) return -std::min({radii[0], radii[1], radii[2]});
        k0 = std::sqrt(k0);
        return k0 * (k0 - 1.0) / std::sqrt(k1);
    }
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

/// Smooth union of two signed distances: min(a, b) with a fillet of about k mm where they meet (k = 0: min).
inline double smoothUnion(double a, double b, double k)
{
    if (k <= 0) return std::min(a, b);
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k * 0.25;
}

/// Smooth subtraction of the solid with distance b from the one with distance a.
inline double smoothSubtract(double a, double b, double k) { return -smoothUnion(-a, b, k); }

/// An axis-aligned ellipsoid.
inline Ellipsoid ellipsoid(Vec3 center, double rx, double ry, double rz) { return {center, {rx, ry, rz}}; }

/// A tapered capsule from a (radius ra) to b (radius rb); the radius varies linearly along the segment.
struct RoundCone {
    Vec3 a, b;
    double ra = 1, rb = 1;

    bool contains(Vec3 p) const { return distance(p) <= 0.0; }
    /// Approximate signed distance in mm: to the axis point nearest p, minus the radius there.
    double distance(Vec3 p) const
    {
        const Vec3 ab = b - a;
        const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
        const Vec3 d = p - (a + t * ab);
        return std::sqrt(dot(d, d)) - (ra + t * (rb - ra));
    }
    Box bounds() const
    {
        const double r = std::max(ra, rb);
        return {{std::min(a.x, b.x) - r, std::min(a.y, b.y) - r, std::min(a.z, b.z) - r},
                {std::max(a.x, b.x) + r, std::max(a.y, b.y) + r, std::max(a.z, b.z) + r}};
    }
};

}  // namespace fp::phantom
