#include "mesh_compare.h"

#include <cstring>

#include "core/io/stl.h"
#include "support/test_support.h"

namespace fp::test {

::testing::AssertionResult sameMesh(const TriangleMesh& a, const TriangleMesh& b)
{
    if (a.vertices.size() != b.vertices.size())
        return ::testing::AssertionFailure() << a.vertices.size() << " vertices vs " << b.vertices.size();
    if (a.triangles.size() != b.triangles.size())
        return ::testing::AssertionFailure() << a.triangles.size() << " triangles vs " << b.triangles.size();
    for (size_t i = 0; i < a.vertices.size(); ++i)
        if (std::memcmp(a.vertices[i].data(), b.vertices[i].data(), sizeof a.vertices[i]) != 0)
            return ::testing::AssertionFailure()
                   << "vertex " << i << ": (" << a.vertices[i][0] << ", " << a.vertices[i][1] << ", "
                   << a.vertices[i][2] << ") vs (" << b.vertices[i][0] << ", " << b.vertices[i][1] << ", "
                   << b.vertices[i][2] << ")";
    for (size_t i = 0; i < a.triangles.size(); ++i)
        if (a.triangles[i] != b.triangles[i])
            return ::testing::AssertionFailure()
                   << "triangle " << i << ": (" << a.triangles[i][0] << ", " << a.triangles[i][1] << ", "
                   << a.triangles[i][2] << ") vs (" << b.triangles[i][0] << ", " << b.triangles[i][1] << ", "
                   << b.triangles[i][2] << ")";
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult sameStlBytes(const TriangleMesh& a, const TriangleMesh& b)
{
    TempDir dir;
    writeStl(dir / "a.stl", a, stlHeader("gl test"));
    writeStl(dir / "b.stl", b, stlHeader("gl test"));
    const std::vector<uint8_t> bytes_a = readFile(dir / "a.stl");
    const std::vector<uint8_t> bytes_b = readFile(dir / "b.stl");
    if (bytes_a.size() != bytes_b.size())
        return ::testing::AssertionFailure() << "STL sizes " << bytes_a.size() << " vs " << bytes_b.size();
    for (size_t i = 0; i < bytes_a.size(); ++i)
        if (bytes_a[i] != bytes_b[i]) return ::testing::AssertionFailure() << "STL bytes differ at offset " << i;
    return ::testing::AssertionSuccess();
}

}  // namespace fp::test
