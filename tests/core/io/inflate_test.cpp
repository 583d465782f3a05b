#include "core/io/inflate.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <sstream>
#include <string>

#include "core/error.h"
#include "support/test_support.h"

namespace {

using fp::CompressedFormat;

std::string deflateBytes(const std::string& data, CompressedFormat format)
{
    z_stream z{};
    const int window_bits = format == CompressedFormat::Gzip ? 15 + 16 : 15;
    EXPECT_EQ(deflateInit2(&z, 6, Z_DEFLATED, window_bits, 8, Z_DEFAULT_STRATEGY), Z_OK);
    std::string out(deflateBound(&z, data.size()) + 64, '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    z.avail_in = static_cast<uInt>(data.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

std::string sampleData(size_t size)
{
    std::string data(size, '\0');
    for (size_t i = 0; i < size; ++i) data[i] = static_cast<char>((i * 7 + i / 13) & 0xff);
    return data;
}

std::vector<uint8_t> inflateString(const std::string& compressed, size_t expected, CompressedFormat format,
                                   uint64_t limit = UINT64_MAX)
{
    std::istringstream in(compressed);
    return fp::inflateExactly(in, limit, expected, format, "test.gz", "data", {});
}

std::string asString(const std::vector<uint8_t>& bytes) { return std::string(bytes.begin(), bytes.end()); }

using fp::test::inputErrorField;

TEST(Inflate, RoundTripsZlibAndGzip)
{
    const std::string data = sampleData(100000);
    EXPECT_EQ(asString(inflateString(deflateBytes(data, CompressedFormat::Zlib), data.size(), CompressedFormat::Zlib)), data);
    EXPECT_EQ(asString(inflateString(deflateBytes(data, CompressedFormat::Gzip), data.size(), CompressedFormat::Gzip)), data);
}

TEST(Inflate, ReadsConcatenatedGzipMembers)
{
    const std::string a = sampleData(3000);
    const std::string b = "second member";
    const std::string both = deflateBytes(a, CompressedFormat::Gzip) + deflateBytes(b, CompressedFormat::Gzip);
    EXPECT_EQ(asString(inflateString(both, a.size() + b.size(), CompressedFormat::Gzip)), a + b);
}

TEST(Inflate, RefusesShortStream)
{
    const std::string compressed = deflateBytes(sampleData(1000), CompressedFormat::Zlib);
    EXPECT_EQ(inputErrorField([&] { inflateString(compressed, 1001, CompressedFormat::Zlib); }), "data");
}

TEST(Inflate, RefusesStreamLongerThanClaimed)
{
    // A 10 MB stream of zeros compresses to ~10 kB; claiming 100 bytes must stop after 100, not inflate it all.
    const std::string bomb = deflateBytes(std::string(10'000'000, '\0'), CompressedFormat::Gzip);
    EXPECT_EQ(inputErrorField([&] { inflateString(bomb, 100, CompressedFormat::Gzip); }), "data");
}

TEST(Inflate, RefusesCorruptStream)
{
    std::string compressed = deflateBytes(sampleData(5000), CompressedFormat::Zlib);
    compressed[compressed.size() / 2] = static_cast<char>(compressed[compressed.size() / 2] ^ 0x55);
    compressed[compressed.size() / 2 + 1] = static_cast<char>(compressed[compressed.size() / 2 + 1] ^ 0xAA);
    EXPECT_EQ(inputErrorField([&] { inflateString(compressed, 5000, CompressedFormat::Zlib); }), "data");
    EXPECT_EQ(inputErrorField([&] { inflateString("not compressed at all", 5, CompressedFormat::Gzip); }), "data");
    EXPECT_EQ(inputErrorField([&] { inflateString("", 5, CompressedFormat::Zlib); }), "data");
}

TEST(Inflate, RefusesEveryTruncation)
{
    const std::string data = sampleData(2000);
    for (const auto format : {CompressedFormat::Zlib, CompressedFormat::Gzip}) {
        const std::string compressed = deflateBytes(data, format);
        for (size_t length = 0; length < compressed.size(); ++length) {
            EXPECT_EQ(inputErrorField([&] { inflateString(compressed.substr(0, length), data.size(), format); }), "data")
                << "length " << length;
        }
    }
}

TEST(Inflate, StopsAtInputLimit)
{
    const std::string data = sampleData(2000);
    const std::string compressed = deflateBytes(data, CompressedFormat::Zlib) + "trailing bytes";
    EXPECT_EQ(asString(inflateString(compressed, data.size(), CompressedFormat::Zlib, compressed.size() - 14)), data);
    EXPECT_EQ(inputErrorField([&] { inflateString(compressed, data.size(), CompressedFormat::Zlib, 10); }), "data");
}

TEST(Inflate, InflaterReadsSkipsAndFinishes)
{
    const std::string data = sampleData(50000);
    std::istringstream in(deflateBytes(data, CompressedFormat::Gzip));
    fp::Inflater inflater(in, UINT64_MAX, CompressedFormat::Gzip, "x.nii.gz", "gzip");
    uint8_t head[10];
    inflater.read(head, sizeof head);
    EXPECT_EQ(std::string(head, head + 10), data.substr(0, 10));
    inflater.skip(30000);
    std::vector<uint8_t> rest(data.size() - 30010);
    inflater.read(rest.data(), rest.size());
    EXPECT_EQ(asString(rest), data.substr(30010));
    EXPECT_EQ(inflater.produced(), data.size());
    EXPECT_NO_THROW(inflater.finish());
}

TEST(Inflate, FinishRefusesExtraOutput)
{
    std::istringstream in(deflateBytes(sampleData(100), CompressedFormat::Zlib));
    fp::Inflater inflater(in, UINT64_MAX, CompressedFormat::Zlib, "x.mha", "ElementDataFile");
    uint8_t head[99];
    inflater.read(head, sizeof head);
    try {
        inflater.finish();
        FAIL() << "no error";
    } catch (const fp::InputError& e) {
        EXPECT_EQ(e.field(), "ElementDataFile");
        EXPECT_NE(std::string(e.what()).find("more than"), std::string::npos) << e.what();
    }
}

}  // namespace
