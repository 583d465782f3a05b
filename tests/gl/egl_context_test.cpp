#include "gl/egl_context.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <system_error>

#include "core/mesh/marching_tetrahedra.h"
#include "gl/gpu_marching_tetrahedra.h"
#include "mesh_compare.h"
#include "support/mask_shapes.h"

namespace {

// The EGL path that scripts/gpu_bench.sh and --backend gpu use on GPU machines, checked here on whatever EGL
// offers (Mesa's llvmpipe through the device or surfaceless platform on a machine without a GPU).
TEST(EglContext, GivesACoreContextThatRunsTheExtractor)
{
    std::string why_not;
    auto context = fp::EglContext::create(fp::EglContext::Renderer::Any, &why_not);
    ASSERT_TRUE(context) << "no OpenGL 4.3 core context through EGL: " << why_not;
    std::printf("EGL: %s\n", context->description().c_str());
    const fp::GlFunctions gl = fp::GlFunctions::load(fp::EglContext::loader());
    const fp::BinaryMask mask = fp::test::sphereMask(17, 6.0);
    fp::GpuMarchingTetrahedra gpu(gl);
    EXPECT_TRUE(fp::test::sameMesh(gpu.extract(mask), fp::extractMarchingTetrahedra(mask)));
}

// Issue 9: without a DRM render node, Mesa's surfaceless platform can only be software, so --backend auto says so
// without initialising it (which loads the driver and libLLVM, about 0.1 s).
TEST(EglContext, HardwareOnlySkipsSurfacelessWithoutARenderNode)
{
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator("/dev/dri", ec))
        if (entry.path().filename().string().rfind("renderD", 0) == 0)
            GTEST_SKIP() << "this machine has a render node (" << entry.path() << "): surfaceless may be hardware";
    std::string why_not;
    auto context = fp::EglContext::create(fp::EglContext::Renderer::HardwareOnly, &why_not);
    EXPECT_FALSE(context) << "a hardware context without a render node: " << context->description();
    if (why_not.find("EGL surfaceless") != std::string::npos) {
        EXPECT_NE(why_not.find("EGL surfaceless: no DRM render node"), std::string::npos) << why_not;
    }
}

}  // namespace
