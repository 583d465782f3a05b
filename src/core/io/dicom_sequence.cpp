#include "core/io/dicom_sequence.h"

// GDCM's sequence readers are templates in its headers, instantiated here; GCC 12 then warns, from inside
// libstdc++, about a null source that GDCM's ByteValue constructor only passes with length 0.
#pragma GCC diagnostic ignored "-Wnonnull"

#include <gdcmByteValue.h>
#include <gdcmException.h>
#include <gdcmExplicitDataElement.h>
#include <gdcmImplicitDataElement.h>
#include <gdcmSwapper.h>

#include <istream>
#include <type_traits>

#include "core/io/dicom_structure.h"

namespace fp {

SpanBuffer::SpanBuffer(std::span<const uint8_t> bytes)
{
    char* begin = const_cast<char*>(reinterpret_cast<const char*>(bytes.data()));
    setg(begin, begin, begin + bytes.size());
}

SpanBuffer::pos_type SpanBuffer::seekoff(off_type offset, std::ios_base::seekdir dir, std::ios_base::openmode)
{
    off_type base = 0;
    if (dir == std::ios_base::cur) base = gptr() - eback();
    if (dir == std::ios_base::end) base = egptr() - eback();
    return seekpos(pos_type(base + offset), std::ios_base::in);
}

SpanBuffer::pos_type SpanBuffer::seekpos(pos_type position, std::ios_base::openmode)
{
    const off_type at = off_type(position);
    if (at < 0 || at > egptr() - eback()) return pos_type(off_type(-1));
    setg(eback(), eback() + at, egptr());
    return position;
}

namespace {

// One try at reading bytes as the items of a sequence in one encoding; null when they are not that.
template <typename Encoding, typename Swap>
gdcm::SmartPointer<gdcm::SequenceOfItems> parseSequence(const gdcm::ByteValue& bytes)
{
    const std::span<const uint8_t> span(reinterpret_cast<const uint8_t*>(bytes.GetPointer()), bytes.GetLength());
    // GDCM allocates each length a value claims before reading it: a few bytes claiming gigabytes cost gigabytes.
    if (!sequenceItemsFit(span, std::is_same_v<Encoding, gdcm::ExplicitDataElement>,
                          std::is_same_v<Swap, gdcm::SwapperDoOp>))
        return nullptr;
    // Held from the start, so that whatever the parse throws, the sequence is freed. GetValueAsSQ() holds it in
    // a plain pointer and loses it to any throw it does not catch: its byte-swapped retry's, and the bare string
    // GDCM throws for an item longer than its sequence (fuzz_dicom finding in CI, LeakSanitizer: 48 bytes from
    // GetValueAsSQ).
    gdcm::SmartPointer<gdcm::SequenceOfItems> sequence = new gdcm::SequenceOfItems;
    sequence->SetLength(bytes.GetLength());
    SpanBuffer buffer(span);
    std::istream in(&buffer);
    try {
        sequence->Read<Encoding, Swap>(in, true);
    } catch (const gdcm::Exception&) {
        return nullptr;
    } catch (const char*) {  // GDCM throws "Length of Item larger than expected" as a bare string
        return nullptr;
    }
    return sequence;
}

}  // namespace

gdcm::SmartPointer<gdcm::SequenceOfItems> sequenceOf(const gdcm::DataElement& element)
{
    if (element.IsEmpty() || element.GetSequenceOfFragments() != nullptr) return nullptr;
    if (const auto* held = dynamic_cast<const gdcm::SequenceOfItems*>(&element.GetValue()))
        return const_cast<gdcm::SequenceOfItems*>(held);
    const gdcm::ByteValue* bytes = element.GetByteValue();
    if (bytes == nullptr || (element.GetVR() != gdcm::VR::UN && element.GetVR() != gdcm::VR::INVALID)) return nullptr;
    if (auto sequence = parseSequence<gdcm::ImplicitDataElement, gdcm::SwapperNoOp>(*bytes)) return sequence;
    if (auto sequence = parseSequence<gdcm::ExplicitDataElement, gdcm::SwapperDoOp>(*bytes)) return sequence;
    return parseSequence<gdcm::ExplicitDataElement, gdcm::SwapperNoOp>(*bytes);
}

}  // namespace fp
