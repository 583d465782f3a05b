#include "core/io/nifti_reader.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <tuple>

#include "core/error.h"
#include "core/pipeline.h"
#include "support/compression.h"
#include "support/test_support.h"

namespace {

// A NIfTI-1 header written field by field, in either byte order.
struct Header {
    std::array<uint8_t, 348> bytes{};
    bool big = false;

    void put(size_t at, const void* value, size_t size)
    {
        uint8_t b[4];
        std::memcpy(b, value, size);
        for (size_t i = 0; i < size; ++i) bytes[at + i] = big ? b[size - 1 - i] : b[i];
    }
    void i16(size_t at, int v)
    {
        const auto x = static_cast<int16_t>(v);
        put(at, &x, 2);
    }
    void i32(size_t at, int v) { put(at, &v, 4); }
    void f32(size_t at, double v)
    {
        const auto x = static_cast<float>(v);
        put(at, &x, 4);
    }
    void dim(std::array<int, 8> d)
    {
        for (size_t i = 0; i < 8; ++i) i16(40 + 2 * i, d[i]);
    }
    void pixdim(std::array<double, 4> p)
    {
        for (size_t i = 0; i < 4; ++i) f32(76 + 4 * i, p[i]);
    }
    void datatype(int code, int bitpix)
    {
        i16(70, code);
        i16(72, bitpix);
    }
    void magic(const char* m) { std::memcpy(bytes.data() + 344, m, 4); }
    void srow(size_t row, std::array<double, 4> values)
    {
        for (size_t i = 0; i < 4; ++i) f32(280 + 16 * row + 4 * i, values[i]);
    }
    std::string text() const { return std::string(bytes.begin(), bytes.end()); }
};

// A 3 x 2 x 2 uint8 .nii: voxel i holds 10 * i, pixdim 0.5 1 2, no qform or sform.
Header baseHeader(bool big = false)
{
    Header h;
    h.big = big;
    h.i32(0, 348);
    h.dim({3, 3, 2, 2, 1, 1, 1, 1});
    h.datatype(2, 8);
    h.pixdim({1, 0.5, 1, 2});
    h.f32(108, 352);
    h.magic("n+1");
    return h;
}

std::string basePayload()
{
    std::string data;
    for (int i = 0; i < 12; ++i) data += static_cast<char>(10 * i);
    return data;
}

std::string niiFile(const Header& header, const std::string& payload) { return header.text() + std::string(4, '\0') + payload; }

using fp::test::gzipBytes;

std::string int16Payload(std::initializer_list<int> values, bool big)
{
    std::string out;
    for (const int v : values) {
        const auto u = static_cast<uint16_t>(v);
        const char lo = static_cast<char>(u & 0xff);
        const char hi = static_cast<char>(u >> 8);
        out += big ? std::string{hi, lo} : std::string{lo, hi};
    }
    return out;
}

void expectInputError(const std::filesystem::path& path, const std::string& field, const std::string& text,
                      const fp::ReadOptions& options = {})
{
    try {
        fp::readNifti(path, options);
        ADD_FAILURE() << "no error reading " << path;
    } catch (const fp::InputError& e) {
        EXPECT_EQ(e.field(), field) << e.what();
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}

class NiftiReader : public ::testing::Test {
protected:
    fp::test::TempDir dir;

    std::filesystem::path writeNii(const Header& header, const std::string& payload = basePayload(),
                                   const char* name = "v.nii")
    {
        fp::test::writeFile(dir / name, niiFile(header, payload));
        return dir / name;
    }
};

TEST_F(NiftiReader, ReadsUint8WithPixdimGeometry)
{
    const fp::Volume volume = fp::readNifti(writeNii(baseHeader()));
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{3, 2, 2}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{0.5, 1, 2}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{0, 0, 0}));
    EXPECT_EQ(volume.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
    EXPECT_TRUE(volume.mapping.identity());
    for (int64_t i = 0; i < 12; ++i) EXPECT_EQ(volume.voxels[static_cast<size_t>(i)], 10 * i);
}

TEST_F(NiftiReader, AppliesSlopeAndInterceptBeforeMapping)
{
    Header h = baseHeader();
    h.dim({3, 2, 2, 1, 1, 1, 1, 1});
    h.datatype(4, 16);
    h.f32(112, 2.0);
    h.f32(116, -10.0);
    const fp::Volume volume = fp::readNifti(writeNii(h, int16Payload({0, 10, 20, 10}, false)));
    EXPECT_EQ(volume.mapping.source_type, "int16 rescaled");
    EXPECT_EQ(volume.voxels, (std::vector<uint8_t>{0, 128, 255, 128}));  // -10, 10, 30, 10
    EXPECT_NEAR(volume.mapping.toSource(255), 30.0, 1e-9);
    EXPECT_NEAR(volume.mapping.toSource(0), -10.0, 1e-9);

    h.f32(112, 0.0);  // slope 0: no scaling
    EXPECT_EQ(fp::readNifti(writeNii(h, int16Payload({0, 10, 20, 10}, false))).mapping.source_type, "int16");
    h.f32(112, std::numeric_limits<float>::quiet_NaN());
    EXPECT_DOUBLE_EQ(fp::readNifti(writeNii(h, int16Payload({0, 10, 20, 10}, false))).mapping.offset, 0.0);
}

TEST_F(NiftiReader, KeepsUint8BytesUnderAPositiveSlope)
{
    Header h = baseHeader();
    h.f32(112, 0.5);
    h.f32(116, 3.0);
    const fp::Volume volume = fp::readNifti(writeNii(h));
    EXPECT_EQ(volume.voxels[5], 50);
    EXPECT_DOUBLE_EQ(volume.mapping.toSource(50), 28.0);
}

TEST_F(NiftiReader, ReadsByteSwappedHeaderAndBigEndianData)
{
    Header h = baseHeader(true);
    h.dim({3, 2, 2, 1, 1, 1, 1, 1});
    h.datatype(512, 16);
    const fp::Volume volume = fp::readNifti(writeNii(h, int16Payload({1000, 2000, 3000, 2000}, true)));
    EXPECT_EQ(volume.mapping.source_type, "uint16 big endian");
    EXPECT_EQ(volume.voxels, (std::vector<uint8_t>{0, 128, 255, 128}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{0.5, 1, 2}));
}

TEST_F(NiftiReader, ReadsEveryDatatype)
{
    const std::tuple<int, int, std::string> cases[] = {
        {256, 8, std::string("\xF6\x00\x0A\x00", 4)},
        {8, 32, std::string("\xFE\xFF\xFF\xFF\x00\x00\x00\x00\x02\x00\x00\x00\x00\x00\x00\x00", 16)},
        {768, 32, std::string("\x00\x00\x00\x00\x02\x00\x00\x00\x04\x00\x00\x00\x02\x00\x00\x00", 16)},
        {16, 32, std::string("\x00\x00\x00\x00\x00\x00\x00\x3F\x00\x00\x80\x3F\x00\x00\x00\x3F", 16)},
        {64, 64, std::string("\0\0\0\0\0\0\0\0\0\0\0\0\0\0\xE0\x3F\0\0\0\0\0\0\xF0\x3F\0\0\0\0\0\0\xE0\x3F", 32)},
    };
    for (const auto& [code, bitpix, payload] : cases) {
        Header h = baseHeader();
        h.dim({3, 2, 2, 1, 1, 1, 1, 1});
        h.datatype(code, bitpix);
        EXPECT_EQ(fp::readNifti(writeNii(h, payload)).voxels, (std::vector<uint8_t>{0, 128, 255, 128})) << code;
    }
}

TEST_F(NiftiReader, ReadsGzippedNii)
{
    fp::test::writeFile(dir / "v.nii.gz", gzipBytes(niiFile(baseHeader(), basePayload())));
    const fp::Volume volume = fp::readNifti(dir / "v.nii.gz");
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{3, 2, 2}));
    EXPECT_EQ(volume.at(2, 1, 1), 110);
    Header h = baseHeader();
    h.f32(108, 400);  // extension bytes between header and data are skipped
    fp::test::writeFile(dir / "w.nii.gz", gzipBytes(h.text() + std::string(52, 'e') + basePayload()));
    EXPECT_EQ(fp::readNifti(dir / "w.nii.gz").at(1, 0, 0), 10);
    fp::test::writeFile(dir / "long.nii.gz", gzipBytes(niiFile(baseHeader(), basePayload() + "extra")));
    expectInputError(dir / "long.nii.gz", "gzip", "more than");
}

