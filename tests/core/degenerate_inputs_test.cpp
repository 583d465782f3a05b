// Degenerate volumes and geometry: each gives one clear message naming the field, or a printable file; never an
// empty or broken STL. The decisions are documented in docs/bad_inputs.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/mesh/mesh_check.h"
#include "core/pipeline.h"
#include "core/io/stl.h"
#include "core/io/volume_reader.h"
#include "support/test_support.h"

namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

fp::Volume filled(std::array<int64_t, 3> dims, uint8_t value)
{
    fp::Volume volume;
    volume.dims = dims;
    volume.voxels.assign(static_cast<size_t>(volume.voxelCount()), value);
    return volume;
}

// Dark fluid (20) with a bright (200) ball of radius 5 off centre, in a 20³ volume.
fp::Volume ball()
{
    fp::Volume volume = filled({20, 20, 20}, 20);
    for (int64_t z = 0; z < 20; ++z)
        for (int64_t y = 0; y < 20; ++y)
            for (int64_t x = 0; x < 20; ++x) {
                const double dx = x - 8.0, dy = y - 10.0, dz = z - 10.0;
                if (dx * dx + dy * dy + dz * dz <= 25.0) volume.voxels[volume.index(x, y, z)] = 200;
            }
    return volume;
}

fp::PipelineOptions withThreshold(int threshold)
{
    fp::PipelineOptions options;
    options.threshold = threshold;
    return options;
}

// The Error buildPrintMesh throws: its field and message. Fails the test when nothing is thrown.
fp::Error buildError(const fp::Volume& volume, const fp::PipelineOptions& options = {})
{
    try {
        fp::buildPrintMesh(volume, options);
    } catch (const fp::Error& error) {
        return error;
    }
    ADD_FAILURE() << "expected an fp::Error";
    return fp::Error("", "", "");
}

bool contains(const fp::Error& error, const std::string& text)
{
    return std::string(error.what()).find(text) != std::string::npos;
}

std::string floatBytes(const std::vector<float>& values)
{
    std::string bytes(values.size() * 4, '\0');
    std::memcpy(bytes.data(), values.data(), bytes.size());
    return bytes;
}

// A float32 .mha file (little endian, LOCAL data) of the given dims and spacing line.
std::filesystem::path writeFloatMha(const fp::test::TempDir& dir, const std::string& name, std::array<int64_t, 3> dims,
                                    const std::vector<float>& values, const std::string& spacing = "1 1 1")
{
    const std::string header = "ObjectType = Image\nNDims = 3\nDimSize = " + std::to_string(dims[0]) + " " +
                               std::to_string(dims[1]) + " " + std::to_string(dims[2]) +
                               "\nElementSpacing = " + spacing +
                               "\nElementType = MET_FLOAT\nBinaryDataByteOrderMSB = False\nElementDataFile = LOCAL\n";
    fp::test::writeFile(dir / name, header + floatBytes(values));
    return dir / name;
}

// The ball as float32 samples: 0 outside, 100.5 inside.
std::vector<float> ballFloats()
{
    const fp::Volume volume = ball();
    std::vector<float> values(volume.voxels.size());
    for (size_t i = 0; i < values.size(); ++i) values[i] = volume.voxels[i] == 200 ? 100.5f : 0.0f;
    return values;
}

void expectPrintable(const fp::PrintMesh& result)
{
    EXPECT_TRUE(result.check.printable()) << result.check.problems();
    fp::test::TempDir dir;
    const fp::MeshCheck file = fp::exportPrintableStl(dir / "out.stl", result.mesh, "test").check;
    EXPECT_TRUE(file.printable()) << file.problems();
}

TEST(DegenerateInputs, AllZeroVolumeIsBlank)
{
    const fp::Error error = buildError(filled({16, 16, 16}, 0));
    EXPECT_EQ(error.field(), "volume");
    EXPECT_TRUE(contains(error, "every voxel is 0")) << error.what();
}

TEST(DegenerateInputs, ConstantVolumeHasNoContrast)
{
    const fp::Error error = buildError(filled({16, 16, 16}, 90), withThreshold(50));
    EXPECT_EQ(error.field(), "volume");
    EXPECT_TRUE(contains(error, "same value (90)")) << error.what();
}

TEST(DegenerateInputs, ThresholdAboveEveryVoxelNamesTheBrightest)
{
    const fp::Error error = buildError(ball(), withThreshold(201));
    EXPECT_EQ(error.field(), "threshold");
    EXPECT_TRUE(contains(error, "choose a lower threshold (the brightest voxel is 200)")) << error.what();
}

