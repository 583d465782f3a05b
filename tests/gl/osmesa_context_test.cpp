#include "gl/osmesa_context.h"

#include <gtest/gtest.h>

#include "gl_test_context.h"

namespace {

class OsMesaContextTest : public fp::test::GlTest {};

TEST_F(OsMesaContextTest, GivesACoreContextOfAtLeast43)
{
    GLint major = 0;
    GLint minor = 0;
    gl().GetIntegerv(GL_MAJOR_VERSION, &major);
    gl().GetIntegerv(GL_MINOR_VERSION, &minor);
    EXPECT_GE(major * 10 + minor, 43);
    GLint profile = 0;
    gl().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    std::printf("OSMesa renderer: %s, %s\n", gl().renderer().c_str(), gl().version().c_str());
}

TEST_F(OsMesaContextTest, SecondContextCanBeMadeAndDescribesItself)
{
    {
        fp::OsMesaContext second;
        EXPECT_NE(second.description().find("OpenGL 4."), std::string::npos) << second.description();
    }
    // GlTest::SetUp makes the shared context current again for the next test.
}

}  // namespace
