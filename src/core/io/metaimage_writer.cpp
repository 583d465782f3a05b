#include "core/io/metaimage_writer.h"

#include <zlib.h>

#include <algorithm>
#include <cassert>
#include <charconv>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/error.h"

namespace fp {
namespace {

// Shortest text that reads back to the same double.
std::string formatNumber(double value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    assert(result.ec == std::errc{});
    return std::string(buffer, result.ptr);
}

template <typename T, size_t N>
std::string formatList(const std::array<T, N>& values)
{
    std::string text;
    for (size_t i = 0; i < N; ++i) {
        if (i > 0) text += ' ';
        if constexpr (std::is_floating_point_v<T>)
            text += formatNumber(values[i]);
        else
            text += std::to_string(values[i]);
    }
    return text;
}

std::string makeHeader(const Volume& volume, const std::vector<uint8_t>* compressed)
{
    // ITK's TransformMatrix lists axis directions one after another: element [a * 3 + r] = direction[r][a].
    std::array<double, 9> transform{};
    for (int axis = 0; axis < 3; ++axis)
        for (int row = 0; row < 3; ++row) transform[axis * 3 + row] = volume.direction[row * 3 + axis];

    std::string header;
    header += "ObjectType = Image\n";
    header += "NDims = 3\n";
    header += "BinaryData = True\n";
    header += "BinaryDataByteOrderMSB = False\n";
    header += compressed != nullptr ? "CompressedData = True\n" : "CompressedData = False\n";
    if (compressed != nullptr) header += "CompressedDataSize = " + std::to_string(compressed->size()) + "\n";
    header += "TransformMatrix = " + formatList(transform) + "\n";
    header += "Offset = " + formatList(volume.origin) + "\n";
    header += "CenterOfRotation = 0 0 0\n";
    header += "ElementSpacing = " + formatList(volume.spacing) + "\n";
    header += "DimSize = " + formatList(volume.dims) + "\n";
    header += "ElementType = MET_UCHAR\n";
    header += "ElementDataFile = LOCAL\n";
    return header;
}

// One zlib stream of the whole voxel array, fed in chunks so that more than 4 GiB works too.
std::vector<uint8_t> deflateVoxels(const LargeVector<uint8_t>& voxels)
{
    z_stream stream{};
    if (deflateInit(&stream, Z_DEFAULT_COMPRESSION) != Z_OK) throw std::runtime_error("zlib deflateInit failed");
    std::vector<uint8_t> out;
    size_t consumed = 0;
    constexpr size_t kChunk = size_t{1} << 30;
    int status = Z_OK;
    do {
        if (stream.avail_in == 0 && consumed < voxels.size()) {
            const size_t take = std::min(kChunk, voxels.size() - consumed);
            stream.next_in = const_cast<Bytef*>(voxels.data() + consumed);
            stream.avail_in = static_cast<uInt>(take);
            consumed += take;
        }
        const size_t before = out.size();
        const size_t room = std::max<size_t>(size_t{1} << 16, before / 2);
        out.resize(before + room);
        stream.next_out = out.data() + before;
        stream.avail_out = static_cast<uInt>(room);
        const int flush = consumed == voxels.size() ? Z_FINISH : Z_NO_FLUSH;
        status = deflate(&stream, flush);
        out.resize(before + room - stream.avail_out);
    } while (status == Z_OK || status == Z_BUF_ERROR);
    deflateEnd(&stream);
    if (status != Z_STREAM_END) throw std::runtime_error("zlib deflate failed");
    return out;
}

}  // namespace

void writeMetaImage(const std::filesystem::path& path, const Volume& volume, bool compress)
{
    assert(volume.dims[0] > 0 && volume.dims[1] > 0 && volume.dims[2] > 0);
    assert(volume.voxels.size() == static_cast<size_t>(volume.voxelCount()));
    std::vector<uint8_t> compressed;
    if (compress) {
        try {
            compressed = deflateVoxels(volume.voxels);
        } catch (const std::exception& error) {
            throw OutputError(path.string(), "", error.what());
        }
    }
    const std::string header = makeHeader(volume, compress ? &compressed : nullptr);
    const uint8_t* payload = compress ? compressed.data() : volume.voxels.data();
    const size_t payload_size = compress ? compressed.size() : volume.voxels.size();

    AtomicFile out(path);
    out.write(header.data(), header.size());
    out.write(payload, payload_size);
    out.commit();
}

}  // namespace fp
