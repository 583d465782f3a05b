#include "core/io/metaimage_reader.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <tuple>

#include "core/error.h"
#include "support/test_support.h"

namespace {

using Fields = std::vector<std::pair<std::string, std::string>>;

// A 3 x 2 x 2 uint8 volume: voxel i (x fastest) holds 10 * i.
Fields baseFields()
{
    return {{"ObjectType", "Image"},   {"NDims", "3"},      {"DimSize", "3 2 2"},         {"ElementSpacing", "0.5 1 2"},
            {"Offset", "1 2 3"},       {"ElementType", "MET_UCHAR"}, {"ElementDataFile", "LOCAL"}};
}

std::string basePayload()
{
    std::string data;
    for (int i = 0; i < 12; ++i) data += static_cast<char>(10 * i);
    return data;
}

// Replaces a field, or adds it just before ElementDataFile.
Fields with(Fields fields, const std::string& key, const std::string& value)
{
    for (auto& [k, v] : fields) {
        if (k == key) {
            v = value;
            return fields;
        }
    }
    fields.insert(fields.end() - 1, {key, value});
    return fields;
}

Fields without(Fields fields, const std::string& key)
{
    std::erase_if(fields, [&](const auto& field) { return field.first == key; });
    return fields;
}

std::string headerText(const Fields& fields)
{
    std::string text;
    for (const auto& [key, value] : fields) text += key + " = " + value + "\n";
    return text;
}

std::string zlibBytes(const std::string& data)
{
    uLongf size = compressBound(data.size());
    std::string out(size, '\0');
    EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(data.data()),
                        data.size(), 6),
              Z_OK);
    out.resize(size);
    return out;
}

std::string bigEndian16(std::initializer_list<int> values)
{
    std::string out;
    for (const int v : values) {
        out += static_cast<char>((v >> 8) & 0xff);
        out += static_cast<char>(v & 0xff);
    }
    return out;
}

void expectInputError(const std::filesystem::path& path, const std::string& field, const std::string& text,
                      const fp::ReadOptions& options = {})
{
    try {
        fp::readMetaImage(path, options);
        ADD_FAILURE() << "no error reading " << path;
    } catch (const fp::InputError& e) {
        EXPECT_EQ(e.field(), field) << e.what();
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}

class MetaImageReader : public ::testing::Test {
protected:
    fp::test::TempDir dir;

    std::filesystem::path writeMha(const Fields& fields, const std::string& payload, const char* name = "v.mha")
    {
        fp::test::writeFile(dir / name, headerText(fields) + payload);
        return dir / name;
    }
};

TEST_F(MetaImageReader, ReadsLocalUint8WithGeometry)
{
    const fp::Volume volume = fp::readMetaImage(writeMha(baseFields(), basePayload()));
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{3, 2, 2}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{0.5, 1, 2}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{1, 2, 3}));
    EXPECT_EQ(volume.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
    EXPECT_TRUE(volume.mapping.identity());
    for (int64_t z = 0; z < 2; ++z)
        for (int64_t y = 0; y < 2; ++y)
            for (int64_t x = 0; x < 3; ++x) EXPECT_EQ(volume.at(x, y, z), 10 * (x + 3 * y + 6 * z));
}

TEST_F(MetaImageReader, ReadsCrlfHeaderAndCaseInsensitiveKeys)
{
    std::string text;
    for (const auto& [key, value] : with(baseFields(), "elementtype", "MET_UCHAR")) text += key + " = " + value + "\r\n";
    fp::test::writeFile(dir / "crlf.mha", text + basePayload());
    EXPECT_EQ(fp::readMetaImage(dir / "crlf.mha").at(2, 1, 1), 110);
}

TEST_F(MetaImageReader, ReadsDetachedDataRelativeToTheHeader)
{
    std::filesystem::create_directories(dir / "sub");
    fp::test::writeFile(dir / "sub" / "v.raw", basePayload());
    fp::test::writeFile(dir / "v.mhd", headerText(with(baseFields(), "ElementDataFile", "sub/v.raw")));
    EXPECT_EQ(fp::readMetaImage(dir / "v.mhd").at(1, 1, 1), 100);
}

