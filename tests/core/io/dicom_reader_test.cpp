#include "core/io/dicom_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/io/kretz_reader.h"
#include "core/io/volume_reader.h"
#include "support/dicom_writer.h"
#include "support/kretz_writer.h"
#include "support/test_support.h"

namespace {

using fp::test::DicomTestFrame;
using fp::test::DicomTestImage;
using Vec3 = std::array<double, 3>;

std::filesystem::path dicomData(const char* name) { return fp::test::sharedDataDir() / "dicom" / name; }

// Column a of the direction matrix.
Vec3 axis(const fp::Volume& volume, int a)
{
    return {volume.direction[a], volume.direction[3 + a], volume.direction[6 + a]};
}

void expectNear(const Vec3& actual, const Vec3& expected, double tolerance)
{
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

bool anyNoteContains(const fp::Volume& volume, const std::string& text)
{
    return std::any_of(volume.notes.begin(), volume.notes.end(),
                       [&](const std::string& note) { return note.find(text) != std::string::npos; });
}

// The reason of the InputError that reading throws ("<no error>" when it reads).
std::string readError(const std::filesystem::path& path, const fp::ReadOptions& options = {})
{
    try {
        fp::readVolume(path, options);
    } catch (const fp::InputError& error) {
        return error.what();
    }
    return "<no error>";
}

int16_t ramp(int c, int r, int k) { return static_cast<int16_t>(100 * k + 10 * r + c); }

DicomTestImage smallImage()
{
    DicomTestImage image;
    image.samples.assign(size_t{image.rows} * image.columns, 0);
    return image;
}

DicomTestImage enhancedImage(const std::vector<DicomTestFrame>& frames);

std::vector<Vec3> axialPositions(const std::vector<double>& z)
{
    std::vector<Vec3> positions;
    for (double v : z) positions.push_back({-10.0, 20.0, v});
    return positions;
}

// ---- the real files in ../shared/data/dicom (what its README says each must give) -----------------------------

TEST(DicomReader, CtSeriesFromPositions)
{
    FP_REQUIRE_SHARED_DATA();
    const fp::Volume volume = fp::readVolume(dicomData("ct-head-phantom-axial"));
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{512, 512, 28}));
    EXPECT_NEAR(volume.spacing[0], 0.451171875, 1e-9);
    EXPECT_NEAR(volume.spacing[1], 0.451171875, 1e-9);
    EXPECT_NEAR(volume.spacing[2], 5.0, 1e-6);
    expectNear(axis(volume, 0), {1, 0, 0}, 1e-9);
    expectNear(axis(volume, 1), {0, 1, 0}, 1e-9);
    expectNear(axis(volume, 2), {0, 0, 1}, 1e-9);
    expectNear(volume.origin, {-115.5, -1.85, 696.21}, 1e-6);
    expectNear(volume.toPhysical(511, 511, 27), {115.05, 228.70, 831.21}, 0.01);
    EXPECT_NEAR(volume.mapping.toSource(0), -1024.0, 1e-6);
    EXPECT_NEAR(volume.mapping.toSource(255), 782.0, 1e-6);
    const auto above = std::count_if(volume.voxels.begin(), volume.voxels.end(),
                                     [&](uint8_t v) { return volume.mapping.toSource(v) > -300.0; });
    EXPECT_NEAR(static_cast<double>(above) / static_cast<double>(volume.voxelCount()), 0.11, 0.02);
    EXPECT_TRUE(anyNoteContains(volume, "28 slices"));
    EXPECT_TRUE(anyNoteContains(volume, "skipped 2 non-DICOM"));
    EXPECT_FALSE(volume.mirrored());
}

TEST(DicomReader, MrSeriesSpacingIncludesTheGap)
{
    FP_REQUIRE_SHARED_DATA();
    const fp::Volume volume = fp::readVolume(dicomData("mr-head-sag-t1"));
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{256, 256, 35}));
    EXPECT_NEAR(volume.spacing[0], 1.015625, 1e-9);
    EXPECT_NEAR(volume.spacing[2], 4.8, 1e-4);  // SliceThickness says 4
    expectNear(axis(volume, 0), {0, 1, 0}, 1e-6);
    expectNear(axis(volume, 1), {0, 0, -1}, 1e-6);
    expectNear(axis(volume, 2), {-1, 0, 0}, 1e-6);
    expectNear(volume.origin, {81.6, -130, 130}, 1e-3);                 // file 0035
    expectNear(volume.toPhysical(0, 0, 34), {-81.6, -130, 130}, 1e-3);  // file 0001
    EXPECT_NEAR(volume.mapping.toSource(255), 1948.0, 1e-6);
}

