#include "core/io/header_text.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/io/volume_reader.h"
#include "support/test_support.h"

namespace {

using fp::test::inputErrorField;

TEST(HeaderText, SplitsAndTrims)
{
    EXPECT_EQ(fp::trimSpace(" \t a b \r\n"), "a b");
    const auto kv = fp::splitKeyValue("  DimSize = 1 2 3  ", "=");
    ASSERT_TRUE(kv);
    EXPECT_EQ(kv->first, "DimSize");
    EXPECT_EQ(kv->second, "1 2 3");
    EXPECT_FALSE(fp::splitKeyValue("no separator", "="));
    EXPECT_EQ(fp::splitWords("  a  bb\tc "), (std::vector<std::string_view>{"a", "bb", "c"}));
    EXPECT_TRUE(fp::endsWithNoCase("scan.NII.GZ", ".nii.gz"));
    EXPECT_FALSE(fp::endsWithNoCase("gz", ".nii.gz"));
    EXPECT_EQ(fp::toLowerAscii("MET_UChar"), "met_uchar");
    EXPECT_EQ(fp::quoteForMessage(std::string("a\x01", 2)), "\"a\\x01\"");
}

TEST(HeaderText, ParsesNumbersStrictly)
{
    EXPECT_EQ(fp::parseInteger("42", "f", "k"), 42);
    EXPECT_EQ(fp::parseInteger("+7", "f", "k"), 7);
    EXPECT_EQ(fp::parseInteger("-1", "f", "k"), -1);
    EXPECT_DOUBLE_EQ(fp::parseFinite("2.75", "f", "k"), 2.75);
    EXPECT_DOUBLE_EQ(fp::parseFinite("-1e-3", "f", "k"), -1e-3);
    for (const char* bad : {"", "12x", "1.5", "99999999999999999999", "0x10", " 3"})
        EXPECT_EQ(inputErrorField([&] { fp::parseInteger(bad, "f", "DimSize"); }), "DimSize") << bad;
    for (const char* bad : {"", "nan", "NaN", "inf", "-inf", "1e999", "1.0.0", "1,5", "abc"})
        EXPECT_EQ(inputErrorField([&] { fp::parseFinite(bad, "f", "ElementSpacing"); }), "ElementSpacing") << bad;
    EXPECT_EQ(fp::parseIntegers("1 2  3", 3, "f", "k"), (std::vector<int64_t>{1, 2, 3}));
    EXPECT_EQ(inputErrorField([] { fp::parseIntegers("1 2", 3, "f", "k"); }), "k");
    EXPECT_EQ(inputErrorField([] { fp::parseFinites("1 2 3 4", 3, "f", "k"); }), "k");
    EXPECT_TRUE(fp::parseBoolean("True", "f", "k"));
    EXPECT_FALSE(fp::parseBoolean("false", "f", "k"));
    EXPECT_EQ(inputErrorField([] { fp::parseBoolean("maybe", "f", "k"); }), "k");
}

TEST(HeaderText, ChecksVoxelCountWithoutOverflow)
{
    EXPECT_EQ(fp::checkedVoxelCount({2, 3, 4}, 100, "f", "DimSize"), 24);
    EXPECT_EQ(inputErrorField([] { fp::checkedVoxelCount({100000, 100000, 100000}, fp::kDefaultMaxVoxels, "f", "DimSize"); }),
              "DimSize");
    EXPECT_EQ(inputErrorField([] { fp::checkedVoxelCount({INT64_MAX, INT64_MAX, 2}, INT64_MAX, "f", "DimSize"); }),
              "DimSize");
    EXPECT_EQ(inputErrorField([] { fp::checkedVoxelCount({2, 0, 2}, 100, "f", "DimSize"); }), "DimSize");
    EXPECT_EQ(inputErrorField([] { fp::checkedVoxelCount({2, 2, 26}, 100, "f", "DimSize"); }), "DimSize");
    EXPECT_EQ(inputErrorField([] { fp::checkedByteCount(INT64_MAX / 2, 8, "f", "DimSize"); }), "DimSize");
}

TEST(HeaderText, NormalizesNegativeSpacingToAFlip)
{
    std::array<double, 3> spacing{-2.0, 1.0, 0.5};
    std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
    fp::checkSpacing(spacing, "f", "k");
    fp::normalizeAxes("f", "k", spacing, direction);
    EXPECT_EQ(spacing, (std::array<double, 3>{2.0, 1.0, 0.5}));
    EXPECT_EQ(direction, (std::array<double, 9>{-1, 0, 0, 0, 1, 0, 0, 0, 1}));
}

TEST(HeaderText, NormalizesLongDirectionsIntoSpacing)
{
    std::array<double, 3> spacing{1.0, 1.0, 1.0};
    std::array<double, 9> direction{0, 0, 2, 3, 0, 0, 0, 4, 0};
    fp::normalizeAxes("f", "k", spacing, direction);
    EXPECT_EQ(spacing, (std::array<double, 3>{3.0, 4.0, 2.0}));
    EXPECT_EQ(direction, (std::array<double, 9>{0, 0, 1, 1, 0, 0, 0, 1, 0}));
}

TEST(HeaderText, RefusesZeroNonFiniteOrDegenerateGeometry)
{
    EXPECT_EQ(inputErrorField([] { fp::checkSpacing({1.0, 0.0, 1.0}, "f", "spacings"); }), "spacings");
    EXPECT_EQ(inputErrorField([] { fp::checkSpacing({1.0, 1.0, NAN}, "f", "spacings"); }), "spacings");
    EXPECT_EQ(inputErrorField([] {
                  std::array<double, 3> spacing{1, 1, 1};
                  std::array<double, 9> direction{1, 1, 0, 0, 0, 0, 0, 0, 1};
                  fp::normalizeAxes("f", "TransformMatrix", spacing, direction);
              }),
              "TransformMatrix");
    EXPECT_EQ(inputErrorField([] {
                  std::array<double, 3> spacing{1, 1, 1};
                  std::array<double, 9> direction{1, 0, 0, 0, 0, 0, 0, 0, 1};
                  fp::normalizeAxes("f", "TransformMatrix", spacing, direction);
              }),
              "TransformMatrix");
}

TEST(HeaderText, ReadsAtMostTheHeaderLimit)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "small.txt", "abc");
    EXPECT_EQ(fp::readHeaderText(dir / "small.txt"), "abc");
    fp::test::writeFile(dir / "big.txt", std::string(fp::kMaxHeaderBytes + 10, 'x'));
    EXPECT_EQ(fp::readHeaderText(dir / "big.txt").size(), fp::kMaxHeaderBytes);
    EXPECT_THROW(fp::readHeaderText(dir / "missing.txt"), fp::InputError);
    EXPECT_THROW(fp::readHeaderText(dir.path()), fp::InputError);
}

}  // namespace
