#include "gl/egl_context.h"

#include <gtest/gtest.h>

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

}  // namespace
