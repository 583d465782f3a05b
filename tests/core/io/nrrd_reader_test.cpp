#include "core/io/nrrd_reader.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <tuple>

#include "core/error.h"
#include "support/compression.h"
#include "support/test_support.h"

namespace {

using Fields = std::vector<std::pair<std::string, std::string>>;

// A 3 x 2 x 2 uint8 volume: voxel i (x fastest) holds 10 * i.
Fields baseFields()
{
    return {{"type", "uchar"}, {"dimension", "3"}, {"sizes", "3 2 2"}, {"spacings", "0.5 1 2"}, {"encoding", "raw"}};
}

std::string basePayload()
{
    std::string data;
    for (int i = 0; i < 12; ++i) data += static_cast<char>(10 * i);
    return data;
}

Fields with(Fields fields, const std::string& key, const std::string& value)
{
    for (auto& [k, v] : fields) {
        if (k == key) {
            v = value;
            return fields;
        }
    }
    fields.emplace_back(key, value);
    return fields;
}

Fields without(Fields fields, const std::string& key)
{
    std::erase_if(fields, [&](const auto& field) { return field.first == key; });
    return fields;
}

std::string headerText(const Fields& fields)
{
    std::string text = "NRRD0004\n# a comment\n";
    for (const auto& [key, value] : fields) text += key + ": " + value + "\n";
    return text;
}

using fp::test::gzipBytes;

// Little-endian bytes of {0, 1, 2, 1} as `size`-byte integers.
std::string littleEndianRamp(size_t size)
{
    std::string out;
    for (const int v : {0, 1, 2, 1}) {
        out += static_cast<char>(v);
        out += std::string(size - 1, '\0');
    }
    return out;
}

void expectInputError(const std::filesystem::path& path, const std::string& field, const std::string& text,
                      const fp::ReadOptions& options = {})
{
    try {
        fp::readNrrd(path, options);
        ADD_FAILURE() << "no error reading " << path;
    } catch (const fp::InputError& e) {
        EXPECT_EQ(e.field(), field) << e.what();
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}

class NrrdReader : public ::testing::Test {
protected:
    fp::test::TempDir dir;

    // An attached .nrrd: header, blank line, payload.
    std::filesystem::path writeNrrd(const Fields& fields, const std::string& payload, const char* name = "v.nrrd")
    {
        fp::test::writeFile(dir / name, headerText(fields) + "\n" + payload);
        return dir / name;
    }
};

TEST_F(NrrdReader, ReadsAttachedUint8)
{
    const fp::Volume volume = fp::readNrrd(writeNrrd(baseFields(), basePayload()));
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{3, 2, 2}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{0.5, 1, 2}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{0, 0, 0}));
    EXPECT_EQ(volume.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
    EXPECT_TRUE(volume.mapping.identity());
    for (int64_t i = 0; i < 12; ++i) EXPECT_EQ(volume.voxels[static_cast<size_t>(i)], 10 * i);
}

TEST_F(NrrdReader, ReadsDetachedDataFileRelativeToTheHeader)
{
    std::filesystem::create_directories(dir / "sub");
    fp::test::writeFile(dir / "sub" / "v.raw", basePayload());
    fp::test::writeFile(dir / "v.nhdr", headerText(with(baseFields(), "data file", "./sub/v.raw")));
    EXPECT_EQ(fp::readNrrd(dir / "v.nhdr").at(2, 1, 1), 110);
    fp::test::writeFile(dir / "w.nhdr", headerText(with(baseFields(), "datafile", "sub/v.raw")));
    EXPECT_EQ(fp::readNrrd(dir / "w.nhdr").at(1, 0, 0), 10);
}

TEST_F(NrrdReader, ReadsBigEndianUint16)
{
    Fields fields = with(with(baseFields(), "type", "unsigned short"), "endian", "big");
    fields = with(fields, "sizes", "2 2 1");
    const fp::Volume volume = fp::readNrrd(writeNrrd(fields, std::string("\x00\x64\x01\x00\x02\x58\x01\x90", 8)));
    // 100, 256, 600, 400
    EXPECT_EQ(volume.mapping.source_type, "uint16 big endian");
    EXPECT_DOUBLE_EQ(volume.mapping.offset, 100.0);
    EXPECT_EQ(volume.voxels, (std::vector<uint8_t>{0, 80, 255, 153}));
}

TEST_F(NrrdReader, AcceptsEveryTypeSpelling)
{
    const std::pair<const char*, size_t> spellings[] = {
        {"uchar", 1},          {"unsigned char", 1},      {"uint8", 1},     {"uint8_t", 1},
        {"signed char", 1},    {"int8", 1},               {"int8_t", 1},    {"short", 2},
        {"short int", 2},      {"signed short", 2},       {"signed short int", 2}, {"int16", 2},
        {"int16_t", 2},        {"ushort", 2},             {"unsigned short", 2}, {"unsigned short int", 2},
        {"uint16", 2},         {"uint16_t", 2},           {"int", 4},       {"signed int", 4},
        {"int32", 4},          {"int32_t", 4},            {"uint", 4},      {"unsigned int", 4},
        {"uint32", 4},         {"uint32_t", 4},           {"Unsigned  Short", 2},
    };
    for (const auto& [spelling, size] : spellings) {
        const Fields fields = with(with(with(baseFields(), "type", spelling), "sizes", "2 2 1"), "endian", "little");
        const fp::Volume volume = fp::readNrrd(writeNrrd(fields, littleEndianRamp(size)));
        if (size == 1 && std::string(spelling).find("u") == 0)
            EXPECT_EQ(volume.voxels, (std::vector<uint8_t>{0, 1, 2, 1})) << spelling;
        else
            EXPECT_EQ(volume.voxels, (std::vector<uint8_t>{0, 128, 255, 128})) << spelling;
    }
    const float floats[] = {0.0f, 0.5f, 1.0f, 0.5f};
    const double doubles[] = {0.0, 0.5, 1.0, 0.5};
    const Fields fields = with(with(baseFields(), "sizes", "2 2 1"), "endian", "little");
    EXPECT_EQ(fp::readNrrd(writeNrrd(with(fields, "type", "float"), std::string(reinterpret_cast<const char*>(floats), 16)))
                  .voxels,
              (std::vector<uint8_t>{0, 128, 255, 128}));
    EXPECT_EQ(fp::readNrrd(writeNrrd(with(fields, "type", "double"), std::string(reinterpret_cast<const char*>(doubles), 32)))
                  .voxels,
              (std::vector<uint8_t>{0, 128, 255, 128}));
}

TEST_F(NrrdReader, ReadsGzipAttachedAndDetached)
{
    EXPECT_EQ(fp::readNrrd(writeNrrd(with(baseFields(), "encoding", "gzip"), gzipBytes(basePayload()))).at(2, 1, 1), 110);
    EXPECT_EQ(fp::readNrrd(writeNrrd(with(baseFields(), "encoding", "gz"), gzipBytes(basePayload()))).at(1, 0, 0), 10);
    fp::test::writeFile(dir / "v.raw.gz", gzipBytes(basePayload()));
    fp::test::writeFile(dir / "v.nhdr", headerText(with(with(baseFields(), "encoding", "gzip"), "data file", "v.raw.gz")));
    EXPECT_EQ(fp::readNrrd(dir / "v.nhdr").at(2, 0, 0), 20);
}

TEST_F(NrrdReader, ReadsSpaceDirectionsAndOrigin)
{
    Fields fields = with(without(baseFields(), "spacings"), "space", "left-posterior-superior");
    fields = with(fields, "space directions", "(0,2,0) (-1, 0, 0) (0,0,3)");
    fields = with(fields, "space origin", "(10,20,30)");
    const fp::Volume volume = fp::readNrrd(writeNrrd(fields, basePayload()));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{2, 1, 3}));
    EXPECT_EQ(volume.direction, (std::array<double, 9>{0, -1, 0, 1, 0, 0, 0, 0, 1}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{10, 20, 30}));
    const auto p = volume.toPhysical(1, 1, 1);
    EXPECT_EQ(p, (std::array<double, 3>{9, 22, 33}));
    // RAS is kept as given too.
    EXPECT_EQ(fp::readNrrd(writeNrrd(with(fields, "space", "RAS"), basePayload())).origin,
              (std::array<double, 3>{10, 20, 30}));
}

