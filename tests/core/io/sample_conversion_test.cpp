#include "core/io/sample_conversion.h"

#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace {

using fp::ByteOrder;
using fp::SampleFormat;
using fp::SampleType;

// The samples' bytes in the requested byte order.
template <class T>
fp::LargeVector<uint8_t> encode(const std::vector<T>& values, ByteOrder order)
{
    fp::LargeVector<uint8_t> bytes(values.size() * sizeof(T), 0);
    for (size_t i = 0; i < values.size(); ++i) {
        uint8_t b[sizeof(T)];
        std::memcpy(b, &values[i], sizeof(T));
        const bool reverse = (order == ByteOrder::Big) == (std::endian::native == std::endian::little);
        for (size_t k = 0; k < sizeof(T); ++k) bytes[i * sizeof(T) + k] = reverse ? b[sizeof(T) - 1 - k] : b[k];
    }
    return bytes;
}

SampleFormat formatOf(SampleType type, ByteOrder order = ByteOrder::Little)
{
    SampleFormat format;
    format.type = type;
    format.byte_order = order;
    return format;
}

TEST(SampleConversion, KeepsUint8AsIs)
{
    const fp::LargeVector<uint8_t> bytes = {0, 7, 128, 255, 3};
    const auto out = fp::convertSamples(bytes, formatOf(SampleType::UInt8));
    EXPECT_EQ(out.voxels, bytes);
    EXPECT_TRUE(out.mapping.identity());
    EXPECT_EQ(out.mapping.source_type, "uint8");
}

TEST(SampleConversion, MapsInt16RangeToFullScale)
{
    const auto out = fp::convertSamples(encode<int16_t>({-1000, 0, 1000, 550}, ByteOrder::Little),
                                        formatOf(SampleType::Int16));
    EXPECT_EQ(out.voxels, (std::vector<uint8_t>{0, 128, 255, 198}));  // 127.5 rounds up; 0.775 * 255 = 197.6
    EXPECT_EQ(out.mapping.source_type, "int16");
    EXPECT_DOUBLE_EQ(out.mapping.offset, -1000.0);
    EXPECT_DOUBLE_EQ(out.mapping.scale, 255.0 / 2000.0);
    EXPECT_NEAR(out.mapping.toSource(255), 1000.0, 1e-9);
    EXPECT_NEAR(out.mapping.toSource(0), -1000.0, 1e-9);
}

TEST(SampleConversion, DecodesBigEndianUint16)
{
    const auto out = fp::convertSamples(encode<uint16_t>({600, 1050, 100, 4095}, ByteOrder::Big),
                                        formatOf(SampleType::UInt16, ByteOrder::Big));
    EXPECT_EQ(out.mapping.source_type, "uint16 big endian");
    EXPECT_DOUBLE_EQ(out.mapping.offset, 100.0);
    EXPECT_DOUBLE_EQ(out.mapping.scale, 255.0 / 3995.0);
    EXPECT_EQ(out.voxels[0], static_cast<uint8_t>(std::lround(500.0 * 255.0 / 3995.0)));
    EXPECT_EQ(out.voxels[1], static_cast<uint8_t>(std::lround(950.0 * 255.0 / 3995.0)));
    EXPECT_EQ(out.voxels[2], 0);
    EXPECT_EQ(out.voxels[3], 255);
}

TEST(SampleConversion, DecodesEveryTypeInBothByteOrders)
{
    for (const ByteOrder order : {ByteOrder::Little, ByteOrder::Big}) {
        const auto check = [&](fp::LargeVector<uint8_t> bytes, SampleType type) {
            const auto out = fp::convertSamples(std::move(bytes), formatOf(type, order));
            EXPECT_EQ(out.voxels, (std::vector<uint8_t>{0, 51, 255})) << fp::sampleTypeName(type);
        };
        check(encode<int8_t>({-100, -80, 0}, order), SampleType::Int8);
        check(encode<uint32_t>({4000000000u, 4000000100u, 4000000500u}, order), SampleType::UInt32);
        check(encode<int32_t>({-500, -400, 0}, order), SampleType::Int32);
        check(encode<float>({1.0f, 1.2f, 2.0f}, order), SampleType::Float32);
        check(encode<double>({-1e6, -0.8e6, 0.0}, order), SampleType::Float64);
    }
    EXPECT_EQ(fp::convertSamples(encode<float>({1, 2}, ByteOrder::Big), formatOf(SampleType::Float32, ByteOrder::Big))
                  .mapping.source_type,
              "float32 big endian");
    EXPECT_EQ(fp::convertSamples({1, 2}, formatOf(SampleType::Int8, ByteOrder::Big)).mapping.source_type, "int8");
}

