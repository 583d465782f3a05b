// Fuzzes the MetaImage reader. The first byte picks the layout:
//   even: one .mha file (LOCAL data after the header);
//   odd:  a .mhd header and, after kSplit, the data file data.raw it may name.
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size < 1) return 0;
    const std::string_view input = fp::fuzz::bytesOf(data + 1, size - 1);
    fp::fuzz::resetScratchFolder();
    if (data[0] % 2 == 0) {
        fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("volume.mha", input));
    } else {
        const auto [header, payload] = fp::fuzz::splitInput(input);
        fp::fuzz::writeScratchFile("data.raw", payload);
        fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("volume.mhd", header));
    }
    return 0;
}
