#include "gl/gpu_backend.h"

#include <gtest/gtest.h>

#include "core/io/volume_reader.h"
#include "core/mesh/marching_tetrahedra.h"
#include "core/pipeline.h"
#include "gl/gl_functions.h"
#include "gl_test_context.h"
#include "mesh_compare.h"
#include "support/mask_shapes.h"
#include "support/test_support.h"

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
    fp::SurfaceReport report;
    EXPECT_TRUE(sameMesh(gpu->extract(mask, {}, report), fp::extractMarchingTetrahedra(mask)));
    EXPECT_TRUE(fallback.empty()) << fallback;
    EXPECT_EQ(report.extractor, "gpu");
    EXPECT_FALSE(report.renderer.empty());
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

// Issue 9: the compute shader gives the very STL bytes the CPU reference gives, through the whole pipeline.
TEST_F(GpuBackendTest, PipelineWritesTheSameStlBytesOnTheGpuAndTheCpu)
{
    const fp::Volume volume = fp::readVolume(fp::test::sourceDir() / "data" / "sample-fetus.mha");
    std::string notice;
    const auto gpu = fp::makeGpuExtractor(fp::Backend::Gpu, &notice);
    ASSERT_TRUE(gpu.has_value()) << notice;
    fp::PipelineOptions options;
    options.threshold = 60;
    const fp::PrintMesh on_gpu = fp::buildPrintMesh(volume, options, {}, gpu->extract);
    ASSERT_EQ(on_gpu.surface.extractor, "gpu") << on_gpu.surface.fallback_reason;
    const fp::PrintMesh on_cpu = fp::buildPrintMesh(volume, options);
    EXPECT_EQ(on_cpu.surface.extractor, "cpu");
    fp::test::TempDir dir;
    fp::exportPrintableStl(dir / "gpu.stl", on_gpu.mesh, "determinism");
    fp::exportPrintableStl(dir / "cpu.stl", on_cpu.mesh, "determinism");
    const std::vector<uint8_t> gpu_bytes = fp::test::readFile(dir / "gpu.stl");
    ASSERT_GT(gpu_bytes.size(), 84u);
    EXPECT_TRUE(gpu_bytes == fp::test::readFile(dir / "cpu.stl"));
}

}  // namespace
