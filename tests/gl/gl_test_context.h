#pragma once
// The headless OSMesa context the GL tests share. No silent skip: a test fails when no GL 4.3 core context
// can be made, so CI without one goes red instead of green.
#include <gtest/gtest.h>

#include "gl/gl_functions.h"
#include "gl/gpu_marching_tetrahedra.h"

namespace fp::test {

/// A fixture whose SetUp makes the shared OSMesa context current and fails the test when there is none.
class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    /// The function table of the shared context. Precondition: SetUp succeeded.
    const GlFunctions& gl() const;
    /// An extractor with default options, built once (compiling the shaders on llvmpipe takes a while).
    GpuMarchingTetrahedra& extractor() const;
};

}  // namespace fp::test
