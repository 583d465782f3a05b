#include "core/io/zip_archive_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/error.h"
#include "core/io/dicom_reader.h"
#include "core/io/kretz_reader.h"
#include "core/io/volume_reader.h"
#include "support/dicom_writer.h"
#include "support/kretz_writer.h"
#include "support/test_support.h"
#include "support/zip_writer.h"

namespace {

using fp::test::ZipMember;

// A small Cartesian Kretz file: 6×5×4 voxels, n frames (frame f's voxel v = (v + 40 f) mod 256).
std::vector<uint8_t> kretzBytes(int frames = 1)
{
    std::vector<std::vector<uint8_t>> all(static_cast<size_t>(frames), std::vector<uint8_t>(120));
    for (int f = 0; f < frames; ++f)
        for (size_t v = 0; v < 120; ++v) all[f][v] = static_cast<uint8_t>((v + 40 * f) % 256);
    std::vector<fp::test::KretzItem> items = fp::test::kretzCartesianItems({6, 5, 4}, 0.5, all[0]);
    if (frames > 1) fp::test::addKretzFrames(items, all);
    return fp::test::encodeKretz(items);
}

std::vector<uint8_t> text(const std::string& s) { return {s.begin(), s.end()}; }

// The reason of the InputError that reading path throws, "" when it reads.
std::string refusal(const std::filesystem::path& path, const fp::ReadOptions& options = {})
{
    try {
        fp::readVolume(path, options);
    } catch (const fp::InputError& e) {
        return e.reason();
    }
    return "";
}

TEST(ZipArchiveReader, OpensTheVolInsideAThreeDvArchive)
{
    fp::test::TempDir dir;
    const std::vector<uint8_t> vol = kretzBytes();
    for (bool deflate : {true, false}) {
        SCOPED_TRACE(deflate);
        fp::test::writeZip(dir / "scan.3dv", {{"README.txt", text("exported"), true}, {"Volume/scan.vol", vol, deflate}});
        const fp::Volume volume = fp::readVolume(dir / "scan.3dv");
        const fp::Volume expected = fp::readKretzBytes(vol, "scan.vol");
        EXPECT_EQ(volume.dims, expected.dims);
        EXPECT_EQ(volume.spacing, expected.spacing);
        EXPECT_EQ(volume.voxels, expected.voxels);
    }
}

TEST(ZipArchiveReader, FourDvArchiveHonoursTheFrameOption)
{
    fp::test::TempDir dir;
    const std::vector<uint8_t> vol = kretzBytes(4);
    fp::test::writeZip(dir / "cine.4dv", {{"cine.VOL", vol}});
    fp::ReadOptions options;
    options.frame = 3;
    const fp::Volume volume = fp::readVolume(dir / "cine.4dv", options);
    EXPECT_EQ(volume.frames.count, 4);
    EXPECT_EQ(volume.voxels, fp::readKretzBytes(vol, "cine.vol", options).voxels);
}

TEST(ZipArchiveReader, AZipCalledVolIsRecognisedByItsMagic)
{
    fp::test::TempDir dir;
    fp::test::writeZip(dir / "renamed.vol", {{"inner.vol", kretzBytes()}});
    EXPECT_TRUE(fp::looksLikeZip(dir / "renamed.vol"));
    EXPECT_EQ(fp::readVolume(dir / "renamed.vol").dims, (std::array<int64_t, 3>{6, 5, 4}));
}

TEST(ZipArchiveReader, ErrorsInsideTheVolNameTheArchiveAndTheEntry)
{
    fp::test::TempDir dir;
    std::vector<uint8_t> vol = kretzBytes();
    vol[0] = 'X';
    fp::test::writeZip(dir / "scan.3dv", {{"scan.vol", vol}});
    try {
        fp::readVolume(dir / "scan.3dv");
        FAIL() << "no error";
    } catch (const fp::InputError& e) {
        EXPECT_EQ(e.file(), (dir / "scan.3dv").string() + " (scan.vol)");
        EXPECT_EQ(e.field(), "magic");
    }
}

// A classic CT slice of 5 x 6 samples at z (series uid), value 100 k + 10 r + c.
std::vector<uint8_t> ctSlice(const std::string& uid, int k, double z)
{
    fp::test::DicomTestImage image;
    image.series_uid = uid;
    image.sop_instance_uid = uid + "." + std::to_string(k + 1);
    image.position = std::array<double, 3>{0.0, 0.0, z};
    for (int r = 0; r < image.rows; ++r)
        for (int c = 0; c < image.columns; ++c) image.samples.push_back(static_cast<int16_t>(100 * k + 10 * r + c));
    return fp::test::encodeDicom(image);
}

// Two series: "exam/A" with 3 slices (uid ...1), "exam/B" with 4 slices (uid ...2); and a text file.
std::vector<ZipMember> twoSeries()
{
    std::vector<ZipMember> members{{"exam/readme.txt", text("exported")}};
    for (int k = 0; k < 3; ++k) members.push_back({"exam/A/IM" + std::to_string(k), ctSlice("1.2.3.1", k, 2.0 * k)});
    for (int k = 0; k < 4; ++k) members.push_back({"exam/B/IM" + std::to_string(k) + ".dcm", ctSlice("1.2.3.2", k, 1.5 * k)});
    return members;
}

std::vector<uint8_t> enhancedFile()
{
    fp::test::DicomTestImage image;
    image.sop_class_uid = "1.2.840.10008.5.1.4.1.1.4.1";  // Enhanced MR
    image.modality = "MR";
    image.frames = {{{0, 0, 0}}, {{0, 0, 2}}, {{0, 0, 4}}};
    for (size_t n = 0; n < size_t{image.rows} * image.columns * 3; ++n) image.samples.push_back(static_cast<int16_t>(n));
    return fp::test::encodeDicom(image);
}

TEST(ZipArchiveReader, OneDicomFileInsideIsReadInMemory)
{
    fp::test::TempDir dir;
    const std::vector<uint8_t> dcm = enhancedFile();
    fp::test::writeFile(dir / "direct.dcm", dcm);
    for (bool deflate : {true, false}) {
        fp::test::writeZip(dir / "a.3dv", {{"DICOM/IM0001", dcm, deflate}});
        const fp::Volume volume = fp::readVolume(dir / "a.3dv");
        const fp::Volume expected = fp::readVolume(dir / "direct.dcm");
        EXPECT_EQ(volume.dims, expected.dims);
        EXPECT_EQ(volume.origin, expected.origin);
        EXPECT_EQ(volume.voxels, expected.voxels);
        EXPECT_NE(volume.notes.front().find("ZIP archive: 1 DICOM file read in memory"), std::string::npos)
            << volume.notes.front();
    }
}

TEST(ZipArchiveReader, AVolusonDicomInsideReadsItsKretzVolume)
{
    fp::test::TempDir dir;
    const std::vector<uint8_t> vol = kretzBytes();
    fp::test::DicomTestImage image;
    image.modality = "US";
    image.sop_class_uid = "1.2.840.10008.5.1.4.1.1.6.1";  // the 2D screenshot a Voluson file also carries
    image.samples.assign(size_t{image.rows} * image.columns, 0);
    image.kretz = vol;
    fp::test::writeZip(dir / "voluson.3dv", {{"DICOM/IM0001", fp::test::encodeDicom(image)}, {"report.pdf", text("%PDF")}});
    const fp::Volume volume = fp::readVolume(dir / "voluson.3dv");
    const fp::Volume expected = fp::readKretzBytes(vol, "scan.vol");
    EXPECT_EQ(volume.dims, expected.dims);
    EXPECT_EQ(volume.voxels, expected.voxels);
    EXPECT_TRUE(std::any_of(volume.notes.begin(), volume.notes.end(),
                            [](const std::string& n) { return n.find("Voluson 3D DICOM") != std::string::npos; }));
}

TEST(ZipArchiveReader, FolderOfSlicesInsideReadsTheLargestSeriesOrTheChosenOne)
{
    fp::test::TempDir dir;
    const std::vector<ZipMember> members = twoSeries();
    fp::test::writeZip(dir / "exam.zip", members);
    for (const ZipMember& m : members) {  // the same files in a folder
        if (m.name.find("/B/") == std::string::npos) continue;
        std::filesystem::create_directories(dir / "B");
        fp::test::writeFile(dir / "B" / std::filesystem::path(m.name).filename(), m.bytes);
    }
    const fp::Volume volume = fp::readVolume(dir / "exam.zip");
    const fp::Volume folder = fp::readVolume(dir / "B");
    EXPECT_EQ(volume.dims, (std::array<int64_t, 3>{5, 6, 4}));
    EXPECT_EQ(volume.voxels, folder.voxels);
    EXPECT_DOUBLE_EQ(volume.spacing[2], 1.5);
    ASSERT_EQ(volume.series.options.size(), 2u);
    const auto has = [&](const fp::Volume& v, const std::string& text) {
        return std::any_of(v.notes.begin(), v.notes.end(), [&](const std::string& n) { return n.find(text) != std::string::npos; });
    };
    EXPECT_TRUE(has(volume, "other series in the ZIP archive, not read: [1] series 1 (CT), 3 slices, UID 1.2.3.1"));
    EXPECT_TRUE(has(volume, "skipped 1 non-DICOM"));
    fp::ReadOptions options;
    options.series_uid = "1.2.3.1";
    EXPECT_EQ(fp::readVolume(dir / "exam.zip", options).dims[2], 3);
    options = {};
    options.series = 2;
    EXPECT_NE(refusal(dir / "exam.zip", options).find("there is no series 2; there are 2 series: [0]"), std::string::npos);
}

TEST(ZipArchiveReader, DicomFilesInsideThatCannotBeReadNameTheEntry)
{
    fp::test::TempDir dir;
    fp::test::DicomTestImage us;
    us.modality = "US";
    us.sop_class_uid = "1.2.840.10008.5.1.4.1.1.6.1";
    us.samples.assign(size_t{us.rows} * us.columns, 0);
    fp::test::writeZip(dir / "us.3dv", {{"DICOM/IM0001", fp::test::encodeDicom(us)}});
    try {
        fp::readVolume(dir / "us.3dv");
        FAIL() << "no error";
    } catch (const fp::InputError& e) {
        EXPECT_EQ(e.file(), (dir / "us.3dv").string() + " (DICOM/IM0001)");
        EXPECT_NE(e.reason().find("a 2D picture, not a 3D volume"), std::string::npos) << e.reason();
    }
    fp::test::writeZip(dir / "b.zip", {{"exam/image.dcm", std::vector<uint8_t>(10, 1)}});
    try {
        fp::readVolume(dir / "b.zip");
        FAIL() << "no error";
    } catch (const fp::InputError& e) {
        EXPECT_EQ(e.file(), (dir / "b.zip").string() + " (exam/image.dcm)");
        EXPECT_NE(e.reason().find("no \"DICM\" at byte 128"), std::string::npos) << e.reason();
    }
}

TEST(ZipArchiveReader, DicomFilesAboveTheLimitTogetherAreRefusedBeforeInflating)
{
    fp::test::TempDir dir;
    fp::ReadOptions options;
    options.max_voxels = 1;  // the limit is then 64 MiB + 8 bytes: an entry of 65 MiB (of zeros, deflated) passes it
    std::vector<ZipMember> members = twoSeries();
    members.push_back({"exam/C/big.dcm", std::vector<uint8_t>(size_t{65} << 20, 0)});
    fp::test::writeZip(dir / "big.zip", members);
    const std::string reason = refusal(dir / "big.zip", options);
    EXPECT_NE(reason.find("DICOM files hold"), std::string::npos) << reason;
    EXPECT_NE(reason.find("together, more than the limit of " + std::to_string(fp::maxDicomFileBytes(options))),
              std::string::npos)
        << reason;
}

TEST(ZipArchiveReader, EveryTruncationAndCorruptionOfADicomArchiveIsAnInputError)
{
    fp::test::TempDir dir;
    std::vector<ZipMember> members;
    for (int k = 0; k < 2; ++k) members.push_back({"S/IM" + std::to_string(k), ctSlice("1.2.3.1", k, 2.0 * k)});
    fp::test::writeZip(dir / "good.zip", members);
    const std::vector<uint8_t> bytes = fp::test::readFile(dir / "good.zip");
    const fp::LargeVector<uint8_t> expected = fp::readVolume(dir / "good.zip").voxels;
    const auto path = dir / "bad.zip";
    for (size_t length = 0; length < bytes.size(); ++length) {
        fp::test::writeFile(path, std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<ptrdiff_t>(length)));
        try {
            EXPECT_EQ(fp::readVolume(path).voxels, expected) << length;
            EXPECT_GE(length, bytes.size() - 3) << "read a volume from an archive cut at " << length;
        } catch (const fp::InputError&) {
        }
    }
    for (size_t n = 0; n < bytes.size(); ++n) {
        std::vector<uint8_t> corrupt = bytes;
        corrupt[n] ^= 0x5A;
        fp::test::writeFile(path, corrupt);
        try {
            fp::readVolume(path);  // a byte in an unchecked field may still read cleanly
        } catch (const fp::InputError&) {
        }
    }
}

