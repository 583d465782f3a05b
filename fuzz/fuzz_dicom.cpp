// Fuzzes the DICOM reader (element structure check, GDCM parsing, enhanced frames, Voluson routing, decoding).
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    fp::fuzz::resetScratchFolder();
    fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("image.dcm", fp::fuzz::bytesOf(data, size)));
    return 0;
}
