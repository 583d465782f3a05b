#pragma once
// Bounded zlib / gzip decompression: output goes only into caller-sized buffers, so a stream that claims or
// produces more than the header said (a zip bomb) is refused without allocating for it.
#include <cstdint>
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "core/progress.h"

namespace fp {

/// zlib (RFC 1950, MetaImage CompressedData) or gzip (RFC 1952, .nii.gz, NRRD gzip; concatenated members allowed).
enum class CompressedFormat { Zlib, Gzip };

/// A streaming decompressor over an input stream; keeps the zlib state between reads (e.g. a NIfTI header, then data).
class Inflater {
public:
    /// Decodes a stream read from `in` at its current position, taking at most `input_limit` bytes from it.
    /// file and field name the source in error messages.
    Inflater(std::istream& in, uint64_t input_limit, CompressedFormat format, std::string file, std::string field);
    ~Inflater();
    Inflater(const Inflater&) = delete;
    Inflater& operator=(const Inflater&) = delete;

    /// Fills out[0, size) with the next decompressed bytes.
    /// Throws InputError(file, field, ...) if the stream is corrupt or ends first.
    void read(uint8_t* out, size_t size);

    /// Decompresses and discards the next `size` bytes, using a fixed-size buffer.
    /// Throws InputError(file, field, ...) as read() does.
    void skip(uint64_t size);

    /// Checks the stream ends exactly here, with its end marker and checksum.
    /// Throws InputError(file, field, ...) if it would produce more bytes, is truncated or corrupt.
    void finish();

    /// Decompressed bytes produced so far.
    uint64_t produced() const;

private:
    struct State;
    std::unique_ptr<State> m_state;
};

/// Decompresses a whole stream read from `in` into exactly `expected_size` bytes; reports "read" from 0 to 0.5.
/// Throws InputError(file, field, ...) if the stream is corrupt, shorter or longer than expected_size;
/// CancelledError if cancelled. Allocates expected_size bytes, never more.
std::vector<uint8_t> inflateExactly(std::istream& in, uint64_t input_limit, size_t expected_size,
                                    CompressedFormat format, const std::string& file, const std::string& field,
                                    const Progress& progress);

/// inflateExactly() into `out`, which holds expected_size bytes (a volume's own buffer: no copy after).
void inflateExactlyInto(std::istream& in, uint64_t input_limit, uint8_t* out, size_t expected_size,
                        CompressedFormat format, const std::string& file, const std::string& field,
                        const Progress& progress);

}  // namespace fp
