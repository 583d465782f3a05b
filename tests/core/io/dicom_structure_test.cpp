#include "core/io/dicom_structure.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "core/io/volume_reader.h"
#include "support/dicom_writer.h"
#include "support/test_support.h"

namespace {

fp::test::DicomTestImage enhanced()
{
    fp::test::DicomTestImage image;
    image.sop_class_uid = "1.2.840.10008.5.1.4.1.1.4.1";
    image.frames = {{{0, 0, 0}}, {{0, 0, 1}}};
    image.samples.assign(size_t{image.rows} * image.columns * 2, 7);
    return image;
}

std::string field(const std::vector<uint8_t>& bytes)
{
    return fp::test::inputErrorField([&] { fp::checkDicomStructure(bytes, "f"); });
}

TEST(DicomStructure, AcceptsAWholeFileAndReportsItsEncoding)
{
    const auto bytes = fp::test::encodeDicom(enhanced());
    EXPECT_TRUE(fp::hasDicomMagic(bytes));
    const fp::DicomStructure structure = fp::checkDicomStructure(bytes, "f");
    EXPECT_EQ(structure.transfer_syntax, "1.2.840.10008.1.2.1");
    EXPECT_TRUE(structure.explicit_vr);
    EXPECT_TRUE(structure.has_pixel_data);
}

TEST(DicomStructure, EveryCutInsideAnElementIsRefused)
{
    const auto bytes = fp::test::encodeDicom(enhanced());
    // A cut between two top-level elements leaves a shorter, well-formed file (the reader then misses what it
    // needs); a cut anywhere else (inside an element, a sequence, the pixel data) must be refused here.
    const size_t pixel_value = bytes.size() - size_t{5} * 6 * 2 * 2;
    size_t refused = 0;
    for (size_t size = 140; size < bytes.size(); ++size) {
        const std::string f = field(std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(size)));
        ASSERT_NE(f, "<other exception>") << size;
        if (size > pixel_value - 12) {
            EXPECT_NE(f, "<no error>") << size;
        }
        refused += f != "<no error>";
    }
    EXPECT_GT(refused, (bytes.size() - 140) * 9 / 10);
}

TEST(DicomStructure, HugeLengthIsRefusedBeforeAnyParserSeesIt)
{
    auto bytes = fp::test::encodeDicom(enhanced());
    // The pixel data's 4-byte length follows "OW\0\0" after its tag (E0 7F 10 00).
    const uint8_t tag[] = {0xE0, 0x7F, 0x10, 0x00, 'O', 'W', 0, 0};
    const auto at = std::search(bytes.begin(), bytes.end(), std::begin(tag), std::end(tag));
    ASSERT_NE(at, bytes.end());
    const auto length = static_cast<size_t>(at - bytes.begin()) + 8;
    bytes[length] = bytes[length + 1] = bytes[length + 2] = 0xFF;
    bytes[length + 3] = 0x7F;
    EXPECT_EQ(field(bytes), "(7FE0,0010)");
}

TEST(DicomStructure, RefusesDeflateAndEndlessSequences)
{
    std::vector<uint8_t> bytes(128, 0);
    for (char c : std::string("DICM")) bytes.push_back(static_cast<uint8_t>(c));
    const std::string uid = "1.2.840.10008.1.2.1.99";
    const uint8_t meta[] = {0x02, 0x00, 0x10, 0x00, 'U', 'I', static_cast<uint8_t>(uid.size()), 0};
    bytes.insert(bytes.end(), std::begin(meta), std::end(meta));
    bytes.insert(bytes.end(), uid.begin(), uid.end());
    EXPECT_EQ(field(bytes), "TransferSyntaxUID (0002,0010)");
    // Explicit VR little endian with a sequence of undefined length that never ends.
    std::vector<uint8_t> endless(bytes.begin(), bytes.begin() + 132);
    const std::string le = "1.2.840.10008.1.2.1";
    const uint8_t meta_le[] = {0x02, 0x00, 0x10, 0x00, 'U', 'I', static_cast<uint8_t>(le.size() + 1), 0};
    endless.insert(endless.end(), std::begin(meta_le), std::end(meta_le));
    endless.insert(endless.end(), le.begin(), le.end());
    endless.push_back(0);
    const uint8_t sequence[] = {0x00, 0x52, 0x30, 0x92, 'S', 'Q', 0, 0, 0xFF, 0xFF, 0xFF, 0xFF,
                                0xFE, 0xFF, 0x00, 0xE0, 0xFF, 0xFF, 0xFF, 0xFF};
    endless.insert(endless.end(), std::begin(sequence), std::end(sequence));
    EXPECT_THROW(fp::checkDicomStructure(endless, "f"), fp::InputError);
}

}  // namespace

