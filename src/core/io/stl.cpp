#include "core/io/stl.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <mutex>
#include <vector>

#include "core/error.h"
#include "core/huge_page_allocator.h"
#include "core/parallel_for.h"

namespace fp {
namespace {

constexpr size_t kHeaderBytes = 80;
constexpr size_t kFacetBytes = 50;

uint32_t canonicalBits(float value)
{
    if (value == 0.0f) value = 0.0f;  // -0.0 → +0.0
    uint32_t bits = 0;
    std::memcpy(&bits, &value, 4);
    return bits;
}

void putFloat(uint8_t* out, float value)
{
    const uint32_t bits = canonicalBits(value);
    if constexpr (std::endian::native == std::endian::little) std::memcpy(out, &bits, 4);
    else
        for (int i = 0; i < 4; ++i) out[i] = static_cast<uint8_t>(bits >> (8 * i));
}

uint32_t getBits(const uint8_t* in)
{
    uint32_t bits = 0;
    for (int i = 0; i < 4; ++i) bits |= uint32_t{in[i]} << (8 * i);
    return bits;
}

float getFloat(const uint8_t* in)
{
    const uint32_t bits = getBits(in);
    float value = 0.0f;
    std::memcpy(&value, &bits, 4);
    return value;
}

std::array<float, 3> facetNormal(const std::array<float, 3>& p, const std::array<float, 3>& q,
                                 const std::array<float, 3>& r)
{
    const double u[3] = {double(q[0]) - p[0], double(q[1]) - p[1], double(q[2]) - p[2]};
    const double w[3] = {double(r[0]) - p[0], double(r[1]) - p[1], double(r[2]) - p[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (length == 0.0) return {0, 0, 0};
    return {float(n[0] / length), float(n[1] / length), float(n[2] / length)};
}

void serialiseFacets(const TriangleMesh& mesh, size_t first, size_t last, uint8_t* out)
{
    for (size_t f = first; f < last; ++f, out += kFacetBytes) {
        const auto& t = mesh.triangles[f];
        const auto n = facetNormal(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
        for (int a = 0; a < 3; ++a) putFloat(out + 4 * a, n[a]);
        for (int v = 0; v < 3; ++v)
            for (int a = 0; a < 3; ++a) putFloat(out + 12 + 12 * v + 4 * a, mesh.vertices[t[v]][a]);
        out[48] = 0;
        out[49] = 0;
    }
}

// Facets per group: serialised (or compared) on all cores, then written (or read) at once; progress between.
constexpr size_t kFacetsPerGroup = size_t{1} << 16;

// Reads exactly size bytes at offset; false on error or end of file.
bool readAt(int fd, uint8_t* out, size_t size, uint64_t offset)
{
    while (size > 0) {
        const ssize_t got = ::pread(fd, out, size, static_cast<off_t>(offset));
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) return false;
        out += got;
        size -= static_cast<size_t>(got);
        offset += static_cast<uint64_t>(got);
    }
    return true;
}


}  // namespace

std::string stlHeader(const std::string& description)
{
    std::string header = "FetalPrint 0.1.0 binary STL, mm";
    if (!description.empty()) header += ", " + description;
    header.resize(kHeaderBytes, ' ');
    return header;
}

void writeStl(AtomicFile& file, const TriangleMesh& mesh, const std::string& header, const Progress& progress)
{
    std::string head = header;
    head.resize(kHeaderBytes, ' ');
    file.write(head.data(), kHeaderBytes);
    const auto count = static_cast<uint32_t>(mesh.triangles.size());
    const uint8_t count_bytes[4] = {uint8_t(count), uint8_t(count >> 8), uint8_t(count >> 16), uint8_t(count >> 24)};
    file.write(count_bytes, 4);
    file.flush();
    progress.report(Stage::Write, 0.0);
    // Each thread takes the next group, serialises it into a buffer of its own and writes it in place (pwrite):
    // while one thread's bytes are copied into the page cache (one writer at a time in the kernel), the other
    // serialises. Serialising a group on all cores and then writing it left one core idle for every write.
    const size_t total = mesh.triangles.size();
    const size_t groups = (total + kFacetsPerGroup - 1) / kFacetsPerGroup;
    std::atomic<size_t> next{0};
    std::atomic<size_t> written{0};
    std::atomic<bool> stop{false};
    std::mutex failure_lock;
    std::exception_ptr failure;
    parallelFor(std::min<int64_t>(threadLimit(), static_cast<int64_t>(groups)), [&](int64_t thread, int64_t) {
        LargeVector<uint8_t> buffer;
        for (size_t g = next++; g < groups && !stop; g = next++) {
            if (progress.cancelled()) {
                stop = true;  // report() below throws
                break;
            }
            const size_t first = g * kFacetsPerGroup;
            const size_t last = std::min(total, first + kFacetsPerGroup);
            buffer.resize((last - first) * kFacetBytes);
            serialiseFacets(mesh, first, last, buffer.data());
            try {
                file.writeAt(buffer.data(), buffer.size(), kHeaderBytes + 4 + uint64_t{first} * kFacetBytes);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failure_lock);
                if (!failure) failure = std::current_exception();
                stop = true;
                break;
            }
            file.startWriteback();  // the disk writes while the next groups are serialised
            const size_t done = ++written;
            if (thread == 0) progress.tell(Stage::Write, static_cast<double>(done) / static_cast<double>(groups));
        }
    }, 1);
    if (failure) std::rethrow_exception(failure);
    progress.report(Stage::Write, 1.0);  // throws if the user cancelled
}

void writeStl(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& header,
              const Progress& progress)
{
    AtomicFile file(path);
    writeStl(file, mesh, header, progress);
    file.commit();
}

bool stlMatchesMesh(const std::filesystem::path& path, const TriangleMesh& mesh, const Progress& progress)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    const size_t total = mesh.triangles.size();
    struct stat info{};
    uint8_t head[kHeaderBytes + 4];
    if (::fstat(fd, &info) != 0 || static_cast<uint64_t>(info.st_size) != kHeaderBytes + 4 + uint64_t{total} * kFacetBytes ||
        !readAt(fd, head, sizeof head, 0) || getBits(head + kHeaderBytes) != total)
        return false;
    LargeVector<uint8_t> buffer(std::min(total, kFacetsPerGroup) * kFacetBytes);
    std::atomic<bool> same{true};
    for (size_t first = 0; first < total && same; first += kFacetsPerGroup) {
        progress.report(Stage::Verify, 0.5 * static_cast<double>(first) / static_cast<double>(total));
        const size_t last = std::min(total, first + kFacetsPerGroup);
        parallelFor(static_cast<int64_t>(last - first), [&](int64_t begin, int64_t end) {
            uint8_t* bytes = buffer.data() + static_cast<size_t>(begin) * kFacetBytes;
            const size_t from = first + static_cast<size_t>(begin);
            const size_t to = first + static_cast<size_t>(end);
            if (!readAt(fd, bytes, (to - from) * kFacetBytes, kHeaderBytes + 4 + uint64_t{from} * kFacetBytes)) {
                same = false;
                return;
            }
            bool equal = true;
            for (size_t f = from; f < to; ++f, bytes += kFacetBytes)
                for (int v = 0; v < 3; ++v)
                    for (int a = 0; a < 3; ++a)
                        equal &= getBits(bytes + 12 + 12 * v + 4 * a) == canonicalBits(mesh.vertices[mesh.triangles[f][v]][a]);
            if (!equal) same = false;
        });
    }
    return same;
}

TriangleMesh readStl(const std::filesystem::path& path, std::string* header)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string(), "", "cannot open the file");
    std::vector<uint8_t> head(kHeaderBytes + 4);
    in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
    if (in.gcount() != static_cast<std::streamsize>(head.size()))
        throw InputError(path.string(), "header", "file is shorter than the 84-byte binary STL header");
    if (header != nullptr) header->assign(head.begin(), head.begin() + kHeaderBytes);
    const uint32_t count = uint32_t{head[80]} | uint32_t{head[81]} << 8 | uint32_t{head[82]} << 16 |
                           uint32_t{head[83]} << 24;
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(path.string(), "", "cannot read the file size: " + ec.message());
    if (size != kHeaderBytes + 4 + uint64_t{count} * kFacetBytes)
        throw InputError(path.string(), "triangle count",
                         "header says " + std::to_string(count) + " triangles (" +
                             std::to_string(kHeaderBytes + 4 + uint64_t{count} * kFacetBytes) +
                             " bytes) but the file has " + std::to_string(size) + " bytes");
    TriangleMesh mesh;
    mesh.vertices.reserve(size_t{count} * 3);
    mesh.triangles.reserve(count);
    constexpr uint32_t kFacetsPerChunk = 8192;
    std::vector<uint8_t> chunk(size_t{kFacetsPerChunk} * kFacetBytes);
    for (uint32_t first = 0; first < count; first += kFacetsPerChunk) {
        const uint32_t n = std::min(kFacetsPerChunk, count - first);
        in.read(reinterpret_cast<char*>(chunk.data()), static_cast<std::streamsize>(size_t{n} * kFacetBytes));
        if (!in) throw InputError(path.string(), "facets", "file ended early");
        for (uint32_t f = 0; f < n; ++f) {
            const uint8_t* facet = chunk.data() + size_t{f} * kFacetBytes;
            const auto base = static_cast<uint32_t>(mesh.vertices.size());
            for (int v = 0; v < 3; ++v)
                mesh.vertices.push_back({getFloat(facet + 12 + 12 * v), getFloat(facet + 16 + 12 * v),
                                         getFloat(facet + 20 + 12 * v)});
            mesh.triangles.push_back({base, base + 1, base + 2});
        }
    }
    return mesh;
}

}  // namespace fp
