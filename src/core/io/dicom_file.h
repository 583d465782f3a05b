#pragma once
// One DICOM file as the volume reader needs it: the attributes that decide what it is (a slice of a series, an
// enhanced multi-frame volume, a 2D picture, a Voluson file carrying a Kretz volume) and, on demand, its decoded
// pixel samples. The toolkit (GDCM) stays behind this header.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/io/sample_conversion.h"

namespace fp {

/// The geometry and rescale of one frame (a classic file's only frame, or one item of the per-frame groups).
struct DicomFrame {
    std::optional<std::array<double, 3>> position;     ///< ImagePositionPatient, mm (LPS)
    std::optional<std::array<double, 6>> orientation;  ///< ImageOrientationPatient: row, then column direction
    std::optional<std::array<double, 2>> pixel_spacing;  ///< PixelSpacing: between rows, between columns (mm)
    double slope = 1.0;      ///< RescaleSlope (1 when absent)
    double intercept = 0.0;  ///< RescaleIntercept (0 when absent)
    std::string stack_id;             ///< FrameContent StackID (enhanced files)
    int64_t temporal_index = 0;       ///< FrameContent TemporalPositionIndex, 0 when absent
};

/// What one DICOM file holds, read from its header.
struct DicomFile {
    std::string name;              ///< path named in errors
    std::string sop_class_uid;     ///< (0008,0016)
    std::string sop_class_name;    ///< e.g. "CT Image Storage"; the UID when unknown
    std::string modality;          ///< (0008,0060)
    std::string series_uid;        ///< (0020,000E)
    std::string series_description;
    int64_t series_number = 0;
    int64_t instance_number = 0;
    std::string transfer_syntax;        ///< UID
    std::string transfer_syntax_name;   ///< e.g. "JPEG Lossless, Non-Hierarchical, First-Order Prediction"
    std::string photometric;            ///< (0028,0004), e.g. "MONOCHROME2", "RGB"
    int64_t rows = 0;
    int64_t columns = 0;
    int64_t frames = 1;                 ///< NumberOfFrames (1 when absent)
    int64_t samples_per_pixel = 1;
    int64_t bits_allocated = 0;
    int64_t bits_stored = 0;
    int64_t pixel_representation = 0;   ///< 1: signed samples
    bool has_pixel_data = false;
    bool encapsulated = false;          ///< compressed pixel data (fragments)
    uint64_t pixel_data_bytes = 0;      ///< native pixel data: the element's length
    uint16_t pixel_element = 0x0010;    ///< (7FE0,eeee): 0x0010 PixelData, 0x0008 FloatPixelData, 0x0009 DoubleFloat
    bool enhanced = false;              ///< has per-frame functional groups
    bool dicomdir = false;              ///< a DICOMDIR index, not an image
    double gantry_tilt = 0.0;           ///< (0018,1120), degrees
    DicomFrame frame;                   ///< the classic (single-frame) attributes, or the shared groups' values
    std::vector<DicomFrame> per_frame;  ///< enhanced files: one entry per frame, shared groups filled in
    std::vector<uint8_t> kretz;         ///< Voluson: the Kretz file in (7FE1,xx01) under creator "KRETZ_US"
};

/// The whole file's bytes; refuses files larger than max_bytes.
/// Throws InputError(path, "", ...) for a missing, non-regular, unreadable or oversized file.
std::vector<uint8_t> readDicomBytes(const std::filesystem::path& path, uint64_t max_bytes);

/// Parses a DICOM file's header from its bytes (checkDicomStructure() first, so no length can run past the end).
/// Throws InputError(name, field, ...) for a file the toolkit cannot parse or a malformed attribute it needs.
DicomFile parseDicomFile(std::span<const uint8_t> bytes, const std::string& name);

/// The field name of the file's pixel data element, e.g. "FloatPixelData (7FE0,0008)".
inline std::string pixelDataField(const DicomFile& file)
{
    if (file.pixel_element == 0x0008) return "FloatPixelData (7FE0,0008)";
    if (file.pixel_element == 0x0009) return "DoubleFloatPixelData (7FE0,0009)";
    return "PixelData (7FE0,0010)";
}

/// The decoded stored samples of every frame (frame after frame, rows of columns), and their type.
struct DicomPixels {
    std::vector<uint8_t> bytes;
    SampleType type = SampleType::UInt16;
};

/// Decodes the pixel data (any transfer syntax GDCM has a codec for), masks unused high bits and sign-extends
/// signed samples of BitsStored < BitsAllocated. Float Pixel Data (7FE0,0008) and Double Float Pixel Data
/// (7FE0,0009) are returned as Float32 / Float64 samples as stored (NaN and infinities included).
/// Preconditions: file came from parseDicomFile(bytes) and has one sample per pixel.
/// Throws InputError(file.name, "PixelData (7FE0,0010)" or the float element, ...) if it cannot be decoded or its
/// size is wrong; InputError(file.name, "BitsAllocated (0028,0100)", ...) for float data not of 32 / 64 bits.
DicomPixels decodeDicomPixels(std::span<const uint8_t> bytes, const DicomFile& file);

}  // namespace fp