TEST_F(NiftiReader, ReadsHdrImgPairs)
{
    Header h = baseHeader();
    h.magic("ni1");
    h.f32(108, 0);
    fp::test::writeFile(dir / "p.hdr", h.text());
    fp::test::writeFile(dir / "p.img", basePayload());
    EXPECT_EQ(fp::readNifti(dir / "p.hdr").at(2, 1, 1), 110);
    EXPECT_EQ(fp::readNifti(dir / "p.img").at(2, 1, 1), 110);
    fp::test::writeFile(dir / "q.hdr", h.text());
    fp::test::writeFile(dir / "q.img.gz", gzipBytes(basePayload()));
    EXPECT_EQ(fp::readNifti(dir / "q.hdr").at(1, 0, 0), 10);
    fp::test::writeFile(dir / "r.hdr", h.text());
    expectInputError(dir / "r.hdr", "data", "r.img is missing");
    fp::test::writeFile(dir / "s.img", basePayload());
    expectInputError(dir / "s.img", "", "does not exist");
}

TEST_F(NiftiReader, ReadsAnalyzePairsWithPixdimOnly)
{
    Header h = baseHeader();
    h.magic("\0\0\0");
    h.f32(108, 0);
    h.f32(112, 5.0);  // Analyze's funused1: not a NIfTI slope
    h.i16(254, 1);    // not a NIfTI sform either
    fp::test::writeFile(dir / "a.hdr", h.text());
    fp::test::writeFile(dir / "a.img", basePayload());
    const fp::Volume volume = fp::readNifti(dir / "a.hdr");
    EXPECT_TRUE(volume.mapping.identity());
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{0.5, 1, 2}));
    fp::test::writeFile(dir / "a.nii", niiFile(h, basePayload()));
    expectInputError(dir / "a.nii", "magic", "n+1");
}

