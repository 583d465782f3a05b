#include "core/io/volume_reader.h"

#include <cstring>
#include <fstream>
#include <new>
#include <string>

#include "core/error.h"
#include "core/io/header_text.h"
#include "core/io/dicom_reader.h"
#include "core/io/kretz_reader.h"
#include "core/io/metaimage_reader.h"
#include "core/io/nifti_reader.h"
#include "core/io/nrrd_reader.h"
#include "core/io/raw_reader.h"
#include "core/io/zip_archive_reader.h"

namespace fp {
namespace {

using Reader = Volume (*)(const std::filesystem::path&, const ReadOptions&, const Progress&);

struct Format {
    const char* extension;  // lower case, matched at the end of the file name
    Reader reader;
};

// Longest extensions first so ".nii.gz" wins over a plain ".gz" test.
constexpr Format kFormats[] = {
    {".nii.gz", readNifti}, {".img.gz", readNifti}, {".mha", readMetaImage}, {".mhd", readMetaImage},
    {".nrrd", readNrrd},    {".nhdr", readNrrd},    {".nii", readNifti},     {".hdr", readNifti},
    {".img", readNifti},    {".raw", readRaw},      {".vol", readKretz},     {".3dv", readZipArchive},
    {".4dv", readZipArchive}, {".zip", readZipArchive}, {".dcm", readDicom},
};

constexpr const char* kSupported = ".mha, .mhd, .nrrd, .nhdr, .nii, .nii.gz, .hdr/.img, .raw, .vol, .3dv/.4dv/.zip, .dcm (or DICOM files without extension, and folders of DICOM slices)";

// Formats recognisable by their first bytes, for files with an unknown extension.
Reader readerFromMagic(const std::filesystem::path& path)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return nullptr;
    std::ifstream in(path, std::ios::binary);
    char head[348] = {};
    in.read(head, sizeof head);
    const auto got = static_cast<size_t>(in.gcount());
    if (got >= 8 && std::memcmp(head, "NRRD000", 7) == 0) return readNrrd;
    if (got == sizeof head && std::memcmp(head + 344, "n+1", 4) == 0) return readNifti;
    if (got >= 132 && std::memcmp(head + 128, "DICM", 4) == 0) return readDicom;
    return nullptr;
}

Reader chooseReader(const std::filesystem::path& path)
{
    // A ZIP container is one whatever it is called (Voluson archives are often renamed .vol).
    if (looksLikeZip(path)) return readZipArchive;
    const std::string name = path.filename().string();
    for (const Format& format : kFormats) {
        if (endsWithNoCase(name, format.extension)) return format.reader;
    }
    if (Reader reader = readerFromMagic(path)) return reader;
    throw InputError(path.string(), "",
                     "unknown file type " + quoteForMessage(path.extension().string()) + "; FetalPrint reads " +
                         kSupported);
}

}  // namespace

Volume readVolume(const std::filesystem::path& path, const ReadOptions& options, const Progress& progress)
{
    std::error_code ec;
    const Reader reader = std::filesystem::is_directory(path, ec) ? readDicom : chooseReader(path);
    try {
        return reader(path, options, progress);
    } catch (const std::bad_alloc&) {
        throw InputError(path.string(), "", "not enough memory to read this volume");
    }
}

const char* volumeFilePatterns()
{
    return "*.mha *.mhd *.nrrd *.nhdr *.nii *.nii.gz *.hdr *.img *.raw *.vol *.3dv *.4dv *.dcm";
}

}  // namespace fp