TEST(ZipArchiveReader, ArchivesOfSomethingElseSayWhatTheyHold)
{
    fp::test::TempDir dir;
    fp::test::writeZip(dir / "a.4dv", {{"a.jpg", text("jpeg")}, {"b.xml", text("<x/>")}, {"c.txt", text("t")},
                                       {"d.bin", text("b")}});
    const std::string reason = refusal(dir / "a.4dv");
    EXPECT_NE(reason.find("no Kretz .vol and no DICOM (4 files: \"a.jpg\", \"b.xml\", \"c.txt\", ...)"),
              std::string::npos)
        << reason;
    fp::test::writeZip(dir / "empty.3dv", {});
    EXPECT_NE(refusal(dir / "empty.3dv").find("empty ZIP archive"), std::string::npos) << refusal(dir / "empty.3dv");
}

TEST(ZipArchiveReader, SeveralVolumesAreListedNotGuessed)
{
    fp::test::TempDir dir;
    fp::test::writeZip(dir / "two.3dv", {{"a.vol", kretzBytes()}, {"b.vol", kretzBytes()}});
    const std::string reason = refusal(dir / "two.3dv");
    EXPECT_NE(reason.find("several Kretz volumes (2 .vol files: \"a.vol\", \"b.vol\")"), std::string::npos) << reason;
}

