// Fuzzes the NIfTI-1 reader. The first byte picks the layout:
//   0: one .nii file;
//   1: one .nii.gz file, gzipped here from the input (so mutations reach the header behind the decompressor);
//   2: one .nii.gz file as given (corrupt, truncated and concatenated gzip streams);
//   3: a .hdr header and, after kSplit, its .img image file.
#include <zlib.h>

#include <string>

#include "fuzz_support.h"

namespace {

std::string gzip(std::string_view bytes)
{
    z_stream z{};
    if (deflateInit2(&z, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) __builtin_trap();
    std::string out(deflateBound(&z, bytes.size()), '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    z.avail_in = static_cast<uInt>(bytes.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    if (deflate(&z, Z_FINISH) != Z_STREAM_END) __builtin_trap();
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size < 1) return 0;
    const std::string_view input = fp::fuzz::bytesOf(data + 1, size - 1);
    fp::fuzz::resetScratchFolder();
    switch (data[0] % 4) {
    case 0: fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("volume.nii", input)); break;
    case 1: fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("volume.nii.gz", gzip(input))); break;
    case 2: fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("volume.nii.gz", input)); break;
    default: {
        const auto [header, image] = fp::fuzz::splitInput(input);
        fp::fuzz::writeScratchFile("volume.img", image);
        fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("volume.hdr", header));
        break;
    }
    }
    return 0;
}
