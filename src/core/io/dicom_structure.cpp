#include "core/io/dicom_structure.h"

#include <cstdio>
#include <cstring>
#include <string_view>

#include "core/error.h"
#include "core/io/header_text.h"

namespace fp {
namespace {

constexpr int kMaxDepth = 32;
constexpr uint32_t kUndefined = 0xFFFFFFFFu;
constexpr uint16_t kItemGroup = 0xFFFE;
constexpr uint16_t kItem = 0xE000;
constexpr uint16_t kItemEnd = 0xE00D;
constexpr uint16_t kSequenceEnd = 0xE0DD;

std::string tagName(uint16_t group, uint16_t element)
{
    char text[16];
    std::snprintf(text, sizeof text, "(%04X,%04X)", group, element);
    return text;
}

class Walker {
public:
    Walker(std::span<const uint8_t> bytes, const std::string& file) : m_bytes(bytes), m_file(file) {}

    DicomStructure encoding;

    // Reads the file meta group (always explicit VR little endian) and returns where the data set starts.
    size_t readMeta(size_t pos)
    {
        const DicomStructure meta_encoding{};
        while (pos + 8 <= m_bytes.size() && u16(pos, false) == 0x0002) {
            const Header header = readHeader(pos, meta_encoding, m_bytes.size());
            if (header.length == kUndefined) fail(header, "has an undefined length in the file meta information");
            if (header.element == 0x0010) {
                std::string_view uid(reinterpret_cast<const char*>(m_bytes.data() + header.value), header.length);
                while (!uid.empty() && (uid.back() == '\0' || uid.back() == ' ')) uid.remove_suffix(1);
                encoding.transfer_syntax = std::string(uid);
            }
            pos = header.value + header.length;
        }
        return pos;
    }

    // Walks elements from pos to end; stops early at an item or sequence delimiter when inside one (returns its
    // position past the delimiter). depth counts the enclosing sequences.
    size_t walk(size_t pos, size_t end, int depth, bool until_item_end)
    {
        if (depth > kMaxDepth)
            throw InputError(m_file, "", "sequences are nested more than " + std::to_string(kMaxDepth) + " levels deep");
        while (pos < end) {
            if (pos + 8 > end) throw InputError(m_file, "", "truncated element header at byte " + std::to_string(pos));
            const uint16_t group = u16(pos, encoding.big_endian);
            const uint16_t element = u16(pos + 2, encoding.big_endian);
            if (group == kItemGroup) {
                // Only an item delimiter of length 0 may appear among elements, and only inside an item.
                if (element == kItemEnd && until_item_end && u32(pos + 4, encoding.big_endian) == 0) return pos + 8;
                throw InputError(m_file, tagName(group, element), "an item tag or delimiter out of place");
            }
            // GDCM reads this tag, in explicit VR, as the start of pixel data running to the end of the file (its
            // workaround for one broken writer), and then asserts on what follows (fuzz finding).
            if (group == 0x00FF && element == 0x4AA5 && encoding.explicit_vr)
                throw InputError(m_file, tagName(group, element),
                                 "a tag the DICOM toolkit takes for pixel data; not a valid element here");
            const Header header = readHeader(pos, encoding, end);
            if (depth == 0 && header.group == 0x7FE0 && (header.element == 0x0010 || header.element == 0x0008 ||
                                                         header.element == 0x0009))
            {
                encoding.has_pixel_data = true;
                encoding.encapsulated = header.length == kUndefined;
                encoding.pixel_data_bytes = header.length == kUndefined ? 0 : header.length;
                encoding.pixel_element = header.element;
            }
            if (header.length != kUndefined) {
                if (header.is_sequence || looksLikeItems(header))
                    walkItems(header.value, header.value + header.length, depth + 1, false, false);
                pos = header.value + header.length;
            } else if (header.is_unknown) {
                // An undefined-length UN holds a sequence encoded implicit VR little endian.
                const DicomStructure saved = encoding;
                encoding.explicit_vr = false;
                encoding.big_endian = false;
                pos = walkItems(header.value, end, depth + 1, true, false);
                encoding = saved;
            } else {
                pos = walkItems(header.value, end, depth + 1, true, header.is_pixel_data);
            }
        }
        if (until_item_end) throw InputError(m_file, "", "an item with undefined length never ends (truncated file)");
        return pos;
    }

