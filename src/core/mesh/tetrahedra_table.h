#pragma once
// The one home of the marching-tetrahedra tables, read by the CPU reference (marching_tetrahedra.cpp) and
// turned into GLSL at build time for the compute shader (src/gl/generate_tet_tables.cpp).
//
// Cube corner c sits at (c & 1, (c >> 1) & 1, (c >> 2) & 1). The cube is split into six tetrahedra that all
// share the main diagonal 0–7 (one per monotone path 0 → 7 along the axes), so neighbouring cubes split their
// shared faces the same way. Every tetrahedron edge joins a corner p to a corner p | t with p & t == 0; it is
// *owned* by the cube whose corner 0 is p, as that cube's edge of type t (1..7). Each cube therefore owns the
// seven edges leaving its minimum corner, which welds vertices without hashing: a vertex is (owner cube, type).
#include <array>
#include <cstdint>

namespace fp::tet {

inline constexpr int kTetrahedronCount = 6;
inline constexpr int kEdgeTypeCount = 7;  ///< edge types 1..7 (a bit per axis the edge advances along)

/// Corners of each tetrahedron, in the order of the monotone path from corner 0 to corner 7.
inline constexpr std::array<std::array<uint8_t, 4>, kTetrahedronCount> kTetCorners{{
    {0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7},
}};

/// A vertex on a cube edge, encoded as owner corner p (0..7) times 8 plus edge type t (1..7).
constexpr uint8_t encodeEdge(uint8_t p, uint8_t t) { return static_cast<uint8_t>(p * 8 + t); }
constexpr uint8_t edgeCorner(uint8_t code) { return code / 8; }
constexpr uint8_t edgeType(uint8_t code) { return code % 8; }

/// Up to two triangles for one tetrahedron case; vertices as encoded edges, wound so the right-hand normal
/// points from inside corners to outside corners.
struct TetCase {
    uint8_t triangle_count = 0;
    std::array<std::array<uint8_t, 3>, 2> triangles{};
};

namespace detail {

constexpr std::array<int, 3> cornerPosition(uint8_t c) { return {c & 1, (c >> 1) & 1, (c >> 2) & 1}; }

constexpr uint8_t edgeBetween(uint8_t a, uint8_t b)
{
    return encodeEdge(static_cast<uint8_t>(a & b), static_cast<uint8_t>(a ^ b));
}

// Twice the edge midpoint, in integer cube coordinates.
constexpr std::array<int, 3> doubledMidpoint(uint8_t code)
{
    const auto p = cornerPosition(edgeCorner(code));
    const auto q = cornerPosition(static_cast<uint8_t>(edgeCorner(code) | edgeType(code)));
    return {p[0] + q[0], p[1] + q[1], p[2] + q[2]};
}

constexpr std::array<uint8_t, 3> orient(std::array<uint8_t, 3> tri, std::array<int, 3> outward)
{
    const auto a = doubledMidpoint(tri[0]);
    const auto b = doubledMidpoint(tri[1]);
    const auto c = doubledMidpoint(tri[2]);
    const int u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const int v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const int n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const int dot = n[0] * outward[0] + n[1] * outward[1] + n[2] * outward[2];
    if (dot == 0) throw "degenerate orientation in tetrahedra table";  // unreachable: fails compilation
    if (dot < 0) return {tri[0], tri[2], tri[1]};
    return tri;
}

constexpr TetCase makeCase(const std::array<uint8_t, 4>& corners, int inside_bits)
{
    uint8_t in[4]{};
    uint8_t out[4]{};
    int n_in = 0;
    int n_out = 0;
    std::array<int, 3> sum_in{0, 0, 0};
    std::array<int, 3> sum_out{0, 0, 0};
    for (int i = 0; i < 4; ++i) {
        const auto p = cornerPosition(corners[i]);
        if ((inside_bits >> i) & 1) {
            in[n_in++] = corners[i];
            for (int a = 0; a < 3; ++a) sum_in[a] += p[a];
        } else {
            out[n_out++] = corners[i];
            for (int a = 0; a < 3; ++a) sum_out[a] += p[a];
        }
    }
    TetCase result;
    if (n_in == 0 || n_out == 0) return result;
    std::array<int, 3> outward{};
    for (int a = 0; a < 3; ++a) outward[a] = n_in * sum_out[a] - n_out * sum_in[a];
    if (n_in == 1 || n_out == 1) {
        const uint8_t apex = n_in == 1 ? in[0] : out[0];
        const uint8_t* others = n_in == 1 ? out : in;
        result.triangle_count = 1;
        result.triangles[0] = orient({edgeBetween(apex, others[0]), edgeBetween(apex, others[1]),
                                      edgeBetween(apex, others[2])},
                                     outward);
        return result;
    }
    // Two inside, two outside: the crossed edges form a quad in + cyclic order; split on a fixed diagonal.
    const uint8_t q0 = edgeBetween(in[0], out[0]);
    const uint8_t q1 = edgeBetween(in[0], out[1]);
    const uint8_t q2 = edgeBetween(in[1], out[1]);
    const uint8_t q3 = edgeBetween(in[1], out[0]);
    result.triangle_count = 2;
    result.triangles[0] = orient({q0, q1, q2}, outward);
    result.triangles[1] = orient({q0, q2, q3}, outward);
    return result;
}

constexpr std::array<std::array<TetCase, 16>, kTetrahedronCount> makeCaseTable()
{
    std::array<std::array<TetCase, 16>, kTetrahedronCount> table{};
    for (int t = 0; t < kTetrahedronCount; ++t)
        for (int m = 0; m < 16; ++m) table[t][m] = makeCase(kTetCorners[t], m);
    return table;
}

}  // namespace detail

/// kCases[tet][case]: case bit i is set when corner kTetCorners[tet][i] is inside the mask.
inline constexpr std::array<std::array<TetCase, 16>, kTetrahedronCount> kCases = detail::makeCaseTable();

}  // namespace fp::tet
