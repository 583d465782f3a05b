#include "core/io/atomic_file.h"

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
    // Preferably an unnamed file (O_TMPFILE): if the process is killed mid-write it vanishes with the process.
    int fd = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
    if (fd >= 0) {
        m_unnamed = true;
        m_temp = "/proc/self/fd/" + std::to_string(fd);
    } else {
        std::string name = ".";  // appended, not "." + string: GCC 12 -O3 warns falsely (-Wrestrict) on that
        name += m_target.filename().string();
        name += ".tmp-XXXXXX";
        std::string pattern = (folder / name).string();
        fd = ::mkstemp(pattern.data());
        if (fd < 0) {
            const int error_number = errno;
            throw OutputError(m_target.string(), "",
                              "cannot create a file in " + folder.string() + ": " + std::strerror(error_number));
        }
        ::fchmod(fd, 0644);
        m_temp = pattern;
    }
    m_fd = fd;
    m_stream = ::fdopen(fd, "wb");
    if (m_stream == nullptr) {
        const int error_number = errno;
        ::close(fd);
        m_fd = -1;
        fail("cannot open the temporary file", error_number);
    }
}

AtomicFile::~AtomicFile()
{
    if (m_stream != nullptr) std::fclose(m_stream);
    else if (m_fd >= 0) ::close(m_fd);
    if (!m_committed && !m_unnamed && !m_temp.empty()) {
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

void AtomicFile::flush()
{
    if (m_stream == nullptr) throw OutputError(m_target.string(), "", "write after the file was closed");
    if (std::fflush(m_stream) != 0) fail("write failed", errno);
}

void AtomicFile::writeAt(const void* data, size_t size, uint64_t offset)
{
    if (m_stream == nullptr) throw OutputError(m_target.string(), "", "write after the file was closed");
    const int fd = ::fileno(m_stream);
    const auto* bytes = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t done = ::pwrite(fd, bytes, size, static_cast<off_t>(offset));
        if (done < 0 && errno == EINTR) continue;
        if (done <= 0) fail("write failed", done < 0 ? errno : ENOSPC);
        bytes += done;
        size -= static_cast<size_t>(done);
        offset += static_cast<uint64_t>(done);
    }
}

void AtomicFile::startWriteback()
{
    if (m_stream == nullptr || std::fflush(m_stream) != 0) return;  // a failed flush shows again in finishWriting()
    ::sync_file_range(::fileno(m_stream), 0, 0, SYNC_FILE_RANGE_WRITE);
}

void AtomicFile::finishWriting()
{
    if (m_stream == nullptr) return;
    std::FILE* stream = m_stream;
    m_stream = nullptr;
    int error_number = 0;
    if (std::fflush(stream) != 0) error_number = errno;
    // The descriptor stays open (m_fd) so an unnamed file can still be read back and linked into place.
    const int fd = ::dup(::fileno(stream));
    if (std::fclose(stream) != 0 && error_number == 0) error_number = errno;
    m_fd = fd;
    if (error_number != 0) fail("write failed", error_number);
    if (m_fd < 0) fail("cannot keep the temporary file open", errno);
    if (m_unnamed) m_temp = "/proc/self/fd/" + std::to_string(m_fd);
}

void AtomicFile::sync()
{
    finishWriting();
    if (m_synced) return;
    if (::fsync(m_fd) != 0 && errno != EINVAL) fail("write failed", errno);
    m_synced = true;
}

void AtomicFile::commit()
{
    sync();
    std::filesystem::path named = m_temp;
    if (m_unnamed) {
        // Give the unnamed file a unique temporary name, then rename it over the target atomically.
        std::filesystem::path folder = m_target.parent_path();
        if (folder.empty()) folder = ".";
        for (int attempt = 0;; ++attempt) {
            std::string name = ".";  // appended, as above
            name += m_target.filename().string();
            name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(attempt);
            named = folder / name;
            if (::linkat(AT_FDCWD, m_temp.c_str(), AT_FDCWD, named.c_str(), AT_SYMLINK_FOLLOW) == 0) break;
            if (errno != EEXIST || attempt > 100) fail("cannot name the finished file", errno);
        }
    }
    std::error_code ec;
    std::filesystem::rename(named, m_target, ec);
    if (ec) {
        std::error_code ignored;
        if (m_unnamed) std::filesystem::remove(named, ignored);
        throw OutputError(m_target.string(), "", "cannot rename the finished file into place: " + ec.message());
    }
    m_committed = true;
    if (!m_unnamed) m_temp = m_target;
}

}  // namespace fp
