#pragma once
// The indexed triangle mesh every extractor (CPU reference, compute shader) produces and every later stage
// (smoothing, checks, STL) consumes.
#include <array>
#include <cstdint>
#include <vector>

namespace fp {

/// Welded triangle mesh: each vertex shared by all its triangles; triangles wound counter-clockwise seen from
/// outside (right-hand normal points out of the solid). Coordinates in millimetres.
struct TriangleMesh {
    std::vector<std::array<float, 3>> vertices;
    std::vector<std::array<uint32_t, 3>> triangles;

    bool empty() const { return triangles.empty(); }
};

}  // namespace fp