TEST(DicomReader, JpegLosslessSeriesGivesIdenticalVoxels)
{
    FP_REQUIRE_SHARED_DATA();
    const fp::Volume plain = fp::readVolume(dicomData("mr-head-sag-t1"));
    const fp::Volume jpeg = fp::readVolume(dicomData("mr-head-sag-t1-jpegll"));
    EXPECT_EQ(jpeg.dims, plain.dims);
    EXPECT_EQ(jpeg.origin, plain.origin);
    EXPECT_EQ(jpeg.direction, plain.direction);
    EXPECT_EQ(jpeg.mapping.offset, plain.mapping.offset);
    EXPECT_EQ(jpeg.mapping.scale, plain.mapping.scale);
    EXPECT_TRUE(jpeg.voxels == plain.voxels);
    EXPECT_TRUE(anyNoteContains(jpeg, "1.2.840.10008.1.2.4.70"));
}

TEST(DicomReader, ObliqueEnhancedMrFromPerFrameGroups)
{
    FP_REQUIRE_SHARED_DATA();
    const fp::Volume volume = fp::readVolume(dicomData("mr-enhanced-philips-pcasl/1901_WIP_3DpCASL_real.dcm"));
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{96, 96, 40}));
    EXPECT_NEAR(volume.spacing[0], 2.5, 1e-9);
    EXPECT_NEAR(volume.spacing[2], 4.0, 1e-3);
    expectNear(axis(volume, 0), {0.9974, 0.0387, 0.0608}, 1e-4);
    expectNear(axis(volume, 1), {-0.0386, 0.9993, -0.0024}, 1e-4);
    expectNear(axis(volume, 2), {-0.0609, 0.0000, 0.9981}, 1e-4);
    expectNear(volume.origin, {-109.645, -126.079, -53.042}, 1e-3);
    expectNear(volume.toPhysical(0, 0, 39), {-119.139, -126.079, 102.668}, 0.01);
    EXPECT_NEAR(volume.mapping.toSource(0), 0.0, 1e-9);
    EXPECT_NEAR(volume.mapping.toSource(255), 403.1, 1e-3);  // RescaleSlope 0.1 on stored 0..4031
}

TEST(DicomReader, EnhancedCtSortsFramesAlongTheNormal)
{
    FP_REQUIRE_SHARED_DATA();
    const fp::Volume volume = fp::readVolume(dicomData("ct-enhanced-2frame/eCT_Supplemental.dcm"));
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{512, 512, 2}));
    EXPECT_NEAR(volume.spacing[0], 0.388672, 1e-6);
    EXPECT_NEAR(volume.spacing[2], 10.0, 1e-6);
    expectNear(axis(volume, 0), {-1, 0, 0}, 1e-9);
    expectNear(axis(volume, 1), {0, 1, 0}, 1e-9);
    expectNear(axis(volume, 2), {0, 0, -1}, 1e-9);
    expectNear(volume.origin, {99.5, -301.5, -149}, 1e-6);  // frame 2 comes first along the normal
    EXPECT_NEAR(volume.mapping.toSource(0), -1024.0, 1e-6);
    EXPECT_NEAR(volume.mapping.toSource(255), 172.0, 1e-6);
}

TEST(DicomReader, TwoDUltrasoundAndCineAreRefusedWithTheReason)
{
    FP_REQUIRE_SHARED_DATA();
    for (const char* name : {"us-2d-ge-logiq/US1_UNCR.dcm", "us-2d-ge-logiq/US1_J2KR.dcm"})
        EXPECT_NE(readError(dicomData(name)).find("a 2D picture, not a 3D volume: export the volume"), std::string::npos)
            << name;
    const std::string cine = readError(dicomData("us-2d-cine-sonosite/examples_ybr_color.dcm"));
    EXPECT_NE(cine.find("2D cine loop (30 frames over time), not a 3D volume"), std::string::npos) << cine;
    EXPECT_NE(readError(dicomData("us-2d-ge-logiq")).find("a 2D picture"), std::string::npos);
}

TEST(DicomReader, OneSliceOpensItsSeries)
{
    FP_REQUIRE_SHARED_DATA();
    const fp::Volume volume = fp::readVolume(dicomData("ct-head-phantom-axial/I10"));  // no extension: magic
    EXPECT_EQ(volume.dims[2], 28);
    EXPECT_TRUE(anyNoteContains(volume, "I10 is one slice"));
}

