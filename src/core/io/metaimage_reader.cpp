#include "core/io/metaimage_reader.h"

#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/io/data_file.h"
#include "core/error.h"
#include "core/io/header_text.h"
#include "core/io/sample_conversion.h"

namespace fp {
namespace {

struct Header {
    std::map<std::string, std::pair<std::string, std::string>> fields;  // lower-case key -> (key as written, value)
    std::string data_file;                                              // the ElementDataFile value
    uint64_t data_start = 0;                                            // just after the ElementDataFile line
};

// Lines "Key = Value" up to and including ElementDataFile, which MetaIO requires to be the last field.
Header parseHeader(const std::string& text, const std::string& file)
{
    Header header;
    size_t pos = 0;
    int line_number = 0;
    while (pos < text.size()) {
        const size_t eol = text.find('\n', pos);
        const size_t end = eol == std::string::npos ? text.size() : eol;
        const std::string_view line = trimSpace(std::string_view(text).substr(pos, end - pos));
        pos = eol == std::string::npos ? text.size() : eol + 1;
        ++line_number;
        if (line.empty()) continue;
        const auto key_value = splitKeyValue(line, "=");
        if (!key_value || key_value->first.empty())
            throw InputError(file, "",
                             "line " + std::to_string(line_number) + " is not a \"Key = Value\" line: " +
                                 quoteForMessage(line) + " (is this a MetaImage file?)");
        const std::string key = toLowerAscii(key_value->first);
        if (key == "elementdatafile") {
            header.data_file = std::string(key_value->second);
            header.data_start = pos;
            return header;
        }
        header.fields[key] = {std::string(key_value->first), std::string(key_value->second)};
    }
    throw InputError(file, "ElementDataFile",
                     "missing: a MetaImage header ends with ElementDataFile (none in the first " +
                         std::to_string(text.size()) + " bytes)");
}

struct Field {
    std::string name;  // as written in the file, for messages
    std::string value;
};

// The first of the synonyms present, e.g. {"Offset", "Position", "Origin"}.
std::optional<Field> findField(const Header& header, std::initializer_list<const char*> names)
{
    for (const char* name : names) {
        const auto it = header.fields.find(toLowerAscii(name));
        if (it != header.fields.end()) return Field{it->second.first, it->second.second};
    }
    return std::nullopt;
}

Field requireField(const Header& header, const char* name, const std::string& file)
{
    auto field = findField(header, {name});
    if (!field) throw InputError(file, name, "missing (a MetaImage volume needs it)");
    return *field;
}

SampleType parseElementType(const Field& field, const std::string& file)
{
    static const std::map<std::string, SampleType> kTypes = {
        {"MET_UCHAR", SampleType::UInt8},   {"MET_CHAR", SampleType::Int8},    {"MET_USHORT", SampleType::UInt16},
        {"MET_SHORT", SampleType::Int16},   {"MET_UINT", SampleType::UInt32},  {"MET_INT", SampleType::Int32},
        {"MET_FLOAT", SampleType::Float32}, {"MET_DOUBLE", SampleType::Float64},
    };
    const auto it = kTypes.find(std::string(trimSpace(field.value)));
    if (it == kTypes.end())
        throw InputError(file, field.name,
                         "unsupported element type " + quoteForMessage(field.value) +
                             "; FetalPrint reads MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT, MET_UINT, MET_INT, "
                             "MET_FLOAT and MET_DOUBLE");
    return it->second;
}

// NDims and DimSize, reduced to 3 axes (a 4-D file whose last size is 1 is one 3-D volume).
std::array<int64_t, 3> parseDims(const Header& header, const std::string& file, int64_t& ndims)
{
    const Field ndims_field = requireField(header, "NDims", file);
    ndims = parseInteger(trimSpace(ndims_field.value), file, ndims_field.name);
    if (ndims == 2) throw InputError(file, ndims_field.name, "this is a single 2-D image, not a 3-D volume");
    if (ndims != 3 && ndims != 4)
        throw InputError(file, ndims_field.name,
                         std::to_string(ndims) + " dimensions: FetalPrint reads 3-D volumes (NDims = 3)");
    const Field size_field = requireField(header, "DimSize", file);
    const auto sizes = parseIntegers(size_field.value, static_cast<size_t>(ndims), file, size_field.name);
    for (const int64_t size : sizes) {
        if (size < 1) throw InputError(file, size_field.name, "sizes must be at least 1, got " + quoteForMessage(size_field.value));
    }
    if (ndims == 4 && sizes[3] != 1)
        throw InputError(file, size_field.name,
                         "this is a 4-D (time series) volume of " + std::to_string(sizes[3]) +
                             " frames; FetalPrint reads one 3-D volume");
    return {sizes[0], sizes[1], sizes[2]};
}

void checkContent(const Header& header, const std::string& file)
{
    if (const auto type = findField(header, {"ObjectType"}); type && toLowerAscii(type->value) != "image")
        throw InputError(file, type->name, "this MetaImage object is " + quoteForMessage(type->value) + ", not an Image");
    if (const auto channels = findField(header, {"ElementNumberOfChannels"})) {
        const int64_t count = parseInteger(trimSpace(channels->value), file, channels->name);
        if (count < 1) throw InputError(file, channels->name, "must be at least 1, got " + std::to_string(count));
        if (count > 1)
            throw InputError(file, channels->name,
                             "this file has " + std::to_string(count) +
                                 " channels per voxel; FetalPrint reads single-channel (grey) volumes");
    }
    if (const auto binary = findField(header, {"BinaryData"}); binary && !parseBoolean(binary->value, file, binary->name))
        throw InputError(file, binary->name, "text (ASCII) voxel data is not supported; save the volume as binary");
}

void readGeometry(const Header& header, int64_t ndims, const std::string& file, Volume& volume)
{
    const auto n = static_cast<size_t>(ndims);
    std::string spacing_name = "ElementSpacing";
    if (const auto spacing = findField(header, {"ElementSpacing", "ElementSize"})) {
        const auto values = parseFinites(spacing->value, n, file, spacing->name);
        volume.spacing = {values[0], values[1], values[2]};
        spacing_name = spacing->name;
    }
    checkSpacing(volume.spacing, file, spacing_name);
    if (const auto offset = findField(header, {"Offset", "Position", "Origin"})) {
        const auto values = parseFinites(offset->value, n, file, offset->name);
        volume.origin = {values[0], values[1], values[2]};
    }
    std::string direction_name = spacing_name;
    if (const auto matrix = findField(header, {"TransformMatrix", "Rotation", "Orientation"})) {
        const auto values = parseFinites(matrix->value, n * n, file, matrix->name);
        // ITK: numbers a*n .. a*n+n-1 are the direction of axis a, i.e. column a of our row-major matrix.
        for (size_t axis = 0; axis < 3; ++axis) {
            for (size_t row = 0; row < 3; ++row) volume.direction[row * 3 + axis] = values[axis * n + row];
        }
        direction_name = matrix->name;
    }
    normalizeAxes(file, direction_name, volume.spacing, volume.direction);
}

SampleFormat readSampleFormat(const Header& header, const std::string& file)
{
    SampleFormat format;
    format.type = parseElementType(requireField(header, "ElementType", file), file);
    if (const auto msb = findField(header, {"BinaryDataByteOrderMSB", "ElementByteOrderMSB"}))
        format.byte_order = parseBoolean(msb->value, file, msb->name) ? ByteOrder::Big : ByteOrder::Little;
    return format;
}

DataFile locateData(const Header& header, const std::filesystem::path& path)
{
    const std::string file = path.string();
    DataFile data;
    data.field = "ElementDataFile";
    const std::string value(trimSpace(header.data_file));
    const std::string lower = toLowerAscii(value);
    const bool local = lower == "local";
    if (value.empty()) throw InputError(file, data.field, "is empty");
    if (lower == "list" || lower.rfind("list ", 0) == 0)
        throw InputError(file, data.field,
                         "a list of slice files (LIST) is not supported; save the volume as one .mha file");
    if (value.find('%') != std::string::npos)
        throw InputError(file, data.field,
                         "a numbered file pattern " + quoteForMessage(value) +
                             " is not supported; save the volume as one .mha file");
    data.path = local ? path : path.parent_path() / value;

    bool compressed = false;
    if (const auto field = findField(header, {"CompressedData"})) compressed = parseBoolean(field->value, file, field->name);
    data.encoding = compressed ? DataEncoding::Zlib : DataEncoding::Raw;
    if (const auto field = findField(header, {"CompressedDataSize"}); field && compressed) {
        const int64_t size = parseInteger(trimSpace(field->value), file, field->name);
        if (size < 1) throw InputError(file, field->name, "must be at least 1, got " + std::to_string(size));
        data.compressed_size = static_cast<uint64_t>(size);
    }

    int64_t header_size = 0;
    std::string header_size_name = "HeaderSize";
    if (const auto field = findField(header, {"HeaderSize"})) {
        header_size = parseInteger(trimSpace(field->value), file, field->name);
        header_size_name = field->name;
        if (header_size < -1) throw InputError(file, field->name, "must be -1 or more, got " + std::to_string(header_size));
    }
    if (header_size > 0) {
        data.offset = header_size;  // MetaIO seeks HeaderSize from the start of the data file, even for LOCAL
    } else if (header_size == 0) {
        data.offset = local ? static_cast<int64_t>(header.data_start) : 0;
    } else if (!compressed) {
        data.offset = -1;
    } else {
        if (!data.compressed_size)
            throw InputError(file, header_size_name, "-1 (data at the end) with CompressedData needs CompressedDataSize");
        const uint64_t file_size = regularFileSize(data.path, data.field);
        if (*data.compressed_size > file_size)
            throw InputError(file, "CompressedDataSize",
                             std::to_string(*data.compressed_size) + " bytes is more than the data file holds (" +
                                 std::to_string(file_size) + ")");
        data.offset = static_cast<int64_t>(file_size - *data.compressed_size);
    }
    return data;
}

}  // namespace

Volume readMetaImage(const std::filesystem::path& path, const ReadOptions& options, const Progress& progress)
{
    const std::string file = path.string();
    progress.report("read", 0.0);
    const Header header = parseHeader(readHeaderText(path), file);
    checkContent(header, file);
    int64_t ndims = 0;
    Volume volume;
    volume.dims = parseDims(header, file, ndims);
    const SampleFormat format = readSampleFormat(header, file);
    readGeometry(header, ndims, file, volume);
    const int64_t voxels = checkedVoxelCount(volume.dims, options.max_voxels, file, "DimSize");
    const size_t bytes = checkedByteCount(voxels, sampleSize(format.type), file, "DimSize");
    const DataFile data = locateData(header, path);
    ConvertedSamples converted = convertSamples(readDataFile(data, bytes, progress), format, progress);
    volume.voxels = std::move(converted.voxels);
    volume.mapping = std::move(converted.mapping);
    return volume;
}

}  // namespace fp
