// Fuzzes the GE Kretz .vol reader (tagged items, angle tables, scan conversion).
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    fp::fuzz::resetScratchFolder();
    fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("volume.vol", fp::fuzz::bytesOf(data, size)));
    return 0;
}
