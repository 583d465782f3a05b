#include "support/zip_writer.h"

#include <zip.h>

#include <cstdio>
#include <cstdlib>

namespace fp::test {

void writeZip(const std::filesystem::path& path, const std::vector<ZipMember>& members)
{
    zipFile zip = zipOpen64(path.c_str(), APPEND_STATUS_CREATE);
    bool ok = zip != nullptr;
    for (const ZipMember& member : members) {
        if (!ok) break;
        zip_fileinfo info{};
        ok = zipOpenNewFileInZip64(zip, member.name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr,
                                   member.deflate ? Z_DEFLATED : 0, member.deflate ? Z_DEFAULT_COMPRESSION : 0,
                                   0) == ZIP_OK &&
             zipWriteInFileInZip(zip, member.bytes.data(), static_cast<unsigned>(member.bytes.size())) == ZIP_OK &&
             zipCloseFileInZip(zip) == ZIP_OK;
    }
    if (zip != nullptr && zipClose(zip, nullptr) != ZIP_OK) ok = false;
    if (!ok) {
        std::fprintf(stderr, "zip writer: cannot write %s\n", path.c_str());
        std::abort();
    }
}

}  // namespace fp::test