// ---- files made here -------------------------------------------------------------------------------------------

TEST(DicomReader, SeriesSortedByPositionWithRescale)
{
    fp::test::TempDir dir;
    DicomTestImage base = smallImage();
    base.slope = 2.0;
    base.intercept = -100.0;
    // Written out of order; positions 3 mm apart along z.
    fp::test::writeDicomSeries(dir / "s", base, axialPositions({6.0, 0.0, 9.0, 3.0}), ramp);
    fp::test::writeFile(dir / "s" / "README.txt", std::string("not DICOM"));
    const fp::Volume volume = fp::readVolume(dir / "s");
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{5, 6, 4}));
    EXPECT_DOUBLE_EQ(volume.spacing[2], 3.0);
    expectNear(volume.origin, {-10, 20, 0}, 1e-9);
    // Slice written second (z = 0, k = 1) comes first; its value at (c, r) is 2 * (100 + 10 r + c) - 100.
    const auto value = [&](int64_t x, int64_t y, int64_t z) { return volume.mapping.toSource(volume.at(x, y, z)); };
    EXPECT_NEAR(value(0, 0, 0), 2.0 * 100 - 100, 2.0 / volume.mapping.scale);
    EXPECT_NEAR(value(4, 5, 1), 2.0 * (300 + 54) - 100, 2.0 / volume.mapping.scale);
    EXPECT_NEAR(value(4, 5, 3), 2.0 * (200 + 54) - 100, 2.0 / volume.mapping.scale);
    EXPECT_NE(volume.mapping.source_type.find("rescaled"), std::string::npos);
}

// A series of 3 slices whose samples are ramp(), stored as int16 or as float32 (FloatPixelData).
void writeRampSeries(const std::filesystem::path& folder, bool as_float, double slope, double intercept)
{
    std::filesystem::create_directories(folder);
    for (int k = 0; k < 3; ++k) {
        DicomTestImage image = smallImage();
        image.slope = slope;
        image.intercept = intercept;
        image.position = Vec3{0.0, 0.0, 2.0 * k};
        image.sop_instance_uid = image.series_uid + "." + std::to_string(k + 1);
        for (int r = 0; r < image.rows; ++r)
            for (int c = 0; c < image.columns; ++c) {
                image.samples[static_cast<size_t>(r) * image.columns + c] = ramp(c, r, k);
                if (as_float) image.float_samples.push_back(static_cast<float>(ramp(c, r, k)));
            }
        fp::test::writeDicom(folder / ("slice" + std::to_string(k) + ".dcm"), image);
    }
}

TEST(DicomReader, FloatPixelDataIsMappedAsIntegerDataAre)
{
    fp::test::TempDir dir;
    writeRampSeries(dir / "int", false, 2.0, -100.0);
    writeRampSeries(dir / "float", true, 2.0, -100.0);
    const fp::Volume integer = fp::readVolume(dir / "int");
    const fp::Volume floating = fp::readVolume(dir / "float");
    EXPECT_EQ(floating.dims, integer.dims);
    EXPECT_EQ(floating.voxels, integer.voxels);
    EXPECT_DOUBLE_EQ(floating.mapping.offset, integer.mapping.offset);
    EXPECT_DOUBLE_EQ(floating.mapping.scale, integer.mapping.scale);
    EXPECT_EQ(floating.mapping.source_type, "float32 rescaled");
    EXPECT_TRUE(anyNoteContains(floating, "FloatPixelData (7FE0,0008): float32 samples, their finite range mapped "
                                          "linearly to 0-255 as integer samples are"));
    // Double floats in an enhanced file give what int16 samples of the same values give.
    DicomTestImage image = enhancedImage({{{0, 0, 0}}, {{-2, 0, 0}}, {{-4, 0, 0}}});
    fp::test::writeDicom(dir / "int.dcm", image);
    for (int16_t v : image.samples) image.double_samples.push_back(v);
    fp::test::writeDicom(dir / "double.dcm", image);
    const fp::Volume int_enhanced = fp::readVolume(dir / "int.dcm");
    const fp::Volume double_enhanced = fp::readVolume(dir / "double.dcm");
    EXPECT_EQ(double_enhanced.voxels, int_enhanced.voxels);
    EXPECT_DOUBLE_EQ(double_enhanced.mapping.toSource(255), int_enhanced.mapping.toSource(255));
    EXPECT_TRUE(anyNoteContains(double_enhanced, "DoubleFloatPixelData (7FE0,0009): float64 samples"));
}

