#include "gl/shader_program.h"

#include <gtest/gtest.h>

#include "gl/gl_error.h"
#include "gl_test_context.h"

namespace {

class ShaderProgramTest : public fp::test::GlTest {};

TEST_F(ShaderProgramTest, CompilesAValidComputeShader)
{
    const fp::ShaderProgram program(gl(), "fill.comp",
                                    "#version 430 core\nlayout(local_size_x = 1) in;\n"
                                    "layout(std430, binding = 0) buffer B { uint b[]; };\nvoid main() { b[0] = 7u; }\n");
    EXPECT_NE(program.id(), 0u);
}

TEST_F(ShaderProgramTest, SyntaxErrorThrowsWithTheDriverInfoLog)
{
    try {
        const fp::ShaderProgram program(gl(), "broken.comp",
                                        "#version 430 core\nlayout(local_size_x = 1) in;\nvoid main() { uint x = ; }\n");
        FAIL() << "expected GlError";
    } catch (const fp::GlError& error) {
        const std::string text = error.what();
        EXPECT_EQ(error.field(), "broken.comp");
        EXPECT_NE(text.find("broken.comp: compute shader failed to compile"), std::string::npos) << text;
        // Mesa's log names the line: "0:3(23): error: syntax error, unexpected ';'".
        EXPECT_NE(text.find("0:3("), std::string::npos) << text;
        EXPECT_NE(text.find("syntax error"), std::string::npos) << text;
    }
}

TEST_F(ShaderProgramTest, LinkErrorThrowsWithTheDriverInfoLog)
{
    // A compute shader without a local size compiles but does not link.
    try {
        const fp::ShaderProgram program(gl(), "no_size.comp", "#version 430 core\nvoid main() {}\n");
        FAIL() << "expected GlError";
    } catch (const fp::GlError& error) {
        const std::string text = error.what();
        EXPECT_NE(text.find("no_size.comp: compute program failed to"), std::string::npos) << text;
        EXPECT_NE(text.find("local"), std::string::npos) << text;
    }
}

}  // namespace