namespace {

std::vector<uint8_t> positionItem(bool explicit_vr, bool big_endian)
{
    const std::string bytes = fp::test::positionItemBytes(explicit_vr, big_endian);
    return {bytes.begin(), bytes.end()};
}

TEST(DicomStructure, SequenceItemsFitOnlyInTheirOwnEncoding)
{
    for (const bool explicit_vr : {false, true}) {
        for (const bool big_endian : {false, true}) {
            const std::vector<uint8_t> item = positionItem(explicit_vr, big_endian);
            for (const bool as_explicit : {false, true}) {
                for (const bool as_big : {false, true}) {
                    const bool own = as_explicit == explicit_vr && as_big == big_endian;
                    EXPECT_EQ(fp::sequenceItemsFit(item, as_explicit, as_big), own)
                        << explicit_vr << big_endian << as_explicit << as_big;
                }
            }
            // Every cut leaves an item or an element longer than what is left.
            for (size_t size = 1; size < item.size(); ++size)
                EXPECT_FALSE(fp::sequenceItemsFit(std::span(item).first(size), explicit_vr, big_endian)) << size;
        }
    }
    std::vector<uint8_t> huge = positionItem(false, false);
    huge[4] = huge[5] = huge[6] = 0x7F;  // the item claims ~2 GB
    EXPECT_FALSE(fp::sequenceItemsFit(huge, false, false));
    EXPECT_TRUE(fp::sequenceItemsFit({}, false, false));  // an empty sequence
}

// Fuzz finding: an unknown VR ("U@") in the meta group made GDCM guess a length and zero-fill megabytes per element.
TEST(DicomStructure, UnknownValueRepresentationIsRefused)
{
    const auto bytes = fp::test::readFile(fp::test::sourceDir() / "tests/data/regressions/dicom-unknown-vr-in-meta.dcm");
    EXPECT_EQ(field(bytes), "(0002,0010)");
}

}  // namespace

namespace {

// Fuzz findings that reached GDCM: a sequence delimiter inside a defined-length sequence (a GDCM assertion), native
// pixel data shorter than the image (its raw codec read past it), a rescale value of the wrong VR (an assertion in
// its ImageReader, no longer used), a file ending after its meta group and a bare data set without preamble (both
// GDCM assertions), and an enhanced file whose functional group sequence GDCM kept as bytes (its item was read
// after the sequence parsed from them was freed), and an enhanced file whose native pixel data GDCM read as 28
// bytes where the structure check had found the 48 the image needs (its raw codec read past them). All but the
// rescale and sequence files are InputErrors now.
TEST(DicomStructure, FuzzFindingsReadCleanlyOrAreInputErrors)
{
    for (const char* name :
         {"dicom-delimiter-in-defined-sequence.dcm", "dicom-pixel-data-short.dcm", "dicom-rescale-wrong-vr.dcm",
          "dicom-no-data-set.dcm", "dicom-bare-data-set.dcm", "dicom-pixel-data-as-sequence.dcm",
          "dicom-un-sequence-item.dcm", "dicom-pixel-data-short-as-the-toolkit-reads-it.dcm",
          "dicom-digitex-pixel-data-tag.dcm"}) {
        const auto path = fp::test::sourceDir() / "tests/data/regressions" / name;
        const std::string f = fp::test::inputErrorField([&] { fp::readVolume(path); });
        // These two are readable volumes: the reader reads them.
        const std::string file = name;
        if (file == "dicom-rescale-wrong-vr.dcm" || file == "dicom-un-sequence-item.dcm")
            EXPECT_EQ(f, "<no error>") << name;
        else
            EXPECT_NE(f, "<no error>") << name;
        EXPECT_NE(f, "<other exception>") << name;
    }
}

}  // namespace