TEST(DicomReader, NonFiniteFloatSamplesAreNoDataAndTheNoteNamesTheFileAndField)
{
    fp::test::TempDir dir;
    DicomTestImage image = enhancedImage({{{0, 0, 0}}, {{-2, 0, 0}}});
    for (int16_t v : image.samples) image.float_samples.push_back(v);
    image.float_samples[3] = std::numeric_limits<float>::quiet_NaN();
    image.float_samples[40] = std::numeric_limits<float>::infinity();
    fp::test::writeDicom(dir / "nan.dcm", image);
    const fp::Volume volume = fp::readVolume(dir / "nan.dcm");
    EXPECT_EQ(volume.mapping.non_finite_samples, 2);
    EXPECT_EQ(volume.voxels[3], 0);
    EXPECT_TRUE(anyNoteContains(volume, "FloatPixelData (7FE0,0008): float32 samples, their finite range mapped "
                                        "linearly to 0-255 as integer samples are; 2 NaN or infinite samples read as "
                                        "0 (no data), e.g. in " + (dir / "nan.dcm").string()));
    // Finite values keep the integer mapping: 10 (x 0.5 rescale) at the darkest voxels.
    EXPECT_NEAR(volume.mapping.toSource(0), 5.0, 1e-6);
}

TEST(DicomReader, ShortOrMislabelledFloatPixelDataIsRefused)
{
    fp::test::TempDir dir;
    DicomTestImage image = enhancedImage({{{0, 0, 0}}, {{-2, 0, 0}}});
    for (int16_t v : image.samples) image.float_samples.push_back(v);
    const auto whole = fp::test::encodeDicom(image);
    image.float_samples.resize(image.float_samples.size() - 2);
    fp::test::writeDicom(dir / "short.dcm", image);
    EXPECT_NE(readError(dir / "short.dcm").find("FloatPixelData (7FE0,0008): holds 232 bytes; 5 x 6 x 2 samples of 32 "
                                                "bits need 240"),
              std::string::npos)
        << readError(dir / "short.dcm");
    // BitsAllocated 16 with float data.
    std::vector<uint8_t> bytes = whole;
    const uint8_t bits32[] = {0x28, 0x00, 0x00, 0x01, 'U', 'S', 0x02, 0x00, 0x20, 0x00};
    const auto at = std::search(bytes.begin(), bytes.end(), std::begin(bits32), std::end(bits32));
    ASSERT_NE(at, bytes.end());
    *(at + 8) = 0x10;
    fp::test::writeFile(dir / "bits.dcm", bytes);
    EXPECT_NE(readError(dir / "bits.dcm").find("BitsAllocated (0028,0100): is 16, but FloatPixelData (7FE0,0008) holds "
                                               "32-bit floats"),
              std::string::npos)
        << readError(dir / "bits.dcm");
    // Every truncation is an InputError.
    for (size_t size = 0; size < whole.size(); size += (size < 200 ? 1 : 5)) {
        fp::test::writeFile(dir / "cut.dcm",
                            std::vector<uint8_t>(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(size)));
        const std::string field = fp::test::inputErrorField([&] { fp::readVolume(dir / "cut.dcm"); });
        EXPECT_TRUE(field != "<other exception>" && field != "<no error>") << size << ": " << field;
    }
}

