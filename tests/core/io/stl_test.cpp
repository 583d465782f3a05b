#include "core/io/stl.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/mesh/marching_tetrahedra.h"
#include "core/mesh/mesh_check.h"
#include "support/mask_shapes.h"
#include "support/test_support.h"

namespace {

fp::TriangleMesh sampleMesh() { return fp::extractMarchingTetrahedra(fp::test::sphereMask(10, 3.5)); }

TEST(Stl, WritesFiftyBytesPerTriangleAfterTheHeader)
{
    fp::test::TempDir dir;
    const auto mesh = sampleMesh();
    fp::writeStl(dir / "a.stl", mesh, fp::stlHeader("test"));
    EXPECT_EQ(std::filesystem::file_size(dir / "a.stl"), 84 + 50 * mesh.triangles.size());
    const auto bytes = fp::test::readFile(dir / "a.stl");
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 10), "FetalPrint");
}

TEST(Stl, RoundTripKeepsEveryCoordinateBitExact)
{
    fp::test::TempDir dir;
    const auto mesh = sampleMesh();
    fp::writeStl(dir / "a.stl", mesh, fp::stlHeader(""));
    std::string header;
    const fp::TriangleMesh back = fp::readStl(dir / "a.stl", &header);
    ASSERT_EQ(back.triangles.size(), mesh.triangles.size());
    for (size_t f = 0; f < mesh.triangles.size(); ++f)
        for (int v = 0; v < 3; ++v) EXPECT_EQ(back.vertices[back.triangles[f][v]], mesh.vertices[mesh.triangles[f][v]]);
    const fp::TriangleMesh welded = fp::weldByPosition(back);
    EXPECT_EQ(welded.vertices.size(), mesh.vertices.size());
    EXPECT_TRUE(fp::checkMesh(welded).printable());
    EXPECT_EQ(header.size(), 80u);
}

TEST(Stl, FacetNormalsAreUnitAndOutward)
{
    fp::test::TempDir dir;
    fp::writeStl(dir / "a.stl", sampleMesh(), fp::stlHeader(""));
    const auto bytes = fp::test::readFile(dir / "a.stl");
    float n[3], p[3];
    std::memcpy(n, &bytes[84], 12);
    std::memcpy(p, &bytes[96], 12);
    EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-5);
    const float c = 4.5f;  // sphere centre
    EXPECT_GT(n[0] * (p[0] - c) + n[1] * (p[1] - c) + n[2] * (p[2] - c), 0.0f);
}

TEST(Stl, NegativeZeroIsWrittenAsPositiveZero)
{
    fp::test::TempDir dir;
    fp::TriangleMesh mesh;
    mesh.vertices = {{-0.0f, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.triangles = {{0, 1, 2}};
    fp::writeStl(dir / "z.stl", mesh, fp::stlHeader(""));
    const auto back = fp::readStl(dir / "z.stl");
    EXPECT_FALSE(std::signbit(back.vertices[0][0]));
}

TEST(Stl, MissingFolderIsAnOutputErrorAndLeavesNothing)
{
    fp::test::TempDir dir;
    EXPECT_THROW(fp::writeStl(dir / "missing" / "a.stl", sampleMesh(), ""), fp::OutputError);
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(Stl, CancelledWriteLeavesExistingFileUntouchedAndNoTemporary)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "a.stl", std::string_view("previous good file"));
    std::atomic<bool> cancel{true};
    EXPECT_THROW(fp::writeStl(dir / "a.stl", sampleMesh(), "", fp::Progress{{}, &cancel}), fp::CancelledError);
    const auto bytes = fp::test::readFile(dir / "a.stl");
    EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "previous good file");
    int files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++files;
    EXPECT_EQ(files, 1);
}

TEST(Stl, ReaderRejectsTruncatedFiles)
{
    fp::test::TempDir dir;
    fp::writeStl(dir / "a.stl", sampleMesh(), "");
    const auto bytes = fp::test::readFile(dir / "a.stl");
    for (size_t length : {size_t{0}, size_t{50}, size_t{83}, size_t{84}, bytes.size() - 1}) {
        fp::test::writeFile(dir / "t.stl", std::vector<uint8_t>(bytes.begin(), bytes.begin() + length));
        EXPECT_THROW(fp::readStl(dir / "t.stl"), fp::InputError) << length << " bytes";
    }
}

}  // namespace
