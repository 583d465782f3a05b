#include "gl/extractor_policy.h"

#include <gtest/gtest.h>

#include <new>

#include "core/mesh/marching_tetrahedra.h"
#include "gl/gl_error.h"
#include "mesh_compare.h"
#include "support/mask_shapes.h"

namespace {

using fp::test::sameMesh;

TEST(ExtractorPolicy, GlFailureFallsBackToTheCpuWithTheReason)
{
    const fp::BinaryMask mask = fp::test::sphereMask(9, 3.0);
    std::string notice;
    const fp::SurfaceExtractor extract = fp::withCpuFallback(
        [](const fp::BinaryMask&, const fp::Progress&, fp::SurfaceReport& report) -> std::optional<fp::TriangleMesh> {
            report.renderer = "test renderer";
            throw fp::GlError("emit_rows.comp", "compute shader failed to compile:\n0:1(1): error: oops");
        },
        [&](const std::string& line) { notice = line; });
    fp::SurfaceReport report;
    EXPECT_TRUE(sameMesh(extract(mask, {}, report), fp::extractMarchingTetrahedra(mask)));
    EXPECT_NE(notice.find("emit_rows.comp: compute shader failed to compile"), std::string::npos) << notice;
    EXPECT_NE(notice.find("used the CPU reference"), std::string::npos) << notice;
    EXPECT_EQ(report.extractor, "cpu") << "a CPU fallback must not be reported as the GPU";
    EXPECT_NE(report.fallback_reason.find("emit_rows.comp"), std::string::npos) << report.fallback_reason;
    EXPECT_EQ(report.renderer, "test renderer");
}

TEST(ExtractorPolicy, OutOfMemoryFallsBackAndCancelPassesThrough)
{
    const fp::BinaryMask mask = fp::test::sphereMask(7, 2.0);
    int notices = 0;
    const fp::SurfaceExtractor oom = fp::withCpuFallback(
        [](const fp::BinaryMask&, const fp::Progress&, fp::SurfaceReport&) -> std::optional<fp::TriangleMesh> {
            throw std::bad_alloc();
        },
        [&](const std::string&) { ++notices; });
    fp::SurfaceReport report;
    EXPECT_FALSE(oom(mask, {}, report).empty());
    EXPECT_EQ(notices, 1);
    EXPECT_EQ(report.extractor, "cpu");
    EXPECT_FALSE(report.fallback_reason.empty());
    const fp::SurfaceExtractor cancelled = fp::withCpuFallback(
        [](const fp::BinaryMask&, const fp::Progress&, fp::SurfaceReport&) -> std::optional<fp::TriangleMesh> {
            throw fp::CancelledError();
        });
    EXPECT_THROW(cancelled(mask, {}, report), fp::CancelledError);
}

TEST(ExtractorPolicy, SkippedAttemptRunsTheCpuWithoutANotice)
{
    const fp::BinaryMask mask = fp::test::sphereMask(7, 2.0);
    int notices = 0;
    const fp::SurfaceExtractor skip = fp::withCpuFallback(
        [](const fp::BinaryMask&, const fp::Progress&, fp::SurfaceReport& report) -> std::optional<fp::TriangleMesh> {
            report.skip_reason = "software renderer";
            return std::nullopt;
        },
        [&](const std::string&) { ++notices; });
    fp::SurfaceReport report;
    EXPECT_TRUE(sameMesh(skip(mask, {}, report), fp::extractMarchingTetrahedra(mask)));
    EXPECT_EQ(notices, 0);
    EXPECT_EQ(report.extractor, "cpu");
    EXPECT_EQ(report.skip_reason, "software renderer");
    EXPECT_TRUE(report.fallback_reason.empty());
}

TEST(ExtractorPolicy, SuccessfulAttemptIsReportedAsTheGpu)
{
    const fp::BinaryMask mask = fp::test::sphereMask(7, 2.0);
    const fp::SurfaceExtractor gpu = fp::withCpuFallback(
        [](const fp::BinaryMask& m, const fp::Progress& p, fp::SurfaceReport&) -> std::optional<fp::TriangleMesh> {
            return fp::extractMarchingTetrahedra(m, p);
        });
    fp::SurfaceReport report;
    EXPECT_FALSE(gpu(mask, {}, report).empty());
    EXPECT_EQ(report.extractor, "gpu");
}

}  // namespace