TEST(DicomReader, MonochromeOneIsInvertedAfterTheRescale)
{
    fp::test::TempDir dir;
    DicomTestImage base = smallImage();
    base.slope = 2.0;
    base.intercept = -100.0;
    fp::test::writeDicomSeries(dir / "m2", base, axialPositions({0, 1, 2}), ramp);
    base.photometric = "MONOCHROME1";
    fp::test::writeDicomSeries(dir / "m1", base, axialPositions({0, 1, 2}), ramp);
    const fp::Volume m2 = fp::readVolume(dir / "m2");
    const fp::Volume m1 = fp::readVolume(dir / "m1");
    ASSERT_EQ(m1.voxels.size(), m2.voxels.size());
    for (size_t i = 0; i < m1.voxels.size(); ++i) ASSERT_EQ(m1.voxels[i], 255 - m2.voxels[i]) << i;
    // The lowest stored value (slice 0, row 0, column 0: 2 * 0 - 100) is white; toSource still gives file values.
    EXPECT_EQ(m1.at(0, 0, 0), 255);
    EXPECT_NEAR(m1.mapping.toSource(255), -100.0, 1e-9);
    EXPECT_NEAR(m1.mapping.toSource(0), 2.0 * (200 + 54) - 100, 1e-9);
    EXPECT_NEAR(m1.mapping.toSource(m1.at(4, 5, 1)), 2.0 * (100 + 54) - 100, 1.0 / std::abs(m1.mapping.scale));
    EXPECT_TRUE(anyNoteContains(m1, "MONOCHROME1 (the lowest value is white): the grey scale is inverted after the "
                                    "rescale"));
    EXPECT_FALSE(anyNoteContains(m2, "MONOCHROME1"));
    // A series mixing both is refused, naming both slices.
    std::filesystem::copy_file(dir / "m2" / "slice001.dcm", dir / "m1" / "slice001.dcm",
                               std::filesystem::copy_options::overwrite_existing);
    const std::string error = readError(dir / "m1");
    EXPECT_NE(error.find("PhotometricInterpretation (0028,0004): "), std::string::npos) << error;
    EXPECT_NE(error.find("one grey scale is inverted and the other not"), std::string::npos) << error;
}

TEST(DicomReader, SeveralSeriesReadsTheLargestAndSaysSo)
{
    fp::test::TempDir dir;
    DicomTestImage base = smallImage();
    fp::test::writeDicomSeries(dir.path(), base, axialPositions({0, 1, 2}), ramp);
    base.series_uid = "1.2.826.0.1.3680043.9.7777.2";
    base.series_number = 2;
    base.sop_instance_uid = "x";
    // A second, larger series in the same folder (names differ: slice00N of another series would collide).
    fp::test::TempDir other;
    fp::test::writeDicomSeries(other.path(), base, axialPositions({0, 2, 4, 6, 8}), ramp);
    for (const auto& entry : std::filesystem::directory_iterator(other.path()))
        std::filesystem::copy_file(entry.path(), dir / ("b-" + entry.path().filename().string()));
    const fp::Volume volume = fp::readVolume(dir.path());
    EXPECT_EQ(volume.dims[2], 5);
    EXPECT_DOUBLE_EQ(volume.spacing[2], 2.0);
    EXPECT_TRUE(anyNoteContains(volume, "series 2 (CT), 5 slices"));
    EXPECT_TRUE(anyNoteContains(volume, "other series in the folder, not read: [1] series 1 (CT), 3 slices"));
    ASSERT_EQ(volume.series.options.size(), 2u);
    EXPECT_EQ(volume.series.chosen, 0);
    EXPECT_EQ(volume.series.options[1], "series 1 (CT), 3 slices, UID 1.2.826.0.1.3680043.9.7777.1");
}

// A folder with a 3-slice series (UID ...1) and a 5-slice one (UID ...2).
void writeTwoSeries(const std::filesystem::path& folder)
{
    DicomTestImage base = smallImage();
    fp::test::writeDicomSeries(folder, base, axialPositions({0, 1, 2}), ramp);
    base.series_uid = "1.2.826.0.1.3680043.9.7777.2";
    base.series_number = 2;
    fp::test::TempDir other;
    fp::test::writeDicomSeries(other.path(), base, axialPositions({0, 2, 4, 6, 8}), ramp);
    for (const auto& entry : std::filesystem::directory_iterator(other.path()))
        std::filesystem::copy_file(entry.path(), folder / ("b-" + entry.path().filename().string()));
}

TEST(DicomReader, SeriesIsChosenByIndexOrUid)
{
    fp::test::TempDir dir;
    writeTwoSeries(dir.path());
    fp::ReadOptions options;
    options.series = 1;
    const fp::Volume by_index = fp::readVolume(dir.path(), options);
    EXPECT_EQ(by_index.dims[2], 3);
    EXPECT_EQ(by_index.series.chosen, 1);
    EXPECT_TRUE(anyNoteContains(by_index, "(series [1] was chosen)"));
    options = {};
    options.series_uid = "1.2.826.0.1.3680043.9.7777.1";
    EXPECT_EQ(fp::readVolume(dir.path(), options).dims[2], 3);
    // One slice opened with a choice reads the folder's choice.
    options = {};
    options.series = 0;
    EXPECT_EQ(fp::readVolume(dir / "slice000.dcm", options).dims[2], 5);
    EXPECT_EQ(fp::readVolume(dir / "slice000.dcm").dims[2], 3);
}

