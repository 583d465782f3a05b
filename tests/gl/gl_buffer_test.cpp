#include "gl/gl_buffer.h"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "gl/gl_error.h"
#include "gl_test_context.h"

namespace {

class GlBufferTest : public fp::test::GlTest {};

TEST_F(GlBufferTest, UploadsAndDownloadsBytes)
{
    fp::GlBuffer buffer(gl(), "test buffer");
    buffer.reserve(4096);
    EXPECT_EQ(buffer.capacity(), 4096u);
    std::vector<uint32_t> data(1024);
    std::iota(data.begin(), data.end(), 5u);
    buffer.upload(0, 4096, data.data());
    std::vector<uint32_t> back(10);
    buffer.download(400, 40, back.data());
    EXPECT_EQ(back.front(), 105u);
    EXPECT_EQ(back.back(), 114u);
    buffer.reserve(100);  // never shrinks
    EXPECT_EQ(buffer.capacity(), 4096u);
}

TEST_F(GlBufferTest, MovedBufferKeepsItsName)
{
    fp::GlBuffer a(gl(), "a");
    const unsigned id = a.id();
    fp::GlBuffer b(std::move(a));
    EXPECT_EQ(b.id(), id);
    EXPECT_EQ(a.id(), 0u);
}

TEST_F(GlBufferTest, AllocationTheDriverRefusesThrows)
{
    fp::GlBuffer buffer(gl(), "the huge buffer");
    try {
        buffer.reserve(size_t{1} << 46);  // 64 TiB
        FAIL() << "expected GlError";
    } catch (const fp::GlError& error) {
        EXPECT_NE(std::string(error.what()).find("GL_OUT_OF_MEMORY"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("the huge buffer"), std::string::npos) << error.what();
    }
    EXPECT_EQ(buffer.capacity(), 0u);
    EXPECT_EQ(gl().GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
