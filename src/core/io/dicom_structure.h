#pragma once
// Checking a DICOM file's element structure before a toolkit parses it: every element, item and fragment must
// fit in the bytes that are there, so a corrupt length can neither make the parser allocate gigabytes nor read
// past the end. GDCM sizes its buffers from the lengths a file claims; this check runs first.
#include <cstdint>
#include <span>
#include <string>

namespace fp {

/// How a DICOM file's data set is encoded (from its file meta information), and whether it holds pixel data.
struct DicomStructure {
    std::string transfer_syntax;  ///< (0002,0010) without padding; empty for a file without meta information
    bool has_preamble = false;    ///< "DICM" at offset 128
    bool explicit_vr = true;
    bool big_endian = false;
    bool has_pixel_data = false;  ///< a top-level (7FE0,0010), (7FE0,0008) or (7FE0,0009) element
    bool encapsulated = false;    ///< the top-level (7FE0,0010) has undefined length (compressed fragments)
    uint64_t pixel_data_bytes = 0;  ///< the top-level pixel data element's length when defined
    uint16_t pixel_element = 0;     ///< that element: 0x0010 (integer), 0x0008 (float32) or 0x0009 (float64)
};

/// True when the bytes carry the "DICM" magic at offset 128.
bool hasDicomMagic(std::span<const uint8_t> bytes);

/// Walks every element of the file (nested sequences and items included, at most 32 levels deep) and checks that
/// each length fits in what is left of its container and of the file.
/// Returns the encoding it found. Throws InputError(file, "(gggg,eeee)", reason) for a file without the preamble and
/// "DICM" magic (a bare data set), a length past the end, a
/// sequence or item that never ends, nesting deeper than 32 levels, or a deflated data set (not supported).
DicomStructure checkDicomStructure(std::span<const uint8_t> bytes, const std::string& file);

/// True when bytes are the items of a sequence of defined length (PS3.5 7.5) in the given encoding, every element,
/// item and nested sequence in them fitting, as checkDicomStructure() checks a file. For a value the file gives as
/// bytes (VR UN), which checkDicomStructure() cannot know to be a sequence, before a toolkit parses it as one.
bool sequenceItemsFit(std::span<const uint8_t> bytes, bool explicit_vr, bool big_endian);

}  // namespace fp