TEST(DicomReader, ABadSeriesChoiceListsTheSeriesThatExist)
{
    fp::test::TempDir dir;
    writeTwoSeries(dir.path());
    fp::ReadOptions options;
    options.series = 2;
    const std::string error = readError(dir.path(), options);
    EXPECT_NE(error.find(": series: there is no series 2; there are 2 series: [0] series 2 (CT), 5 slices, UID "
                         "1.2.826.0.1.3680043.9.7777.2; [1] series 1 (CT), 3 slices, UID 1.2.826.0.1.3680043.9.7777.1"),
              std::string::npos)
        << error;
    EXPECT_EQ(error.find('\n'), std::string::npos);
    options = {};
    options.series_uid = "1.2.3";
    EXPECT_NE(readError(dir.path(), options).find("no series has the UID \"1.2.3\"; there are 2 series: [0]"),
              std::string::npos);
    options = {};
    options.volume = 1;
    EXPECT_NE(readError(dir.path(), options).find("volume: there is no volume 1: this holds one volume"),
              std::string::npos);
}

TEST(DicomReader, UnevenSpacingIsRefused)
{
    fp::test::TempDir dir;
    fp::test::writeDicomSeries(dir.path(), smallImage(), axialPositions({0, 2, 4, 8, 10}), ramp);
    const std::string error = readError(dir.path());
    EXPECT_NE(error.find("ImagePositionPatient (0020,0032): uneven slice spacing: gaps from 2 mm to 4 mm"),
              std::string::npos)
        << error;
}

TEST(DicomReader, TiltedSeriesIsRefused)
{
    fp::test::TempDir dir;
    std::vector<Vec3> positions;
    for (int k = 0; k < 5; ++k) positions.push_back({0.0, 2.0 * k * std::tan(15.0 * M_PI / 180.0), 2.0 * k});
    fp::test::writeDicomSeries(dir.path(), smallImage(), positions, ramp);
    const std::string error = readError(dir.path());
    EXPECT_NE(error.find("sheared by 15.0 degrees against their normal (gantry tilt)"), std::string::npos) << error;
}

TEST(DicomReader, DuplicatePositionsAndOneSliceAreRefused)
{
    fp::test::TempDir dir;
    fp::test::writeDicomSeries(dir / "dup", smallImage(), axialPositions({0, 1, 1, 2}), ramp);
    EXPECT_NE(readError(dir / "dup").find("lie at the same position"), std::string::npos);
    fp::test::writeDicomSeries(dir / "one", smallImage(), axialPositions({0}), ramp);
    EXPECT_NE(readError(dir / "one").find("a single 2D slice, not a 3D volume"), std::string::npos);
    EXPECT_NE(readError(dir / "one" / "slice000.dcm").find("a single 2D slice"), std::string::npos);
}

DicomTestImage enhancedImage(const std::vector<DicomTestFrame>& frames)
{
    DicomTestImage image = smallImage();
    image.sop_class_uid = "1.2.840.10008.5.1.4.1.1.4.1";  // Enhanced MR
    image.modality = "MR";
    image.orientation = std::array<double, 6>{0, 1, 0, 0, 0, -1};  // sagittal: normal (-1, 0, 0)
    image.slope = 0.5;
    image.frames = frames;
    image.samples.resize(size_t{image.rows} * image.columns * frames.size());
    for (size_t f = 0; f < frames.size(); ++f)
        std::fill_n(image.samples.begin() + static_cast<std::ptrdiff_t>(f * image.rows * image.columns),
                    image.rows * image.columns, static_cast<int16_t>(10 * (f + 1)));
    return image;
}

TEST(DicomReader, EnhancedMultiFrameVolumeIsStackedFromItsFrames)
{
    fp::test::TempDir dir;
    // Frames written in shuffled order along x; the normal is -x, so x = 4 comes first.
    const DicomTestImage image = enhancedImage({{{0, 0, 0}}, {{4, 0, 0}}, {{2, 0, 0}}});
    fp::test::writeDicom(dir / "enhanced.dcm", image);
    const fp::Volume volume = fp::readVolume(dir / "enhanced.dcm");
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{5, 6, 3}));
    EXPECT_DOUBLE_EQ(volume.spacing[2], 2.0);
    expectNear(volume.origin, {4, 0, 0}, 1e-9);
    expectNear(axis(volume, 2), {-1, 0, 0}, 1e-12);
    // Frame values 10, 20, 30 (x 0.5 rescale): stacked as frame 2 (x=4), frame 3 (x=2), frame 1 (x=0).
    EXPECT_NEAR(volume.mapping.toSource(volume.at(0, 0, 0)), 10.0, 0.1);
    EXPECT_NEAR(volume.mapping.toSource(volume.at(0, 0, 1)), 15.0, 0.1);
    EXPECT_NEAR(volume.mapping.toSource(volume.at(0, 0, 2)), 5.0, 0.1);
    EXPECT_TRUE(anyNoteContains(volume, "3 frames, one volume"));
}