TEST_F(MetaImageReader, ReadsBigEndianInt16)
{
    Fields fields = with(with(baseFields(), "ElementType", "MET_SHORT"), "BinaryDataByteOrderMSB", "True");
    fields = with(fields, "DimSize", "2 1 2");
    const fp::Volume volume = fp::readMetaImage(writeMha(fields, bigEndian16({-100, 0, 300, 100})));
    EXPECT_EQ(volume.mapping.source_type, "int16 big endian");
    EXPECT_DOUBLE_EQ(volume.mapping.offset, -100.0);
    EXPECT_EQ(volume.voxels, (std::vector<uint8_t>{0, 64, 255, 128}));
    fields = with(without(fields, "BinaryDataByteOrderMSB"), "ElementByteOrderMSB", "True");
    EXPECT_EQ(fp::readMetaImage(writeMha(fields, bigEndian16({-100, 0, 300, 100}))).voxels,
              (std::vector<uint8_t>{0, 64, 255, 128}));
}

TEST_F(MetaImageReader, ReadsEveryElementType)
{
    const std::pair<const char*, std::string> cases[] = {
        {"MET_CHAR", std::string("\xF6\x00\x0A\x00", 4)},  // -10 0 10 0
        {"MET_USHORT", std::string("\x00\x00\x02\x00\x04\x00\x02\x00", 8)},
        {"MET_UINT", std::string("\x00\x00\x00\x00\x02\x00\x00\x00\x04\x00\x00\x00\x02\x00\x00\x00", 16)},
        {"MET_INT", std::string("\xFE\xFF\xFF\xFF\x00\x00\x00\x00\x02\x00\x00\x00\x00\x00\x00\x00", 16)},
        {"MET_FLOAT", std::string("\x00\x00\x00\x00\x00\x00\x00\x3F\x00\x00\x80\x3F\x00\x00\x00\x3F", 16)},
        {"MET_DOUBLE", std::string("\0\0\0\0\0\0\0\0\0\0\0\0\0\0\xE0\x3F\0\0\0\0\0\0\xF0\x3F\0\0\0\0\0\0\xE0\x3F", 32)},
    };
    for (const auto& [type, payload] : cases) {
        const Fields fields = with(with(baseFields(), "ElementType", type), "DimSize", "2 2 1");
        const fp::Volume volume = fp::readMetaImage(writeMha(fields, payload));
        EXPECT_EQ(volume.voxels, (std::vector<uint8_t>{0, 128, 255, 128})) << type;
    }
}

TEST_F(MetaImageReader, ReadsZlibWithAndWithoutCompressedDataSize)
{
    const std::string compressed = zlibBytes(basePayload());
    Fields fields = with(baseFields(), "CompressedData", "True");
    EXPECT_EQ(fp::readMetaImage(writeMha(fields, compressed)).at(2, 1, 1), 110);
    fields = with(fields, "CompressedDataSize", std::to_string(compressed.size()));
    EXPECT_EQ(fp::readMetaImage(writeMha(fields, compressed + "trailing")).at(2, 1, 1), 110);
    fp::test::writeFile(dir / "v.zraw", compressed);
    EXPECT_EQ(fp::readMetaImage(writeMha(with(fields, "ElementDataFile", "v.zraw"), "", "v.mhd")).at(1, 0, 0), 10);
}

TEST_F(MetaImageReader, RefusesCorruptOrMislabelledCompressedData)
{
    Fields fields = with(baseFields(), "CompressedData", "True");
    expectInputError(writeMha(fields, basePayload()), "ElementDataFile", "corrupt");
    const std::string compressed = zlibBytes(basePayload());
    expectInputError(writeMha(with(fields, "CompressedDataSize", "5"), compressed), "ElementDataFile", "truncated");
    expectInputError(writeMha(with(fields, "DimSize", "3 2 3"), compressed), "ElementDataFile", "needed");
    expectInputError(writeMha(with(fields, "DimSize", "3 2 1"), compressed), "ElementDataFile", "more than");
}

TEST_F(MetaImageReader, HonoursHeaderSizeOffsetsAndDataAtTheEnd)
{
    fp::test::writeFile(dir / "skip.raw", "JUNK" + basePayload());
    Fields fields = with(baseFields(), "ElementDataFile", "skip.raw");
    EXPECT_EQ(fp::readMetaImage(writeMha(with(fields, "HeaderSize", "4"), "", "a.mhd")).at(1, 0, 0), 10);
    EXPECT_EQ(fp::readMetaImage(writeMha(with(fields, "HeaderSize", "-1"), "", "b.mhd")).at(1, 0, 0), 10);
    EXPECT_EQ(fp::readMetaImage(writeMha(with(baseFields(), "HeaderSize", "-1"), "padding" + basePayload())).at(1, 0, 0), 10);
    const std::string compressed = zlibBytes(basePayload());
    fields = with(with(baseFields(), "CompressedData", "True"), "HeaderSize", "-1");
    expectInputError(writeMha(fields, "pad" + compressed), "HeaderSize", "CompressedDataSize");
    fields = with(fields, "CompressedDataSize", std::to_string(compressed.size()));
    EXPECT_EQ(fp::readMetaImage(writeMha(fields, "pad" + compressed)).at(1, 0, 0), 10);
    expectInputError(writeMha(with(fields, "CompressedDataSize", "100000"), compressed), "CompressedDataSize", "more than");
    expectInputError(writeMha(with(baseFields(), "HeaderSize", "-2"), basePayload()), "HeaderSize", "-1 or more");
}

