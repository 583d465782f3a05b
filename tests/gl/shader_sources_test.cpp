#include "gl/shader_sources.h"

#include <gtest/gtest.h>

#include <string>

namespace {

TEST(ShaderSources, EmbedsEveryPassWithIncludesExpanded)
{
    for (const char* name : {"classify_rows.comp", "scan_blocks.comp", "scan_add_block_sums.comp", "emit_rows.comp"}) {
        const std::string source(fp::embeddedShader(name));
        SCOPED_TRACE(name);
        EXPECT_EQ(source.rfind("#version 430 core\n", 0), 0u);
        EXPECT_EQ(source.find("#include"), std::string::npos);
    }
}

TEST(ShaderSources, TablesAreGeneratedFromTheCoreTable)
{
    const std::string source(fp::embeddedShader("emit_rows.comp"));
    EXPECT_NE(source.find("Generated from src/core/mesh/tetrahedra_table.h"), std::string::npos);
    EXPECT_NE(source.find("const uint kCubeTriangleCount[256]"), std::string::npos);
    EXPECT_NE(source.find("const uint kTetCorners[24] = uint[24](\n    0u, 1u, 3u, 7u, 0u, 1u, 5u, 7u,"),
              std::string::npos);
}

}  // namespace
