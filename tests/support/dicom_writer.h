#pragma once
// Writing synthetic DICOM files for tests with GDCM's writer: classic slices, enhanced multi-frame files with
// per-frame functional groups, Voluson files carrying a Kretz file in private tags, and images that must be refused.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fp::test {

/// One frame of an enhanced multi-frame file.
struct DicomTestFrame {
    std::array<double, 3> position{0.0, 0.0, 0.0};
    std::string stack_id = "1";
    uint32_t temporal_index = 0;  ///< 0: TemporalPositionIndex not written
};

/// What to write. Samples are int16 (signed, 16 bits stored), rows of columns, frame after frame.
struct DicomTestImage {
    std::string sop_class_uid = "1.2.840.10008.5.1.4.1.1.2";  ///< CT Image Storage
    std::string modality = "CT";
    std::string series_uid = "1.2.826.0.1.3680043.9.7777.1";
    std::string sop_instance_uid = "1.2.826.0.1.3680043.9.7777.1.1";
    int64_t series_number = 1;
    std::string series_description;  ///< (0008,103E); empty: not written
    uint16_t rows = 6;
    uint16_t columns = 5;
    std::vector<int16_t> samples;                     ///< rows·columns·max(1, frames.size()) values
    std::optional<std::array<double, 3>> position = std::array<double, 3>{0.0, 0.0, 0.0};
    std::optional<std::array<double, 6>> orientation = std::array<double, 6>{1, 0, 0, 0, 1, 0};
    std::array<double, 2> pixel_spacing{0.5, 0.5};    ///< between rows, between columns
    double slope = 1.0;
    double intercept = 0.0;
    std::vector<DicomTestFrame> frames;   ///< non-empty: an enhanced multi-frame file (geometry per frame)
    std::vector<uint8_t> kretz;           ///< non-empty: private creator (7FE1,0011) "KRETZ_US", data (7FE1,1101)
    std::string photometric = "MONOCHROME2";  ///< (0028,0004)
    /// Non-empty: FloatPixelData (7FE0,0008) of these samples, BitsAllocated 32, instead of the int16 samples.
    std::vector<float> float_samples;
    /// Non-empty: DoubleFloatPixelData (7FE0,0009), BitsAllocated 64.
    std::vector<double> double_samples;
    bool pixel_data = true;               ///< false: no (7FE0,0010)
    bool image_attributes = true;         ///< false: no Rows/Columns/pixel module (a non-image object)
    /// true: each frame's PlanePositionSequence (0020,9113) has VR UN and a defined length, its item encoded in
    /// implicit VR little endian (PS3.5 6.2.2), as converters and anonymisers that do not know the tag leave it.
    bool un_plane_position = false;
};

/// Appends value little endian (DICOM's byte order), for tests that encode elements by hand.
void appendU16(std::string& out, uint16_t value);
void appendU32(std::string& out, uint32_t value);
/// The bytes of one sequence item of defined length holding ImagePositionPatient (0020,0032) "1\2\3 ", in implicit
/// or explicit VR, little or big endian: a sequence's value, for tests that parse such bytes themselves.
std::string positionItemBytes(bool explicit_vr, bool big_endian = false);

/// The file's bytes: preamble, "DICM", meta information, explicit VR little endian data set.
std::vector<uint8_t> encodeDicom(const DicomTestImage& image);
/// encodeDicom() written to path.
void writeDicom(const std::filesystem::path& path, const DicomTestImage& image);

/// A classic series in folder: one file per position (slice000.dcm, ...), in the given order, each slice's samples
/// from sample(column, row, slice index) and a distinct SOP instance UID.
void writeDicomSeries(const std::filesystem::path& folder, DicomTestImage base,
                      const std::vector<std::array<double, 3>>& positions, int16_t (*sample)(int, int, int));

}  // namespace fp::test
