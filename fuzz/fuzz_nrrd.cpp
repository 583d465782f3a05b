// Fuzzes the NRRD reader. The first byte picks the layout:
//   0: one .nrrd file (attached data);
//   1: a .nhdr header and, after kSplit, the data file data.raw it may name;
//   2: one file with an unknown extension, found by its "NRRD000" magic.
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size < 1) return 0;
    const std::string_view input = fp::fuzz::bytesOf(data + 1, size - 1);
    fp::fuzz::resetScratchFolder();
    switch (data[0] % 3) {
    case 0: fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("volume.nrrd", input)); break;
    case 1: {
        const auto [header, payload] = fp::fuzz::splitInput(input);
        fp::fuzz::writeScratchFile("data.raw", payload);
        fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("volume.nhdr", header));
        break;
    }
    default: fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("volume.dat", input)); break;
    }
    return 0;
}
