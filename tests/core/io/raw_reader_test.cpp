#include "core/io/raw_reader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "support/test_support.h"

namespace {

void expectInputError(const std::filesystem::path& path, const fp::ReadOptions& options, const std::string& field,
                      const std::string& text)
{
    try {
        fp::readRaw(path, options);
        ADD_FAILURE() << "no error reading " << path;
    } catch (const fp::InputError& e) {
        EXPECT_EQ(e.field(), field) << e.what();
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}

fp::ReadOptions rawOptions(std::array<int64_t, 3> dims, std::array<double, 3> spacing = {1, 1, 1})
{
    fp::ReadOptions options;
    options.raw_dims = dims;
    options.raw_spacing = spacing;
    return options;
}

TEST(RawReader, ReadsUint8WithGivenDimsAndSpacing)
{
    fp::test::TempDir dir;
    std::string data;
    for (int i = 0; i < 24; ++i) data += static_cast<char>(i * 10);
    fp::test::writeFile(dir / "v.raw", data);
    const fp::Volume volume = fp::readRaw(dir / "v.raw", rawOptions({4, 3, 2}, {0.5, 0.25, 2}));
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{4, 3, 2}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{0.5, 0.25, 2}));
    EXPECT_EQ(volume.origin, (std::array<double, 3>{0, 0, 0}));
    EXPECT_TRUE(volume.mapping.identity());
    EXPECT_EQ(volume.at(3, 2, 1), 230);
    EXPECT_EQ(volume.at(1, 0, 0), 10);
}

TEST(RawReader, NegativeSpacingFlipsTheAxis)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "v.raw", std::string(8, 'a'));
    const fp::Volume volume = fp::readRaw(dir / "v.raw", rawOptions({2, 2, 2}, {1, 1, -3}));
    EXPECT_EQ(volume.spacing, (std::array<double, 3>{1, 1, 3}));
    EXPECT_EQ(volume.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, -1}));
}

TEST(RawReader, NeedsDims)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "v.raw", std::string(8, 'a'));
    expectInputError(dir / "v.raw", {}, "--raw-dims", "headerless .raw needs --raw-dims X Y Z");
}

TEST(RawReader, RefusesSizeMismatchStatingBothSizes)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "short.raw", std::string(7, 'a'));
    expectInputError(dir / "short.raw", rawOptions({2, 2, 2}), "--raw-dims", "need 8 bytes, but the file has 7 (too short)");
    fp::test::writeFile(dir / "long.raw", std::string(9, 'a'));
    expectInputError(dir / "long.raw", rawOptions({2, 2, 2}), "--raw-dims", "need 8 bytes, but the file has 9 (too long)");
}

TEST(RawReader, ASizeThatFitsNoVolumeSaysWhatItCouldBe)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "slices.raw", std::string(4 * 3 * 7, 'a'));
    expectInputError(dir / "slices.raw", rawOptions({4, 3, 5}), "--raw-dims",
                     "(too long); that is 7 slices of 4 x 3 (--raw-dims 4 3 7?)");
    fp::test::writeFile(dir / "wide.raw", std::string(2 * 4 * 3 * 5, 'a'));
    expectInputError(dir / "wide.raw", rawOptions({4, 3, 5}), "--raw-dims", "exactly 2 bytes per voxel: 16-bit samples");
    fp::test::writeFile(dir / "odd.raw", std::string(61, 'a'));
    expectInputError(dir / "odd.raw", rawOptions({4, 3, 5}), "--raw-dims",
                     "not a whole number of 4 x 3 slices, so the dims are wrong or the file has a header");
}

TEST(RawReader, RefusesBadDimsSpacingAndFiles)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "v.raw", std::string(8, 'a'));
    expectInputError(dir / "v.raw", rawOptions({2, 0, 2}), "--raw-dims", "at least 1");
    expectInputError(dir / "v.raw", rawOptions({100000, 100000, 100000}), "--raw-dims", "more than the limit");
    expectInputError(dir / "v.raw", rawOptions({2, 2, 2}, {1, 0, 1}), "--raw-spacing", "zero");
    expectInputError(dir / "v.raw", rawOptions({2, 2, 2}, {1, NAN, 1}), "--raw-spacing", "finite");
    expectInputError(dir / "missing.raw", rawOptions({2, 2, 2}), "", "does not exist");
    expectInputError(dir.path(), rawOptions({2, 2, 2}), "", "folder");
}

}  // namespace