TEST(DegenerateInputs, ThresholdKeepingEveryVoxelIsRefused)
{
    for (const int threshold : {0, 20}) {
        const fp::Error error = buildError(ball(), withThreshold(threshold));
        EXPECT_EQ(error.field(), "threshold");
        EXPECT_TRUE(contains(error, "every voxel is at or above the threshold " + std::to_string(threshold)))
            << error.what();
        EXPECT_TRUE(contains(error, "raise the threshold (the darkest voxel is 20")) << error.what();
    }
}

TEST(DegenerateInputs, ShellEnclosingTheWholeVolumeIsRefused)
{
    // Bright on every face, dark inside: with its cavity filled, what prints is the whole box.
    fp::Volume volume = filled({10, 10, 10}, 200);
    for (int64_t z = 1; z < 9; ++z)
        for (int64_t y = 1; y < 9; ++y)
            for (int64_t x = 1; x < 9; ++x) volume.voxels[volume.index(x, y, z)] = 10;
    const fp::Error error = buildError(volume, withThreshold(100));
    EXPECT_EQ(error.field(), "threshold");
    EXPECT_TRUE(contains(error, "encloses all the rest")) << error.what();
}

TEST(DegenerateInputs, SingleVoxelVolumeIsRefused)
{
    const fp::Error error = buildError(filled({1, 1, 1}, 255), withThreshold(128));
    EXPECT_EQ(error.field(), "dimensions");
    EXPECT_TRUE(contains(error, "at least 2 voxels along each axis")) << error.what();
}

TEST(DegenerateInputs, OneVoxelThickSlabIsRefused)
{
    fp::Volume slab = filled({24, 24, 1}, 10);
    for (int64_t y = 8; y < 16; ++y)
        for (int64_t x = 8; x < 16; ++x) slab.voxels[slab.index(x, y, 0)] = 200;
    const fp::Error error = buildError(slab, withThreshold(100));
    EXPECT_EQ(error.field(), "dimensions");
    EXPECT_TRUE(contains(error, "24 x 24 x 1 voxels is one voxel thick along z")) << error.what();
    EXPECT_THROW(fp::segmentPrintMask(slab, withThreshold(100)), fp::Error);  // the GUI preview says so too
}

TEST(DegenerateInputs, TwoByTwoByTwoWithOneBrightVoxelPrints)
{
    fp::Volume tiny = filled({2, 2, 2}, 0);
    tiny.voxels[tiny.index(1, 0, 1)] = 255;
    const fp::PrintMesh result = fp::buildPrintMesh(tiny, withThreshold(128));
    EXPECT_EQ(result.segmentation.components.kept_voxels, 1);
    expectPrintable(result);
}

TEST(DegenerateInputs, TwoByTwoByTwoAllBrightIsRefused)
{
    fp::Volume tiny = filled({2, 2, 2}, 0);
    for (size_t i = 0; i < 8; ++i) tiny.voxels[i] = static_cast<uint8_t>(200 + i);
    const fp::Error error = buildError(tiny, withThreshold(128));
    EXPECT_EQ(error.field(), "threshold");
    EXPECT_TRUE(contains(error, "solid block the size of the whole volume")) << error.what();
}

TEST(DegenerateInputs, NanAndInfiniteFloatsAreReadAsNoDataAndTheRestPrints)
{
    fp::test::TempDir dir;
    std::vector<float> values = ballFloats();
    values[0] = kNan;
    values[1] = kInf;
    values[2] = -kInf;
    values[values.size() - 1] = kNan;
    const fp::Volume volume = fp::readVolume(writeFloatMha(dir, "nan.mha", {20, 20, 20}, values));
    EXPECT_EQ(volume.mapping.non_finite_samples, 4);
    EXPECT_EQ(volume.voxels[0], 0);
    EXPECT_EQ(volume.voxels[1], 0);
    EXPECT_EQ(volume.voxels[2], 0);
    EXPECT_EQ(volume.voxels[volume.index(8, 10, 10)], 255);  // the finite range 0..100.5 spans 0..255
    const fp::PrintMesh result = fp::buildPrintMesh(volume, withThreshold(128));
    EXPECT_EQ(result.segmentation.components.component_count, 1);
    expectPrintable(result);
}

TEST(DegenerateInputs, AllNanFloatVolumeIsRefused)
{
    fp::test::TempDir dir;
    const std::vector<float> values(8 * 8 * 8, kNan);
    const fp::Volume volume = fp::readVolume(writeFloatMha(dir, "nan.mha", {8, 8, 8}, values));
    const fp::Error error = buildError(volume);
    EXPECT_EQ(error.field(), "volume");
    EXPECT_TRUE(contains(error, "every sample is NaN or infinite")) << error.what();
}

