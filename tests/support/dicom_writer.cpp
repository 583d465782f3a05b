#include "support/dicom_writer.h"

#include <gdcmDataSet.h>
#include <gdcmFileMetaInformation.h>
#include <gdcmItem.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTransferSyntax.h>
#include <gdcmWriter.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "support/test_support.h"

namespace fp::test {

void appendU16(std::string& out, uint16_t value)
{
    out += static_cast<char>(value & 0xFF);
    out += static_cast<char>(value >> 8);
}

void appendU32(std::string& out, uint32_t value)
{
    appendU16(out, static_cast<uint16_t>(value & 0xFFFF));
    appendU16(out, static_cast<uint16_t>(value >> 16));
}

std::string positionItemBytes(bool explicit_vr, bool big_endian)
{
    std::string out;
    auto put16 = [&](uint16_t v) {
        out += static_cast<char>(big_endian ? v >> 8 : v & 0xFF);
        out += static_cast<char>(big_endian ? v & 0xFF : v >> 8);
    };
    auto put32 = [&](uint32_t v) {
        put16(static_cast<uint16_t>(big_endian ? v >> 16 : v & 0xFFFF));
        put16(static_cast<uint16_t>(big_endian ? v & 0xFFFF : v >> 16));
    };
    const std::string value = "1\\2\\3 ";
    put16(0xFFFE);
    put16(0xE000);
    put32(static_cast<uint32_t>(value.size() + 8));
    put16(0x0020);
    put16(0x0032);
    if (explicit_vr) {
        out += "DS";
        put16(static_cast<uint16_t>(value.size()));
    } else {
        put32(static_cast<uint32_t>(value.size()));
    }
    return out + value;
}

namespace {

std::string numbersText(const double* values, size_t count)
{
    std::string text;
    for (size_t i = 0; i < count; ++i) {
        char word[32];
        std::snprintf(word, sizeof word, "%.10g", values[i]);
        text += (i ? "\\" : "") + std::string(word);
    }
    return text;
}

void putText(gdcm::DataSet& ds, uint16_t group, uint16_t element, gdcm::VR vr, std::string value)
{
    if (value.size() % 2) value += vr == gdcm::VR::UI ? '\0' : ' ';
    gdcm::DataElement de(gdcm::Tag(group, element));
    de.SetVR(vr);
    de.SetByteValue(value.data(), static_cast<uint32_t>(value.size()));
    ds.Replace(de);
}

void putU16(gdcm::DataSet& ds, uint16_t group, uint16_t element, uint16_t value)
{
    const char bytes[2] = {static_cast<char>(value & 0xFF), static_cast<char>(value >> 8)};
    gdcm::DataElement de(gdcm::Tag(group, element));
    de.SetVR(gdcm::VR::US);
    de.SetByteValue(bytes, 2);
    ds.Replace(de);
}

void putU32(gdcm::DataSet& ds, uint16_t group, uint16_t element, uint32_t value)
{
    const char bytes[4] = {static_cast<char>(value & 0xFF), static_cast<char>(value >> 8 & 0xFF),
                           static_cast<char>(value >> 16 & 0xFF), static_cast<char>(value >> 24)};
    gdcm::DataElement de(gdcm::Tag(group, element));
    de.SetVR(gdcm::VR::UL);
    de.SetByteValue(bytes, 4);
    ds.Replace(de);
}

void putBytes(gdcm::DataSet& ds, uint16_t group, uint16_t element, gdcm::VR vr, const void* data, size_t size)
{
    gdcm::DataElement de(gdcm::Tag(group, element));
    de.SetVR(vr);
    de.SetByteValue(static_cast<const char*>(data), static_cast<uint32_t>(size));
    ds.Replace(de);
}

// A sequence of the given items, each one nested data set.
void putSequence(gdcm::DataSet& ds, uint16_t group, uint16_t element, const std::vector<gdcm::DataSet>& items)
{
    gdcm::SmartPointer<gdcm::SequenceOfItems> sq = new gdcm::SequenceOfItems();
    sq->SetLengthToUndefined();
    for (const gdcm::DataSet& nested : items) {
        gdcm::Item item;
        item.SetVLToUndefined();
        item.SetNestedDataSet(nested);
        sq->AddItem(item);
    }
    gdcm::DataElement de(gdcm::Tag(group, element));
    de.SetVR(gdcm::VR::SQ);
    de.SetValue(*sq);
    de.SetVLToUndefined();
    ds.Replace(de);
}

// A sequence of one item holding one text element, as VR UN: the item's bytes in implicit VR little endian.
void putUnSequenceOfText(gdcm::DataSet& ds, uint16_t group, uint16_t element, uint16_t text_group,
                         uint16_t text_element, std::string value)
{
    if (value.size() % 2) value += ' ';
    std::string nested;
    appendU16(nested, text_group);
    appendU16(nested, text_element);
    appendU32(nested, static_cast<uint32_t>(value.size()));
    nested += value;
    std::string bytes;
    appendU16(bytes, 0xFFFE);
    appendU16(bytes, 0xE000);
    appendU32(bytes, static_cast<uint32_t>(nested.size()));
    bytes += nested;
    putBytes(ds, group, element, gdcm::VR::UN, bytes.data(), bytes.size());
}

gdcm::DataSet single(uint16_t group, uint16_t element, gdcm::VR vr, const std::string& value)
{
    gdcm::DataSet ds;
    putText(ds, group, element, vr, value);
    return ds;
}

void putFunctionalGroups(gdcm::DataSet& ds, const DicomTestImage& image)
{
    gdcm::DataSet shared;
    putSequence(shared, 0x0020, 0x9116, {single(0x0020, 0x0037, gdcm::VR::DS, numbersText(image.orientation->data(), 6))});
    gdcm::DataSet measures;
    putText(measures, 0x0028, 0x0030, gdcm::VR::DS, numbersText(image.pixel_spacing.data(), 2));
    putSequence(shared, 0x0028, 0x9110, {measures});
    gdcm::DataSet rescale;
    putText(rescale, 0x0028, 0x1052, gdcm::VR::DS, numbersText(&image.intercept, 1));
    putText(rescale, 0x0028, 0x1053, gdcm::VR::DS, numbersText(&image.slope, 1));
    putSequence(shared, 0x0028, 0x9145, {rescale});
    putSequence(ds, 0x5200, 0x9229, {shared});

    std::vector<gdcm::DataSet> per_frame;
    for (const DicomTestFrame& frame : image.frames) {
        gdcm::DataSet item;
        const std::string position = numbersText(frame.position.data(), 3);
        if (image.un_plane_position)
            putUnSequenceOfText(item, 0x0020, 0x9113, 0x0020, 0x0032, position);
        else
            putSequence(item, 0x0020, 0x9113, {single(0x0020, 0x0032, gdcm::VR::DS, position)});
        gdcm::DataSet content;
        putText(content, 0x0020, 0x9056, gdcm::VR::SH, frame.stack_id);
        if (frame.temporal_index > 0) putU32(content, 0x0020, 0x9128, frame.temporal_index);
        putSequence(item, 0x0020, 0x9111, {content});
        per_frame.push_back(item);
    }
    putSequence(ds, 0x5200, 0x9230, per_frame);
    putText(ds, 0x0028, 0x0008, gdcm::VR::IS, std::to_string(image.frames.size()));
}

}  // namespace

std::vector<uint8_t> encodeDicom(const DicomTestImage& image)
{
    gdcm::Writer writer;
    gdcm::File& file = writer.GetFile();
    gdcm::DataSet& ds = file.GetDataSet();
    putText(ds, 0x0008, 0x0016, gdcm::VR::UI, image.sop_class_uid);
    putText(ds, 0x0008, 0x0018, gdcm::VR::UI, image.sop_instance_uid);
    putText(ds, 0x0008, 0x0060, gdcm::VR::CS, image.modality);
    putText(ds, 0x0020, 0x000D, gdcm::VR::UI, "1.2.826.0.1.3680043.9.7777");
    putText(ds, 0x0020, 0x000E, gdcm::VR::UI, image.series_uid);
    putText(ds, 0x0020, 0x0011, gdcm::VR::IS, std::to_string(image.series_number));
    if (!image.series_description.empty()) putText(ds, 0x0008, 0x103E, gdcm::VR::LO, image.series_description);
    if (image.image_attributes) {
        putU16(ds, 0x0028, 0x0002, 1);
        putText(ds, 0x0028, 0x0004, gdcm::VR::CS, image.photometric);
        putU16(ds, 0x0028, 0x0010, image.rows);
        putU16(ds, 0x0028, 0x0011, image.columns);
        const bool floats = !image.float_samples.empty() || !image.double_samples.empty();
        if (floats) {
            putU16(ds, 0x0028, 0x0100, image.float_samples.empty() ? 64 : 32);
        } else {
            putU16(ds, 0x0028, 0x0100, 16);
            putU16(ds, 0x0028, 0x0101, 16);
            putU16(ds, 0x0028, 0x0102, 15);
            putU16(ds, 0x0028, 0x0103, 1);
        }
        if (!image.frames.empty()) {
            putFunctionalGroups(ds, image);
        } else {
            if (image.position) putText(ds, 0x0020, 0x0032, gdcm::VR::DS, numbersText(image.position->data(), 3));
            if (image.orientation) putText(ds, 0x0020, 0x0037, gdcm::VR::DS, numbersText(image.orientation->data(), 6));
            putText(ds, 0x0028, 0x0030, gdcm::VR::DS, numbersText(image.pixel_spacing.data(), 2));
            putText(ds, 0x0028, 0x1052, gdcm::VR::DS, numbersText(&image.intercept, 1));
            putText(ds, 0x0028, 0x1053, gdcm::VR::DS, numbersText(&image.slope, 1));
        }
        if (image.pixel_data && !image.float_samples.empty())
            putBytes(ds, 0x7FE0, 0x0008, gdcm::VR::OF, image.float_samples.data(), image.float_samples.size() * sizeof(float));
        else if (image.pixel_data && !image.double_samples.empty())
            putBytes(ds, 0x7FE0, 0x0009, gdcm::VR::OD, image.double_samples.data(),
                     image.double_samples.size() * sizeof(double));
        else if (image.pixel_data)
            putBytes(ds, 0x7FE0, 0x0010, gdcm::VR::OW, image.samples.data(), image.samples.size() * sizeof(int16_t));
    }
    if (!image.kretz.empty()) {
        putText(ds, 0x7FE1, 0x0011, gdcm::VR::LO, "KRETZ_US");
        std::vector<uint8_t> payload = image.kretz;
        if (payload.size() % 2) payload.push_back(0);
        putBytes(ds, 0x7FE1, 0x1101, gdcm::VR::OB, payload.data(), payload.size());
    }
    file.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    std::ostringstream out;
    writer.SetStream(out);
    if (!writer.Write()) {
        std::fprintf(stderr, "dicom_writer: GDCM could not write the test file\n");
        std::abort();
    }
    const std::string text = out.str();
    return {text.begin(), text.end()};
}

void writeDicom(const std::filesystem::path& path, const DicomTestImage& image) { writeFile(path, encodeDicom(image)); }

void writeDicomSeries(const std::filesystem::path& folder, DicomTestImage base,
                      const std::vector<std::array<double, 3>>& positions, int16_t (*sample)(int, int, int))
{
    std::filesystem::create_directories(folder);
    for (size_t k = 0; k < positions.size(); ++k) {
        base.position = positions[k];
        base.sop_instance_uid = base.series_uid + "." + std::to_string(k + 1);
        base.samples.assign(size_t{base.rows} * base.columns, 0);
        for (int r = 0; r < base.rows; ++r) {
            for (int c = 0; c < base.columns; ++c)
                base.samples[static_cast<size_t>(r) * base.columns + c] = sample(c, r, static_cast<int>(k));
        }
        char name[32];
        std::snprintf(name, sizeof name, "slice%03zu.dcm", k);
        writeDicom(folder / name, base);
    }
}

}  // namespace fp::test
