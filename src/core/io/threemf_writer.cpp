#include "core/io/threemf_writer.h"

#include <unzip.h>
#include <zip.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace fp {
namespace {

constexpr const char* kModelPart = "3D/3dmodel.model";
constexpr uint64_t kMaxModelBytes = uint64_t{4} << 30;
constexpr size_t kFlushBytes = size_t{1} << 20;

constexpr const char* kContentTypes =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">"
    "<Default Extension=\"rels\" ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>"
    "<Default Extension=\"model\" ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/>"
    "</Types>\n";

constexpr const char* kRelationships =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
    "<Relationship Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
    "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/>"
    "</Relationships>\n";

// minizip writes through these callbacks into the atomic file's stream; C code cannot carry exceptions, so
// the first errno is kept for the error message.
struct ZipSink {
    std::FILE* stream = nullptr;
    int error = 0;
};

voidpf ZCALLBACK sinkOpen(voidpf opaque, const void*, int) { return static_cast<ZipSink*>(opaque)->stream; }
uLong ZCALLBACK sinkRead(voidpf, voidpf, void*, uLong) { return 0; }
uLong ZCALLBACK sinkWrite(voidpf opaque, voidpf stream, const void* buffer, uLong size)
{
    const size_t written = std::fwrite(buffer, 1, size, static_cast<std::FILE*>(stream));
    auto* sink = static_cast<ZipSink*>(opaque);
    if (written != size && sink->error == 0) sink->error = errno != 0 ? errno : EIO;
    return static_cast<uLong>(written);
}
ZPOS64_T ZCALLBACK sinkTell(voidpf, voidpf stream) { return static_cast<ZPOS64_T>(::ftello(static_cast<std::FILE*>(stream))); }
long ZCALLBACK sinkSeek(voidpf opaque, voidpf stream, ZPOS64_T offset, int origin)
{
    const int whence = origin == ZLIB_FILEFUNC_SEEK_CUR ? SEEK_CUR : origin == ZLIB_FILEFUNC_SEEK_END ? SEEK_END : SEEK_SET;
    if (::fseeko(static_cast<std::FILE*>(stream), static_cast<off_t>(offset), whence) == 0) return 0;
    auto* sink = static_cast<ZipSink*>(opaque);
    if (sink->error == 0) sink->error = errno != 0 ? errno : EIO;
    return -1;
}
int ZCALLBACK sinkClose(voidpf, voidpf) { return 0; }  // the atomic file owns the stream
int ZCALLBACK sinkError(voidpf opaque, voidpf stream)
{
    return static_cast<ZipSink*>(opaque)->error != 0 || std::ferror(static_cast<std::FILE*>(stream)) ? 1 : 0;
}

class ZipWriter {
public:
    explicit ZipWriter(AtomicFile& file) : m_file(file)
    {
        m_sink.stream = file.stream();
        zlib_filefunc64_def functions{sinkOpen, sinkRead, sinkWrite, sinkTell, sinkSeek, sinkClose, sinkError, &m_sink};
        m_zip = zipOpen2_64("", APPEND_STATUS_CREATE, nullptr, &functions);
        if (m_zip == nullptr) fail("cannot start the zip package");
    }
    ~ZipWriter()
    {
        if (m_zip != nullptr) zipClose(m_zip, nullptr);
    }
    ZipWriter(const ZipWriter&) = delete;
    ZipWriter& operator=(const ZipWriter&) = delete;

    void beginEntry(const char* name, bool large)
    {
        zip_fileinfo info{};
        info.tmz_date.tm_year = 1980;  // a fixed timestamp keeps the bytes deterministic
        info.tmz_date.tm_mday = 1;
        if (zipOpenNewFileInZip64(m_zip, name, &info, nullptr, 0, nullptr, 0, nullptr, Z_DEFLATED, Z_DEFAULT_COMPRESSION,
                                  large ? 1 : 0) != ZIP_OK)
            fail("cannot add an entry to the zip package");
    }
    void write(std::string_view bytes)
    {
        while (!bytes.empty()) {
            const auto n = static_cast<unsigned>(std::min<size_t>(bytes.size(), 1u << 30));
            if (zipWriteInFileInZip(m_zip, bytes.data(), n) != ZIP_OK) fail("cannot write the zip package");
            bytes.remove_prefix(n);
        }
    }
    void endEntry()
    {
        if (zipCloseFileInZip(m_zip) != ZIP_OK) fail("cannot finish a zip entry");
    }
    void close()
    {
        const int status = zipClose(m_zip, nullptr);
        m_zip = nullptr;
        if (status != ZIP_OK) fail("cannot finish the zip package");
    }

private:
    [[noreturn]] void fail(const char* what)
    {
        std::string reason = what;
        if (m_sink.error != 0) reason += std::string(": ") + std::strerror(m_sink.error);
        throw OutputError(m_file.target().string(), "3mf", reason);
    }

