#include "core/io/dicom_sequence.h"

#include <gdcmByteValue.h>
#include <gdcmDataSet.h>
#include <gdcmItem.h>
#include <gdcmSequenceOfItems.h>

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdint>
#include <string>

#include "support/dicom_writer.h"

namespace {

using fp::test::appendU16;
using fp::test::appendU32;

gdcm::DataElement elementWithBytes(gdcm::VR vr, const std::string& bytes)
{
    gdcm::DataElement element(gdcm::Tag(0x0020, 0x9113));
    element.SetVR(vr);
    element.SetByteValue(bytes.data(), static_cast<uint32_t>(bytes.size()));
    return element;
}

std::string positionIn(const gdcm::SmartPointer<gdcm::SequenceOfItems>& sequence)
{
    if (!sequence || sequence->GetNumberOfItems() != 1) return "(no single item)";
    const gdcm::DataSet& item = sequence->GetItem(1).GetNestedDataSet();
    const gdcm::Tag tag(0x0020, 0x0032);
    if (!item.FindDataElement(tag)) return "(no position)";
    const gdcm::ByteValue* value = item.GetDataElement(tag).GetByteValue();
    return value == nullptr ? "(empty)" : std::string(value->GetPointer(), value->GetLength());
}

TEST(DicomSequence, ASequenceTheElementHoldsIsReturnedItself)
{
    gdcm::SmartPointer<gdcm::SequenceOfItems> held = new gdcm::SequenceOfItems;
    gdcm::Item item;
    held->AddItem(item);
    gdcm::DataElement element(gdcm::Tag(0x0020, 0x9113));
    element.SetVR(gdcm::VR::SQ);
    element.SetValue(*held);
    EXPECT_EQ(fp::sequenceOf(element).GetPointer(), held.GetPointer());
}

TEST(DicomSequence, BytesInImplicitVrAreParsedForVrUnAndForAnUnknownVr)
{
    const std::string bytes = fp::test::positionItemBytes(false);
    EXPECT_EQ(positionIn(fp::sequenceOf(elementWithBytes(gdcm::VR::UN, bytes))), "1\\2\\3 ");
    EXPECT_EQ(positionIn(fp::sequenceOf(elementWithBytes(gdcm::VR::INVALID, bytes))), "1\\2\\3 ");
}

TEST(DicomSequence, BytesInExplicitVrAreParsedWhenImplicitFails)
{
    const std::string bytes = fp::test::positionItemBytes(true);
    EXPECT_EQ(positionIn(fp::sequenceOf(elementWithBytes(gdcm::VR::UN, bytes))), "1\\2\\3 ");
}

TEST(DicomSequence, OtherValuesAreNoSequence)
{
    EXPECT_FALSE(fp::sequenceOf(elementWithBytes(gdcm::VR::OB, fp::test::positionItemBytes(false))));
    EXPECT_FALSE(fp::sequenceOf(gdcm::DataElement(gdcm::Tag(0x0020, 0x9113))));
}

// An item tag as Philips byte-swaps it, then bytes that are no item.
std::string swappedItemThenGarbage()
{
    std::string out;
    appendU16(out, 0xFEFF);
    appendU16(out, 0x00E0);
    appendU32(out, 16);
    return out + "garbagegarbage12";
}

// GDCM's own GetValueAsSQ() loses the sequence it allocated on such bytes (a byte-swapped item tag, then no item; an
// item longer than the value): the ASan build's LeakSanitizer fails this test if sequenceOf() leaks the same way.
TEST(DicomSequence, BytesThatAreNoSequenceGiveNullAndLeakNothing)
{
    EXPECT_FALSE(fp::sequenceOf(elementWithBytes(gdcm::VR::INVALID, swappedItemThenGarbage())));
    EXPECT_FALSE(fp::sequenceOf(elementWithBytes(gdcm::VR::UN, swappedItemThenGarbage())));
    std::string longer_item = fp::test::positionItemBytes(false);
    longer_item[4] = static_cast<char>(longer_item[4] + 2);  // GDCM throws a bare string for this one
    longer_item += "  ";
    EXPECT_FALSE(fp::sequenceOf(elementWithBytes(gdcm::VR::UN, longer_item)));
}

long peakRssKiB()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

// GDCM allocates (and zeroes) the length a value claims before reading it; such bytes must not reach it.
TEST(DicomSequence, LengthsPastTheBytesAreNoSequenceAndCostNoMemory)
{
    std::string huge_item;
    appendU16(huge_item, 0xFFFE);
    appendU16(huge_item, 0xE000);
    appendU32(huge_item, 8);
    appendU16(huge_item, 0x0020);
    appendU16(huge_item, 0x0032);
    appendU32(huge_item, 0x60000000);  // 1.5 GiB claimed, none there
    const long before = peakRssKiB();
    for (const gdcm::VR vr : {gdcm::VR::UN, gdcm::VR::INVALID})
        EXPECT_FALSE(fp::sequenceOf(elementWithBytes(vr, huge_item)));
    EXPECT_FALSE(fp::sequenceOf(elementWithBytes(gdcm::VR::INVALID, swappedItemThenGarbage())));
    EXPECT_LT(peakRssKiB() - before, 64 * 1024) << "KiB";
}

// Every truncation of a valid value, in both encodings and for both VRs, parses or gives null (ASan checks the
// reads); the whole value parses.
TEST(DicomSequence, EveryTruncationParsesOrGivesNull)
{
    for (const bool explicit_vr : {false, true}) {
        const std::string item = fp::test::positionItemBytes(explicit_vr);
        const std::string bytes = item + item;
        for (const gdcm::VR vr : {gdcm::VR::UN, gdcm::VR::INVALID}) {
            for (size_t length = 2; length < bytes.size(); length += 2) {
                const auto sequence = fp::sequenceOf(elementWithBytes(vr, bytes.substr(0, length)));
                if (sequence) {
                    EXPECT_LE(sequence->GetNumberOfItems(), 2u) << length;
                }
            }
            const auto whole = fp::sequenceOf(elementWithBytes(vr, bytes));
            ASSERT_TRUE(whole) << explicit_vr;
            EXPECT_EQ(whole->GetNumberOfItems(), 2u);
        }
    }
}

}  // namespace