    // Walks a sequence's value of defined length that spans all the bytes.
    void walkSequenceValue() { walkItems(0, m_bytes.size(), 1, false, false); }

private:
    struct Header {
        uint16_t group = 0;
        uint16_t element = 0;
        uint32_t length = 0;
        size_t value = 0;  // where the value starts
        bool is_sequence = false;
        bool is_unknown = false;
        bool is_pixel_data = false;
    };

    uint16_t u16(size_t at, bool big) const
    {
        const uint8_t* p = m_bytes.data() + at;
        return big ? static_cast<uint16_t>(p[0] << 8 | p[1]) : static_cast<uint16_t>(p[1] << 8 | p[0]);
    }
    uint32_t u32(size_t at, bool big) const
    {
        const uint8_t* p = m_bytes.data() + at;
        return big ? (uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | p[3])
                   : (uint32_t{p[3]} << 24 | uint32_t{p[2]} << 16 | uint32_t{p[1]} << 8 | p[0]);
    }

    [[noreturn]] void fail(const Header& header, const std::string& reason) const
    {
        throw InputError(m_file, tagName(header.group, header.element), reason);
    }

    Header readHeader(size_t pos, const DicomStructure& enc, size_t end) const
    {
        Header header;
        header.group = u16(pos, enc.big_endian);
        header.element = u16(pos + 2, enc.big_endian);
        header.is_pixel_data = header.group == 0x7FE0 && header.element == 0x0010;
        const bool item_tag = header.group == kItemGroup;
        if (enc.explicit_vr && !item_tag) {
            const char vr[2] = {static_cast<char>(m_bytes[pos + 4]), static_cast<char>(m_bytes[pos + 5])};
            static constexpr const char* kLongVrs[] = {"OB", "OW", "OF", "OD", "OL", "OV", "SQ", "UT",
                                                       "UN", "UC", "UR", "SV", "UV"};
            static constexpr const char* kShortVrs[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FL", "FD",
                                                        "IS", "LO", "LT", "PN", "SH", "SL", "SS", "ST", "TM",
                                                        "UI", "UL", "US"};
            bool long_form = false;
            bool known = false;
            for (const char* name : kLongVrs) long_form = long_form || std::memcmp(vr, name, 2) == 0;
            for (const char* name : kShortVrs) known = known || std::memcmp(vr, name, 2) == 0;
            // A parser that meets an unknown VR guesses a layout; refuse instead of letting it read a wrong length.
            if (!long_form && !known) fail(header, "has an unknown value representation " + quoteForMessage(std::string_view(vr, 2)));
            header.is_sequence = std::memcmp(vr, "SQ", 2) == 0;
            // GDCM asserts on pixel data (7FE0,0008/0009/0010) read as a sequence (a fuzz finding).
            if (header.is_sequence && header.group == 0x7FE0 &&
                (header.element == 0x0010 || header.element == 0x0008 || header.element == 0x0009))
                fail(header, "pixel data encoded as a sequence (VR SQ)");
            header.is_unknown = std::memcmp(vr, "UN", 2) == 0;
            if (long_form) {
                if (pos + 12 > end) fail(header, "truncated element header");
                header.length = u32(pos + 8, enc.big_endian);
                header.value = pos + 12;
            } else {
                header.length = u16(pos + 6, enc.big_endian);
                header.value = pos + 8;
            }
        } else {
            header.length = u32(pos + 4, enc.big_endian);
            header.value = pos + 8;
            header.is_sequence = header.length == kUndefined;
        }
        if (header.length != kUndefined && header.length > end - header.value)
            fail(header, "claims " + std::to_string(header.length) + " bytes but only " +
                             std::to_string(end - header.value) + " remain: the file is truncated or corrupt");
        if (header.length == kUndefined && !header.is_sequence && !header.is_unknown && !header.is_pixel_data)
            fail(header, "has an undefined length but is not a sequence");
        return header;
    }

