#include "core/io/data_file.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include "core/error.h"
#include "core/parallel_for.h"
#include "support/compression.h"
#include "support/test_support.h"

namespace {

using fp::test::gzipBytes;

std::string asString(const fp::LargeVector<uint8_t>& bytes) { return std::string(bytes.begin(), bytes.end()); }

using fp::test::inputErrorField;

TEST(DataFile, ReadsAtOffsetAfterLineAndByteSkips)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "d.raw", "line one\nline two\nXXabcdef");
    fp::DataFile data;
    data.path = dir / "d.raw";
    data.field = "data file";
    data.offset = 5;
    data.line_skip = 2;
    data.byte_skip = 2;
    EXPECT_EQ(asString(fp::readDataFile(data, 4, {})), "abcd");
}

TEST(DataFile, ReadsTheLastBytesForOffsetMinusOne)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "d.raw", "header junk1234");
    fp::DataFile data;
    data.path = dir / "d.raw";
    data.offset = -1;
    EXPECT_EQ(asString(fp::readDataFile(data, 4, {})), "1234");
    data.field = "HeaderSize";
    EXPECT_EQ(inputErrorField([&] { fp::readDataFile(data, 100, {}); }), "HeaderSize");
}

TEST(DataFile, RefusesShortMissingAndNonRegularFiles)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "d.raw", "12345");
    fp::DataFile data;
    data.path = dir / "d.raw";
    data.field = "ElementDataFile";
    try {
        fp::readDataFile(data, 6, {});
        FAIL() << "no error";
    } catch (const fp::InputError& e) {
        EXPECT_EQ(e.field(), "ElementDataFile");
        EXPECT_NE(std::string(e.what()).find("expected 6 bytes"), std::string::npos) << e.what();
    }
    data.line_skip = 3;
    EXPECT_EQ(inputErrorField([&] { fp::readDataFile(data, 1, {}); }), "ElementDataFile");
    data.line_skip = 0;
    data.path = dir / "missing.raw";
    EXPECT_EQ(inputErrorField([&] { fp::readDataFile(data, 1, {}); }), "ElementDataFile");
    data.path = dir.path();
    EXPECT_EQ(inputErrorField([&] { fp::readDataFile(data, 1, {}); }), "ElementDataFile");
    data.path = "/dev/zero";
    EXPECT_EQ(inputErrorField([&] { fp::readDataFile(data, 1, {}); }), "ElementDataFile");
}

TEST(DataFile, DecompressesGzipWithDecodedSkip)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "d.gz", "HEAD" + gzipBytes("skipme-payload"));
    fp::DataFile data;
    data.path = dir / "d.gz";
    data.field = "data file";
    data.offset = 4;
    data.encoding = fp::DataEncoding::Gzip;
    data.byte_skip = 7;
    EXPECT_EQ(asString(fp::readDataFile(data, 7, {})), "payload");
    EXPECT_EQ(inputErrorField([&] { fp::readDataFile(data, 8, {}); }), "data file");
    EXPECT_EQ(inputErrorField([&] { fp::readDataFile(data, 6, {}); }), "data file");
    data.offset = 100;
    EXPECT_EQ(inputErrorField([&] { fp::readDataFile(data, 7, {}); }), "data file");
}

TEST(DataFile, ReportsProgressInTheFirstHalf)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "d.raw", std::string(1000, 'a'));
    fp::DataFile data;
    data.path = dir / "d.raw";
    double last = -1.0;
    fp::Progress progress;
    progress.on_progress = [&](std::string_view, double f) {
        EXPECT_GE(f, last);
        EXPECT_LE(f, 0.5);
        last = f;
    };
    fp::readDataFile(data, 1000, progress);
    EXPECT_DOUBLE_EQ(last, 0.5);
}

// A raw read of several pieces is split over the cores (each thread preads the next piece into the buffer as it
// finishes one): every byte lands where it belongs, after the header, for any thread count.
TEST(DataFile, ARawReadOfManyPiecesHoldsEveryByteInPlace)
{
    fp::test::TempDir dir;
    constexpr size_t kHeader = 37;
    constexpr size_t kBytes = (size_t{9} << 20) + 123;  // five 2 MiB pieces, the last one short
    std::vector<uint8_t> file(kHeader + kBytes);
    for (size_t i = 0; i < file.size(); ++i) file[i] = static_cast<uint8_t>((i * 7 + i / 4096) & 0xFF);
    fp::test::writeFile(dir / "big.raw", file);
    fp::DataFile data;
    data.path = dir / "big.raw";
    data.offset = static_cast<int64_t>(kHeader);
    for (const int threads : {1, 2, 3}) {
        fp::setThreadLimit(threads);
        const fp::LargeVector<uint8_t> bytes = fp::readDataFile(data, kBytes, {});
        ASSERT_EQ(bytes.size(), kBytes);
        size_t wrong = 0;
        for (size_t i = 0; i < kBytes; ++i) wrong += bytes[i] != file[kHeader + i] ? 1 : 0;
        EXPECT_EQ(wrong, 0u) << threads << " threads";
    }
    fp::setThreadLimit(0);
    EXPECT_EQ(inputErrorField([&] { fp::readDataFile(data, kBytes + 1, {}); }), "");  // one byte more than there is
}

}  // namespace
