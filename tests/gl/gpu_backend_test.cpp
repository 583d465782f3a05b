#include "gl/gpu_backend.h"

#include <gtest/gtest.h>

#include "core/mesh/marching_tetrahedra.h"
#include "gl/gl_error.h"
#include "gl/gl_functions.h"
#include "gl_test_context.h"
#include "mesh_compare.h"
#include "support/mask_shapes.h"

namespace {

using fp::test::sameMesh;

TEST(GpuBackend, ParsesTheThreeNames)
{
    fp::Backend backend = fp::Backend::Cpu;
    EXPECT_TRUE(fp::parseBackend("auto", backend));
    EXPECT_EQ(backend, fp::Backend::Auto);
    EXPECT_TRUE(fp::parseBackend("gpu", backend));
    EXPECT_EQ(backend, fp::Backend::Gpu);
    EXPECT_TRUE(fp::parseBackend("cpu", backend));
    EXPECT_EQ(backend, fp::Backend::Cpu);
    EXPECT_FALSE(fp::parseBackend("GPU", backend));
    EXPECT_FALSE(fp::parseBackend("", backend));
    EXPECT_STREQ(fp::backendName(fp::Backend::Auto), "auto");
}

TEST(GpuBackend, GlFailureFallsBackToTheCpuWithTheReason)
{
    const fp::BinaryMask mask = fp::test::sphereMask(9, 3.0);
    std::string notice;
    const fp::SurfaceExtractor extract = fp::withCpuFallback(
        [](const fp::BinaryMask&, const fp::Progress&) -> fp::TriangleMesh {
            throw fp::GlError("emit_rows.comp", "compute shader failed to compile:\n0:1(1): error: oops");
        },
        [&](const std::string& line) { notice = line; });
    EXPECT_TRUE(sameMesh(extract(mask, {}), fp::extractMarchingTetrahedra(mask)));
    EXPECT_NE(notice.find("emit_rows.comp: compute shader failed to compile"), std::string::npos) << notice;
    EXPECT_NE(notice.find("used the CPU reference"), std::string::npos) << notice;
}

TEST(GpuBackend, OutOfMemoryFallsBackAndCancelPassesThrough)
{
    const fp::BinaryMask mask = fp::test::sphereMask(7, 2.0);
    int notices = 0;
    const fp::SurfaceExtractor oom = fp::withCpuFallback(
        [](const fp::BinaryMask&, const fp::Progress&) -> fp::TriangleMesh { throw std::bad_alloc(); },
        [&](const std::string&) { ++notices; });
    EXPECT_FALSE(oom(mask, {}).empty());
    EXPECT_EQ(notices, 1);
    const fp::SurfaceExtractor cancelled = fp::withCpuFallback(
        [](const fp::BinaryMask&, const fp::Progress&) -> fp::TriangleMesh { throw fp::CancelledError(); }, {});
    EXPECT_THROW(cancelled(mask, {}), fp::CancelledError);
}

TEST(GpuBackend, CpuBackendGivesNoExtractor)
{
    std::string notice = "stale";
    EXPECT_FALSE(fp::makeGpuExtractor(fp::Backend::Cpu, &notice).has_value());
    EXPECT_TRUE(notice.empty());
}

class GpuBackendTest : public fp::test::GlTest {};

TEST_F(GpuBackendTest, GpuBackendMatchesTheCpuReference)
{
    std::string notice;
    std::string fallback;
    const auto gpu = fp::makeGpuExtractor(fp::Backend::Gpu, &notice, [&](const std::string& line) { fallback = line; });
    ASSERT_TRUE(gpu.has_value()) << notice;
    EXPECT_EQ(gpu->name.rfind("gpu (", 0), 0u) << gpu->name;
    std::printf("--backend gpu: %s\n", gpu->name.c_str());
    const fp::BinaryMask mask = fp::test::torusMask(24, 7.0, 3.0);
    EXPECT_TRUE(sameMesh(gpu->extract(mask, {}), fp::extractMarchingTetrahedra(mask)));
    EXPECT_TRUE(fallback.empty()) << fallback;
}

TEST_F(GpuBackendTest, AutoUsesOnlyHardwareRenderers)
{
    std::string notice;
    const auto chosen = fp::makeGpuExtractor(fp::Backend::Auto, &notice);
    if (chosen.has_value()) {
        EXPECT_FALSE(fp::isSoftwareRenderer(chosen->name)) << chosen->name;
    } else {
        EXPECT_NE(notice.find("using the CPU reference"), std::string::npos) << notice;
        EXPECT_EQ(notice.find('\n'), std::string::npos) << "the notice is one line: " << notice;
    }
    std::printf("--backend auto: %s\n", chosen ? chosen->name.c_str() : notice.c_str());
}

}  // namespace