    // An implicit-VR element of defined length whose value starts with an item tag is a sequence.
    bool looksLikeItems(const Header& header) const
    {
        return !encoding.explicit_vr && header.length >= 8 && u16(header.value, encoding.big_endian) == kItemGroup &&
               u16(header.value + 2, encoding.big_endian) == kItem;
    }

    // Walks items (or, with fragments, encapsulated pixel-data fragments, which hold no elements) from pos; with
    // until_end, up to the sequence delimiter.
    size_t walkItems(size_t pos, size_t end, int depth, bool until_end, bool fragments)
    {
        while (pos < end) {
            if (pos + 8 > end) throw InputError(m_file, "", "truncated item header at byte " + std::to_string(pos));
            Header header;
            header.group = u16(pos, encoding.big_endian);
            header.element = u16(pos + 2, encoding.big_endian);
            header.length = u32(pos + 4, encoding.big_endian);
            header.value = pos + 8;
            if (header.group != kItemGroup) fail(header, "expected an item (FFFE,E000) inside a sequence");
            if (header.element == kSequenceEnd) {
                // GDCM asserts on a delimiter inside a defined-length sequence or one with a length.
                if (!until_end || header.length != 0) fail(header, "a sequence delimiter out of place");
                return pos + 8;
            }
            if (header.element != kItem) fail(header, "unexpected delimiter inside a sequence");
            if (header.length == kUndefined) {
                if (fragments) fail(header, "a pixel-data fragment has an undefined length");
                pos = walk(header.value, end, depth, true);
                continue;
            }
            if (header.length > end - header.value)
                fail(header, "an item claims " + std::to_string(header.length) + " bytes but only " +
                                 std::to_string(end - header.value) + " remain: the file is truncated or corrupt");
            if (!fragments) walk(header.value, header.value + header.length, depth, false);
            pos = header.value + header.length;
        }
        if (until_end) throw InputError(m_file, "", "a sequence with undefined length never ends (truncated file)");
        return pos;
    }

    std::span<const uint8_t> m_bytes;
    const std::string& m_file;
};

}  // namespace

bool hasDicomMagic(std::span<const uint8_t> bytes)
{
    return bytes.size() >= 132 && std::memcmp(bytes.data() + 128, "DICM", 4) == 0;
}

DicomStructure checkDicomStructure(std::span<const uint8_t> bytes, const std::string& file)
{
    Walker walker(bytes, file);
    size_t pos = 0;
    walker.encoding.has_preamble = hasDicomMagic(bytes);
    if (walker.encoding.has_preamble) {
        pos = walker.readMeta(132);
        const std::string& ts = walker.encoding.transfer_syntax;
        if (ts.empty()) throw InputError(file, "TransferSyntaxUID (0002,0010)", "is missing from the file meta information");
        if (ts == "1.2.840.10008.1.2.1.99")
            throw InputError(file, "TransferSyntaxUID (0002,0010)",
                             "deflated explicit VR (1.2.840.10008.1.2.1.99) is not supported; save the file uncompressed");
        walker.encoding.explicit_vr = ts != "1.2.840.10008.1.2";
        walker.encoding.big_endian = ts == "1.2.840.10008.1.2.2";
    } else {
        // A bare data set (no preamble, e.g. ACR-NEMA) makes GDCM guess its encoding, and its guesser asserts.
        throw InputError(file, "", "no \"DICM\" at byte 128: not a DICOM file with the standard preamble and meta "
                                   "information (re-export it as DICOM Part 10)");
    }
    // GDCM asserts on a file that ends right after its meta information.
    if (pos >= bytes.size()) throw InputError(file, "", "the file ends after its meta information: no data set (truncated)");
    walker.walk(pos, bytes.size(), 0, false);
    return walker.encoding;
}

bool sequenceItemsFit(std::span<const uint8_t> bytes, bool explicit_vr, bool big_endian)
{
    const std::string no_file;
    Walker walker(bytes, no_file);
    walker.encoding.explicit_vr = explicit_vr;
    walker.encoding.big_endian = big_endian;
    try {
        walker.walkSequenceValue();
    } catch (const InputError&) {
        return false;
    }
    return true;
}

}  // namespace fp
