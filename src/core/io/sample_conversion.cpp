#include "core/io/sample_conversion.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <type_traits>

namespace fp {
namespace {

constexpr size_t kSamplesPerReport = size_t{1} << 22;

template <size_t N> struct UnsignedOfSize;
template <> struct UnsignedOfSize<1> { using type = uint8_t; };
template <> struct UnsignedOfSize<2> { using type = uint16_t; };
template <> struct UnsignedOfSize<4> { using type = uint32_t; };
template <> struct UnsignedOfSize<8> { using type = uint64_t; };

inline uint8_t byteSwap(uint8_t v) { return v; }
inline uint16_t byteSwap(uint16_t v) { return __builtin_bswap16(v); }
inline uint32_t byteSwap(uint32_t v) { return __builtin_bswap32(v); }
inline uint64_t byteSwap(uint64_t v) { return __builtin_bswap64(v); }

template <class T>
T loadSample(const uint8_t* p, bool swap)
{
    using Bits = typename UnsignedOfSize<sizeof(T)>::type;
    Bits bits;
    std::memcpy(&bits, p, sizeof bits);
    if (swap) bits = byteSwap(bits);
    return std::bit_cast<T>(bits);
}

template <class T>
bool isFiniteSample(T v)
{
    if constexpr (std::is_floating_point_v<T>) return std::isfinite(v);
    return true;
}

std::string sourceTypeName(const SampleFormat& format, bool rescaled)
{
    std::string name = sampleTypeName(format.type);
    if (sampleSize(format.type) > 1 && format.byte_order == ByteOrder::Big) name += " big endian";
    if (rescaled) name += " rescaled";
    if (format.invert) name += " inverted";
    return name;
}

template <class T>
ConvertedSamples convertTyped(const LargeVector<uint8_t>& bytes, const SampleFormat& format, const Progress& progress)
{
    const bool swap = (format.byte_order == ByteOrder::Big) != (std::endian::native == std::endian::big);
    const bool rescaled = format.slope != 1.0 || format.intercept != 0.0;
    const size_t count = bytes.size() / sizeof(T);
    const uint8_t* src = bytes.data();
    ConvertedSamples out;
    out.mapping.source_type = sourceTypeName(format, rescaled);

    // Pass 1: the range of the finite samples.
    bool any_finite = false;
    T lo{};
    T hi{};
    for (size_t i = 0; i < count; ++i) {
        if (i % kSamplesPerReport == 0)
            progress.report("read", 0.5 + 0.25 * static_cast<double>(i) / static_cast<double>(count));
        const T v = loadSample<T>(src + i * sizeof(T), swap);
        if (!isFiniteSample(v)) {
            ++out.mapping.non_finite_samples;
            continue;
        }
        if (!any_finite) {
            lo = hi = v;
            any_finite = true;
        }
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    out.voxels.assign(count, 0);
    if (!any_finite) return out;

    const double a = std::clamp(static_cast<double>(lo) * format.slope + format.intercept, -DBL_MAX, DBL_MAX);
    const double b = std::clamp(static_cast<double>(hi) * format.slope + format.intercept, -DBL_MAX, DBL_MAX);
    const double lo_value = std::min(a, b);
    const double hi_value = std::max(a, b);
    out.mapping.offset = lo_value;
    if (lo_value == hi_value) return out;  // constant: all 0, toSource(0) is the value

    // A range wider than DBL_MAX is mapped at half scale so nothing overflows.
    const bool half = !std::isfinite(hi_value - lo_value);
    const double factor = half ? 0.5 : 1.0;
    const double range = hi_value * factor - lo_value * factor;
    const double lo_scaled = lo_value * factor;
    out.mapping.scale = 255.0 / range * factor;
    if (!std::isfinite(out.mapping.scale)) {  // a range of a few denormals: as good as constant
        out.mapping.scale = 1.0;
        return out;
    }

    // Pass 2: map each sample; NaN, inf and overflowing rescales become 0.
    uint8_t* dst = out.voxels.data();
    for (size_t i = 0; i < count; ++i) {
        if (i % kSamplesPerReport == 0)
            progress.report("read", 0.75 + 0.25 * static_cast<double>(i) / static_cast<double>(count));
        const T v = loadSample<T>(src + i * sizeof(T), swap);
        const double value = rescaled ? static_cast<double>(v) * format.slope + format.intercept : static_cast<double>(v);
        if (!std::isfinite(value)) continue;
        const double mapped = (value * factor - lo_scaled) / range * 255.0;  // divide first: exact at midpoints
        const uint8_t q = mapped > 0.0 ? (mapped >= 254.5 ? uint8_t{255} : static_cast<uint8_t>(mapped + 0.5)) : uint8_t{0};
        dst[i] = format.invert ? static_cast<uint8_t>(255 - q) : q;
    }
    if (format.invert) {  // stored = (value - hi) * -scale
        out.mapping.offset = hi_value;
        out.mapping.scale = -out.mapping.scale;
    }
    return out;
}

}  // namespace

size_t sampleSize(SampleType type)
{
    switch (type) {
    case SampleType::UInt8:
    case SampleType::Int8: return 1;
    case SampleType::UInt16:
    case SampleType::Int16: return 2;
    case SampleType::UInt32:
    case SampleType::Int32:
    case SampleType::Float32: return 4;
    case SampleType::Float64: return 8;
    }
    return 1;
}

const char* sampleTypeName(SampleType type)
{
    switch (type) {
    case SampleType::UInt8: return "uint8";
    case SampleType::Int8: return "int8";
    case SampleType::UInt16: return "uint16";
    case SampleType::Int16: return "int16";
    case SampleType::UInt32: return "uint32";
    case SampleType::Int32: return "int32";
    case SampleType::Float32: return "float32";
    case SampleType::Float64: return "float64";
    }
    return "unknown";
}

ConvertedSamples convertSamples(LargeVector<uint8_t> bytes, const SampleFormat& format, const Progress& progress)
{
    assert(bytes.size() % sampleSize(format.type) == 0);
    assert(std::isfinite(format.slope) && format.slope != 0.0 && std::isfinite(format.intercept));
    const bool rescaled = format.slope != 1.0 || format.intercept != 0.0;
    if (format.type == SampleType::UInt8 && (!rescaled || format.slope > 0.0)) {
        ConvertedSamples out;
        out.voxels = std::move(bytes);
        out.mapping.source_type = sourceTypeName(format, rescaled);
        out.mapping.offset = format.intercept;
        out.mapping.scale = 1.0 / format.slope;
        if (format.invert) {  // 255 - stored = (value - (intercept + 255 slope)) * -1/slope
            for (uint8_t& v : out.voxels) v = static_cast<uint8_t>(255 - v);
            out.mapping.offset = format.intercept + 255.0 * format.slope;
            out.mapping.scale = -out.mapping.scale;
        }
        progress.report("read", 1.0);
        return out;
    }
    ConvertedSamples out;
    switch (format.type) {
    case SampleType::UInt8: out = convertTyped<uint8_t>(bytes, format, progress); break;
    case SampleType::Int8: out = convertTyped<int8_t>(bytes, format, progress); break;
    case SampleType::UInt16: out = convertTyped<uint16_t>(bytes, format, progress); break;
    case SampleType::Int16: out = convertTyped<int16_t>(bytes, format, progress); break;
    case SampleType::UInt32: out = convertTyped<uint32_t>(bytes, format, progress); break;
    case SampleType::Int32: out = convertTyped<int32_t>(bytes, format, progress); break;
    case SampleType::Float32: out = convertTyped<float>(bytes, format, progress); break;
    case SampleType::Float64: out = convertTyped<double>(bytes, format, progress); break;
    }
    progress.report("read", 1.0);
    return out;
}

}  // namespace fp
