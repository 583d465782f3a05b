#include "core/io/nifti_reader.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

#include "core/io/data_file.h"
#include "core/error.h"
#include "core/io/header_text.h"
#include "core/io/inflate.h"
#include "core/io/sample_conversion.h"

namespace fp {
namespace {

constexpr size_t kHeaderBytes = 348;
constexpr double kMaxVoxOffset = 1099511627776.0;  // 2^40: far above any real header plus extensions

// The 348-byte NIfTI-1 header, read in its own byte order.
struct RawHeader {
    std::array<uint8_t, kHeaderBytes> bytes{};
    bool swap = false;

    uint32_t u32(size_t at) const
    {
        uint32_t v;
        std::memcpy(&v, bytes.data() + at, 4);
        return swap ? __builtin_bswap32(v) : v;
    }
    int32_t i32(size_t at) const { return static_cast<int32_t>(u32(at)); }
    int16_t i16(size_t at) const
    {
        uint16_t v;
        std::memcpy(&v, bytes.data() + at, 2);
        return static_cast<int16_t>(swap ? __builtin_bswap16(v) : v);
    }
    double f32(size_t at) const { return std::bit_cast<float>(u32(at)); }
};

enum class Magic { Single, Pair, Analyze };

struct Layout {
    Magic magic = Magic::Single;
    std::array<int64_t, 3> dims{};
    SampleFormat format;
    uint64_t vox_offset = 0;
};

std::string fileNameLower(const std::filesystem::path& path) { return toLowerAscii(path.filename().string()); }

// The path with its extension (.nii, .hdr, .img, each optionally .gz) replaced.
std::filesystem::path withExtension(const std::filesystem::path& path, const char* extension)
{
    std::filesystem::path stem = path;
    if (endsWithNoCase(stem.filename().string(), ".gz")) stem.replace_extension();
    stem.replace_extension(extension);
    return stem;
}

Magic checkIdentity(const RawHeader& header, const std::string& file, bool opened_as_hdr)
{
    const uint32_t size = header.u32(0);
    if (size == 540 || __builtin_bswap32(size) == 540)
        throw InputError(file, "sizeof_hdr", "this is a NIfTI-2 file; FetalPrint reads NIfTI-1 (save it as NIfTI-1)");
    if (size != kHeaderBytes)
        throw InputError(file, "sizeof_hdr", std::to_string(size) + " is not 348: this is not a NIfTI-1 or Analyze header");
    const char* magic = reinterpret_cast<const char*>(header.bytes.data() + 344);
    if (std::memcmp(magic, "n+1\0", 4) == 0) return Magic::Single;
    if (std::memcmp(magic, "ni1\0", 4) == 0) return Magic::Pair;
    if (opened_as_hdr) return Magic::Analyze;
    throw InputError(file, "magic",
                     quoteForMessage(std::string_view(magic, 4)) + " is not the NIfTI-1 magic \"n+1\" or \"ni1\"");
}

std::array<int64_t, 3> readDims(const RawHeader& header, const std::string& file)
{
    std::array<int64_t, 8> dim{};
    for (size_t i = 0; i < 8; ++i) dim[i] = header.i16(40 + 2 * i);
    const int64_t rank = dim[0];
    if (rank < 1 || rank > 7) throw InputError(file, "dim", "dim[0] = " + std::to_string(rank) + " must be 1 to 7");
    if (rank == 2) throw InputError(file, "dim", "this is a single 2-D image, not a 3-D volume");
    if (rank < 3) throw InputError(file, "dim", "this is a 1-D image, not a 3-D volume");
    for (int64_t i = 1; i <= rank; ++i) {
        if (dim[i] < 1)
            throw InputError(file, "dim",
                             "dim[" + std::to_string(i) + "] = " + std::to_string(dim[i]) + " must be at least 1");
    }
    if (rank >= 4 && dim[4] > 1)
        throw InputError(file, "dim",
                         "this is a 4-D (time series) volume of " + std::to_string(dim[4]) +
                             " frames; FetalPrint reads one 3-D volume");
    for (int64_t i = 5; i <= rank; ++i) {
        if (dim[i] > 1)
            throw InputError(file, "dim",
                             "this file has " + std::to_string(dim[i]) +
                                 " components per voxel; FetalPrint reads single-channel (grey) volumes");
    }
    return {dim[1], dim[2], dim[3]};
}

SampleType readDatatype(const RawHeader& header, const std::string& file)
{
    const int datatype = header.i16(70);
    SampleType type = SampleType::UInt8;
    switch (datatype) {
    case 2: type = SampleType::UInt8; break;
    case 4: type = SampleType::Int16; break;
    case 8: type = SampleType::Int32; break;
    case 16: type = SampleType::Float32; break;
    case 64: type = SampleType::Float64; break;
    case 256: type = SampleType::Int8; break;
    case 512: type = SampleType::UInt16; break;
    case 768: type = SampleType::UInt32; break;
    case 128:
    case 2304:
        throw InputError(file, "datatype",
                         std::string("this file has ") + (datatype == 128 ? "3" : "4") +
                             " channels per voxel (RGB); FetalPrint reads single-channel (grey) volumes");
    case 32:
    case 1792:
    case 2048: throw InputError(file, "datatype", "complex samples are not supported");
    case 1024:
    case 1280: throw InputError(file, "datatype", "64-bit integer samples are not supported");
    default: throw InputError(file, "datatype", std::to_string(datatype) + " is not a supported NIfTI-1 data type");
    }
    const int bitpix = header.i16(72);
    if (bitpix != static_cast<int>(8 * sampleSize(type)))
        throw InputError(file, "bitpix",
                         std::to_string(bitpix) + " does not match datatype " + std::to_string(datatype) + " (" +
                             sampleTypeName(type) + ", " + std::to_string(8 * sampleSize(type)) + " bits)");
    return type;
}

uint64_t readVoxOffset(const RawHeader& header, Magic magic, const std::string& file)
{
    const double offset = header.f32(108);
    if (!std::isfinite(offset) || offset < 0.0 || offset > kMaxVoxOffset || offset != std::floor(offset))
        throw InputError(file, "vox_offset", "expected a whole number of bytes, got " + std::to_string(offset));
    if (magic == Magic::Single && offset < static_cast<double>(kHeaderBytes))
        throw InputError(file, "vox_offset",
                         std::to_string(static_cast<int64_t>(offset)) + " is inside the 348-byte header");
    return static_cast<uint64_t>(offset);
}

void readRescale(const RawHeader& header, Magic magic, SampleFormat& format)
{
    if (magic == Magic::Analyze) return;
    const double slope = header.f32(112);
    const double intercept = header.f32(116);
    if (!std::isfinite(slope) || slope == 0.0) return;  // "no scaling", as nibabel reads it
    format.slope = slope;
    format.intercept = std::isfinite(intercept) ? intercept : 0.0;
}

std::array<double, 3> readTriple(const RawHeader& header, size_t at, size_t stride, const std::string& file,
                                 const char* field)
{
    std::array<double, 3> values{};
    for (size_t i = 0; i < 3; ++i) {
        values[i] = header.f32(at + i * stride);
        if (!std::isfinite(values[i])) throw InputError(file, field, "holds a value that is not a finite number");
    }
    return values;
}

// The rotation of the qform quaternion (b, c, d), as nifti1_io's nifti_quatern_to_mat44 builds it.
std::array<double, 9> quaternionRotation(double b, double c, double d)
{
    double a = 1.0 - (b * b + c * c + d * d);
    if (a < 1e-7) {  // a 180-degree rotation; (b, c, d) is normalised
        const double norm = 1.0 / std::sqrt(b * b + c * c + d * d);
        b *= norm;
        c *= norm;
        d *= norm;
        a = 0.0;
    } else {
        a = std::sqrt(a);
    }
    return {a * a + b * b - c * c - d * d, 2 * (b * c - a * d),         2 * (b * d + a * c),
            2 * (b * c + a * d),         a * a + c * c - b * b - d * d, 2 * (c * d - a * b),
            2 * (b * d - a * c),         2 * (c * d + a * b),         a * a + d * d - c * c - b * b};
}

void readGeometry(const RawHeader& header, Magic magic, const std::string& file, Volume& volume)
{
    const int qform_code = header.i16(252);
    const int sform_code = header.i16(254);
    if (magic != Magic::Analyze && sform_code > 0) {
        const auto rows = std::array{readTriple(header, 280, 4, file, "srow_x"), readTriple(header, 296, 4, file, "srow_y"),
                                     readTriple(header, 312, 4, file, "srow_z")};
        volume.origin = readTriple(header, 292, 16, file, "srow_x");
        for (size_t row = 0; row < 3; ++row) {
            for (size_t axis = 0; axis < 3; ++axis) volume.direction[row * 3 + axis] = rows[row][axis];
        }
        volume.spacing = {1.0, 1.0, 1.0};
        normalizeAxes(file, "srow_x", volume.spacing, volume.direction);
        return;
    }
    volume.spacing = readTriple(header, 80, 4, file, "pixdim");
    checkSpacing(volume.spacing, file, "pixdim");
    if (magic != Magic::Analyze && qform_code > 0) {
        const auto quaternion = readTriple(header, 256, 4, file, "quatern_b");
        volume.origin = readTriple(header, 268, 4, file, "qoffset_x");
        volume.direction = quaternionRotation(quaternion[0], quaternion[1], quaternion[2]);
        if (header.f32(76) < 0.0) {  // qfac = pixdim[0] = -1: the third axis is flipped
            for (size_t row = 0; row < 3; ++row) volume.direction[row * 3 + 2] = -volume.direction[row * 3 + 2];
        }
        normalizeAxes(file, "quatern_b", volume.spacing, volume.direction);
        return;
    }
    normalizeAxes(file, "pixdim", volume.spacing, volume.direction);
}

// Reads the header; a gzip file leaves its decompressor positioned just after the header.
RawHeader readHeader(std::ifstream& in, uint64_t file_size, const std::string& file, std::unique_ptr<Inflater>& inflater)
{
    RawHeader header;
    uint8_t magic[2] = {0, 0};
    in.read(reinterpret_cast<char*>(magic), 2);
    in.clear();
    in.seekg(0);
    if (magic[0] == 0x1f && magic[1] == 0x8b) {
        inflater = std::make_unique<Inflater>(in, file_size, CompressedFormat::Gzip, file, "gzip");
        inflater->read(header.bytes.data(), kHeaderBytes);
    } else {
        if (file_size < kHeaderBytes)
            throw InputError(file, "sizeof_hdr",
                             "the file has " + std::to_string(file_size) + " bytes, less than the 348-byte header");
        in.read(reinterpret_cast<char*>(header.bytes.data()), kHeaderBytes);
        if (static_cast<size_t>(in.gcount()) != kHeaderBytes) throw InputError(file, "", "reading the header failed");
    }
    header.swap = header.u32(0) != kHeaderBytes && __builtin_bswap32(header.u32(0)) == kHeaderBytes;
    return header;
}

LargeVector<uint8_t> readInflated(Inflater& inflater, const Layout& layout, size_t bytes, const Progress& progress)
{
    constexpr size_t kChunk = size_t{4} << 20;
    inflater.skip(layout.vox_offset - kHeaderBytes);
    LargeVector<uint8_t> data(bytes);  // unset: every byte is inflated into
    for (size_t done = 0; done < bytes;) {
        progress.report("read", 0.5 * static_cast<double>(done) / static_cast<double>(bytes));
        const size_t chunk = std::min(kChunk, bytes - done);
        inflater.read(data.data() + done, chunk);
        done += chunk;
    }
    inflater.finish();
    return data;
}

DataFile locatePairImage(const std::filesystem::path& header_path, const std::filesystem::path& opened,
                         const Layout& layout)
{
    DataFile data;
    data.field = "data";
    const std::string name = fileNameLower(opened);
    if (name.ends_with(".img") || name.ends_with(".img.gz")) {
        data.path = opened;
    } else {
        data.path = withExtension(header_path, ".img");
        std::error_code ec;
        if (!std::filesystem::exists(data.path, ec)) {
            const auto gz = std::filesystem::path(data.path.string() + ".gz");
            if (!std::filesystem::exists(gz, ec))
                throw InputError(header_path.string(), "data",
                                 "the image file " + data.path.filename().string() + " is missing");
            data.path = gz;
        }
    }
    if (fileNameLower(data.path).ends_with(".gz")) {
        data.encoding = DataEncoding::Gzip;
        data.byte_skip = layout.vox_offset;
    } else {
        data.offset = static_cast<int64_t>(layout.vox_offset);
    }
    return data;
}

}  // namespace

Volume readNifti(const std::filesystem::path& path, const ReadOptions& options, const Progress& progress)
{
    progress.report("read", 0.0);
    const std::string opened_name = fileNameLower(path);
    const bool opened_as_image = opened_name.ends_with(".img") || opened_name.ends_with(".img.gz");
    const std::filesystem::path header_path = opened_as_image ? withExtension(path, ".hdr") : path;
    const bool opened_as_hdr = opened_as_image || opened_name.ends_with(".hdr");
    const std::string file = header_path.string();

    const uint64_t file_size = regularFileSize(header_path, "");
    std::ifstream in = openRegularFile(header_path, "");
    std::unique_ptr<Inflater> inflater;
    const RawHeader header = readHeader(in, file_size, file, inflater);

    Layout layout;
    layout.magic = checkIdentity(header, file, opened_as_hdr);
    layout.dims = readDims(header, file);
    layout.format.type = readDatatype(header, file);
    const bool big_endian_file = (std::endian::native == std::endian::big) != header.swap;
    layout.format.byte_order = big_endian_file ? ByteOrder::Big : ByteOrder::Little;
    layout.vox_offset = readVoxOffset(header, layout.magic, file);
    readRescale(header, layout.magic, layout.format);

    Volume volume;
    volume.dims = layout.dims;
    readGeometry(header, layout.magic, file, volume);
    const int64_t voxels = checkedVoxelCount(volume.dims, options.max_voxels, file, "dim");
    const size_t bytes = checkedByteCount(voxels, sampleSize(layout.format.type), file, "dim");

    LargeVector<uint8_t> samples;
    if (layout.magic == Magic::Single && inflater) {
        samples = readInflated(*inflater, layout, bytes, progress);
    } else if (layout.magic == Magic::Single) {
        DataFile data;
        data.path = header_path;
        data.field = "data";
        data.offset = static_cast<int64_t>(layout.vox_offset);
        samples = readDataFile(data, bytes, progress);
    } else {
        samples = readDataFile(locatePairImage(header_path, path, layout), bytes, progress);
    }
    ConvertedSamples converted = convertSamples(std::move(samples), layout.format, progress);
    volume.voxels = std::move(converted.voxels);
    volume.mapping = std::move(converted.mapping);
    return volume;
}

}  // namespace fp
