// Fuzzes the GE Kretz .vol reader (tagged items, angle tables, scan conversion, Voluson 4D frames).
#include "fuzz_support.h"

#include "core/error.h"
#include "core/io/kretz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    fp::fuzz::resetScratchFolder();
    fp::fuzz::readAndCheck(fp::fuzz::writeScratchFile("volume.vol", fp::fuzz::bytesOf(data, size)));
    // The same bytes from memory (as a Voluson DICOM embeds them), asking for a later frame and an average,
    // so that 4D files exercise frame selection and averaging too.
    fp::ReadOptions options;
    options.max_voxels = fp::fuzz::kMaxVoxels;
    options.frame = 1;
    options.average_frames = 2;
    try {
        const fp::Volume volume = fp::readKretzBytes({data, size}, "fuzz.vol", options);
        if (std::ssize(volume.voxels) != volume.voxelCount() || volume.frames.first != 1 ||
            volume.frames.averaged != 2 || volume.frames.count < 3)
            __builtin_trap();
    } catch (const fp::Error&) {
    }
    return 0;
}