    AtomicFile& m_file;
    ZipSink m_sink;
    zipFile m_zip = nullptr;
};

std::string escapeXml(const std::string& text)
{
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default:
            if (static_cast<unsigned char>(c) >= 0x20 || c == '\t') out += c;  // XML 1.0 forbids other controls
        }
    }
    return out;
}

void appendNumber(std::string& out, float value)
{
    char text[32];
    if (value == 0.0f) value = 0.0f;  // -0 as 0, as the STL writer does
    const auto result = std::to_chars(text, text + sizeof text, value);
    out.append(text, result.ptr);
}

void appendNumber(std::string& out, uint32_t value)
{
    char text[16];
    const auto result = std::to_chars(text, text + sizeof text, value);
    out.append(text, result.ptr);
}

void writeModel(ZipWriter& zip, const TriangleMesh& mesh, const std::string& name, const Progress& progress)
{
    const std::string escaped = escapeXml(name);
    std::string xml =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<model unit=\"millimeter\" xml:lang=\"en-US\" xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n"
        " <metadata name=\"Title\">" + escaped + "</metadata>\n"
        " <metadata name=\"Application\">FetalPrint</metadata>\n"
        " <resources>\n"
        "  <object id=\"1\" name=\"" + escaped + "\" type=\"model\">\n"
        "   <mesh>\n"
        "    <vertices>\n";
    const double total = static_cast<double>(mesh.vertices.size() + mesh.triangles.size());
    size_t done = 0;
    const auto flushIfFull = [&] {
        if (xml.size() < kFlushBytes) return;
        zip.write(xml);
        xml.clear();
        progress.report("write", static_cast<double>(done) / total);
    };
    for (const auto& v : mesh.vertices) {
        xml += "     <vertex x=\"";
        appendNumber(xml, v[0]);
        xml += "\" y=\"";
        appendNumber(xml, v[1]);
        xml += "\" z=\"";
        appendNumber(xml, v[2]);
        xml += "\"/>\n";
        ++done;
        flushIfFull();
    }
    xml += "    </vertices>\n    <triangles>\n";
    for (const auto& t : mesh.triangles) {
        xml += "     <triangle v1=\"";
        appendNumber(xml, t[0]);
        xml += "\" v2=\"";
        appendNumber(xml, t[1]);
        xml += "\" v3=\"";
        appendNumber(xml, t[2]);
        xml += "\"/>\n";
        ++done;
        flushIfFull();
    }
    xml += "    </triangles>\n   </mesh>\n  </object>\n </resources>\n <build>\n  <item objectid=\"1\"/>\n </build>\n</model>\n";
    zip.write(xml);
}

// --- reading back -------------------------------------------------------------------------------------------