TEST_F(NrrdReader, NegatesXInALeftHandedSpace)
{
    Fields fields = with(without(baseFields(), "spacings"), "space", "left-anterior-superior");
    fields = with(with(fields, "space directions", "(1,0,0) (0,1,0) (0,0,1)"), "space origin", "(10,20,30)");
    const fp::Volume volume = fp::readNrrd(writeNrrd(fields, basePayload()));
    EXPECT_EQ(volume.direction, (std::array<double, 9>{-1, 0, 0, 0, 1, 0, 0, 0, 1}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{-10, 20, 30}));
}

TEST_F(NrrdReader, SpaceDirectionsOverrideSpacingsAndNegativeSpacingFlips)
{
    Fields fields = with(with(baseFields(), "space", "RAS"), "space directions", "(4,0,0) (0,4,0) (0,0,4)");
    EXPECT_EQ(fp::readNrrd(writeNrrd(fields, basePayload())).spacing, (std::array<double, 3>{4, 4, 4}));
    const fp::Volume flipped = fp::readNrrd(writeNrrd(with(baseFields(), "spacings", "0.5 1 -2"), basePayload()));
    EXPECT_EQ(flipped.spacing, (std::array<double, 3>{0.5, 1, 2}));
    EXPECT_EQ(flipped.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, -1}));
    EXPECT_EQ(fp::readNrrd(writeNrrd(without(baseFields(), "spacings"), basePayload())).spacing,
              (std::array<double, 3>{1, 1, 1}));
}

