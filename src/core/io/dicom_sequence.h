#pragma once
// The sequence a DICOM element holds, read with GDCM, for the DICOM toolkit module (dicom_toolkit.cpp).
#include <gdcmDataElement.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmSmartPointer.h>

#include <cstdint>
#include <span>
#include <streambuf>

namespace fp {

/// A read-only, seekable stream buffer over bytes in memory (GDCM seeks), without copying them.
class SpanBuffer : public std::streambuf {
public:
    explicit SpanBuffer(std::span<const uint8_t> bytes);

protected:
    pos_type seekoff(off_type offset, std::ios_base::seekdir dir, std::ios_base::openmode) override;
    pos_type seekpos(pos_type position, std::ios_base::openmode) override;
};

/// The sequence of items element holds, or null when it holds none (empty, fragments, other values, or bytes
/// that are a sequence in none of the encodings below).
/// A value GDCM kept as bytes (VR UN, or in implicit VR a tag its dictionary lacks) is parsed here, in the
/// encodings GDCM's own GetValueAsSQ() tries for VR UN: implicit VR little endian (PS3.5 6.2.2), then explicit VR
/// byte-swapped, then explicit VR little endian; only bytes whose every length fits (sequenceItemsFit()) reach
/// GDCM. The returned pointer owns such a parse; nothing leaks whatever the bytes are.
/// Throws what GDCM throws other than its parse errors (std::bad_alloc).
gdcm::SmartPointer<gdcm::SequenceOfItems> sequenceOf(const gdcm::DataElement& element);

}  // namespace fp
