#include "core/io/data_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "core/parallel_for.h"
#include "core/io/inflate.h"

namespace fp {
namespace {

constexpr size_t kReadPiece = size_t{2} << 20;  // a piece of a raw read: one huge page of the buffer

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

// The raw samples, read (pread) into the volume's own buffer on all cores, each thread taking the next piece as it
// finishes one: the first touch of fresh pages and the copy out of the page cache are the read's cost, and on one
// core they took 6–21 and 3.5 ms for the 300³ phantom's 27 MB here. A fresh page's first touch costs more or less
// as the host has it at hand or not: with halves fixed in advance, a perf timeline of that read showed one thread
// clearing pages alone for ~20 ms (under perf). The calling thread reports progress; every thread stops on cancel.
LargeVector<uint8_t> readRaw(const DataFile& data, uint64_t offset, uint64_t file_size, size_t size,
                             const Progress& progress)
{
    const std::string file = data.path.string();
    if (offset > file_size || file_size - offset < size)
        throw InputError(file, data.field,
                         "the data is short: expected " + std::to_string(size) + " bytes at offset " +
                             std::to_string(offset) + ", but the file has " + std::to_string(file_size) + " bytes");
    const int fd = ::open(data.path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(file, data.field, "cannot open the file for reading: " + std::string(std::strerror(errno)));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    LargeVector<uint8_t> bytes(size);  // unset: every byte is read into below
    const auto pieces = static_cast<int64_t>((size + kReadPiece - 1) / kReadPiece);
    std::atomic<int64_t> next{0}, done_pieces{0};
    std::atomic<size_t> short_at{size};  // the first byte of the first piece that could not be read in whole
    parallelFor(std::min<int64_t>(pieces, threadLimit()), [&](int64_t first, int64_t) {
        for (int64_t p = next++; p < pieces && !progress.cancelled(); p = next++) {
            if (first == 0)  // the calling thread
                progress.tell(Stage::Read, 0.5 * static_cast<double>(done_pieces.load()) / static_cast<double>(pieces));
            const size_t begin = static_cast<size_t>(p) * kReadPiece;
            const size_t length = std::min(kReadPiece, size - begin);
            size_t done = 0;
            while (done < length) {
                const ssize_t got = ::pread(fd, bytes.data() + begin + done, length - done,
                                            static_cast<off_t>(offset + begin + done));
                if (got < 0 && errno == EINTR) continue;
                if (got <= 0) break;
                done += static_cast<size_t>(got);
            }
            if (done < length) {
                size_t seen = short_at.load();
                while (begin + done < seen && !short_at.compare_exchange_weak(seen, begin + done)) {
                }
                return;
            }
            ++done_pieces;
        }
    }, 1);
    progress.report("read", 0.5);  // throws if cancelled
    if (short_at.load() < size)
        throw InputError(file, data.field, "reading the data failed after " + std::to_string(short_at.load()) + " bytes");
    return bytes;
}

LargeVector<uint8_t> readCompressed(std::ifstream& in, const DataFile& data, uint64_t offset, uint64_t file_size,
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
    LargeVector<uint8_t> bytes(size);  // unset: every byte is inflated into
    if (data.byte_skip == 0) {
        inflateExactlyInto(in, limit, bytes.data(), size, format, file, data.field, progress);
        return bytes;
    }
    Inflater inflater(in, limit, format, file, data.field);
    inflater.skip(data.byte_skip);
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

LargeVector<uint8_t> readDataFile(const DataFile& data, size_t size, const Progress& progress)
{
    const uint64_t file_size = regularFileSize(data.path, data.field);
    std::ifstream in = openRegularFile(data.path, data.field);
    progress.report("read", 0.0);
    if (data.offset < 0) {
        if (file_size < size)
            throw InputError(data.path.string(), data.field,
                             "the data is short: expected " + std::to_string(size) + " bytes, but the file has " +
                                 std::to_string(file_size));
        return readRaw(data, file_size - size, file_size, size, progress);
    }
    const uint64_t offset = skipLines(in, data, static_cast<uint64_t>(data.offset));
    in.clear();
    if (data.encoding == DataEncoding::Raw) return readRaw(data, offset + data.byte_skip, file_size, size, progress);
    return readCompressed(in, data, offset, file_size, size, progress);
}

}  // namespace fp
