#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/error.h"

namespace fp {

AtomicFile::AtomicFile(std::filesystem::path target) : m_target(std::move(target))
{
    std::filesystem::path folder = m_target.parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw OutputError(m_target.string(), "", "the folder " + folder.string() + " does not exist");
    if (std::filesystem::is_directory(m_target, ec))
        throw OutputError(m_target.string(), "", "is a folder, not a file name");
    std::string pattern = (folder / ("." + m_target.filename().string() + ".tmp-XXXXXX")).string();
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0) {
        const int error_number = errno;
        throw OutputError(m_target.string(), "",
                          "cannot create a file in " + folder.string() + ": " + std::strerror(error_number));
    }
    ::fchmod(fd, 0644);
    m_temp = pattern;
    m_stream = ::fdopen(fd, "wb");
    if (m_stream == nullptr) {
        const int error_number = errno;
        ::close(fd);
        fail("cannot open the temporary file", error_number);
    }
}

AtomicFile::~AtomicFile()
{
    if (m_stream != nullptr) std::fclose(m_stream);
    if (!m_committed && !m_temp.empty()) {
        std::error_code ec;
        std::filesystem::remove(m_temp, ec);
    }
}

void AtomicFile::fail(const char* what, int error_number)
{
    throw OutputError(m_target.string(), "", std::string(what) + ": " + std::strerror(error_number));
}

void AtomicFile::write(const void* data, size_t size)
{
    if (m_stream == nullptr) throw OutputError(m_target.string(), "", "write after the file was closed");
    if (std::fwrite(data, 1, size, m_stream) != size) fail("write failed", errno);
}

void AtomicFile::finishWriting()
{
    if (m_stream == nullptr) return;
    std::FILE* stream = m_stream;
    m_stream = nullptr;
    if (std::fflush(stream) != 0) {
        const int error_number = errno;
        std::fclose(stream);
        fail("write failed", error_number);
    }
    if (::fsync(::fileno(stream)) != 0 && errno != EINVAL) {
        const int error_number = errno;
        std::fclose(stream);
        fail("write failed", error_number);
    }
    if (std::fclose(stream) != 0) fail("write failed", errno);
}

void AtomicFile::commit()
{
    finishWriting();
    std::error_code ec;
    std::filesystem::rename(m_temp, m_target, ec);
    if (ec) throw OutputError(m_target.string(), "", "cannot rename the finished file into place: " + ec.message());
    m_committed = true;
}

}  // namespace fp
