#include "core/io/zip_archive_reader.h"

#include <unzip.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/io/data_file.h"
#include "core/io/dicom_reader.h"
#include "core/io/header_text.h"
#include "core/io/kretz_reader.h"

namespace fp {
namespace {

constexpr const char* kField = "ZIP";
constexpr int64_t kMaxEntries = 100000;       // a directory longer than this is not a scanner export
constexpr size_t kReadPiece = size_t{1} << 20;  // inflate this much between progress reports

constexpr uintmax_t kEmptyArchiveBytes = 22;   // just the end-of-directory record, which minizip will not open

bool startsWith(const std::filesystem::path& path, std::string_view magic)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return false;
    std::ifstream in(path, std::ios::binary);
    std::string head(magic.size(), '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    return in.gcount() == std::ssize(head) && head == magic;
}

struct Entry {
    std::string name;
    uint64_t size = 0;  ///< uncompressed, as the directory claims
    unsigned long method = 0;
    bool encrypted = false;
    unz64_file_pos position{};
};

bool isDirectory(const Entry& entry) { return !entry.name.empty() && entry.name.back() == '/'; }

/// An open archive; every failure is an InputError naming the archive and "ZIP".
class Archive {
public:
    explicit Archive(const std::filesystem::path& path) : m_file(path.string())
    {
        regularFileSize(path, "");
        m_zip = unzOpen64(m_file.c_str());
        std::error_code ec;
        if (m_zip == nullptr && std::filesystem::file_size(path, ec) == kEmptyArchiveBytes && startsWith(path, "PK\5\6"))
            fail("an empty ZIP archive: it holds no files");
        if (m_zip == nullptr) fail("not a readable ZIP archive: its directory is missing, corrupt or truncated");
    }
    ~Archive() { unzClose(m_zip); }
    Archive(const Archive&) = delete;
    Archive& operator=(const Archive&) = delete;

    /// Every file (not folder) in the directory, in directory order.
    std::vector<Entry> entries()
    {
        std::vector<Entry> found;
        for (int status = unzGoToFirstFile(m_zip); status != UNZ_END_OF_LIST_OF_FILE; status = unzGoToNextFile(m_zip)) {
            if (status != UNZ_OK) fail("the archive directory is corrupt (entry " + std::to_string(found.size()) + ")");
            if (std::ssize(found) >= kMaxEntries)
                fail("the archive lists more than " + std::to_string(kMaxEntries) + " files; not a scanner export");
            unz_file_info64 info{};
            std::array<char, 1024> name{};
            if (unzGetCurrentFileInfo64(m_zip, &info, name.data(), name.size() - 1, nullptr, 0, nullptr, 0) != UNZ_OK)
                fail("the archive directory is corrupt (entry " + std::to_string(found.size()) + ")");
            Entry entry;
            entry.name.assign(name.data(), std::min<size_t>(info.size_filename, name.size() - 1));
            entry.size = info.uncompressed_size;
            entry.method = info.compression_method;
            entry.encrypted = (info.flag & 1u) != 0;
            if (unzGetFilePos64(m_zip, &entry.position) != UNZ_OK) fail("the archive directory is corrupt");
            if (!isDirectory(entry)) found.push_back(std::move(entry));
        }
        return found;
    }

    /// The entry's first `count` bytes (fewer if it is shorter); empty when it cannot be inflated.
    std::vector<uint8_t> head(const Entry& entry, size_t count)
    {
        if (entry.encrypted || unzGoToFilePos64(m_zip, &entry.position) != UNZ_OK || unzOpenCurrentFile(m_zip) != UNZ_OK)
            return {};
        std::vector<uint8_t> bytes(count);
        const int got = unzReadCurrentFile(m_zip, bytes.data(), static_cast<unsigned>(count));
        unzCloseCurrentFile(m_zip);
        bytes.resize(got > 0 ? static_cast<size_t>(got) : 0);
        return bytes;
    }

    /// The whole entry, checked against its claimed size and its CRC. Reports "read" from 0 to 0.5.
    std::vector<uint8_t> read(const Entry& entry, uint64_t limit, const Progress& progress)
    {
        const std::string what = quoteForMessage(entry.name);
        if (entry.encrypted) fail(what + " is password-protected; save the archive again without a password");
        if (entry.method != 0 && entry.method != Z_DEFLATED)
            fail(what + " uses compression method " + std::to_string(entry.method) +
                 ", which cannot be read (only stored and deflate)");
        if (entry.size > limit)
            fail(what + " holds " + std::to_string(entry.size) + " bytes, more than the limit of " +
                 std::to_string(limit) + "; extract it and open it directly");
        if (unzGoToFilePos64(m_zip, &entry.position) != UNZ_OK || unzOpenCurrentFile(m_zip) != UNZ_OK)
            fail("cannot open " + what + " in the archive (corrupt local header)");
        std::vector<uint8_t> bytes(static_cast<size_t>(entry.size));
        size_t done = 0;
        while (done < bytes.size()) {
            progress.report("read", 0.5 * static_cast<double>(done) / static_cast<double>(bytes.size()));
            const size_t piece = std::min(kReadPiece, bytes.size() - done);
            const int got = unzReadCurrentFile(m_zip, bytes.data() + done, static_cast<unsigned>(piece));
            if (got < 0) closeAndFail(what + " is corrupt (the compressed data cannot be inflated)");
            if (got == 0)
                closeAndFail(what + " is truncated: " + std::to_string(done) + " of the " +
                             std::to_string(bytes.size()) + " bytes its header claims");
            done += static_cast<size_t>(got);
        }
        uint8_t extra = 0;
        if (unzReadCurrentFile(m_zip, &extra, 1) != 0)
            closeAndFail(what + " holds more than the " + std::to_string(bytes.size()) + " bytes its header claims");
        if (unzCloseCurrentFile(m_zip) != UNZ_OK) fail(what + " fails its CRC check: the archive is corrupt");
        progress.report("read", 0.5);
        return bytes;
    }