TEST_F(NrrdReader, HonoursByteSkipAndLineSkip)
{
    fp::test::writeFile(dir / "skip.raw", "two\nlines\nXYZ" + basePayload());
    Fields fields = with(baseFields(), "data file", "skip.raw");
    fields = with(with(fields, "line skip", "2"), "byte skip", "3");
    fp::test::writeFile(dir / "a.nhdr", headerText(fields));
    EXPECT_EQ(fp::readNrrd(dir / "a.nhdr").at(1, 0, 0), 10);
    fp::test::writeFile(dir / "b.nhdr", headerText(with(with(baseFields(), "data file", "skip.raw"), "byte skip", "-1")));
    EXPECT_EQ(fp::readNrrd(dir / "b.nhdr").at(2, 0, 0), 20);
    fp::test::writeFile(dir / "c.nhdr", headerText(with(with(baseFields(), "data file", "skip.raw"), "line skip", "9")));
    expectInputError(dir / "c.nhdr", "data file", "lines to skip");

    Fields gz = with(with(baseFields(), "encoding", "gzip"), "byte skip", "4");
    EXPECT_EQ(fp::readNrrd(writeNrrd(gz, gzipBytes("SKIP" + basePayload()))).at(1, 0, 0), 10);
    expectInputError(writeNrrd(with(gz, "byte skip", "-1"), gzipBytes(basePayload())), "byte skip", "raw");
    expectInputError(writeNrrd(with(gz, "byte skip", "1000000"), gzipBytes(basePayload())), "byte skip", "refused");
    expectInputError(writeNrrd(with(baseFields(), "byte skip", "-2"), basePayload()), "byte skip", "-1 or more");
    expectInputError(writeNrrd(with(baseFields(), "line skip", "-1"), basePayload()), "line skip", "0 or more");
}