TEST_F(NiftiReader, PrefersSformAndSplitsIt)
{
    Header h = baseHeader();
    h.i16(254, 2);
    h.i16(252, 1);  // a qform too: sform wins
    h.f32(256, 0.5);
    h.srow(0, {0, -2, 0, 10});
    h.srow(1, {1, 0, 0, 20});
    h.srow(2, {0, 0, 3, 30});
    const fp::Volume volume = fp::readNifti(writeNii(h));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{1, 2, 3}));
    EXPECT_EQ(volume.direction, (std::array<double, 9>{0, -1, 0, 1, 0, 0, 0, 0, 1}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{10, 20, 30}));
    EXPECT_EQ(volume.toPhysical(1, 1, 1), (std::array<double, 3>{8, 21, 33}));
}

TEST_F(NiftiReader, ReadsQformQuaternionWithQfac)
{
    Header h = baseHeader();
    h.i16(252, 1);
    h.f32(264, std::sqrt(0.5));  // 90 degrees about z
    h.f32(268, 1);
    h.f32(272, 2);
    h.f32(276, 3);
    h.pixdim({-1, 0.5, 1, 2});  // qfac -1 flips the third axis
    const fp::Volume volume = fp::readNifti(writeNii(h));
    const std::array<double, 9> expected{0, -1, 0, 1, 0, 0, 0, 0, -1};
    for (size_t i = 0; i < 9; ++i) EXPECT_NEAR(volume.direction[i], expected[i], 1e-6) << i;
    for (size_t a = 0; a < 3; ++a) EXPECT_NEAR(volume.spacing[a], (std::array<double, 3>{0.5, 1, 2})[a], 1e-6);
    EXPECT_EQ(volume.origin, (std::array<double, 3>{1, 2, 3}));

    h.pixdim({1, 0.5, 1, 2});
    h.f32(256, 1);  // b = 1: 180 degrees about x, the a = 0 special case
    h.f32(264, 0);
    const fp::Volume turned = fp::readNifti(writeNii(h));
    const std::array<double, 9> diag{1, 0, 0, 0, -1, 0, 0, 0, -1};
    for (size_t i = 0; i < 9; ++i) EXPECT_NEAR(turned.direction[i], diag[i], 1e-6) << i;
}

TEST_F(NiftiReader, NegativePixdimFlipsTheAxis)
{
    Header h = baseHeader();
    h.pixdim({1, -0.5, 1, 2});
    const fp::Volume volume = fp::readNifti(writeNii(h));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{0.5, 1, 2}));
    EXPECT_EQ(volume.direction, (std::array<double, 9>{-1, 0, 0, 0, 1, 0, 0, 0, 1}));
}

TEST_F(NiftiReader, AcceptsFourDimensionsWithOneFrame)
{
    Header h = baseHeader();
    h.dim({4, 3, 2, 2, 1, 1, 1, 1});
    EXPECT_EQ(fp::readNifti(writeNii(h)).dims, (std::array<int64_t, 3>{3, 2, 2}));
}

TEST_F(NiftiReader, RefusesTwoDFourDMultiComponentAndRgb)
{
    Header h = baseHeader();
    h.dim({2, 3, 4, 1, 1, 1, 1, 1});
    expectInputError(writeNii(h), "dim", "this is a single 2-D image, not a 3-D volume");
    h.dim({4, 3, 2, 2, 5, 1, 1, 1});
    expectInputError(writeNii(h), "dim", "4-D (time series) volume of 5 frames; FetalPrint reads one 3-D volume");
    h.dim({5, 3, 2, 2, 1, 3, 1, 1});
    expectInputError(writeNii(h), "dim", "3 components per voxel");
    h = baseHeader();
    h.datatype(128, 24);
    expectInputError(writeNii(h), "datatype", "this file has 3 channels per voxel");
}

