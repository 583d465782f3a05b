#include "core/io/threemf_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/mesh/marching_tetrahedra.h"
#include "core/mesh/mesh_check.h"
#include "core/pipeline.h"
#include "support/mask_shapes.h"
#include "support/test_support.h"

namespace {

const fp::TriangleMesh& torus()
{
    static const fp::TriangleMesh mesh = [] {
        fp::TriangleMesh m = fp::extractMarchingTetrahedra(fp::test::torusMask(24, 7.0, 3.0));
        for (auto& v : m.vertices) v = {v[0] * 0.37f - 3.0f, v[1] * 0.37f, v[2] * 0.37f + 1e-3f};
        return m;
    }();
    return mesh;
}

void writeTo(const std::filesystem::path& path, const fp::TriangleMesh& mesh, const std::string& name)
{
    fp::AtomicFile file(path);
    fp::writeThreemf(file, mesh, name);
    file.commit();
}

TEST(ThreemfWriter, RoundTripKeepsEveryVertexBitForBitWithUnitAndName)
{
    fp::test::TempDir dir;
    const std::string name = "Baby <A&B> \"1\" 'x'";
    writeTo(dir / "baby.3mf", torus(), name);
    const std::vector<uint8_t> bytes = fp::test::readFile(dir / "baby.3mf");
    ASSERT_GE(bytes.size(), 4u);
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), std::string("PK\x03\x04", 4));  // a zip package
    const fp::ThreemfModel model = fp::readThreemf(dir / "baby.3mf");
    EXPECT_EQ(model.unit, "millimeter");
    EXPECT_EQ(model.name, name);
    EXPECT_EQ(model.mesh.vertices, torus().vertices);
    EXPECT_EQ(model.mesh.triangles, torus().triangles);
    EXPECT_TRUE(fp::checkMesh(model.mesh).printable());
}

TEST(ThreemfWriter, BytesAreDeterministic)
{
    fp::test::TempDir dir;
    writeTo(dir / "a.3mf", torus(), "a");
    writeTo(dir / "b.3mf", torus(), "a");
    EXPECT_EQ(fp::test::readFile(dir / "a.3mf"), fp::test::readFile(dir / "b.3mf"));
}

TEST(ThreemfWriter, ExportRefusesAnOpenMeshAndLeavesNothingBehind)
{
    fp::test::TempDir dir;
    fp::TriangleMesh open = torus();
    open.triangles.pop_back();
    EXPECT_THROW(fp::exportPrintable3mf(dir / "open.3mf", open, "open"), fp::MeshCheckError);
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
    // An existing file is untouched by a refused export.
    fp::test::writeFile(dir / "keep.3mf", std::string_view("old"));
    EXPECT_THROW(fp::exportPrintable3mf(dir / "keep.3mf", open, "open"), fp::MeshCheckError);
    EXPECT_EQ(fp::test::readFile(dir / "keep.3mf").size(), 3u);
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()), 1);
}

TEST(ThreemfWriter, ExportWritesAVerifiedFile)
{
    fp::test::TempDir dir;
    const fp::MeshCheck check = fp::exportPrintable3mf(dir / "ok.3mf", torus(), "torus").check;
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(check.triangle_count, static_cast<int64_t>(torus().triangles.size()));
    EXPECT_EQ(fp::readThreemf(dir / "ok.3mf").name, "torus");
}

TEST(ThreemfWriter, MissingFolderIsAnOutputError)
{
    fp::test::TempDir dir;
    EXPECT_THROW(fp::exportPrintable3mf(dir / "no" / "x.3mf", torus(), "x"), fp::OutputError);
}

TEST(ThreemfWriter, ReaderRefusesWhatIsNotA3mf)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "text.3mf", std::string_view("not a zip at all"));
    EXPECT_EQ(fp::test::inputErrorField([&] { fp::readThreemf(dir / "text.3mf"); }), "3mf");
    EXPECT_EQ(fp::test::inputErrorField([&] { fp::readThreemf(dir / "absent.3mf"); }), "3mf");
}

TEST(ThreemfWriter, ReaderRefusesTruncatedAndCorruptedPackages)
{
    fp::test::TempDir dir;
    writeTo(dir / "good.3mf", torus(), "t");
    const std::vector<uint8_t> bytes = fp::test::readFile(dir / "good.3mf");
    for (size_t length = 0; length < bytes.size(); length += bytes.size() / 23 + 1) {
        fp::test::writeFile(dir / "cut.3mf", std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<long>(length)));
        EXPECT_EQ(fp::test::inputErrorField([&] { fp::readThreemf(dir / "cut.3mf"); }), "3mf") << length << " bytes";
    }
    std::vector<uint8_t> flipped = bytes;
    flipped[flipped.size() / 2] ^= 0x5A;  // inside the compressed model part
    fp::test::writeFile(dir / "bad.3mf", flipped);
    EXPECT_NE(fp::test::inputErrorField([&] { fp::readThreemf(dir / "bad.3mf"); }), "<no error>");
}

}  // namespace