TEST_F(NrrdReader, RefusesTwoDFourDAndMultiChannelData)
{
    expectInputError(writeNrrd(with(with(with(baseFields(), "dimension", "2"), "sizes", "3 4"), "spacings", "1 1"),
                               basePayload()),
                     "dimension", "this is a single 2-D image, not a 3-D volume");
    Fields rgb = with(with(with(baseFields(), "dimension", "4"), "sizes", "3 3 2 2"), "spacings", "nan 1 1 1");
    expectInputError(writeNrrd(with(rgb, "kinds", "RGB-color domain domain domain"), ""), "kinds",
                     "this file has 3 channels per voxel; FetalPrint reads single-channel (grey) volumes");
    Fields none = with(with(with(baseFields(), "dimension", "4"), "sizes", "2 3 2 2"), "space", "RAS");
    none = with(without(none, "spacings"), "space directions", "none (1,0,0) (0,1,0) (0,0,1)");
    expectInputError(writeNrrd(none, ""), "space directions", "this file has 2 channels per voxel");
    expectInputError(writeNrrd(with(with(with(baseFields(), "dimension", "3"), "sizes", "3 2 2"), "kinds",
                                    "3-color domain domain"),
                               ""),
                     "kinds", "3 channels per voxel");
    Fields time = with(with(with(baseFields(), "dimension", "4"), "sizes", "3 2 2 5"), "spacings", "1 1 1 nan");
    expectInputError(writeNrrd(with(time, "kinds", "domain domain domain time"), ""), "kinds", "4-D (time series)");
    expectInputError(writeNrrd(without(time, "spacings"), ""), "dimension", "4-D (time series)");
    expectInputError(writeNrrd(with(baseFields(), "kinds", "domain domain banana"), basePayload()), "kinds", "unknown kind");
}

TEST_F(NrrdReader, DropsSizeOneExtraAxes)
{
    Fields fields = with(with(with(baseFields(), "dimension", "4"), "sizes", "1 3 2 2"), "spacings", "nan 0.5 1 2");
    const fp::Volume stub = fp::readNrrd(writeNrrd(with(fields, "kinds", "stub domain domain domain"), basePayload()));
    EXPECT_EQ(stub.dims, (std::array<int64_t, 3>{3, 2, 2}));
    EXPECT_EQ(stub.spacing, (std::array<double, 3>{0.5, 1, 2}));
    fields = with(with(with(baseFields(), "dimension", "4"), "sizes", "3 2 2 1"), "spacings", "0.5 1 2 1");
    EXPECT_EQ(fp::readNrrd(writeNrrd(fields, basePayload())).dims, (std::array<int64_t, 3>{3, 2, 2}));
}

TEST_F(NrrdReader, NamesEveryMissingRequiredField)
{
    for (const char* field : {"type", "dimension", "sizes", "encoding"})
        expectInputError(writeNrrd(without(baseFields(), field), basePayload()), field, "missing");
    expectInputError(writeNrrd(with(baseFields(), "type", "short"), basePayload()), "endian", "missing");
}

TEST_F(NrrdReader, NamesEveryMalformedField)
{
    const std::tuple<const char*, const char*, const char*> cases[] = {
        {"type", "quaternion", "unknown or unsupported type"},
        {"type", "long long", "64-bit"},
        {"type", "uint64", "64-bit"},
        {"type", "block", "unsupported"},
        {"encoding", "ascii", "encoding \"ascii\" is not supported"},
        {"encoding", "bzip2", "not supported"},
        {"encoding", "hex", "not supported"},
        {"endian", "middle", "little or big"},
        {"dimension", "0", "1 to 16"},
        {"dimension", "3.0", "integer"},
        {"sizes", "3 2", "expected 3"},
        {"sizes", "3 2 0", "at least 1"},
        {"spacings", "1 nan 1", "finite"},
        {"spacings", "1 0 1", "zero"},
        {"spacings", "1 1", "expected 3"},
        {"space directions", "(1,0,0) (0,1,0)", "expected 3 directions"},
        {"space directions", "(1,0) (0,1,0) (0,0,1)", "3 components"},
        {"space directions", "(1,0,0 (0,1,0) (0,0,1)", "3 components"},
        {"space directions", "(1,0,0) (0,1,0) (0,0,0)", "zero"},
        {"space directions", "(1,0,0) (1,0,0) (0,0,1)", "parallel"},
        {"space directions", "(1,0,0) (0,1,0) 001", "vector"},
        {"space origin", "(1,2)", "3 components"},
        {"space origin", "(1,2,x)", "finite"},
        {"space origin", "(1,2,3) junk", "unexpected text"},
        {"space", "weird", "unknown space"},
        {"space", "RAST", "time axis"},
        {"space dimension", "2", "3-D space"},
        {"kinds", "domain domain", "expected 3 kinds"},
        {"byte skip", "x", "integer"},
    };
    for (const auto& [field, value, text] : cases) {
        SCOPED_TRACE(std::string(field) + ": " + value);
        expectInputError(writeNrrd(with(baseFields(), field, value), basePayload()), field, text);
    }
    fp::test::writeFile(dir / "twice.nrrd", headerText(with(baseFields(), "type", "uchar")) + "type: uchar\n\n" + basePayload());
    expectInputError(dir / "twice.nrrd", "type", "twice");
    fp::test::writeFile(dir / "nocolon.nrrd", "NRRD0004\ntype uchar\n\n");
    expectInputError(dir / "nocolon.nrrd", "", "field: value");
    for (const char* magic : {"NRRD", "NRRX0004\n", "nrrd0004\n", "", "NRRD000A\n"}) {
        fp::test::writeFile(dir / "magic.nrrd", std::string(magic) + "type: uchar\n");
        expectInputError(dir / "magic.nrrd", "magic", "NRRD000");
    }
}