TEST(DicomReader, FunctionalGroupsWithVrUnAreParsedAsSequences)
{
    // GDCM keeps a UN value as bytes and parses a new sequence from them on request; the positions read from
    // it must come from that sequence while it is alive (the ASan build catches a dangling item).
    fp::test::TempDir dir;
    DicomTestImage image = enhancedImage({{{0, 0, 0}}, {{4, 0, 0}}, {{2, 0, 0}}});
    image.un_plane_position = true;
    fp::test::writeDicom(dir / "un.dcm", image);
    const fp::Volume volume = fp::readVolume(dir / "un.dcm");
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{5, 6, 3}));
    EXPECT_DOUBLE_EQ(volume.spacing[2], 2.0);
    expectNear(volume.origin, {4, 0, 0}, 1e-9);
    EXPECT_NEAR(volume.mapping.toSource(volume.at(0, 0, 0)), 10.0, 0.1);
}

TEST(DicomReader, SeveralVolumesInOneFileReadsOneAndListsThem)
{
    fp::test::TempDir dir;
    std::vector<DicomTestFrame> frames;
    for (uint32_t t = 1; t <= 2; ++t) {
        for (int k = 0; k < (t == 1 ? 3 : 4); ++k) frames.push_back({{-2.0 * k, 0, 0}, "1", t});
    }
    fp::test::writeDicom(dir / "4d.dcm", enhancedImage(frames));
    const fp::Volume volume = fp::readVolume(dir / "4d.dcm");
    EXPECT_EQ(volume.dims[2], 4);
    EXPECT_TRUE(anyNoteContains(volume, "7 frames in 2 volumes"));
    EXPECT_TRUE(anyNoteContains(volume, "read volume [1] (4 frames, stack \"1\", time point 2), the one with the most "
                                        "frames; the others: [0] (3 frames, stack \"1\", time point 1)"));
    EXPECT_EQ(volume.volumes.options, (std::vector<std::string>{"3 frames, stack \"1\", time point 1",
                                                                "4 frames, stack \"1\", time point 2"}));
    EXPECT_EQ(volume.volumes.chosen, 1);
    fp::ReadOptions options;
    options.volume = 0;
    const fp::Volume chosen = fp::readVolume(dir / "4d.dcm", options);
    EXPECT_EQ(chosen.dims[2], 3);
    EXPECT_EQ(chosen.volumes.chosen, 0);
    EXPECT_TRUE(anyNoteContains(chosen, "read volume [0] (3 frames, stack \"1\", time point 1) as chosen"));
    options.volume = 2;
    const std::string error = readError(dir / "4d.dcm", options);
    EXPECT_NE(error.find("volume: there is no volume 2; the file holds 2 volumes: [0] 3 frames, stack \"1\", time "
                         "point 1; [1] 4 frames, stack \"1\", time point 2"),
              std::string::npos)
        << error;
    options = {};
    options.series = 1;
    EXPECT_NE(readError(dir / "4d.dcm", options).find("series: there is no series 1: this file holds one"),
              std::string::npos);
    // Repeated positions without time indices split by repeat.
    std::vector<DicomTestFrame> repeats;
    for (int rep = 0; rep < 2; ++rep) {
        for (int k = 0; k < 3; ++k) repeats.push_back({{-2.0 * k, 0, 0}});
    }
    fp::test::writeDicom(dir / "repeats.dcm", enhancedImage(repeats));
    const fp::Volume first = fp::readVolume(dir / "repeats.dcm");
    EXPECT_EQ(first.dims[2], 3);
    EXPECT_TRUE(anyNoteContains(first, "6 frames in 2 volumes"));
}