    [[noreturn]] void fail(const std::string& reason) const { throw InputError(m_file, kField, reason); }

private:
    [[noreturn]] void closeAndFail(const std::string& reason)
    {
        unzCloseCurrentFile(m_zip);
        fail(reason);
    }

    std::string m_file;
    unzFile m_zip = nullptr;
};

// A ".dcm"/".dicom" name, a DICOMDIR, or the "DICM" preamble in the first bytes (as for files in a folder).
bool isDicom(Archive& archive, const Entry& entry)
{
    const std::string base = std::filesystem::path(entry.name).filename().string();
    if (endsWithNoCase(base, ".dcm") || endsWithNoCase(base, ".dicom") || toLowerAscii(base) == "dicomdir") return true;
    const std::vector<uint8_t> head = archive.head(entry, 132);
    return head.size() == 132 && std::memcmp(head.data() + 128, "DICM", 4) == 0;
}

/// Up to three quoted names and how many there are, e.g. `3 files: "a.jpg", "b.xml", "c.txt"`.
std::string someNames(const std::vector<const Entry*>& entries, const char* noun)
{
    std::string text = std::to_string(entries.size()) + " " + noun + (entries.size() == 1 ? "" : "s") + ": ";
    for (size_t n = 0; n < std::min<size_t>(entries.size(), 3); ++n)
        text += (n > 0 ? ", " : "") + quoteForMessage(entries[n]->name);
    return text + (entries.size() > 3 ? ", ..." : "");
}

// The archive's DICOM files read as a folder's are, each inflated in memory when the reader asks for it (its
// header, then its pixels). The claimed sizes of all of them together are capped before any is inflated.
Volume readDicomEntries(Archive& archive, const std::filesystem::path& path, const std::vector<const Entry*>& dicom,
                        int64_t others, uint64_t dicom_bytes, const ReadOptions& options, const Progress& progress)
{
    const uint64_t limit = maxDicomFileBytes(options);
    if (dicom_bytes > limit)
        archive.fail("its " + std::to_string(dicom.size()) + " DICOM files hold " + std::to_string(dicom_bytes) +
                     " bytes together, more than the limit of " + std::to_string(limit) +
                     "; extract the archive and open the folder");
    const Progress cancel_only{nullptr, progress.cancel};  // the DICOM reader reports the read stage itself
    std::vector<DicomSource> sources;
    for (const Entry* entry : dicom)
        sources.push_back({path.string() + " (" + entry->name + ")",
                           [&archive, entry, limit, cancel_only] { return archive.read(*entry, limit, cancel_only); }});
    Volume volume = readDicomSet(path.string(), "ZIP archive", sources, others, options, progress);
    volume.notes.insert(volume.notes.begin(), "ZIP archive: " + std::to_string(dicom.size()) +
                                                  (dicom.size() == 1 ? " DICOM file" : " DICOM files") +
                                                  " read in memory (nothing extracted to disk)");
    return volume;
}

}  // namespace

bool looksLikeZip(const std::filesystem::path& path)
{
    return startsWith(path, "PK\3\4") || startsWith(path, "PK\5\6");
}

Volume readZipArchive(const std::filesystem::path& path, const ReadOptions& options, const Progress& progress)
{
    Archive archive(path);
    const std::vector<Entry> entries = archive.entries();
    if (entries.empty()) archive.fail("an empty ZIP archive: it holds no files");
    std::vector<const Entry*> volumes;
    for (const Entry& entry : entries)
        if (endsWithNoCase(entry.name, ".vol")) volumes.push_back(&entry);
    if (volumes.size() > 1)
        archive.fail("holds several Kretz volumes (" + someNames(volumes, ".vol file") +
                     "); extract the one to print and open it");
    if (volumes.size() == 1) {
        const Entry& entry = *volumes.front();
        const std::vector<uint8_t> bytes =
            archive.read(entry, static_cast<uint64_t>(std::max<int64_t>(options.max_voxels, 0)), progress);
        return readKretzBytes(bytes, path.string() + " (" + entry.name + ")", options, progress);
    }
    std::vector<const Entry*> dicom;
    uint64_t dicom_bytes = 0;
    for (const Entry& entry : entries) {
        if (!isDicom(archive, entry)) continue;
        dicom.push_back(&entry);
        dicom_bytes += entry.size;
    }
    if (!dicom.empty()) return readDicomEntries(archive, path, dicom, static_cast<int64_t>(entries.size() - dicom.size()),
                                                dicom_bytes, options, progress);
    std::vector<const Entry*> all;
    for (const Entry& entry : entries) all.push_back(&entry);
    archive.fail("a ZIP archive holding no Kretz .vol and no DICOM (" + someNames(all, "file") +
                 "); extract the volume file and open it");
}

}  // namespace fp