TEST(ZipArchiveReader, AnEntryAboveTheLimitIsRefusedBeforeInflating)
{
    fp::test::TempDir dir;
    fp::test::writeZip(dir / "big.3dv", {{"big.vol", std::vector<uint8_t>(100000, 0)}});
    fp::ReadOptions options;
    options.max_voxels = 5000;
    EXPECT_NE(refusal(dir / "big.3dv", options).find("more than the limit of 5000"), std::string::npos);
}

TEST(ZipArchiveReader, PasswordProtectedEntriesAreRefused)
{
    fp::test::TempDir dir;
    fp::test::writeZip(dir / "locked.3dv", {{"scan.vol", kretzBytes()}});
    std::vector<uint8_t> bytes = fp::test::readFile(dir / "locked.3dv");
    for (size_t n = 0; n + 4 <= bytes.size(); ++n)  // the "encrypted" flag bit, in the local and central headers
        if (bytes[n] == 'P' && bytes[n + 1] == 'K') {
            if (bytes[n + 2] == 3 && bytes[n + 3] == 4) bytes[n + 6] |= 1;
            if (bytes[n + 2] == 1 && bytes[n + 3] == 2) bytes[n + 8] |= 1;
        }
    fp::test::writeFile(dir / "locked.3dv", bytes);
    EXPECT_NE(refusal(dir / "locked.3dv").find("password-protected"), std::string::npos) << refusal(dir / "locked.3dv");
}