TEST_F(NiftiReader, NamesEveryMalformedField)
{
    const auto check = [&](const char* what, const std::function<void(Header&)>& change, const char* field,
                           const char* text) {
        SCOPED_TRACE(what);
        Header h = baseHeader();
        change(h);
        expectInputError(writeNii(h), field, text);
    };
    check("nifti2", [](Header& h) { h.i32(0, 540); }, "sizeof_hdr", "NIfTI-2");
    check("sizeof", [](Header& h) { h.i32(0, 100); }, "sizeof_hdr", "not a NIfTI-1");
    check("magic", [](Header& h) { h.magic("abc"); }, "magic", "n+1");
    check("rank0", [](Header& h) { h.dim({0, 3, 2, 2, 1, 1, 1, 1}); }, "dim", "1 to 7");
    check("rank8", [](Header& h) { h.dim({8, 3, 2, 2, 1, 1, 1, 1}); }, "dim", "1 to 7");
    check("rank1", [](Header& h) { h.dim({1, 3, 1, 1, 1, 1, 1, 1}); }, "dim", "1-D");
    check("dim0", [](Header& h) { h.dim({3, 3, 0, 2, 1, 1, 1, 1}); }, "dim", "dim[2] = 0");
    check("dimneg", [](Header& h) { h.dim({3, 3, 2, -2, 1, 1, 1, 1}); }, "dim", "at least 1");
    check("complex", [](Header& h) { h.datatype(32, 64); }, "datatype", "complex");
    check("int64", [](Header& h) { h.datatype(1024, 64); }, "datatype", "64-bit");
    check("unknown", [](Header& h) { h.datatype(999, 8); }, "datatype", "999");
    check("bitpix", [](Header& h) { h.datatype(2, 16); }, "bitpix", "does not match");
    check("voxinside", [](Header& h) { h.f32(108, 100); }, "vox_offset", "inside");
    check("voxfrac", [](Header& h) { h.f32(108, 352.5); }, "vox_offset", "whole number");
    check("voxnan", [](Header& h) { h.f32(108, NAN); }, "vox_offset", "whole number");
    check("voxneg", [](Header& h) { h.f32(108, -4); }, "vox_offset", "whole number");
    check("voxhuge", [](Header& h) { h.f32(108, 1e30); }, "vox_offset", "whole number");
    check("voxpast", [](Header& h) { h.f32(108, 4096); }, "data", "expected 12 bytes at offset 4096");
    check("pixzero", [](Header& h) { h.pixdim({1, 0.5, 0, 2}); }, "pixdim", "zero");
    check("pixnan", [](Header& h) { h.pixdim({1, NAN, 1, 2}); }, "pixdim", "finite");
    check("pixinf", [](Header& h) { h.pixdim({1, INFINITY, 1, 2}); }, "pixdim", "finite");
    check("srownan", [](Header& h) {
        h.i16(254, 1);
        h.srow(0, {NAN, 0, 0, 0});
        h.srow(1, {0, 1, 0, 0});
        h.srow(2, {0, 0, 1, 0});
    }, "srow_x", "finite");
    check("srowzero", [](Header& h) {
        h.i16(254, 1);
        h.srow(0, {1, 0, 0, 0});
        h.srow(1, {0, 1, 0, 0});
    }, "srow_x", "zero");
    check("quatnan", [](Header& h) {
        h.i16(252, 1);
        h.f32(260, NAN);
    }, "quatern_b", "finite");
    check("qpixzero", [](Header& h) {
        h.i16(252, 1);
        h.pixdim({1, 0.5, 1, 0});
    }, "pixdim", "zero");
    expectInputError(writeNii(baseHeader(), "short"), "data", "expected 12 bytes");
    fp::test::writeFile(dir / "tiny.nii", "abc");
    expectInputError(dir / "tiny.nii", "sizeof_hdr", "348-byte header");
    expectInputError(dir / "none.nii", "", "does not exist");
    fp::test::writeFile(dir / "junk.nii.gz", std::string("\x1f\x8b junk that is not deflate", 27));
    expectInputError(dir / "junk.nii.gz", "gzip", "corrupt");
}

