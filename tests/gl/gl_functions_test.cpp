#include "gl/gl_functions.h"

#include <gtest/gtest.h>

#include <cstring>

#include "gl/gl_error.h"
#include "gl/osmesa_context.h"
#include "gl_test_context.h"

namespace {

class GlFunctionsTest : public fp::test::GlTest {};

TEST_F(GlFunctionsTest, LoadsEveryEntryPointFromTheInjectedLoader)
{
    int asked = 0;
    const fp::GlLoader real = fp::OsMesaContext::loader();
    const fp::GlFunctions loaded = fp::GlFunctions::load([&](const char* name) {
        ++asked;
        return real(name);
    });
    EXPECT_GT(asked, 30);
    EXPECT_NE(loaded.DispatchCompute, nullptr);
    EXPECT_FALSE(loaded.renderer().empty());
    EXPECT_NE(loaded.version().find("4."), std::string::npos);
}

TEST_F(GlFunctionsTest, MissingEntryPointsAreNamed)
{
    const fp::GlLoader real = fp::OsMesaContext::loader();
    try {
        fp::GlFunctions::load([&](const char* name) -> void* {
            return std::strcmp(name, "glDispatchCompute") == 0 || std::strcmp(name, "glMemoryBarrier") == 0
                       ? nullptr
                       : real(name);
        });
        FAIL() << "expected GlError";
    } catch (const fp::GlError& error) {
        EXPECT_NE(std::string(error.what()).find("lacks glDispatchCompute, glMemoryBarrier"), std::string::npos)
            << error.what();
    }
}

TEST(GlFunctions, TellsSoftwareRenderersFromHardware)
{
    EXPECT_TRUE(fp::isSoftwareRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
    EXPECT_TRUE(fp::isSoftwareRenderer("softpipe"));
    EXPECT_TRUE(fp::isSoftwareRenderer("Mesa X11 swrast"));
    EXPECT_FALSE(fp::isSoftwareRenderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
    EXPECT_FALSE(fp::isSoftwareRenderer("AMD Radeon RX 6600 (navi23, LLVM 15.0.6, DRM 3.49, 6.1.0)"));
    EXPECT_FALSE(fp::isSoftwareRenderer("Mesa Intel(R) UHD Graphics 620 (KBL GT2)"));
}

}  // namespace
