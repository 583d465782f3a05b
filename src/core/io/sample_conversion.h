#pragma once
// Converting a file's samples (any integer or float type, either byte order) to the uint8 voxels of a Volume,
// recording the mapping so thresholds can be translated back to file units.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/progress.h"
#include "core/volume.h"

namespace fp {

enum class SampleType { UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32, Float64 };
enum class ByteOrder { Little, Big };

/// Bytes per sample of the type.
size_t sampleSize(SampleType type);

/// The type's name as used in IntensityMapping::source_type: "uint8", "int16", "float32", ...
const char* sampleTypeName(SampleType type);

/// How the samples are stored, and an optional rescale value = slope * sample + intercept (NIfTI scl_slope/inter).
struct SampleFormat {
    SampleType type = SampleType::UInt8;
    ByteOrder byte_order = ByteOrder::Little;
    double slope = 1.0;      ///< 1 with intercept 0: no rescale. Must be finite and non-zero.
    double intercept = 0.0;  ///< must be finite
    bool invert = false;     ///< reverse the grey scale after the rescale (DICOM MONOCHROME1: the lowest value is white)
};

struct ConvertedSamples {
    LargeVector<uint8_t> voxels;  ///< the volume's (Volume::voxels)
    IntensityMapping mapping;
};

/// Converts samples to uint8 voxels; reports "read" from 0.5 to 1.
/// - uint8 without rescale: the bytes are kept as they are (identity mapping, no copy).
/// - uint8 with a positive slope: the bytes are kept; the mapping records the rescale (toSource gives rescaled units).
/// - otherwise: the [min, max] of the finite (rescaled) values maps linearly to 0..255, rounded and clamped;
///   NaN and infinite samples become 0, do not count for min and max, and are counted in
///   mapping.non_finite_samples. A constant volume (or one whose range is too narrow to scale, a few denormals)
///   maps to 0 with offset = its value (toSource(0) gives the value back); a volume with no finite sample maps
///   to 0, identity.
/// - invert: the same mapping reversed, 255 - q, over the mapped range (uint8: over 0..255), so the lowest value
///   becomes 255; the mapping's scale is then negative (toSource() still gives file values). NaN and infinite
///   samples stay 0 and a constant volume stays 0.
/// source_type is the type name, with " big endian" for multi-byte big-endian data, " rescaled" for a rescale and
/// " inverted" for invert.
/// Preconditions: bytes.size() is a multiple of sampleSize(format.type); slope finite and non-zero; intercept finite.
/// Throws CancelledError if progress is cancelled.
ConvertedSamples convertSamples(LargeVector<uint8_t> bytes, const SampleFormat& format, const Progress& progress = {});

}  // namespace fp
