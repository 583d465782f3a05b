// Fuzzes the ZIP container reader (Voluson .3dv/.4dv: minizip's directory walk and inflate, then the Kretz
// reader on the .vol inside, or the DICOM reader on the DICOM files inside read in memory, or the explanation of
// what else the archive holds).
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    fp::fuzz::resetScratchFolder();
    fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("archive.4dv", fp::fuzz::bytesOf(data, size)));
    return 0;
}