TEST(SampleConversion, NonFiniteSamplesBecomeZeroAndDoNotCount)
{
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const auto out = fp::convertSamples(encode<float>({nan, 10.0f, inf, 20.0f, -inf, 15.0f}, ByteOrder::Little),
                                        formatOf(SampleType::Float32));
    EXPECT_EQ(out.voxels, (std::vector<uint8_t>{0, 0, 0, 255, 0, 128}));
    EXPECT_DOUBLE_EQ(out.mapping.offset, 10.0);
}

TEST(SampleConversion, ConstantVolumeMapsToZeroWithItsValueAsOffset)
{
    const auto out = fp::convertSamples(encode<int16_t>({300, 300, 300}, ByteOrder::Little), formatOf(SampleType::Int16));
    EXPECT_EQ(out.voxels, (std::vector<uint8_t>{0, 0, 0}));
    EXPECT_DOUBLE_EQ(out.mapping.toSource(0), 300.0);
}

TEST(SampleConversion, RangeTooNarrowToScaleMapsLikeAConstant)
{
    const double tiny = std::numeric_limits<double>::denorm_min();
    const auto out = fp::convertSamples(encode<double>({0.0, tiny}, ByteOrder::Little), formatOf(SampleType::Float64));
    EXPECT_EQ(out.voxels, (std::vector<uint8_t>{0, 0}));
    EXPECT_TRUE(std::isfinite(out.mapping.scale));
    EXPECT_DOUBLE_EQ(out.mapping.toSource(0), 0.0);
}

TEST(SampleConversion, AllNonFiniteMapsToZero)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto out = fp::convertSamples(encode<double>({nan, nan}, ByteOrder::Little), formatOf(SampleType::Float64));
    EXPECT_EQ(out.voxels, (std::vector<uint8_t>{0, 0}));
}

TEST(SampleConversion, HugeFloat64RangeDoesNotOverflow)
{
    const auto out = fp::convertSamples(encode<double>({-1e308, 0.0, 1e308}, ByteOrder::Little),
                                        formatOf(SampleType::Float64));
    EXPECT_EQ(out.voxels, (std::vector<uint8_t>{0, 128, 255}));
    EXPECT_TRUE(std::isfinite(out.mapping.scale));
    EXPECT_NEAR(out.mapping.toSource(0), -1e308, 1e294);
}

TEST(SampleConversion, Uint8WithPositiveSlopeKeepsBytesAndRecordsRescale)
{
    SampleFormat format = formatOf(SampleType::UInt8);
    format.slope = 0.5;
    format.intercept = 10.0;
    const auto out = fp::convertSamples({0, 100, 255}, format);
    EXPECT_EQ(out.voxels, (std::vector<uint8_t>{0, 100, 255}));
    EXPECT_EQ(out.mapping.source_type, "uint8 rescaled");
    EXPECT_DOUBLE_EQ(out.mapping.toSource(100), 60.0);
    EXPECT_DOUBLE_EQ(out.mapping.toSource(0), 10.0);
}

TEST(SampleConversion, RescaleIsAppliedBeforeMapping)
{
    SampleFormat format = formatOf(SampleType::Int16);
    format.slope = -2.0;
    format.intercept = 100.0;
    // values: 100 - 2 * {0, 10, 50} = {100, 80, 0}
    const auto out = fp::convertSamples(encode<int16_t>({0, 10, 50}, ByteOrder::Little), format);
    EXPECT_EQ(out.voxels, (std::vector<uint8_t>{255, 204, 0}));
    EXPECT_DOUBLE_EQ(out.mapping.offset, 0.0);
    EXPECT_NEAR(out.mapping.toSource(255), 100.0, 1e-9);
    EXPECT_EQ(out.mapping.source_type, "int16 rescaled");
}

