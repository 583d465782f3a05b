#pragma once
// Exact comparison of two meshes for the GPU-vs-CPU tests: the same vertex floats (bit for bit), the same
// triangles, in the same order, and the same STL bytes.
#include <gtest/gtest.h>

#include "core/mesh/triangle_mesh.h"

namespace fp::test {

/// Success when a and b have bit-identical vertices and identical triangles in the same order; else the
/// first difference.
::testing::AssertionResult sameMesh(const TriangleMesh& a, const TriangleMesh& b);

/// Success when fp::writeStl writes the same bytes for a and b (into a temporary folder).
::testing::AssertionResult sameStlBytes(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace fp::test
