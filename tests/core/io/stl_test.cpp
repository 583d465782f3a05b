#include "core/io/stl.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <cmath>
#include <cstring>
#include <atomic>
#include <filesystem>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/parallel_for.h"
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

// Binary STL as the format defines it, one facet at a time: normal, three vertices, zero attribute.
std::vector<uint8_t> referenceStl(const fp::TriangleMesh& mesh, const std::string& header)
{
    std::vector<uint8_t> bytes(header.begin(), header.end());
    bytes.resize(80, ' ');
    auto put32 = [&](uint32_t value) {
        for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<uint8_t>(value >> (8 * i)));
    };
    auto putFloat = [&](float value) {
        uint32_t bits = 0;
        value = value == 0.0f ? 0.0f : value;
        std::memcpy(&bits, &value, 4);
        put32(bits);
    };
    put32(static_cast<uint32_t>(mesh.triangles.size()));
    for (const auto& t : mesh.triangles) {
        const auto& p = mesh.vertices[t[0]];
        const auto& q = mesh.vertices[t[1]];
        const auto& r = mesh.vertices[t[2]];
        const double u[3] = {double(q[0]) - p[0], double(q[1]) - p[1], double(q[2]) - p[2]};
        const double w[3] = {double(r[0]) - p[0], double(r[1]) - p[1], double(r[2]) - p[2]};
        const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
        const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int a = 0; a < 3; ++a) putFloat(length == 0.0 ? 0.0f : float(n[a] / length));
        for (uint32_t v : t)
            for (int a = 0; a < 3; ++a) putFloat(mesh.vertices[v][a]);
        bytes.push_back(0);
        bytes.push_back(0);
    }
    return bytes;
}

// A mesh of several write groups, with a signed zero and a degenerate facet.
fp::TriangleMesh largeMesh()
{
    fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::sphereMask(90, 40.0));
    mesh.vertices[0][1] = -0.0f;
    mesh.triangles[5] = {mesh.triangles[5][0], mesh.triangles[5][0], mesh.triangles[5][1]};
    return mesh;
}

// Groups of facets are written in place by whichever thread serialised them.
TEST(Stl, LargeMeshIsWrittenExactlyAsTheFormatDefinesOnAnyThreadCount)
{
    fp::test::TempDir dir;
    const fp::TriangleMesh mesh = largeMesh();
    ASSERT_GT(mesh.triangles.size(), 2u * 65536u);
    const auto reference = referenceStl(mesh, fp::stlHeader("big"));
    for (const int threads : {1, 2, 3}) {
        fp::setThreadLimit(threads);
        fp::writeStl(dir / "a.stl", mesh, fp::stlHeader("big"));
        fp::setThreadLimit(0);
        EXPECT_TRUE(fp::test::readFile(dir / "a.stl") == reference) << threads << " threads";
    }
}

TEST(Stl, AWriteThatFailsOnAnyThreadIsAnOutputErrorNamingTheFileAndLeavesNothing)
{
    fp::test::TempDir dir;
    const fp::TriangleMesh mesh = largeMesh();
    ASSERT_GT(mesh.triangles.size(), 2u * 65536u);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{84 + 50 * 65536 + 1000, 84 + 50 * 65536 + 1000};  // the second group's write fails
        ::setrlimit(RLIMIT_FSIZE, &limit);
        fp::setThreadLimit(2);
        try {
            fp::writeStl(dir / "a.stl", mesh, fp::stlHeader(""));
        } catch (const fp::OutputError& error) {
            ::_exit(std::string(error.what()).find("a.stl") != std::string::npos ? 42 : 1);
        } catch (...) {
            ::_exit(2);
        }
        ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << status;
    EXPECT_EQ(WEXITSTATUS(status), 42);
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// The calling thread reports how many groups are written, from 0 to 1; a cancel stops every thread before its next
// group, and the file is not left. (The cancel is asked for in the first report: a later one could come only after
// the other thread had written every group, for the calling thread reports only the groups it writes itself.)
TEST(Stl, WritingReportsProgressAndHonoursCancellation)
{
    fp::test::TempDir dir;
    const fp::TriangleMesh mesh = largeMesh();
    std::vector<double> fractions;
    const fp::Progress reporting{[&](std::string_view stage, double fraction) {
        EXPECT_EQ(stage, "write");
        fractions.push_back(fraction);
    }};
    fp::writeStl(dir / "a.stl", mesh, fp::stlHeader(""), reporting);
    ASSERT_GE(fractions.size(), 2u);
    EXPECT_EQ(fractions.front(), 0.0);
    EXPECT_EQ(fractions.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    std::filesystem::remove(dir / "a.stl");

    std::atomic<bool> cancel{false};
    fractions.clear();
    const fp::Progress cancelling{[&](std::string_view, double fraction) {
                                      fractions.push_back(fraction);
                                      cancel = true;
                                  },
                                  &cancel};
    EXPECT_THROW(fp::writeStl(dir / "a.stl", mesh, fp::stlHeader(""), cancelling), fp::CancelledError);
    EXPECT_EQ(fractions, std::vector<double>{0.0});  // none after the cancel
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(Stl, MatchesMeshOnlyForTheFileOfThatMesh)
{
    fp::test::TempDir dir;
    const fp::TriangleMesh mesh = largeMesh();
    fp::writeStl(dir / "a.stl", mesh, fp::stlHeader(""));
    EXPECT_TRUE(fp::stlMatchesMesh(dir / "a.stl", mesh));
    auto bytes = fp::test::readFile(dir / "a.stl");
    const size_t last_coordinate = bytes.size() - 2 - 4;
    bytes[last_coordinate] ^= 1;  // one bit of the last facet's last coordinate
    fp::test::writeFile(dir / "b.stl", bytes);
    EXPECT_FALSE(fp::stlMatchesMesh(dir / "b.stl", mesh));
    bytes[last_coordinate] ^= 1;
    bytes[84] ^= 1;  // a normal: not compared
    fp::test::writeFile(dir / "c.stl", bytes);
    EXPECT_TRUE(fp::stlMatchesMesh(dir / "c.stl", mesh));
    bytes.resize(bytes.size() - 50);
    fp::test::writeFile(dir / "d.stl", bytes);
    EXPECT_FALSE(fp::stlMatchesMesh(dir / "d.stl", mesh));
    EXPECT_FALSE(fp::stlMatchesMesh(dir / "missing.stl", mesh));
    fp::TriangleMesh other = mesh;
    std::swap(other.triangles[100], other.triangles[150000]);
    EXPECT_FALSE(fp::stlMatchesMesh(dir / "a.stl", other));
}

TEST(Stl, VerifyingReportsProgressAndHonoursCancellation)
{
    fp::test::TempDir dir;
    const fp::TriangleMesh mesh = largeMesh();
    fp::writeStl(dir / "a.stl", mesh, fp::stlHeader(""));
    std::atomic<bool> cancel{false};
    int reports = 0;
    const fp::Progress progress{[&](std::string_view stage, double) {
                                    EXPECT_EQ(stage, "verify");
                                    if (++reports == 2) cancel = true;
                                },
                                &cancel};
    EXPECT_THROW(fp::stlMatchesMesh(dir / "a.stl", mesh, progress), fp::CancelledError);
    EXPECT_EQ(reports, 2);
}

}  // namespace