TEST(DicomReader, VolusonDicomReadsTheKretzFileItCarries)
{
    fp::test::TempDir dir;
    std::vector<uint8_t> voxels(size_t{4} * 5 * 6);
    for (size_t n = 0; n < voxels.size(); ++n) voxels[n] = static_cast<uint8_t>(3 * n);
    const auto kretz = fp::test::encodeKretz(fp::test::kretzCartesianItems({4, 5, 6}, 0.6, voxels));
    fp::test::writeFile(dir / "direct.vol", kretz);
    DicomTestImage image = smallImage();
    image.modality = "US";
    image.sop_class_uid = "1.2.840.10008.5.1.4.1.1.6.1";  // the 2D screenshot a Voluson file also carries
    image.kretz = kretz;
    fp::test::writeDicom(dir / "voluson", image);  // no extension: found by its magic
    const fp::Volume direct = fp::readVolume(dir / "direct.vol");
    const fp::Volume wrapped = fp::readVolume(dir / "voluson");
    EXPECT_EQ(wrapped.dims, direct.dims);
    EXPECT_EQ(wrapped.spacing, direct.spacing);
    EXPECT_TRUE(wrapped.voxels == direct.voxels);
    EXPECT_TRUE(anyNoteContains(wrapped, "Voluson 3D DICOM"));
    // A broken Kretz payload is named by the DICOM file and the private tag.
    image.kretz.resize(40);
    fp::test::writeDicom(dir / "broken.dcm", image);
    EXPECT_EQ(fp::test::inputErrorField([&] { fp::readVolume(dir / "broken.dcm"); }).rfind("Kretz data (7FE1,1101)", 0),
              0u);
}

TEST(DicomReader, NonImageAndMissingPixelDataAreRefused)
{
    fp::test::TempDir dir;
    DicomTestImage report = smallImage();
    report.sop_class_uid = "1.2.840.10008.5.1.4.1.1.88.22";  // Enhanced SR
    report.modality = "SR";
    report.image_attributes = false;
    fp::test::writeDicom(dir / "report.dcm", report);
    const std::string error = readError(dir / "report.dcm");
    EXPECT_NE(error.find("holds no image (Enhanced SR"), std::string::npos) << error;
    DicomTestImage no_pixels = smallImage();
    no_pixels.pixel_data = false;
    fp::test::writeDicom(dir / "nopixels.dcm", no_pixels);
    EXPECT_EQ(fp::test::inputErrorField([&] { fp::readVolume(dir / "nopixels.dcm"); }), "PixelData (7FE0,0010)");
}

TEST(DicomReader, EveryTruncationIsAnInputError)
{
    fp::test::TempDir dir;
    const auto bytes = fp::test::encodeDicom(enhancedImage({{{0, 0, 0}}, {{-1, 0, 0}}}));
    ASSERT_EQ(fp::test::inputErrorField([&] {
                  fp::test::writeFile(dir / "whole.dcm", bytes);
                  fp::readVolume(dir / "whole.dcm");
              }),
              "<no error>");
    for (size_t size = 0; size < bytes.size(); size += (size < 200 ? 1 : 7)) {
        fp::test::writeFile(dir / "cut.dcm", std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(size)));
        const std::string field = fp::test::inputErrorField([&] { fp::readVolume(dir / "cut.dcm"); });
        EXPECT_TRUE(field != "<other exception>" && field != "<no error>") << size << ": " << field;
    }
}

TEST(DicomReader, TruncatedSliceInAFolderNamesTheFile)
{
    fp::test::TempDir dir;
    fp::test::writeDicomSeries(dir.path(), smallImage(), axialPositions({0, 1, 2}), ramp);
    auto bytes = fp::test::readFile(dir / "slice001.dcm");
    bytes.resize(bytes.size() - 11);
    fp::test::writeFile(dir / "slice001.dcm", bytes);
    const std::string error = readError(dir.path());
    EXPECT_NE(error.find("slice001.dcm: (7FE0,0010): claims"), std::string::npos) << error;
}

TEST(DicomReader, VoxelCapIsCheckedBeforeDecoding)
{
    fp::test::TempDir dir;
    fp::test::writeDicomSeries(dir.path(), smallImage(), axialPositions({0, 1, 2}), ramp);
    fp::ReadOptions options;
    options.max_voxels = 5 * 6 * 2;
    EXPECT_NE(readError(dir.path(), options).find("more than the limit"), std::string::npos);
}

TEST(DicomReader, EmptyFolderSaysSo)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "notes.txt", std::string("hello"));
    EXPECT_NE(readError(dir.path()).find("no DICOM image files in this folder"), std::string::npos);
}

}  // namespace
