#include "core/io/dicom_toolkit.h"

#include <gdcmDataSet.h>
#include <gdcmFileMetaInformation.h>
#include <gdcmImage.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTrace.h>
#include <gdcmTransferSyntax.h>
#include <gdcmUIDs.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <mutex>
#include <new>

#include "core/error.h"
#include "core/io/dicom_sequence.h"
#include "core/io/dicom_structure.h"
#include "core/io/header_text.h"

namespace fp {
namespace {

// GDCM reports through its own streams; the core never prints.
void silenceToolkit()
{
    static std::once_flag once;
    std::call_once(once, [] {
        gdcm::Trace::DebugOff();
        gdcm::Trace::WarningOff();
        gdcm::Trace::ErrorOff();
    });
}

std::string tagField(const char* name, uint16_t group, uint16_t element)
{
    char text[64];
    std::snprintf(text, sizeof text, "%s (%04X,%04X)", name, group, element);
    return text;
}

std::string trimmed(std::string_view text)
{
    while (!text.empty() && (text.back() == '\0' || text.back() == ' ')) text.remove_suffix(1);
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    return std::string(text);
}

const gdcm::ByteValue* valueOf(const gdcm::DataSet& ds, uint16_t group, uint16_t element)
{
    const gdcm::Tag tag(group, element);
    if (!ds.FindDataElement(tag)) return nullptr;
    const gdcm::DataElement& de = ds.GetDataElement(tag);
    const gdcm::ByteValue* value = de.GetByteValue();
    return value != nullptr && value->GetLength() > 0 ? value : nullptr;
}

std::string text(const gdcm::DataSet& ds, uint16_t group, uint16_t element)
{
    const gdcm::ByteValue* value = valueOf(ds, group, element);
    return value ? trimmed(std::string_view(value->GetPointer(), value->GetLength())) : std::string();
}

// A decimal-string (DS) or integer-string (IS) attribute with exactly `count` values, or nullopt when absent.
template <size_t N>
std::optional<std::array<double, N>> numbers(const gdcm::DataSet& ds, uint16_t group, uint16_t element, const char* name,
                                             const std::string& file)
{
    const std::string value = text(ds, group, element);
    if (value.empty()) return std::nullopt;
    const std::string field = tagField(name, group, element);
    std::array<double, N> out{};
    size_t count = 0;
    size_t start = 0;
    while (start <= value.size()) {
        size_t stop = value.find('\\', start);
        if (stop == std::string::npos) stop = value.size();
        if (count == N)
            throw InputError(file, field, "has more than " + std::to_string(N) + " values: " + quoteForMessage(value));
        out[count++] = parseFinite(trimSpace(std::string_view(value).substr(start, stop - start)), file, field);
        start = stop + 1;
    }
    if (count != N)
        throw InputError(file, field, "has " + std::to_string(count) + " values, expected " + std::to_string(N));
    return out;
}

double number(const gdcm::DataSet& ds, uint16_t group, uint16_t element, const char* name, const std::string& file,
              double fallback)
{
    const auto value = numbers<1>(ds, group, element, name, file);
    return value ? (*value)[0] : fallback;
}

// A binary unsigned attribute (US or UL, little endian), or fallback when absent.
int64_t unsignedValue(const gdcm::DataSet& ds, uint16_t group, uint16_t element, const char* name,
                      const std::string& file, int64_t fallback)
{
    const gdcm::ByteValue* value = valueOf(ds, group, element);
    if (value == nullptr) return fallback;
    const auto* p = reinterpret_cast<const uint8_t*>(value->GetPointer());
    if (value->GetLength() == 2) return p[0] | p[1] << 8;
    if (value->GetLength() == 4) return int64_t{p[0]} | int64_t{p[1]} << 8 | int64_t{p[2]} << 16 | int64_t{p[3]} << 24;
    throw InputError(file, tagField(name, group, element),
                     "has " + std::to_string(value->GetLength()) + " bytes, expected a 2- or 4-byte binary number");
}

// The first item of a sequence. It holds the sequence, which for a value GDCM kept as bytes is parsed here and
// lives only as long as this.
class FirstItem {
public:
    FirstItem(const gdcm::DataSet& ds, uint16_t group, uint16_t element)
    {
        const gdcm::Tag tag(group, element);
        if (!ds.FindDataElement(tag)) return;
        sequence_ = sequenceOf(ds.GetDataElement(tag));
        if (sequence_ && sequence_->GetNumberOfItems() > 0) item_ = &sequence_->GetItem(1).GetNestedDataSet();
    }
    explicit operator bool() const { return item_ != nullptr; }
    const gdcm::DataSet& operator*() const { return *item_; }

private:
    gdcm::SmartPointer<gdcm::SequenceOfItems> sequence_;
    const gdcm::DataSet* item_ = nullptr;
};

// Fills a frame's attributes from the functional groups of one item (shared or per-frame); absent ones stay.
void readFunctionalGroups(const gdcm::DataSet& groups, const std::string& file, DicomFrame& frame)
{
    if (const FirstItem g{groups, 0x0020, 0x9113}) {
        if (auto v = numbers<3>(*g, 0x0020, 0x0032, "ImagePositionPatient", file)) frame.position = v;
    }
    if (const FirstItem g{groups, 0x0020, 0x9116}) {
        if (auto v = numbers<6>(*g, 0x0020, 0x0037, "ImageOrientationPatient", file)) frame.orientation = v;
    }
    if (const FirstItem g{groups, 0x0028, 0x9110}) {
        if (auto v = numbers<2>(*g, 0x0028, 0x0030, "PixelSpacing", file)) frame.pixel_spacing = v;
    }
    if (const FirstItem g{groups, 0x0028, 0x9145}) {
        frame.slope = number(*g, 0x0028, 0x1053, "RescaleSlope", file, frame.slope);
        frame.intercept = number(*g, 0x0028, 0x1052, "RescaleIntercept", file, frame.intercept);
    }
    if (const FirstItem g{groups, 0x0020, 0x9111}) {
        const std::string stack = text(*g, 0x0020, 0x9056);
        if (!stack.empty()) frame.stack_id = stack;
        frame.temporal_index = unsignedValue(*g, 0x0020, 0x9128, "TemporalPositionIndex", file, frame.temporal_index);
    }
}

void readEnhancedFrames(const gdcm::DataSet& ds, const std::string& file, DicomFile& out)
{
    const gdcm::Tag per_frame_tag(0x5200, 0x9230);
    if (!ds.FindDataElement(per_frame_tag)) return;
    const gdcm::SmartPointer<gdcm::SequenceOfItems> per_frame = sequenceOf(ds.GetDataElement(per_frame_tag));
    if (!per_frame) return;
    out.enhanced = true;
    DicomFrame shared = out.frame;
    if (const FirstItem g{ds, 0x5200, 0x9229}) readFunctionalGroups(*g, file, shared);
    const auto items = static_cast<int64_t>(per_frame->GetNumberOfItems());
    if (items != out.frames)
        throw InputError(file, "PerFrameFunctionalGroupsSequence (5200,9230)",
                         "has " + std::to_string(items) + " items for " + std::to_string(out.frames) + " frames");
    out.per_frame.reserve(static_cast<size_t>(items));
    for (int64_t i = 1; i <= items; ++i) {
        DicomFrame frame = shared;
        readFunctionalGroups(per_frame->GetItem(static_cast<gdcm::SequenceOfItems::SizeType>(i)).GetNestedDataSet(),
                             file, frame);
        out.per_frame.push_back(std::move(frame));
    }
}

void readKretzPayload(const gdcm::DataSet& ds, DicomFile& out)
{
    for (uint16_t slot = 0x10; slot <= 0xFF; ++slot) {
        if (text(ds, 0x7FE1, slot) != "KRETZ_US") continue;
        const gdcm::ByteValue* value = valueOf(ds, 0x7FE1, static_cast<uint16_t>(slot << 8 | 0x01));
        if (value == nullptr) return;
        const auto* p = reinterpret_cast<const uint8_t*>(value->GetPointer());
        out.kretz.assign(p, p + value->GetLength());
        return;
    }
}

DicomFile readAttributes(const gdcm::File& gdcm_file, const std::string& file)
{
    const gdcm::DataSet& ds = gdcm_file.GetDataSet();
    const gdcm::FileMetaInformation& meta = gdcm_file.GetHeader();
    DicomFile out;
    out.name = file;
    out.sop_class_uid = text(ds, 0x0008, 0x0016);
    if (out.sop_class_uid.empty()) out.sop_class_uid = text(meta, 0x0002, 0x0002);
    gdcm::UIDs uid;
    out.sop_class_name = !out.sop_class_uid.empty() && uid.SetFromUID(out.sop_class_uid.c_str()) && uid.GetName()
                             ? uid.GetName()
                             : out.sop_class_uid;
    out.dicomdir = out.sop_class_uid == "1.2.840.10008.1.3.10" || ds.FindDataElement(gdcm::Tag(0x0004, 0x1220));
    out.modality = text(ds, 0x0008, 0x0060);
    out.series_uid = text(ds, 0x0020, 0x000E);
    out.series_description = text(ds, 0x0008, 0x103E);
    out.series_number = static_cast<int64_t>(number(ds, 0x0020, 0x0011, "SeriesNumber", file, 0.0));
    out.instance_number = static_cast<int64_t>(number(ds, 0x0020, 0x0013, "InstanceNumber", file, 0.0));
    out.photometric = text(ds, 0x0028, 0x0004);
    out.rows = unsignedValue(ds, 0x0028, 0x0010, "Rows", file, 0);
    out.columns = unsignedValue(ds, 0x0028, 0x0011, "Columns", file, 0);
    const double frames = number(ds, 0x0028, 0x0008, "NumberOfFrames", file, 1.0);
    if (frames < 1.0 || frames > 1e6 || frames != static_cast<double>(static_cast<int64_t>(frames)))
        throw InputError(file, "NumberOfFrames (0028,0008)", "must be a whole number from 1 to a million");
    out.frames = static_cast<int64_t>(frames);
    out.samples_per_pixel = unsignedValue(ds, 0x0028, 0x0002, "SamplesPerPixel", file, 1);
    out.bits_allocated = unsignedValue(ds, 0x0028, 0x0100, "BitsAllocated", file, 0);
    out.bits_stored = unsignedValue(ds, 0x0028, 0x0101, "BitsStored", file, out.bits_allocated);
    out.pixel_representation = unsignedValue(ds, 0x0028, 0x0103, "PixelRepresentation", file, 0);
    out.gantry_tilt = number(ds, 0x0018, 0x1120, "GantryDetectorTilt", file, 0.0);
    out.frame.position = numbers<3>(ds, 0x0020, 0x0032, "ImagePositionPatient", file);
    out.frame.orientation = numbers<6>(ds, 0x0020, 0x0037, "ImageOrientationPatient", file);
    out.frame.pixel_spacing = numbers<2>(ds, 0x0028, 0x0030, "PixelSpacing", file);
    out.frame.slope = number(ds, 0x0028, 0x1053, "RescaleSlope", file, 1.0);
    out.frame.intercept = number(ds, 0x0028, 0x1052, "RescaleIntercept", file, 0.0);
    readEnhancedFrames(ds, file, out);
    readKretzPayload(ds, out);
    return out;
}

// Runs body, which calls GDCM: our own errors and bad_alloc pass through; GDCM's exceptions (and the bare
// strings it also throws) become one InputError naming the file (`unknown`: the message for the latter).
template <typename Body>
auto withToolkitErrors(const std::string& file, const std::string& field, const char* unknown, Body&& body)
{
    try {
        return body();
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& error) {
        throw InputError(file, "", std::string("the DICOM toolkit could not parse the file: ") + error.what());
    } catch (...) {
        throw InputError(file, field, unknown);
    }
}

// Parses bytes with GDCM and runs body(const gdcm::File&) on the result, inside withToolkitErrors(); a file GDCM
// cannot read is an InputError (file, field, unreadable).
template <typename Body>
auto withParsedFile(std::span<const uint8_t> bytes, const std::string& file, const std::string& field,
                    const char* unknown, const char* unreadable, Body&& body)
{
    return withToolkitErrors(file, field, unknown, [&] {
        SpanBuffer buffer(bytes);
        std::istream stream(&buffer);
        gdcm::Reader reader;
        reader.SetStream(stream);
        if (!reader.Read()) throw InputError(file, field, unreadable);
        return body(static_cast<const gdcm::File&>(reader.GetFile()));
    });
}

}  // namespace

DicomFile toolkitParseDicomFile(std::span<const uint8_t> bytes, const std::string& name)
{
    silenceToolkit();
    const DicomStructure structure = checkDicomStructure(bytes, name);
    // An unknown transfer syntax makes GDCM guess the encoding (and its guesser asserts).
    if (gdcm::TransferSyntax::GetTSType(structure.transfer_syntax.c_str()) == gdcm::TransferSyntax::TS_END)
        throw InputError(name, "TransferSyntaxUID (0002,0010)",
                         quoteForMessage(structure.transfer_syntax) + " is not a transfer syntax this reader knows");
    if (structure.big_endian)
        throw InputError(name, "TransferSyntaxUID (0002,0010)",
                         "explicit VR big endian (1.2.840.10008.1.2.2, retired) is not supported");
    return withParsedFile(bytes, name, "", "the DICOM toolkit could not parse the file",
                          "not a DICOM file the toolkit can parse (corrupt or truncated)", [&](const gdcm::File& parsed) {
        DicomFile file = readAttributes(parsed, name);
        file.has_pixel_data = structure.has_pixel_data;
        file.encapsulated = structure.encapsulated;
        file.pixel_data_bytes = structure.pixel_data_bytes;
        if (structure.pixel_element != 0) file.pixel_element = structure.pixel_element;
        const gdcm::TransferSyntax& ts = parsed.GetHeader().GetDataSetTransferSyntax();
        file.transfer_syntax = structure.transfer_syntax.empty() ? std::string(ts.GetString() ? ts.GetString() : "")
                                                                 : structure.transfer_syntax;
        gdcm::UIDs uid;
        file.transfer_syntax_name = !file.transfer_syntax.empty() && uid.SetFromUID(file.transfer_syntax.c_str()) &&
                                            uid.GetName()
                                        ? uid.GetName()
                                        : file.transfer_syntax;
        return file;
    });
}

namespace {

SampleType sampleTypeOf(const gdcm::PixelFormat& format, const DicomFile& file)
{
    switch (format.GetScalarType()) {
    case gdcm::PixelFormat::UINT8: return SampleType::UInt8;
    case gdcm::PixelFormat::INT8: return SampleType::Int8;
    case gdcm::PixelFormat::UINT16: return SampleType::UInt16;
    case gdcm::PixelFormat::INT16: return SampleType::Int16;
    case gdcm::PixelFormat::UINT32: return SampleType::UInt32;
    case gdcm::PixelFormat::INT32: return SampleType::Int32;
    case gdcm::PixelFormat::FLOAT32: return SampleType::Float32;
    case gdcm::PixelFormat::FLOAT64: return SampleType::Float64;
    default:
        throw InputError(file.name, "BitsAllocated (0028,0100)",
                         std::string("samples of type ") + format.GetScalarTypeAsString() + " are not supported");
    }
}

// Clears the bits above BitsStored (overlays, garbage) and sign-extends signed samples.
template <typename T>
void maskStoredBits(std::vector<uint8_t>& bytes, int64_t bits_stored, bool is_signed)
{
    using U = std::make_unsigned_t<T>;
    const U mask = static_cast<U>((U{1} << bits_stored) - 1);
    const U sign = static_cast<U>(U{1} << (bits_stored - 1));
    const size_t count = bytes.size() / sizeof(T);
    for (size_t i = 0; i < count; ++i) {
        U v;
        std::memcpy(&v, bytes.data() + i * sizeof(T), sizeof(T));
        v = static_cast<U>(v & mask);
        if (is_signed && (v & sign)) v = static_cast<U>(v | static_cast<U>(~mask));
        std::memcpy(bytes.data() + i * sizeof(T), &v, sizeof(T));
    }
}

// Float Pixel Data (OF) and Double Float Pixel Data (OD): native little-endian IEEE samples, never compressed.
DicomPixels decodeFloatPixels(std::span<const uint8_t> bytes, const DicomFile& file)
{
    const std::string field = pixelDataField(file);
    silenceToolkit();
    const bool single = file.pixel_element == 0x0008;
    const int64_t bits = single ? 32 : 64;
    if (file.bits_allocated != 0 && file.bits_allocated != bits)
        throw InputError(file.name, "BitsAllocated (0028,0100)",
                         "is " + std::to_string(file.bits_allocated) + ", but " + field + " holds " +
                             std::to_string(bits) + "-bit floats");
    if (file.columns > 65535 || file.rows > 65535 || file.frames > 0xFFFFFF)
        throw InputError(file.name, "Rows (0028,0010)", "the image is too large");
    const uint64_t needed = static_cast<uint64_t>(file.rows) * static_cast<uint64_t>(file.columns) *
                            static_cast<uint64_t>(file.frames) * static_cast<uint64_t>(bits / 8);
    if (file.pixel_data_bytes < needed)
        throw InputError(file.name, field,
                         "holds " + std::to_string(file.pixel_data_bytes) + " bytes; " + std::to_string(file.columns) +
                             " x " + std::to_string(file.rows) + " x " + std::to_string(file.frames) + " samples of " +
                             std::to_string(bits) + " bits need " + std::to_string(needed));
    return withParsedFile(bytes, file.name, field, "the DICOM toolkit could not read the pixel data",
                          "the toolkit could not read the file", [&](const gdcm::File& parsed) {
        const gdcm::DataSet& ds = parsed.GetDataSet();
        const gdcm::ByteValue* value = valueOf(ds, 0x7FE0, file.pixel_element);
        if (value == nullptr || value->GetLength() < needed)
            throw InputError(file.name, field, "is missing or shorter than the image");
        DicomPixels pixels;
        pixels.type = single ? SampleType::Float32 : SampleType::Float64;
        const auto* p = reinterpret_cast<const uint8_t*>(value->GetPointer());
        pixels.bytes.assign(p, p + needed);
        return pixels;
    });
}

}  // namespace

DicomPixels toolkitDecodeDicomPixels(std::span<const uint8_t> bytes, const DicomFile& file)
{
    if (file.pixel_element == 0x0008 || file.pixel_element == 0x0009) return decodeFloatPixels(bytes, file);
    const std::string field = "PixelData (7FE0,0010)";
    silenceToolkit();
    // GDCM's raw codec copies the size the image needs even from a shorter element: check first.
    if (file.bits_allocated != 8 && file.bits_allocated != 16 && file.bits_allocated != 32 && file.bits_allocated != 64)
        throw InputError(file.name, "BitsAllocated (0028,0100)",
                         std::to_string(file.bits_allocated) + " is not supported (8, 16, 32 or 64)");
    const uint64_t needed = static_cast<uint64_t>(file.rows) * static_cast<uint64_t>(file.columns) *
                            static_cast<uint64_t>(file.frames) * static_cast<uint64_t>(file.samples_per_pixel) *
                            static_cast<uint64_t>(file.bits_allocated / 8);
    if (!file.encapsulated && file.pixel_data_bytes < needed)
        throw InputError(file.name, field,
                         "holds " + std::to_string(file.pixel_data_bytes) + " bytes; " + std::to_string(file.columns) +
                             " x " + std::to_string(file.rows) + " x " + std::to_string(file.frames) + " samples of " +
                             std::to_string(file.bits_allocated) + " bits need " + std::to_string(needed));
    if (file.bits_stored < 1 || file.bits_stored > file.bits_allocated)
        throw InputError(file.name, "BitsStored (0028,0101)",
                         std::to_string(file.bits_stored) + " must be 1 to BitsAllocated (" +
                             std::to_string(file.bits_allocated) + ")");
    if (file.columns > 65535 || file.rows > 65535 || file.frames > 0xFFFFFF)
        throw InputError(file.name, "Rows (0028,0010)", "the image is too large");
    return withParsedFile(bytes, file.name, field, "the DICOM toolkit could not decode the pixel data",
                          "the toolkit could not read the file", [&](const gdcm::File& parsed) {
        const gdcm::DataSet& ds = parsed.GetDataSet();
        const gdcm::Tag pixel_tag(0x7FE0, 0x0010);
        if (!ds.FindDataElement(pixel_tag)) throw InputError(file.name, field, "is missing");
        // The image is described from the attributes parsed here, not by GDCM's ImageReader: its attribute
        // helpers assert (abort) on malformed values, while the codecs behind Bitmap::GetBuffer only see pixels.
        gdcm::Image image;
        image.SetNumberOfDimensions(file.frames > 1 ? 3 : 2);
        image.SetDimension(0, static_cast<unsigned int>(file.columns));
        image.SetDimension(1, static_cast<unsigned int>(file.rows));
        if (file.frames > 1) image.SetDimension(2, static_cast<unsigned int>(file.frames));
        image.SetPixelFormat(gdcm::PixelFormat(1, static_cast<unsigned short>(file.bits_allocated),
                                               static_cast<unsigned short>(file.bits_stored),
                                               static_cast<unsigned short>(file.bits_stored - 1),
                                               static_cast<unsigned short>(file.pixel_representation != 0)));
        image.SetPhotometricInterpretation(file.photometric == "MONOCHROME1" ? gdcm::PhotometricInterpretation::MONOCHROME1
                                                                               : gdcm::PhotometricInterpretation::MONOCHROME2);
        image.SetTransferSyntax(parsed.GetHeader().GetDataSetTransferSyntax());
        const gdcm::DataElement& pixel_element = ds.GetDataElement(pixel_tag);
        image.SetDataElement(pixel_element);
        DicomPixels pixels;
        pixels.type = sampleTypeOf(image.GetPixelFormat(), file);
        const uint64_t expected = static_cast<uint64_t>(file.rows) * static_cast<uint64_t>(file.columns) *
                                  static_cast<uint64_t>(file.frames) * sampleSize(pixels.type);
        if (image.GetBufferLength() != expected)
            throw InputError(file.name, field,
                             "decodes to " + std::to_string(image.GetBufferLength()) + " bytes, expected " +
                                 std::to_string(expected) + " (" + std::to_string(file.columns) + " x " +
                                 std::to_string(file.rows) + " x " + std::to_string(file.frames) + " samples)");
        // Unencapsulated pixels as the toolkit read them: a malformed file can read differently here than in the
        // structure check above, and the toolkit's raw codec copies the whole image from the element without
        // looking at its length (fuzz_dicom: 48 bytes read from a 27-byte element).
        if (const gdcm::ByteValue* value = pixel_element.GetByteValue(); value != nullptr && value->GetLength() < expected)
            throw InputError(file.name, field,
                             "holds " + std::to_string(value->GetLength()) + " bytes as the DICOM toolkit reads the file; " +
                                 std::to_string(file.columns) + " x " + std::to_string(file.rows) + " x " +
                                 std::to_string(file.frames) + " samples need " + std::to_string(expected));
        pixels.bytes.resize(static_cast<size_t>(expected));
        if (!image.GetBuffer(reinterpret_cast<char*>(pixels.bytes.data())))
            throw InputError(file.name, field,
                             "could not be decoded (transfer syntax " + file.transfer_syntax + ", " +
                                 file.transfer_syntax_name + "): corrupt, truncated or no codec");
        const int64_t allocated = static_cast<int64_t>(8 * sampleSize(pixels.type));
        const bool is_signed = pixels.type == SampleType::Int16 || pixels.type == SampleType::Int8;
        if (file.bits_stored > 0 && file.bits_stored < allocated) {
            if (allocated == 16) maskStoredBits<int16_t>(pixels.bytes, file.bits_stored, is_signed);
            if (allocated == 8) maskStoredBits<int8_t>(pixels.bytes, file.bits_stored, is_signed);
        }
        return pixels;
    });
}

}  // namespace fp