TEST(SampleConversion, InvertReversesTheMappedRangeAfterTheRescale)
{
    SampleFormat format = formatOf(SampleType::Int16);
    format.slope = 2.0;
    format.intercept = -100.0;
    const std::vector<int16_t> stored{0, 10, 50};  // values -100, -80, 0
    const auto plain = fp::convertSamples(encode<int16_t>(stored, ByteOrder::Little), format);
    format.invert = true;
    const auto inverted = fp::convertSamples(encode<int16_t>(stored, ByteOrder::Little), format);
    ASSERT_EQ(inverted.voxels.size(), plain.voxels.size());
    for (size_t i = 0; i < plain.voxels.size(); ++i) EXPECT_EQ(inverted.voxels[i], 255 - plain.voxels[i]) << i;
    EXPECT_EQ(inverted.voxels, (std::vector<uint8_t>{255, 204, 0}));
    EXPECT_LT(inverted.mapping.scale, 0.0);
    EXPECT_NEAR(inverted.mapping.toSource(255), -100.0, 1e-9);  // the lowest value is the brightest
    EXPECT_NEAR(inverted.mapping.toSource(0), 0.0, 1e-9);
    EXPECT_NEAR(inverted.mapping.toSource(204), -80.0, 0.5 / 255.0 * 100.0);
    EXPECT_EQ(inverted.mapping.source_type, "int16 rescaled inverted");
}

TEST(SampleConversion, InvertedUint8IsReversedOverItsWholeRange)
{
    SampleFormat format = formatOf(SampleType::UInt8);
    format.invert = true;
    const auto out = fp::convertSamples({0, 100, 255}, format);
    EXPECT_EQ(out.voxels, (std::vector<uint8_t>{255, 155, 0}));
    EXPECT_DOUBLE_EQ(out.mapping.toSource(155), 100.0);
    format.slope = 0.5;
    format.intercept = 10.0;
    const auto rescaled = fp::convertSamples({0, 100, 255}, format);
    EXPECT_EQ(rescaled.voxels, (std::vector<uint8_t>{255, 155, 0}));
    EXPECT_DOUBLE_EQ(rescaled.mapping.toSource(155), 60.0);
    EXPECT_DOUBLE_EQ(rescaled.mapping.toSource(255), 10.0);
}

TEST(SampleConversion, InvertKeepsNonFiniteAndConstantSamplesAtZero)
{
    const float nan = std::numeric_limits<float>::quiet_NaN();
    SampleFormat format = formatOf(SampleType::Float32);
    format.invert = true;
    const auto out = fp::convertSamples(encode<float>({1.0f, nan, 3.0f}, ByteOrder::Little), format);
    EXPECT_EQ(out.voxels, (std::vector<uint8_t>{255, 0, 0}));
    EXPECT_EQ(out.mapping.non_finite_samples, 1);
    const auto constant = fp::convertSamples(encode<float>({7.0f, 7.0f}, ByteOrder::Little), format);
    EXPECT_EQ(constant.voxels, (std::vector<uint8_t>{0, 0}));
    EXPECT_DOUBLE_EQ(constant.mapping.toSource(0), 7.0);
}

TEST(SampleConversion, ReportsProgressAndStopsWhenCancelled)
{
    std::vector<double> fractions;
    fp::Progress progress;
    progress.on_progress = [&](std::string_view stage, double f) {
        EXPECT_EQ(stage, "read");
        fractions.push_back(f);
    };
    fp::convertSamples(encode<int16_t>({1, 2, 3}, ByteOrder::Little), formatOf(SampleType::Int16), progress);
    ASSERT_FALSE(fractions.empty());
    EXPECT_GE(fractions.front(), 0.5);
    EXPECT_DOUBLE_EQ(fractions.back(), 1.0);

    std::atomic<bool> cancel{true};
    fp::Progress cancelled{nullptr, &cancel};
    EXPECT_THROW(fp::convertSamples(encode<int16_t>({1, 2, 3}, ByteOrder::Little), formatOf(SampleType::Int16), cancelled),
                 fp::CancelledError);
}

TEST(SampleConversion, SampleSizesAndNames)
{
    EXPECT_EQ(fp::sampleSize(SampleType::UInt8), 1u);
    EXPECT_EQ(fp::sampleSize(SampleType::Int16), 2u);
    EXPECT_EQ(fp::sampleSize(SampleType::UInt32), 4u);
    EXPECT_EQ(fp::sampleSize(SampleType::Float64), 8u);
    EXPECT_STREQ(fp::sampleTypeName(SampleType::Float32), "float32");
}

}  // namespace