TEST_F(MetaImageReader, ReadsTransformMatrixAsItkAxisDirections)
{
    // ITK writes its direction matrix column by column: the first three numbers are the x axis's direction.
    const Fields fields = with(baseFields(), "TransformMatrix", "0 1 0 -1 0 0 0 0 1");
    const fp::Volume volume = fp::readMetaImage(writeMha(fields, basePayload()));
    EXPECT_EQ(volume.direction, (std::array<double, 9>{0, -1, 0, 1, 0, 0, 0, 0, 1}));
    const auto p = volume.toPhysical(1, 1, 0);  // origin + 0.5 * (0,1,0) + 1 * (-1,0,0)
    EXPECT_DOUBLE_EQ(p[0], 0.0);
    EXPECT_DOUBLE_EQ(p[1], 2.5);
    EXPECT_DOUBLE_EQ(p[2], 3.0);
    EXPECT_FALSE(volume.mirrored());
}

TEST_F(MetaImageReader, AcceptsSynonymsForSpacingOriginAndMatrix)
{
    Fields fields = with(without(without(baseFields(), "ElementSpacing"), "Offset"), "ElementSize", "2 3 4");
    fields = with(with(fields, "Position", "-1 -2 -3"), "Rotation", "1 0 0 0 1 0 0 0 1");
    const fp::Volume volume = fp::readMetaImage(writeMha(fields, basePayload()));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{2, 3, 4}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{-1, -2, -3}));
    const fp::Volume defaults = fp::readMetaImage(writeMha(without(without(baseFields(), "ElementSpacing"), "Offset"),
                                                           basePayload()));
    EXPECT_EQ(defaults.spacing, (std::array<double, 3>{1, 1, 1}));
    EXPECT_EQ(defaults.origin, (std::array<double, 3>{0, 0, 0}));
}

TEST_F(MetaImageReader, NegativeSpacingFlipsTheAxis)
{
    const fp::Volume volume = fp::readMetaImage(writeMha(with(baseFields(), "ElementSpacing", "0.5 -1 2"), basePayload()));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{0.5, 1, 2}));
    EXPECT_EQ(volume.direction, (std::array<double, 9>{1, 0, 0, 0, -1, 0, 0, 0, 1}));
    EXPECT_DOUBLE_EQ(volume.toPhysical(0, 1, 0)[1], 1.0);
}

TEST_F(MetaImageReader, AcceptsFourDimensionsWithOneFrame)
{
    Fields fields = with(with(baseFields(), "NDims", "4"), "DimSize", "3 2 2 1");
    fields = with(with(fields, "ElementSpacing", "0.5 1 2 1"), "Offset", "1 2 3 0");
    fields = with(fields, "TransformMatrix", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1");
    const fp::Volume volume = fp::readMetaImage(writeMha(fields, basePayload()));
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{3, 2, 2}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{0.5, 1, 2}));
}

TEST_F(MetaImageReader, RefusesTwoDFourDAndMultiChannelData)
{
    expectInputError(writeMha(with(with(baseFields(), "NDims", "2"), "DimSize", "3 4"), basePayload()), "NDims",
                     "this is a single 2-D image, not a 3-D volume");
    Fields four = with(with(with(baseFields(), "NDims", "4"), "DimSize", "3 2 1 2"), "ElementSpacing", "1 1 1 1");
    expectInputError(writeMha(with(four, "Offset", "0 0 0 0"), basePayload()), "DimSize",
                     "4-D (time series) volume of 2 frames; FetalPrint reads one 3-D volume");
    expectInputError(writeMha(with(baseFields(), "ElementNumberOfChannels", "3"), basePayload()), "ElementNumberOfChannels",
                     "this file has 3 channels per voxel; FetalPrint reads single-channel (grey) volumes");
    expectInputError(writeMha(with(baseFields(), "NDims", "5"), basePayload()), "NDims", "3-D");
}

