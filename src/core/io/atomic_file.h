#pragma once
// Atomic file replacement: write a temporary file in the target's folder, then rename it over the target.
// An interrupted or failed write never leaves a partial file and never touches an existing one.
#include <cstdint>
#include <cstdio>
#include <filesystem>

namespace fp {

class AtomicFile {
public:
    /// Creates the temporary file next to target. Throws OutputError when the folder is missing or not writable.
    explicit AtomicFile(std::filesystem::path target);
    /// Removes the temporary file unless commit() succeeded.
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::FILE* stream() { return m_stream; }
    const std::filesystem::path& target() const { return m_target; }
    /// A path that reads the temporary file (a /proc/self/fd path when the file is unnamed).
    const std::filesystem::path& tempPath() const { return m_temp; }

    /// Writes bytes; throws OutputError (e.g. disk full) naming the target.
    void write(const void* data, size_t size);
    /// Passes what write() wrote on to the file; throws OutputError.
    void flush();
    /// Writes bytes at offset (pwrite), the stream's own position left as it is. Several threads may write
    /// disjoint ranges at once. Precondition: what write() wrote is flushed (flush()). Throws OutputError.
    void writeAt(const void* data, size_t size, uint64_t offset);
    /// Asks the kernel to start writing what was written so far to disk without waiting (sync_file_range), so
    /// that sync() later waits only for the rest. A hint: failures show in sync().
    void startWriteback();
    /// Flushes and closes the temporary file's stream, keeping it readable at tempPath(); throws OutputError on
    /// any failure (a full disk shows here or in sync()).
    void finishWriting();
    /// Makes the finished file durable (fsync; finishWriting() first if needed); throws OutputError. May run on
    /// another thread while this one reads tempPath() (the export verifies the file during the fsync), but not
    /// alongside any other member call.
    void sync();
    /// Renames the finished, synced temporary file over the target (finishWriting() and sync() first if needed).
    /// Throws OutputError.
    void commit();

private:
    [[noreturn]] void fail(const char* what, int error_number);

    std::filesystem::path m_target;
    std::filesystem::path m_temp;
    std::FILE* m_stream = nullptr;
    int m_fd = -1;
    bool m_unnamed = false;  ///< O_TMPFILE: no name until commit, so a killed process leaves nothing behind
    bool m_synced = false;
    bool m_committed = false;
};

}  // namespace fp