#if defined(FETALPRINT_DICOM_MODULE_BUILD)
namespace {

// Runs body, handing an InputError or running out of memory back as the module's error; no exception leaves it.
template <typename Body>
bool caught(fp::DicomToolkitError* error, Body&& body)
{
    try {
        body();
        return true;
    } catch (const fp::InputError& e) {
        *error = {e.file(), e.field(), e.reason(), false};
    } catch (const std::bad_alloc&) {
        *error = {"", "", "", true};
    } catch (const std::exception& e) {
        *error = {"", "", std::string("the DICOM toolkit failed: ") + e.what(), false};
    }
    return false;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int fetalprint_dicom_toolkit_version() { return fp::kDicomToolkitVersion; }

extern "C" __attribute__((visibility("default"))) bool fetalprint_dicom_parse(const uint8_t* data, size_t size,
                                                                              const std::string* name, fp::DicomFile* out,
                                                                              fp::DicomToolkitError* error)
{
    return caught(error, [&] { *out = fp::toolkitParseDicomFile({data, size}, *name); });
}

extern "C" __attribute__((visibility("default"))) bool fetalprint_dicom_decode(const uint8_t* data, size_t size,
                                                                               const fp::DicomFile* file, fp::DicomPixels* out,
                                                                               fp::DicomToolkitError* error)
{
    return caught(error, [&] { *out = fp::toolkitDecodeDicomPixels({data, size}, *file); });
}
#endif