TEST_F(MetaImageReader, NamesEveryMissingRequiredField)
{
    for (const char* field : {"NDims", "DimSize", "ElementType"})
        expectInputError(writeMha(without(baseFields(), field), basePayload()), field, "missing");
    expectInputError(writeMha(without(baseFields(), "ElementDataFile"), ""), "ElementDataFile", "missing");
}

TEST_F(MetaImageReader, NamesEveryMalformedField)
{
    const std::tuple<const char*, const char*, const char*> cases[] = {
        {"NDims", "three", "integer"},
        {"DimSize", "3 x 2", "integer"},
        {"DimSize", "3 2", "expected 3"},
        {"DimSize", "3 0 2", "at least 1"},
        {"DimSize", "3 -2 2", "at least 1"},
        {"ElementType", "MET_LONG_LONG", "unsupported element type"},
        {"ElementType", "", "unsupported element type"},
        {"ElementSpacing", "1 nan 1", "finite"},
        {"ElementSpacing", "1 0 1", "zero"},
        {"ElementSpacing", "1 1e999 1", "finite"},
        {"ElementSpacing", "1 1", "expected 3"},
        {"Offset", "1 2 inf", "finite"},
        {"TransformMatrix", "1 0 0 0 1 0 0 0", "expected 9"},
        {"TransformMatrix", "1 0 0 1 0 0 0 0 1", "parallel"},
        {"TransformMatrix", "0 0 0 0 1 0 0 0 1", "zero"},
        {"BinaryDataByteOrderMSB", "perhaps", "True or False"},
        {"CompressedData", "1.5", "True or False"},
        {"BinaryData", "False", "ASCII"},
        {"ObjectType", "Mesh", "not an Image"},
        {"ElementNumberOfChannels", "0", "at least 1"},
        {"ElementNumberOfChannels", "two", "integer"},
        {"HeaderSize", "12abc", "integer"},
    };
    for (const auto& [field, value, text] : cases) {
        SCOPED_TRACE(std::string(field) + " = " + value);
        expectInputError(writeMha(with(baseFields(), field, value), basePayload()), field, text);
    }
    expectInputError(writeMha(with(with(baseFields(), "CompressedData", "True"), "CompressedDataSize", "0"), ""),
                     "CompressedDataSize", "at least 1");
    fp::test::writeFile(dir / "junk.mha", "\x89PNG\r\n\x1a\n binary junk");
    expectInputError(dir / "junk.mha", "", "MetaImage");
}

TEST_F(MetaImageReader, RefusesListsPatternsAndBadDataFiles)
{
    expectInputError(writeMha(with(baseFields(), "ElementDataFile", "LIST"), "a.raw\nb.raw\n"), "ElementDataFile", "LIST");
    expectInputError(writeMha(with(baseFields(), "ElementDataFile", "slice%03d.raw 1 2 1"), ""), "ElementDataFile",
                     "pattern");
    expectInputError(writeMha(with(baseFields(), "ElementDataFile", "missing.raw"), "", "v.mhd"), "ElementDataFile",
                     "does not exist");
    std::filesystem::create_directories(dir / "folder.raw");
    expectInputError(writeMha(with(baseFields(), "ElementDataFile", "folder.raw"), "", "v.mhd"), "ElementDataFile",
                     "folder");
    expectInputError(writeMha(with(baseFields(), "ElementDataFile", "/dev/zero"), "", "v.mhd"), "ElementDataFile",
                     "not a regular file");
    fp::test::writeFile(dir / "short.raw", "12345");
    expectInputError(writeMha(with(baseFields(), "ElementDataFile", "short.raw"), "", "v.mhd"), "ElementDataFile",
                     "expected 12 bytes");
    expectInputError(dir / "nothing.mha", "", "does not exist");
}

TEST_F(MetaImageReader, RefusesEveryTruncation)
{
    const std::string raw = headerText(baseFields()) + basePayload();
    const std::string zlib = headerText(with(baseFields(), "CompressedData", "True")) + zlibBytes(basePayload());
    for (const std::string* full : {&raw, &zlib}) {
        // Shrinking one file in place is much cheaper than rewriting it for every length.
        fp::test::writeFile(dir / "cut.mha", *full);
        for (size_t length = full->size(); length-- > 0;) {
            std::filesystem::resize_file(dir / "cut.mha", length);
            EXPECT_THROW(fp::readMetaImage(dir / "cut.mha"), fp::InputError) << "length " << length;
        }
    }
}

