#include "core/io/metaimage_writer.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/io/metaimage_reader.h"
#include "support/test_support.h"

namespace {

constexpr std::string_view kLastHeaderLine = "ElementDataFile = LOCAL\n";

fp::Volume makeVolume()
{
    fp::Volume volume;
    volume.dims = {3, 2, 4};
    volume.spacing = {0.5, 1.25, 2.0};
    volume.origin = {-10.5, 0.0, 3.0};
    for (int64_t i = 0; i < volume.voxelCount(); ++i) volume.voxels.push_back(static_cast<uint8_t>(i * 7 + 1));
    return volume;
}

struct MetaImageFile {
    std::string header;
    std::vector<uint8_t> payload;
};

MetaImageFile splitFile(const std::filesystem::path& path)
{
    const std::vector<uint8_t> bytes = fp::test::readFile(path);
    const std::string text(bytes.begin(), bytes.end());
    const size_t end = text.find(kLastHeaderLine);
    EXPECT_NE(end, std::string::npos) << "no ElementDataFile line";
    if (end == std::string::npos) return {};
    const size_t header_size = end + kLastHeaderLine.size();
    return {text.substr(0, header_size), std::vector<uint8_t>(bytes.begin() + header_size, bytes.end())};
}

std::vector<uint8_t> inflateAll(const std::vector<uint8_t>& compressed, size_t expected_size)
{
    std::vector<uint8_t> out(expected_size + 16);
    uLongf out_size = out.size();
    const int status = uncompress(out.data(), &out_size, compressed.data(), compressed.size());
    EXPECT_EQ(status, Z_OK);
    out.resize(out_size);
    return out;
}

TEST(MetaImageWriter, WritesItkHeaderAndRawVoxels)
{
    const fp::test::TempDir dir;
    const fp::Volume volume = makeVolume();
    writeMetaImage(dir / "v.mha", volume, false);

    const MetaImageFile file = splitFile(dir / "v.mha");
    EXPECT_EQ(file.header,
              "ObjectType = Image\n"
              "NDims = 3\n"
              "BinaryData = True\n"
              "BinaryDataByteOrderMSB = False\n"
              "CompressedData = False\n"
              "TransformMatrix = 1 0 0 0 1 0 0 0 1\n"
              "Offset = -10.5 0 3\n"
              "CenterOfRotation = 0 0 0\n"
              "ElementSpacing = 0.5 1.25 2\n"
              "DimSize = 3 2 4\n"
              "ElementType = MET_UCHAR\n"
              "ElementDataFile = LOCAL\n");
    EXPECT_EQ(file.payload, volume.voxels);
}

TEST(MetaImageWriter, CompressedPayloadInflatesToVoxels)
{
    const fp::test::TempDir dir;
    fp::Volume volume = makeVolume();
    volume.dims = {40, 30, 20};
    volume.voxels.assign(static_cast<size_t>(volume.voxelCount()), 0);
    for (size_t i = 0; i < volume.voxels.size(); ++i) volume.voxels[i] = static_cast<uint8_t>((i * i) % 251);
    writeMetaImage(dir / "v.mha", volume, true);

    const MetaImageFile file = splitFile(dir / "v.mha");
    EXPECT_NE(file.header.find("CompressedData = True\n"), std::string::npos);
    EXPECT_NE(file.header.find("CompressedDataSize = " + std::to_string(file.payload.size()) + "\n"),
              std::string::npos);
    EXPECT_NE(file.header.find("DimSize = 40 30 20\n"), std::string::npos);
    EXPECT_EQ(inflateAll(file.payload, volume.voxels.size()), volume.voxels);
}

TEST(MetaImageWriter, TransformMatrixListsAxisDirectionsInTurn)
{
    const fp::test::TempDir dir;
    fp::Volume volume = makeVolume();
    // Axis 0 points along +y, axis 1 along -x, axis 2 along +z (columns of the row-major matrix).
    volume.direction = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    writeMetaImage(dir / "v.mha", volume, false);
    EXPECT_NE(splitFile(dir / "v.mha").header.find("TransformMatrix = 0 1 0 -1 0 0 0 0 1\n"), std::string::npos);
}

TEST(MetaImageWriter, SpacingRoundTripsExactlyAsText)
{
    const fp::test::TempDir dir;
    fp::Volume volume = makeVolume();
    volume.spacing = {150.0 / 128.0, 0.1, 1.0 / 3.0};
    writeMetaImage(dir / "v.mha", volume, false);
    const std::string header = splitFile(dir / "v.mha").header;
    const size_t at = header.find("ElementSpacing = ");
    ASSERT_NE(at, std::string::npos);
    double a = 0, b = 0, c = 0;
    ASSERT_EQ(std::sscanf(header.c_str() + at, "ElementSpacing = %lf %lf %lf", &a, &b, &c), 3);
    EXPECT_EQ(a, volume.spacing[0]);
    EXPECT_EQ(b, volume.spacing[1]);
    EXPECT_EQ(c, volume.spacing[2]);
}

TEST(MetaImageWriter, ReplacesExistingFileAndLeavesNoTemporary)
{
    const fp::test::TempDir dir;
    fp::test::writeFile(dir / "v.mha", std::string_view("old contents"));
    writeMetaImage(dir / "v.mha", makeVolume(), true);
    EXPECT_EQ(splitFile(dir / "v.mha").header.rfind("ObjectType = Image\n", 0), 0u);
    int entries = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++entries;
    EXPECT_EQ(entries, 1);
}

TEST(MetaImageWriter, MissingFolderThrowsOutputErrorNamingFile)
{
    const fp::test::TempDir dir;
    const auto path = dir / "no-such-folder" / "v.mha";
    try {
        writeMetaImage(path, makeVolume(), false);
        FAIL() << "expected OutputError";
    } catch (const fp::OutputError& error) {
        EXPECT_EQ(error.file(), path.string());
        EXPECT_FALSE(error.reason().empty());
    }
}

TEST(MetaImageWriter, FolderInTheWayThrowsAndLeavesNothingBehind)
{
    const fp::test::TempDir dir;
    std::filesystem::create_directories(dir / "v.mha" / "occupied");  // a non-empty folder cannot be replaced
    EXPECT_THROW(writeMetaImage(dir / "v.mha", makeVolume(), true), fp::OutputError);
    int entries = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++entries;
    EXPECT_EQ(entries, 1);
    EXPECT_TRUE(std::filesystem::is_directory(dir / "v.mha" / "occupied"));
}

TEST(MetaImageWriter, RoundTripsThroughReaderWithAndWithoutCompression)
{
    const fp::test::TempDir dir;
    fp::Volume volume = makeVolume();
    volume.spacing = {150.0 / 128.0, 0.3, 1.0 / 3.0};
    volume.origin = {0.5859375, -12.25, 1e-3};
    volume.direction = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    for (const bool compress : {false, true}) {
        const auto path = dir / (compress ? "z.mha" : "raw.mha");
        writeMetaImage(path, volume, compress);
        const fp::Volume back = fp::readMetaImage(path);
        EXPECT_EQ(back.dims, volume.dims);
        EXPECT_EQ(back.spacing, volume.spacing);
        EXPECT_EQ(back.origin, volume.origin);
        EXPECT_EQ(back.direction, volume.direction);
        EXPECT_EQ(back.voxels, volume.voxels);
        EXPECT_TRUE(back.mapping.identity());
    }
}

}  // namespace