TEST(ZipArchiveReader, EveryTruncationAndCorruptionIsAnInputError)
{
    fp::test::TempDir dir;
    fp::test::writeZip(dir / "good.3dv", {{"scan.vol", kretzBytes(3)}});
    const std::vector<uint8_t> bytes = fp::test::readFile(dir / "good.3dv");
    const auto path = dir / "bad.3dv";
    const fp::LargeVector<uint8_t> expected = fp::readVolume(dir / "good.3dv").voxels;
    for (size_t length = 0; length < bytes.size(); ++length) {
        fp::test::writeFile(path, std::vector<uint8_t>(bytes.begin(), bytes.begin() + length));
        try {
            // minizip reads a missing end-record tail (comment length, the directory offset's zero high byte) as 0;
            // what it then reads is the complete, CRC-checked entry.
            EXPECT_EQ(fp::readVolume(path).voxels, expected) << length;
            EXPECT_GE(length, bytes.size() - 3) << "read a volume from an archive cut at " << length;
        } catch (const fp::InputError&) {
        }
    }
    for (size_t n = 0; n < bytes.size(); ++n) {
        std::vector<uint8_t> corrupt = bytes;
        corrupt[n] ^= 0x5A;
        fp::test::writeFile(path, corrupt);
        try {
            fp::readVolume(path);  // a byte in an unchecked field may still read cleanly
        } catch (const fp::InputError&) {
        }
    }
}

TEST(ZipArchiveReader, ACorruptedVolIsCaughtByItsCrc)
{
    fp::test::TempDir dir;
    fp::test::writeZip(dir / "stored.3dv", {{"scan.vol", kretzBytes(), false}});
    std::vector<uint8_t> bytes = fp::test::readFile(dir / "stored.3dv");
    const std::vector<uint8_t> vol = kretzBytes();
    const auto at = std::search(bytes.begin(), bytes.end(), vol.begin(), vol.end());
    ASSERT_NE(at, bytes.end());
    *(at + static_cast<ptrdiff_t>(vol.size()) - 1) ^= 1;  // the last voxel: the Kretz file itself stays valid
    fp::test::writeFile(dir / "stored.3dv", bytes);
    EXPECT_NE(refusal(dir / "stored.3dv").find("CRC"), std::string::npos) << refusal(dir / "stored.3dv");
}

}  // namespace
