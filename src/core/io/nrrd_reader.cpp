#include "core/io/nrrd_reader.h"

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/io/data_file.h"
#include "core/error.h"
#include "core/io/header_text.h"
#include "core/io/sample_conversion.h"

namespace fp {
namespace {

struct Field {
    std::string name;  // as written, for messages
    std::string value;
};

struct Header {
    std::map<std::string, Field> fields;  // key: lower case without spaces ("space directions" -> "spacedirections")
    uint64_t data_start = 0;              // just after the blank line (the end of the text when there is none)
};

std::string normalizedKey(std::string_view name)
{
    std::string key;
    for (const char c : toLowerAscii(name)) {
        if (c != ' ' && c != '\t') key += c;
    }
    return key;
}

Header parseHeader(const std::string& text, const std::string& file)
{
    if (text.size() < 8 || text.compare(0, 7, "NRRD000") != 0 || text[7] < '1' || text[7] > '9')
        throw InputError(file, "magic", "not a NRRD file: it does not start with NRRD0001..NRRD0009");
    Header header;
    size_t pos = text.find('\n');
    if (pos == std::string::npos) throw InputError(file, "magic", "the header ends after its first line");
    ++pos;
    int line_number = 1;
    while (true) {
        if (pos >= text.size()) {
            if (text.size() == kMaxHeaderBytes)
                throw InputError(file, "", "the header is longer than " + std::to_string(kMaxHeaderBytes) + " bytes");
            header.data_start = text.size();
            return header;
        }
        const size_t eol = text.find('\n', pos);
        const size_t end = eol == std::string::npos ? text.size() : eol;
        const std::string_view line = trimSpace(std::string_view(text).substr(pos, end - pos));
        pos = eol == std::string::npos ? text.size() : eol + 1;
        ++line_number;
        if (line.empty()) {
            header.data_start = pos;
            return header;
        }
        if (line.front() == '#') continue;
        const size_t colon = line.find(':');
        if (colon == std::string_view::npos || colon == 0)
            throw InputError(file, "",
                             "line " + std::to_string(line_number) + " is not a \"field: value\" line: " +
                                 quoteForMessage(line));
        if (colon + 1 < line.size() && line[colon + 1] == '=') continue;  // "key:=value" pairs carry no geometry
        const std::string name(trimSpace(line.substr(0, colon)));
        const std::string key = normalizedKey(name);
        if (header.fields.count(key) != 0) throw InputError(file, name, "appears twice in the header");
        header.fields[key] = Field{name, std::string(trimSpace(line.substr(colon + 1)))};
    }
}

const Field* findField(const Header& header, const char* key)
{
    const auto it = header.fields.find(key);
    return it == header.fields.end() ? nullptr : &it->second;
}

const Field& requireField(const Header& header, const char* key, const char* name, const std::string& file)
{
    const Field* field = findField(header, key);
    if (field == nullptr) throw InputError(file, name, "missing (a NRRD header needs it)");
    return *field;
}

SampleType parseType(const Field& field, const std::string& file)
{
    static const std::map<std::string, SampleType> kTypes = {
        {"uchar", SampleType::UInt8},           {"unsigned char", SampleType::UInt8},
        {"uint8", SampleType::UInt8},           {"uint8_t", SampleType::UInt8},
        {"signed char", SampleType::Int8},      {"int8", SampleType::Int8},
        {"int8_t", SampleType::Int8},           {"short", SampleType::Int16},
        {"short int", SampleType::Int16},       {"signed short", SampleType::Int16},
        {"signed short int", SampleType::Int16}, {"int16", SampleType::Int16},
        {"int16_t", SampleType::Int16},         {"ushort", SampleType::UInt16},
        {"unsigned short", SampleType::UInt16}, {"unsigned short int", SampleType::UInt16},
        {"uint16", SampleType::UInt16},         {"uint16_t", SampleType::UInt16},
        {"int", SampleType::Int32},             {"signed int", SampleType::Int32},
        {"int32", SampleType::Int32},           {"int32_t", SampleType::Int32},
        {"uint", SampleType::UInt32},           {"unsigned int", SampleType::UInt32},
        {"uint32", SampleType::UInt32},         {"uint32_t", SampleType::UInt32},
        {"float", SampleType::Float32},         {"double", SampleType::Float64},
    };
    const std::string lower = toLowerAscii(field.value);
    std::string spelled;
    for (const auto word : splitWords(lower)) {
        if (!spelled.empty()) spelled += ' ';
        spelled += word;
    }
    const auto it = kTypes.find(spelled);
    if (it != kTypes.end()) return it->second;
    const bool wide = spelled.find("long") != std::string::npos || spelled.find("64") != std::string::npos;
    throw InputError(file, field.name,
                     wide ? "64-bit integer samples (" + quoteForMessage(field.value) + ") are not supported"
                          : "unknown or unsupported type " + quoteForMessage(field.value));
}

enum class AxisRole { Spatial, Channel, Series };

AxisRole roleOfKind(std::string_view kind_word, const std::string& file, const std::string& field)
{
    static const std::set<std::string> kSpatial = {"domain", "space", "???", "none"};
    static const std::set<std::string> kSeries = {"time", "list"};
    static const std::set<std::string> kChannel = {
        "point", "vector", "covariant-vector", "normal", "stub", "scalar", "complex", "2-vector", "3-color",
        "rgb-color", "hsv-color", "xyz-color", "4-color", "rgba-color", "3-vector", "3-gradient", "3-normal",
        "4-vector", "quaternion", "2d-symmetric-matrix", "2d-masked-symmetric-matrix", "2d-matrix",
        "2d-masked-matrix", "3d-symmetric-matrix", "3d-masked-symmetric-matrix", "3d-matrix", "3d-masked-matrix"};
    const std::string kind = toLowerAscii(kind_word);
    if (kSpatial.count(kind) != 0) return AxisRole::Spatial;
    if (kSeries.count(kind) != 0) return AxisRole::Series;
    if (kChannel.count(kind) != 0) return AxisRole::Channel;
    throw InputError(file, field, "unknown kind " + quoteForMessage(kind_word));
}

using Direction = std::optional<std::array<double, 3>>;  // nullopt: "none"

// "(x,y,z)" with optional spaces; pos is advanced past the ')'.
std::array<double, 3> parseVector(std::string_view text, size_t& pos, const std::string& file, const std::string& field)
{
    const size_t close = text.find(')', pos);
    if (text[pos] != '(' || close == std::string_view::npos)
        throw InputError(file, field, "expected a vector like (1,0,0), got " + quoteForMessage(text.substr(pos)));
    const std::string_view inner = text.substr(pos + 1, close - pos - 1);
    std::vector<std::string_view> parts;
    size_t start = 0;
    while (true) {
        const size_t comma = inner.find(',', start);
        parts.push_back(trimSpace(inner.substr(start, comma == std::string_view::npos ? inner.npos : comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    if (parts.size() != 3)
        throw InputError(file, field,
                         "expected 3 components (3-D space), got " + quoteForMessage(text.substr(pos, close - pos + 1)));
    pos = close + 1;
    return {parseFinite(parts[0], file, field), parseFinite(parts[1], file, field), parseFinite(parts[2], file, field)};
}

std::vector<Direction> parseDirections(const Field& field, size_t count, const std::string& file)
{
    const std::string_view text = field.value;
    std::vector<Direction> directions;
    size_t pos = 0;
    while (true) {
        while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t')) ++pos;
        if (pos >= text.size()) break;
        if (toLowerAscii(text.substr(pos, 4)) == "none") {
            directions.push_back(std::nullopt);
            pos += 4;
        } else {
            directions.push_back(parseVector(text, pos, file, field.name));
        }
    }
    if (directions.size() != count)
        throw InputError(file, field.name,
                         "expected " + std::to_string(count) + " directions (one per axis), got " +
                             std::to_string(directions.size()));
    return directions;
}

// Whether the space is left-handed (its x is negated to make the result right-handed).
bool parseSpace(const Header& header, const std::string& file)
{
    if (const Field* dimension = findField(header, "spacedimension")) {
        const int64_t value = parseInteger(trimSpace(dimension->value), file, dimension->name);
        if (value != 3)
            throw InputError(file, dimension->name, std::to_string(value) + "-D space: FetalPrint reads 3-D space");
    }
    const Field* space = findField(header, "space");
    if (space == nullptr) return false;
    static const std::map<std::string, bool> kSpaces = {
        {"right-anterior-superior", false}, {"ras", false}, {"left-anterior-superior", true}, {"las", true},
        {"left-posterior-superior", false}, {"lps", false}, {"scanner-xyz", false},         {"3d-right-handed", false},
        {"3d-left-handed", true},
    };
    const std::string name = toLowerAscii(space->value);
    const auto it = kSpaces.find(name);
    if (it != kSpaces.end()) return it->second;
    if (name.find("time") != std::string::npos || name == "rast" || name == "last" || name == "lpst")
        throw InputError(file, space->name,
                         quoteForMessage(space->value) + " has a time axis: FetalPrint reads one 3-D volume");
    throw InputError(file, space->name, "unknown space " + quoteForMessage(space->value));
}

struct Axes {
    std::array<size_t, 3> spatial{};  // the file axes that become x, y, z
    std::array<int64_t, 3> dims{};
};

// Classifies every axis (kinds, "none" directions) and keeps the three spatial ones; size-1 extras are dropped.
Axes pickSpatialAxes(const Header& header, const std::vector<int64_t>& sizes, const std::vector<Direction>* directions,
                     const std::string& file)
{
    const size_t dimension = sizes.size();
    std::vector<AxisRole> roles(dimension, AxisRole::Spatial);
    std::string role_field = "dimension";
    if (const Field* kinds = findField(header, "kinds")) {
        const auto words = splitWords(kinds->value);
        if (words.size() != dimension)
            throw InputError(file, kinds->name, "expected " + std::to_string(dimension) + " kinds, got " +
                                                    quoteForMessage(kinds->value));
        for (size_t axis = 0; axis < dimension; ++axis) roles[axis] = roleOfKind(words[axis], file, kinds->name);
        role_field = kinds->name;
    }
    for (size_t axis = 0; axis < dimension; ++axis) {
        if (directions != nullptr && !(*directions)[axis] && roles[axis] == AxisRole::Spatial) {
            roles[axis] = AxisRole::Channel;
            if (role_field == "dimension") role_field = "space directions";
        }
        if (sizes[axis] == 1 || roles[axis] == AxisRole::Spatial) continue;
        if (roles[axis] == AxisRole::Channel)
            throw InputError(file, role_field,
                             "this file has " + std::to_string(sizes[axis]) +
                                 " channels per voxel; FetalPrint reads single-channel (grey) volumes");
        throw InputError(file, role_field,
                         "this is a 4-D (time series) volume of " + std::to_string(sizes[axis]) +
                             " frames; FetalPrint reads one 3-D volume");
    }
    std::vector<size_t> spatial;
    for (size_t axis = 0; axis < dimension; ++axis) {
        if (roles[axis] == AxisRole::Spatial) spatial.push_back(axis);
    }
    while (spatial.size() > 3 && sizes[spatial.back()] == 1) spatial.pop_back();
    if (spatial.size() == 2) throw InputError(file, "dimension", "this is a single 2-D image, not a 3-D volume");
    if (spatial.size() == 4)
        throw InputError(file, "dimension", "this is a 4-D (time series) volume; FetalPrint reads one 3-D volume");
    if (spatial.size() != 3)
        throw InputError(file, "dimension",
                         "this is a " + std::to_string(spatial.size()) + "-D image; FetalPrint reads 3-D volumes");
    Axes axes;
    for (size_t a = 0; a < 3; ++a) {
        axes.spatial[a] = spatial[a];
        axes.dims[a] = sizes[spatial[a]];
    }
    return axes;
}

void readGeometry(const Header& header, const Axes& axes, const std::vector<Direction>* directions, size_t dimension,
                  const std::string& file, Volume& volume)
{
    const bool left_handed = parseSpace(header, file);
    std::string field = "spacings";
    if (directions != nullptr) {
        field = "space directions";
        for (size_t a = 0; a < 3; ++a) {
            const auto& vector = *(*directions)[axes.spatial[a]];
            for (size_t row = 0; row < 3; ++row) volume.direction[row * 3 + a] = vector[row];
            volume.spacing[a] = 1.0;
        }
    } else if (const Field* spacings = findField(header, "spacings")) {
        const auto words = splitWords(spacings->value);
        if (words.size() != dimension)
            throw InputError(file, spacings->name, "expected " + std::to_string(dimension) + " spacings, got " +
                                                       quoteForMessage(spacings->value));
        for (size_t a = 0; a < 3; ++a) volume.spacing[a] = parseFinite(words[axes.spatial[a]], file, spacings->name);
        field = spacings->name;
    }
    checkSpacing(volume.spacing, file, field);
    if (const Field* origin = findField(header, "spaceorigin")) {
        size_t pos = 0;
        const std::string_view text = trimSpace(origin->value);
        if (text.empty()) throw InputError(file, origin->name, "is empty");
        volume.origin = parseVector(text, pos, file, origin->name);
        if (!trimSpace(text.substr(pos)).empty())
            throw InputError(file, origin->name, "unexpected text after the vector: " + quoteForMessage(text.substr(pos)));
    }
    if (left_handed) {
        for (size_t a = 0; a < 3; ++a) volume.direction[a] = -volume.direction[a];
        volume.origin[0] = -volume.origin[0];
    }
    normalizeAxes(file, field, volume.spacing, volume.direction);
}

SampleFormat readSampleFormat(const Header& header, const std::string& file)
{
    SampleFormat format;
    format.type = parseType(requireField(header, "type", "type", file), file);
    const Field* endian = findField(header, "endian");
    if (endian != nullptr) {
        const std::string value = toLowerAscii(endian->value);
        if (value != "little" && value != "big")
            throw InputError(file, endian->name, "expected little or big, got " + quoteForMessage(endian->value));
        format.byte_order = value == "big" ? ByteOrder::Big : ByteOrder::Little;
    } else if (sampleSize(format.type) > 1) {
        throw InputError(file, "endian", std::string("missing (needed for ") + sampleTypeName(format.type) + " samples)");
    }
    return format;
}

DataFile locateData(const Header& header, const std::filesystem::path& path, size_t data_bytes)
{
    const std::string file = path.string();
    DataFile data;
    data.path = path;
    data.field = "data";
    data.offset = static_cast<int64_t>(header.data_start);
    if (const Field* name = findField(header, "datafile")) {
        data.field = name->name;
        const std::string value(trimSpace(name->value));
        const auto words = splitWords(value);
        if (value.empty()) throw InputError(file, name->name, "is empty");
        if (toLowerAscii(words.front()) == "list")
            throw InputError(file, name->name, "a LIST of data files is not supported; save the volume as one .nrrd file");
        if (value.find('%') != std::string::npos)
            throw InputError(file, name->name,
                             "formatted multi-file data " + quoteForMessage(value) +
                                 " is not supported; save the volume as one .nrrd file");
        data.path = path.parent_path() / value;
        data.offset = 0;
    }
    const Field& encoding = requireField(header, "encoding", "encoding", file);
    const std::string scheme = toLowerAscii(encoding.value);
    if (scheme == "gzip" || scheme == "gz") {
        data.encoding = DataEncoding::Gzip;
    } else if (scheme != "raw") {
        throw InputError(file, encoding.name,
                         "encoding " + quoteForMessage(encoding.value) + " is not supported; FetalPrint reads raw and gzip");
    }
    if (const Field* lines = findField(header, "lineskip")) {
        data.line_skip = parseInteger(trimSpace(lines->value), file, lines->name);
        if (data.line_skip < 0) throw InputError(file, lines->name, "must be 0 or more, got " + std::to_string(data.line_skip));
    }
    if (const Field* bytes = findField(header, "byteskip")) {
        const int64_t skip = parseInteger(trimSpace(bytes->value), file, bytes->name);
        if (skip < -1) throw InputError(file, bytes->name, "must be -1 or more, got " + std::to_string(skip));
        if (skip == -1 && data.encoding != DataEncoding::Raw)
            throw InputError(file, bytes->name, "-1 (data at the end) works only with raw encoding");
        if (skip > 0 && data.encoding != DataEncoding::Raw && static_cast<uint64_t>(skip) > data_bytes)
            throw InputError(file, bytes->name,
                             "skipping " + std::to_string(skip) + " decompressed bytes (more than the " +
                                 std::to_string(data_bytes) + " data bytes) is refused");
        if (skip == -1) data.offset = -1;
        if (skip > 0) data.byte_skip = static_cast<uint64_t>(skip);
    }
    return data;
}

}  // namespace

Volume readNrrd(const std::filesystem::path& path, const ReadOptions& options, const Progress& progress)
{
    const std::string file = path.string();
    progress.report("read", 0.0);
    const Header header = parseHeader(readHeaderText(path), file);
    const Field& dimension_field = requireField(header, "dimension", "dimension", file);
    const int64_t dimension = parseInteger(trimSpace(dimension_field.value), file, dimension_field.name);
    if (dimension < 1 || dimension > 16)
        throw InputError(file, dimension_field.name, "must be 1 to 16, got " + std::to_string(dimension));
    const auto count = static_cast<size_t>(dimension);
    const Field& sizes_field = requireField(header, "sizes", "sizes", file);
    const auto sizes = parseIntegers(sizes_field.value, count, file, sizes_field.name);
    for (const int64_t size : sizes) {
        if (size < 1) throw InputError(file, sizes_field.name, "sizes must be at least 1, got " + quoteForMessage(sizes_field.value));
    }
    std::optional<std::vector<Direction>> directions;
    if (const Field* field = findField(header, "spacedirections")) directions = parseDirections(*field, count, file);
    const auto* directions_ptr = directions ? &*directions : nullptr;

    const Axes axes = pickSpatialAxes(header, sizes, directions_ptr, file);
    const SampleFormat format = readSampleFormat(header, file);
    Volume volume;
    volume.dims = axes.dims;
    readGeometry(header, axes, directions_ptr, count, file, volume);
    const int64_t voxels = checkedVoxelCount(volume.dims, options.max_voxels, file, sizes_field.name);
    const size_t bytes = checkedByteCount(voxels, sampleSize(format.type), file, sizes_field.name);
    const DataFile data = locateData(header, path, bytes);
    ConvertedSamples converted = convertSamples(readDataFile(data, bytes, progress), format, progress);
    volume.voxels = std::move(converted.voxels);
    volume.mapping = std::move(converted.mapping);
    return volume;
}

}  // namespace fp