TEST_F(MetaImageReader, SurvivesEveryCorruptedHeaderByte)
{
    const Fields fields = baseFields();
    const auto path = writeMha(fields, basePayload());
    const std::string header = headerText(fields);
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    for (size_t at = 0; at < header.size(); ++at) {
        for (const char value : {'0', '9', ' ', '\n', '-', '=', ':', '\xFF', '\x00'}) {
            file.seekp(static_cast<std::streamoff>(at));
            file.put(value).flush();
            try {
                fp::readMetaImage(path);  // anything but a clean read or an InputError fails the test
            } catch (const fp::InputError&) {
            }
            file.seekp(static_cast<std::streamoff>(at));
            file.put(header[at]).flush();
        }
    }
}

TEST_F(MetaImageReader, RefusesHugeClaimsBeforeAllocating)
{
    expectInputError(writeMha(with(baseFields(), "DimSize", "100000 100000 100000"), basePayload()), "DimSize",
                     "more than the limit");
    expectInputError(writeMha(with(baseFields(), "DimSize", "9223372036854775807 9223372036854775807 2"), basePayload()),
                     "DimSize", "more than the limit");
    fp::ReadOptions options;
    options.max_voxels = 11;
    expectInputError(writeMha(baseFields(), basePayload()), "DimSize", "more than the limit", options);
}

TEST_F(MetaImageReader, ReportsProgressAndCancels)
{
    const auto path = writeMha(baseFields(), basePayload());
    int reports = 0;
    fp::Progress progress;
    progress.on_progress = [&](std::string_view stage, double) {
        EXPECT_EQ(stage, "read");
        ++reports;
    };
    fp::readMetaImage(path, {}, progress);
    EXPECT_GE(reports, 3);
    std::atomic<bool> cancel{true};
    EXPECT_THROW(fp::readMetaImage(path, {}, fp::Progress{nullptr, &cancel}), fp::CancelledError);
}

// The payload of a real LOCAL .mha: the bytes after the ElementDataFile line.
std::string localPayload(const std::filesystem::path& path)
{
    const auto bytes = fp::test::readFile(path);
    const std::string text(bytes.begin(), bytes.end());
    const size_t line = text.find("ElementDataFile = LOCAL");
    return text.substr(text.find('\n', line) + 1);
}

TEST(MetaImageReaderRealData, ReadsCompressedSpinePhantom)
{
    FP_REQUIRE_SHARED_DATA();
    const auto path = fp::test::sharedDataDir() / "us-spine-phantom" / "SpinePhantomFreehandReconstructed.mha";
    const fp::Volume volume = fp::readMetaImage(path);
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{147, 106, 104}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{0.5, 0.5, 0.5}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{-74.5217, 165.573, 29.072}));
    EXPECT_EQ(volume.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
    EXPECT_TRUE(volume.mapping.identity());

    // Decompress independently and compare every voxel.
    const std::string compressed = localPayload(path);
    std::vector<uint8_t> expected(volume.voxels.size());
    uLongf size = expected.size();
    ASSERT_EQ(uncompress(expected.data(), &size, reinterpret_cast<const Bytef*>(compressed.data()), compressed.size()), Z_OK);
    ASSERT_EQ(size, expected.size());
    EXPECT_EQ(volume.voxels, expected);
    const auto zeros = std::count(volume.voxels.begin(), volume.voxels.end(), uint8_t{0});
    EXPECT_NEAR(static_cast<double>(zeros) / static_cast<double>(volume.voxels.size()), 0.71, 0.03);
    EXPECT_GT(*std::max_element(volume.voxels.begin(), volume.voxels.end()), 200);  // the bright bone surface
}

TEST(MetaImageReaderRealData, ReadsUncompressedReconstruction)
{
    FP_REQUIRE_SHARED_DATA();
    const auto path = fp::test::sharedDataDir() / "us-spine-phantom" / "vtkVolumeReconstructorTestNNMEANvolumeRef.mha";
    const fp::Volume volume = fp::readMetaImage(path);
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{147, 106, 105}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{0.5, 0.5, 0.5}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{-74.5217, 165.573, 29.072}));
    const std::string payload = localPayload(path);
    EXPECT_EQ(volume.voxels, std::vector<uint8_t>(payload.begin(), payload.end()));
    const auto zeros = std::count(volume.voxels.begin(), volume.voxels.end(), uint8_t{0});
    EXPECT_GT(zeros, static_cast<long>(volume.voxels.size() / 2));
    EXPECT_LT(zeros, static_cast<long>(volume.voxels.size()));
}

}  // namespace
