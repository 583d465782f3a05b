#include "core/io/volume_reader.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>

#include "core/error.h"
#include "support/compression.h"
#include "support/test_support.h"

namespace {

constexpr const char* kMha =
    "ObjectType = Image\nNDims = 3\nDimSize = 2 2 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
constexpr const char* kNrrd = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 1\nencoding: raw\n\n";

std::string payload() { return std::string("\x01\x02\x03\x04", 4); }

std::string niiBytes()
{
    std::string header(352, '\0');
    const auto put16 = [&](size_t at, int16_t v) { std::memcpy(header.data() + at, &v, 2); };
    const int32_t size = 348;
    std::memcpy(header.data(), &size, 4);
    const int16_t dims[8] = {3, 2, 2, 1, 1, 1, 1, 1};
    std::memcpy(header.data() + 40, dims, sizeof dims);
    put16(70, 2);
    put16(72, 8);
    const float pixdim[4] = {1, 1, 1, 1};
    std::memcpy(header.data() + 76, pixdim, sizeof pixdim);
    const float offset = 352;
    std::memcpy(header.data() + 108, &offset, 4);
    std::memcpy(header.data() + 344, "n+1", 4);
    return header + payload();
}

using fp::test::gzipBytes;

TEST(VolumeReader, DispatchesByExtensionIgnoringCase)
{
    fp::test::TempDir dir;
    const std::pair<const char*, std::string> files[] = {
        {"a.mha", kMha + payload()},           {"b.MHA", kMha + payload()},      {"c.nrrd", kNrrd + payload()},
        {"d.NRRD", kNrrd + payload()},         {"e.nii", niiBytes()},            {"f.nii.gz", gzipBytes(niiBytes())},
        {"g.NII.GZ", gzipBytes(niiBytes())},   {"h.raw", payload()},
    };
    fp::ReadOptions options;
    options.raw_dims = std::array<int64_t, 3>{2, 2, 1};
    for (const auto& [name, bytes] : files) {
        fp::test::writeFile(dir / name, bytes);
        const fp::Volume volume = fp::readVolume(dir / name, options);
        EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{2, 2, 1})) << name;
        EXPECT_EQ(volume.voxels, (std::vector<uint8_t>{1, 2, 3, 4})) << name;
    }
}

TEST(VolumeReader, DispatchesDetachedHeadersAndPairs)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "v.raw", payload());
    fp::test::writeFile(dir / "a.mhd", std::string(kMha).replace(std::string(kMha).find("LOCAL"), 5, "v.raw"));
    fp::test::writeFile(dir / "b.nhdr", std::string(kNrrd, std::strlen(kNrrd) - 1) + "data file: v.raw\n");
    std::string pair_header = niiBytes().substr(0, 348);
    std::memcpy(pair_header.data() + 344, "ni1", 4);
    const float zero = 0;
    std::memcpy(pair_header.data() + 108, &zero, 4);
    fp::test::writeFile(dir / "c.hdr", pair_header);
    fp::test::writeFile(dir / "c.img", payload());
    for (const char* name : {"a.mhd", "b.nhdr", "c.hdr", "c.img"})
        EXPECT_EQ(fp::readVolume(dir / name).voxels, (std::vector<uint8_t>{1, 2, 3, 4})) << name;
}

TEST(VolumeReader, RecognisesNrrdAndNiftiByMagicWhateverTheExtension)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "scan.dat", kNrrd + payload());
    EXPECT_EQ(fp::readVolume(dir / "scan.dat").voxels, (std::vector<uint8_t>{1, 2, 3, 4}));
    fp::test::writeFile(dir / "scan.bin", niiBytes());
    EXPECT_EQ(fp::readVolume(dir / "scan.bin").voxels, (std::vector<uint8_t>{1, 2, 3, 4}));
}

TEST(VolumeReader, UnknownExtensionListsTheSupportedOnes)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "photo.jpg", "\xFF\xD8\xFF not a volume");
    try {
        fp::readVolume(dir / "photo.jpg");
        FAIL() << "no error";
    } catch (const fp::InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("unknown file type \".jpg\""), std::string::npos) << message;
        for (const char* ext : {".mha", ".mhd", ".nrrd", ".nhdr", ".nii", ".nii.gz", ".hdr/.img", ".raw", ".vol"})
            EXPECT_NE(message.find(ext), std::string::npos) << ext;
    }
    EXPECT_THROW(fp::readVolume(dir / "missing.xyz"), fp::InputError);
}

TEST(VolumeReader, VolDispatchesToTheKretzReader)
{
    fp::test::TempDir dir;
    fp::test::writeFile(dir / "scan.vol", "definitely not a Kretz file");
    EXPECT_THROW(fp::readVolume(dir / "scan.vol"), fp::InputError);
}

TEST(VolumeReader, FilePatternsCoverEveryFormat)
{
    const std::string patterns = fp::volumeFilePatterns();
    for (const char* pattern : {"*.mha", "*.mhd", "*.nrrd", "*.nhdr", "*.nii", "*.nii.gz", "*.hdr", "*.img", "*.raw", "*.vol"})
        EXPECT_NE(patterns.find(pattern), std::string::npos) << pattern;
}

TEST(VolumeReader, ReadsEverySharedVolume)
{
    FP_REQUIRE_SHARED_DATA();
    const auto data = fp::test::sharedDataDir();
    const std::pair<std::filesystem::path, std::array<int64_t, 3>> files[] = {
        {data / "us-spine-phantom" / "SpinePhantomFreehandReconstructed.mha", {147, 106, 104}},
        {data / "us-spine-phantom" / "vtkVolumeReconstructorTestNNMEANvolumeRef.mha", {147, 106, 105}},
        {data / "ct-tooth" / "tooth.nhdr", {103, 94, 161}},
        {data / "mri-head-small" / "someones_anatomy.nii.gz", {57, 67, 56}},
        {data / "ct-headsq" / "headsq.nhdr", {64, 64, 93}},
    };
    for (const auto& [path, dims] : files) {
        const fp::Volume volume = fp::readVolume(path);
        EXPECT_EQ(volume.dims, dims) << path;
        EXPECT_EQ(volume.voxels.size(), static_cast<size_t>(dims[0] * dims[1] * dims[2])) << path;
    }
}

}  // namespace
