#include "core/io/data_file.h"

#include <algorithm>
#include <array>

#include "core/error.h"
#include "core/huge_pages.h"
#include "core/io/inflate.h"

namespace fp {
namespace {

constexpr size_t kReadChunk = size_t{16} << 20;

// The offset just after `lines` newlines counted from `offset`.
uint64_t skipLines(std::ifstream& in, const DataFile& data, uint64_t offset)
{
    in.seekg(static_cast<std::streamoff>(offset));
    std::array<char, 64 * 1024> buffer;
    int64_t lines_left = data.line_skip;
    while (lines_left > 0) {
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        const auto got = static_cast<size_t>(in.gcount());
        if (got == 0)
            throw InputError(data.path.string(), data.field,
                             "the file ends before the " + std::to_string(data.line_skip) + " lines to skip");
        for (size_t i = 0; i < got; ++i) {
            if (buffer[i] == '\n' && --lines_left == 0) return offset + i + 1;
        }
        offset += got;
    }
    return offset;
}

std::vector<uint8_t> readRaw(std::ifstream& in, const DataFile& data, uint64_t offset, uint64_t file_size, size_t size,
                             const Progress& progress)
{
    const std::string file = data.path.string();
    if (offset > file_size || file_size - offset < size)
        throw InputError(file, data.field,
                         "the data is short: expected " + std::to_string(size) + " bytes at offset " +
                             std::to_string(offset) + ", but the file has " + std::to_string(file_size) + " bytes");
    std::vector<uint8_t> bytes;
    resizeOnHugePages(bytes, size);
    in.seekg(static_cast<std::streamoff>(offset));
    for (size_t done = 0; done < size;) {
        progress.report("read", 0.5 * static_cast<double>(done) / static_cast<double>(size));
        const size_t chunk = std::min(kReadChunk, size - done);
        in.read(reinterpret_cast<char*>(bytes.data() + done), static_cast<std::streamsize>(chunk));
        if (static_cast<size_t>(in.gcount()) != chunk)
            throw InputError(file, data.field, "reading the data failed after " + std::to_string(done) + " bytes");
        done += chunk;
    }
    progress.report("read", 0.5);
    return bytes;
}

std::vector<uint8_t> readCompressed(std::ifstream& in, const DataFile& data, uint64_t offset, uint64_t file_size,
                                    size_t size, const Progress& progress)
{
    const std::string file = data.path.string();
    if (offset >= file_size)
        throw InputError(file, data.field,
                         "the compressed data is missing: it should start at offset " + std::to_string(offset) +
                             ", but the file has " + std::to_string(file_size) + " bytes");
    const uint64_t available = file_size - offset;
    const uint64_t limit = data.compressed_size ? std::min(*data.compressed_size, available) : available;
    in.seekg(static_cast<std::streamoff>(offset));
    const auto format = data.encoding == DataEncoding::Gzip ? CompressedFormat::Gzip : CompressedFormat::Zlib;
    if (data.byte_skip == 0) return inflateExactly(in, limit, size, format, file, data.field, progress);
    Inflater inflater(in, limit, format, file, data.field);
    inflater.skip(data.byte_skip);
    std::vector<uint8_t> bytes(size);
    progress.report("read", 0.0);
    inflater.read(bytes.data(), size);
    inflater.finish();
    progress.report("read", 0.5);
    return bytes;
}

}  // namespace

uint64_t regularFileSize(const std::filesystem::path& path, const std::string& field)
{
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) throw InputError(path.string(), field, "the file does not exist");
    if (std::filesystem::is_directory(status)) throw InputError(path.string(), field, "this is a folder, not a file");
    if (!std::filesystem::is_regular_file(status))
        throw InputError(path.string(), field, "this is not a regular file (a device, pipe or socket)");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(path.string(), field, "cannot get the file size: " + ec.message());
    return static_cast<uint64_t>(size);
}

std::ifstream openRegularFile(const std::filesystem::path& path, const std::string& field)
{
    regularFileSize(path, field);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string(), field, "cannot open the file for reading");
    return in;
}

std::vector<uint8_t> readDataFile(const DataFile& data, size_t size, const Progress& progress)
{
    const uint64_t file_size = regularFileSize(data.path, data.field);
    std::ifstream in = openRegularFile(data.path, data.field);
    progress.report("read", 0.0);
    if (data.offset < 0) {
        if (file_size < size)
            throw InputError(data.path.string(), data.field,
                             "the data is short: expected " + std::to_string(size) + " bytes, but the file has " +
                                 std::to_string(file_size));
        return readRaw(in, data, file_size - size, file_size, size, progress);
    }
    const uint64_t offset = skipLines(in, data, static_cast<uint64_t>(data.offset));
    in.clear();
    if (data.encoding == DataEncoding::Raw) return readRaw(in, data, offset + data.byte_skip, file_size, size, progress);
    return readCompressed(in, data, offset, file_size, size, progress);
}

}  // namespace fp