std::string readModelPart(const std::filesystem::path& path)
{
    unzFile zip = unzOpen64(path.c_str());
    if (zip == nullptr) throw InputError(path.string(), "3mf", "not a zip package");
    struct Closer {
        unzFile zip;
        ~Closer() { unzClose(zip); }
    } closer{zip};
    if (unzLocateFile(zip, kModelPart, 1) != UNZ_OK)
        throw InputError(path.string(), "3mf", std::string("the package has no ") + kModelPart);
    unz_file_info64 info{};
    if (unzGetCurrentFileInfo64(zip, &info, nullptr, 0, nullptr, 0, nullptr, 0) != UNZ_OK)
        throw InputError(path.string(), "3mf", "cannot read the zip directory");
    if (info.uncompressed_size > kMaxModelBytes)
        throw InputError(path.string(), "3mf", "the model part is larger than 4 GiB");
    if (unzOpenCurrentFile(zip) != UNZ_OK) throw InputError(path.string(), "3mf", "cannot open the model part");
    // Grown as data arrives, not from the directory's claim, so a lying header cannot allocate gigabytes.
    std::string text;
    std::vector<char> buffer(size_t{1} << 20);
    int n = 0;
    while ((n = unzReadCurrentFile(zip, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0) {
        if (text.size() + static_cast<size_t>(n) > info.uncompressed_size) break;
        text.append(buffer.data(), static_cast<size_t>(n));
    }
    const int closed = unzCloseCurrentFile(zip);
    if (n < 0 || text.size() != info.uncompressed_size || closed != UNZ_OK)
        throw InputError(path.string(), "3mf", "the model part is truncated or fails its CRC");
    return text;
}

// The value of attribute key in the tag text (between '<' and '>'), or empty with found = false.
std::string_view attribute(std::string_view tag, std::string_view key, bool& found)
{
    size_t at = 0;
    while ((at = tag.find(key, at)) != std::string_view::npos) {
        const size_t after = at + key.size();
        const bool starts = at > 0 && (tag[at - 1] == ' ' || tag[at - 1] == '\t' || tag[at - 1] == '\n' || tag[at - 1] == '\r');
        if (starts && after + 1 < tag.size() && tag[after] == '=' && (tag[after + 1] == '"' || tag[after + 1] == '\'')) {
            const char quote = tag[after + 1];
            const size_t end = tag.find(quote, after + 2);
            if (end == std::string_view::npos) break;
            found = true;
            return tag.substr(after + 2, end - after - 2);
        }
        at = after;
    }
    found = false;
    return {};
}

std::string unescapeXml(std::string_view text)
{
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '&') {
            out += text[i];
            continue;
        }
        static constexpr std::pair<std::string_view, char> kEntities[] = {
            {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
        bool matched = false;
        for (const auto& [entity, c] : kEntities)
            if (text.substr(i, entity.size()) == entity) {
                out += c;
                i += entity.size() - 1;
                matched = true;
                break;
            }
        if (!matched) out += '&';
    }
    return out;
}

template <class T>
T number(const std::filesystem::path& path, std::string_view tag, std::string_view key)
{
    bool found = false;
    const std::string_view text = attribute(tag, key, found);
    T value{};
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (!found || result.ec != std::errc() || result.ptr != text.data() + text.size())
        throw InputError(path.string(), std::string(key), "malformed or missing in <" + std::string(tag.substr(0, 40)) + ">");
    return value;
}

}  // namespace

void writeThreemf(AtomicFile& file, const TriangleMesh& mesh, const std::string& name, const Progress& progress)
{
    progress.report("write", 0.0);
    // The model part needs zip64 beyond 4 GiB; about 130 bytes per vertex or triangle is an upper bound.
    const bool large = (mesh.vertices.size() + mesh.triangles.size()) * 130 > uint64_t{0xFFFFFFFF};
    ZipWriter zip(file);
    zip.beginEntry("[Content_Types].xml", false);
    zip.write(kContentTypes);
    zip.endEntry();
    zip.beginEntry("_rels/.rels", false);
    zip.write(kRelationships);
    zip.endEntry();
    zip.beginEntry(kModelPart, large);
    writeModel(zip, mesh, name, progress);
    zip.endEntry();
    zip.close();
    progress.report("write", 1.0);
}

ThreemfModel readThreemf(const std::filesystem::path& path)
{
    const std::string text = readModelPart(path);
    const std::string_view xml(text);
    ThreemfModel model;
    model.unit = "millimeter";
    bool in_mesh = false;
    size_t at = 0;
    while ((at = xml.find('<', at)) != std::string_view::npos) {
        const size_t end = xml.find('>', at);
        if (end == std::string_view::npos) throw InputError(path.string(), "3mf", "unterminated XML tag");
        const std::string_view tag = xml.substr(at + 1, end - at - 1);
        at = end + 1;
        bool found = false;
        if (tag.rfind("vertex ", 0) == 0 && in_mesh) {
            model.mesh.vertices.push_back(
                {number<float>(path, tag, "x"), number<float>(path, tag, "y"), number<float>(path, tag, "z")});
        } else if (tag.rfind("triangle ", 0) == 0 && in_mesh) {
            model.mesh.triangles.push_back(
                {number<uint32_t>(path, tag, "v1"), number<uint32_t>(path, tag, "v2"), number<uint32_t>(path, tag, "v3")});
        } else if (tag.rfind("model ", 0) == 0) {
            const std::string_view unit = attribute(tag, "unit", found);
            if (found) model.unit = std::string(unit);
        } else if (tag.rfind("object ", 0) == 0 && model.name.empty()) {
            model.name = unescapeXml(attribute(tag, "name", found));
        } else if (tag.rfind("mesh", 0) == 0 && model.mesh.vertices.empty()) {
            in_mesh = true;
        } else if (tag.rfind("/mesh", 0) == 0) {
            if (in_mesh) break;
        }
    }
    for (const auto& t : model.mesh.triangles)
        for (const uint32_t v : t)
            if (v >= model.mesh.vertices.size())
                throw InputError(path.string(), "triangle",
                                 "vertex index " + std::to_string(v) + " beyond the " +
                                     std::to_string(model.mesh.vertices.size()) + " vertices");
    return model;
}

}  // namespace fp