TEST(DegenerateInputs, ZeroSpacingInEveryHeaderIsAnInputErrorNamingTheField)
{
    fp::test::TempDir dir;
    const std::string voxels(8, '\x10');
    struct Case {
        std::string name;
        std::string bytes;
        std::string field;
    };
    std::string nifti(352, '\0');
    const auto put = [&](size_t at, const void* value, size_t size) { std::memcpy(nifti.data() + at, value, size); };
    const int32_t header_size = 348;
    const int16_t dim[8] = {3, 2, 2, 2, 1, 1, 1, 1};
    const int16_t type_bits[2] = {2, 8};
    const float pixdim[4] = {1, 1, 0, 1};
    const float vox_offset = 352;
    put(0, &header_size, 4);
    put(40, dim, sizeof dim);
    put(70, type_bits, sizeof type_bits);
    put(76, pixdim, sizeof pixdim);
    put(108, &vox_offset, 4);
    put(344, "n+1", 4);
    const std::vector<Case> cases = {
        {"zero.mha", "NDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 0 1\nElementType = MET_UCHAR\n"
                     "ElementDataFile = LOCAL\n" + voxels, "ElementSpacing"},
        {"zero.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nspacings: 1 1 0\nencoding: raw\n\n" + voxels,
         "spacings"},
        {"zero.nii", nifti + voxels, "pixdim"},
    };
    for (const Case& c : cases) {
        fp::test::writeFile(dir / c.name, c.bytes);
        try {
            fp::readVolume(dir / c.name);
            ADD_FAILURE() << c.name << ": expected an InputError";
        } catch (const fp::InputError& error) {
            EXPECT_EQ(error.field(), c.field) << c.name;
            EXPECT_NE(std::string(error.what()).find("spacing is zero"), std::string::npos) << error.what();
        }
    }
}

TEST(DegenerateInputs, NegativeSpacingInAHeaderMirrorsAndStillPrintsOutward)
{
    fp::test::TempDir dir;
    const fp::Volume volume = fp::readVolume(writeFloatMha(dir, "neg.mha", {20, 20, 20}, ballFloats(), "-0.5 0.5 0.5"));
    EXPECT_EQ(volume.spacing[0], 0.5);
    EXPECT_TRUE(volume.mirrored());
    const fp::PrintMesh result = fp::buildPrintMesh(volume, withThreshold(128));
    EXPECT_GT(result.check.volume_mm3, 0.0);  // outward normals despite the mirror
    EXPECT_LT(result.check.max[0], 0.0f);     // the x axis runs towards -x
    expectPrintable(result);
}

TEST(DegenerateInputs, ZeroOrNegativeSpacingInAVolumeMadeInCodeIsRefused)
{
    for (const double bad : {0.0, -0.5, std::nan("")}) {
        fp::Volume volume = ball();
        volume.spacing = {0.5, bad, 0.5};
        const fp::Error error = buildError(volume, withThreshold(128));
        EXPECT_EQ(error.field(), "spacing");
        EXPECT_TRUE(contains(error, "the y spacing must be a positive number of mm")) << error.what();
    }
}

TEST(DegenerateInputs, SpacingTooFineForFloat32IsRefused)
{
    // Found by fuzz_nifti: 5e-20 mm at 10 mm from the origin made smoothing's print-safety pass loop forever.
    fp::Volume volume = ball();
    volume.spacing = {5.421e-20, 1.0, 2.6};
    volume.origin = {-10.0, 5.0, 2.0};
    const fp::Error error = buildError(volume, withThreshold(128));
    EXPECT_EQ(error.field(), "spacing");
    EXPECT_TRUE(contains(error, "the x spacing of 5.421e-20 mm is too fine")) << error.what();
}

TEST(DegenerateInputs, VolumeFarFromTheOriginOrHugeIsRefused)
{
    fp::Volume far = ball();
    far.origin = {0.0, 1e30, 0.0};
    const fp::Error far_error = buildError(far, withThreshold(128));
    EXPECT_EQ(far_error.field(), "origin");
    EXPECT_TRUE(contains(far_error, "lies 1e+30 mm from the origin")) << far_error.what();

    fp::Volume huge = ball();
    huge.spacing = {1.0, 1.0, 1e9};
    const fp::Error huge_error = buildError(huge, withThreshold(128));
    EXPECT_EQ(huge_error.field(), "spacing");
    EXPECT_TRUE(contains(huge_error, "mm long along z")) << huge_error.what();
}

}  // namespace