TEST_F(NiftiReader, RefusesEveryTruncation)
{
    const std::string nii = niiFile(baseHeader(), basePayload());
    const std::string gz = gzipBytes(nii);
    for (const std::string* full : {&nii, &gz}) {
        // Shrinking one file in place is much cheaper than rewriting it for every length.
        fp::test::writeFile(dir / "cut.nii", *full);
        for (size_t length = full->size(); length-- > 0;) {
            std::filesystem::resize_file(dir / "cut.nii", length);
            EXPECT_THROW(fp::readNifti(dir / "cut.nii"), fp::InputError) << "length " << length;
        }
    }
}

TEST_F(NiftiReader, SurvivesEveryCorruptedHeaderByte)
{
    Header h = baseHeader();
    h.i16(252, 1);
    h.f32(264, 0.5);
    h.i16(254, 1);
    h.srow(0, {1, 0, 0, 5});
    h.srow(1, {0, 1, 0, 6});
    h.srow(2, {0, 0, 1, 7});
    const std::string full = niiFile(h, basePayload());
    const auto path = writeNii(h);
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    for (size_t at = 0; at < 352; ++at) {
        for (const char value : {'\x00', '\xFF', '\x7F', '\x80', '\x01', '\x40'}) {
            file.seekp(static_cast<std::streamoff>(at));
            file.put(value).flush();
            try {
                fp::readNifti(path);  // anything but a clean read or an InputError fails the test
            } catch (const fp::InputError&) {
            }
            file.seekp(static_cast<std::streamoff>(at));
            file.put(full[at]).flush();
        }
    }
}

TEST_F(NiftiReader, RefusesHugeClaimsBeforeAllocating)
{
    Header h = baseHeader();
    h.dim({3, 32767, 32767, 32767, 1, 1, 1, 1});
    expectInputError(writeNii(h), "dim", "more than the limit");
    fp::test::writeFile(dir / "huge.nii.gz", gzipBytes(niiFile(h, basePayload())));
    expectInputError(dir / "huge.nii.gz", "dim", "more than the limit");
    fp::ReadOptions options;
    options.max_voxels = 11;
    expectInputError(writeNii(baseHeader()), "dim", "more than the limit", options);
}

TEST(NiftiReaderRealData, ReadsGzippedHeadMri)
{
    FP_REQUIRE_SHARED_DATA();
    const auto path = fp::test::sharedDataDir() / "mri-head-small" / "someones_anatomy.nii.gz";
    const fp::Volume volume = fp::readNifti(path);
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{57, 67, 56}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{2.75, 2.75, 2.75}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{-78, -91, -91}));  // from the sform
    EXPECT_EQ(volume.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
    EXPECT_EQ(volume.mapping.source_type, "uint8 rescaled");

    // Gunzip independently: the uint8 bytes after the 352-byte header are kept as they are.
    const auto compressed = fp::test::readFile(path);
    std::vector<uint8_t> whole(352 + volume.voxels.size() + 1);
    z_stream z{};
    ASSERT_EQ(inflateInit2(&z, 15 + 16), Z_OK);
    z.next_in = const_cast<Bytef*>(compressed.data());
    z.avail_in = static_cast<uInt>(compressed.size());
    z.next_out = whole.data();
    z.avail_out = static_cast<uInt>(whole.size());
    ASSERT_EQ(::inflate(&z, Z_FINISH), Z_STREAM_END);
    ASSERT_EQ(z.total_out, 352 + volume.voxels.size());
    inflateEnd(&z);
    float slope;
    float inter;
    std::memcpy(&slope, whole.data() + 112, 4);
    std::memcpy(&inter, whole.data() + 116, 4);
    EXPECT_EQ(volume.voxels, std::vector<uint8_t>(whole.begin() + 352, whole.end() - 1));
    EXPECT_NEAR(volume.mapping.toSource(0), inter, 1e-6);
    EXPECT_NEAR(volume.mapping.toSource(255), 255.0 * slope + inter, 1e-4);
}

std::filesystem::path regression(const char* name) { return fp::test::sourceDir() / "tests/data/regressions" / name; }

TEST(NiftiReaderFuzzRegression, SpacingTooFineForFloat32IsReadThenRefusedByThePipeline)
{
    // fuzz_nifti: a big-endian qform header with pixdim[1] = 5.4e-20 mm hung buildPrintMesh in smoothing.
    const fp::Volume volume = fp::readNifti(regression("nifti-spacing-too-fine.nii"));
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{2, 2, 2}));
    EXPECT_NEAR(volume.spacing[0], 5.421e-20, 1e-23);
    try {
        fp::buildPrintMesh(volume, {});
        FAIL() << "expected an Error";
    } catch (const fp::Error& error) {
        EXPECT_EQ(error.field(), "spacing") << error.what();
    }
}

}  // namespace