TEST_F(NrrdReader, RefusesListsFormattedFilesAndBadDataFiles)
{
    const auto detached = [&](const std::string& data_file) {
        fp::test::writeFile(dir / "d.nhdr", headerText(with(baseFields(), "data file", data_file)));
        return dir / "d.nhdr";
    };
    expectInputError(detached("LIST"), "data file", "LIST");
    expectInputError(detached("LIST 2"), "data file", "LIST");
    expectInputError(detached("slice%03d.raw 1 10 1"), "data file", "formatted multi-file");
    expectInputError(detached("missing.raw"), "data file", "does not exist");
    std::filesystem::create_directories(dir / "folder");
    expectInputError(detached("folder"), "data file", "folder");
    expectInputError(detached("/dev/null"), "data file", "not a regular file");
    fp::test::writeFile(dir / "short.raw", "123");
    expectInputError(detached("short.raw"), "data file", "expected 12 bytes");
    expectInputError(writeNrrd(baseFields(), "123"), "data", "expected 12 bytes");
}

TEST_F(NrrdReader, RefusesEveryTruncation)
{
    const std::string raw = headerText(baseFields()) + "\n" + basePayload();
    const std::string gzip = headerText(with(baseFields(), "encoding", "gzip")) + "\n" + gzipBytes(basePayload());
    for (const std::string* full : {&raw, &gzip}) {
        // Shrinking one file in place is much cheaper than rewriting it for every length.
        fp::test::writeFile(dir / "cut.nrrd", *full);
        for (size_t length = full->size(); length-- > 0;) {
            std::filesystem::resize_file(dir / "cut.nrrd", length);
            EXPECT_THROW(fp::readNrrd(dir / "cut.nrrd"), fp::InputError) << "length " << length;
        }
    }
}

TEST_F(NrrdReader, SurvivesEveryCorruptedHeaderByte)
{
    const Fields fields = with(with(baseFields(), "space", "RAS"), "space directions", "(1,0,0) (0,1,0) (0,0,1)");
    const auto path = writeNrrd(fields, basePayload());
    const std::string header = headerText(fields);
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    for (size_t at = 0; at < header.size(); ++at) {
        for (const char value : {'0', '9', ' ', '\n', '-', '=', ':', '\xFF', '\x00'}) {
            file.seekp(static_cast<std::streamoff>(at));
            file.put(value).flush();
            try {
                fp::readNrrd(path);  // anything but a clean read or an InputError fails the test
            } catch (const fp::InputError&) {
            }
            file.seekp(static_cast<std::streamoff>(at));
            file.put(header[at]).flush();
        }
    }
}

TEST_F(NrrdReader, RefusesHugeClaimsBeforeAllocating)
{
    expectInputError(writeNrrd(with(baseFields(), "sizes", "100000 100000 100000"), basePayload()), "sizes",
                     "more than the limit");
    Fields four = with(with(with(baseFields(), "dimension", "4"), "sizes", "100000 100000 100000 1"), "spacings", "1 1 1 1");
    expectInputError(writeNrrd(four, basePayload()), "sizes", "more than the limit");
}

// Independent conversion for the real-data checks: linear [min, max] -> [0, 255], as the reader documents.
std::vector<uint8_t> expectedMapping(const std::vector<double>& values, double lo, double hi)
{
    std::vector<uint8_t> out;
    for (const double v : values) out.push_back(static_cast<uint8_t>(std::floor((v - lo) / (hi - lo) * 255.0 + 0.5)));
    return out;
}

TEST(NrrdReaderRealData, ReadsBigEndianTooth)
{
    FP_REQUIRE_SHARED_DATA();
    const auto folder = fp::test::sharedDataDir() / "ct-tooth";
    const fp::Volume volume = fp::readNrrd(folder / "tooth.nhdr");
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{103, 94, 161}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{1, 1, 1}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{0, 0, 0}));  // no space fields: index space
    EXPECT_EQ(volume.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
    EXPECT_EQ(volume.mapping.source_type, "uint16 big endian");

    const auto raw = fp::test::readFile(folder / "tooth.raw");
    ASSERT_EQ(raw.size(), volume.voxels.size() * 2);
    std::vector<double> values;
    for (size_t i = 0; i < raw.size(); i += 2) values.push_back(raw[i] * 256.0 + raw[i + 1]);
    const double lo = *std::min_element(values.begin(), values.end());
    const double hi = *std::max_element(values.begin(), values.end());
    EXPECT_LT(hi, 4096.0);  // 12-bit CT; read little-endian the maximum would be near 65535
    EXPECT_DOUBLE_EQ(volume.mapping.offset, lo);
    EXPECT_DOUBLE_EQ(volume.mapping.scale, 255.0 / (hi - lo));
    EXPECT_EQ(volume.voxels, expectedMapping(values, lo, hi));
    // The tooth (outer surface near 600) fills a plausible part of the box: the histogram is not noise.
    const double surface = (600.0 - volume.mapping.offset) * volume.mapping.scale;
    const auto inside = std::count_if(volume.voxels.begin(), volume.voxels.end(), [&](uint8_t v) { return v >= surface; });
    const double fraction = static_cast<double>(inside) / static_cast<double>(volume.voxels.size());
    EXPECT_GT(fraction, 0.05);
    EXPECT_LT(fraction, 0.5);
}

TEST(NrrdReaderRealData, ReadsLittleEndianHeadsq)
{
    FP_REQUIRE_SHARED_DATA();
    const auto folder = fp::test::sharedDataDir() / "ct-headsq";
    const fp::Volume volume = fp::readNrrd(folder / "headsq.nhdr");
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{64, 64, 93}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{3.2, 3.2, 1.5}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{0, 0, 0}));
    EXPECT_EQ(volume.mapping.source_type, "int16");

    const auto raw = fp::test::readFile(folder / "headsq_64x64x93_int16le.raw");
    ASSERT_EQ(raw.size(), volume.voxels.size() * 2);
    std::vector<double> values;
    for (size_t i = 0; i < raw.size(); i += 2) {
        int16_t v;
        const uint16_t bits = static_cast<uint16_t>(raw[i] | (raw[i + 1] << 8));
        std::memcpy(&v, &bits, 2);
        values.push_back(v);
    }
    const double lo = *std::min_element(values.begin(), values.end());
    const double hi = *std::max_element(values.begin(), values.end());
    EXPECT_DOUBLE_EQ(volume.mapping.offset, lo);
    EXPECT_EQ(volume.voxels, expectedMapping(values, lo, hi));
    // Skin near 500 and bone near 1150 translate back through the mapping.
    const double skin = (500.0 - volume.mapping.offset) * volume.mapping.scale;
    EXPECT_NEAR(volume.mapping.toSource(skin), 500.0, 1e-9);
    const auto inside = std::count_if(volume.voxels.begin(), volume.voxels.end(), [&](uint8_t v) { return v >= skin; });
    EXPECT_GT(static_cast<double>(inside) / static_cast<double>(volume.voxels.size()), 0.2);
    EXPECT_LT(static_cast<double>(inside) / static_cast<double>(volume.voxels.size()), 0.6);
}

}  // namespace
