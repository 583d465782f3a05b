#include "core/io/inflate.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "core/error.h"

namespace fp {

struct Inflater::State {
    std::istream& in;
    uint64_t input_left;
    CompressedFormat format;
    std::string file;
    std::string field;
    z_stream z{};
    std::array<uint8_t, 64 * 1024> buffer{};
    bool input_done = false;    // the input is exhausted (end of stream or input_limit reached)
    bool member_ended = false;  // the current zlib stream / gzip member reached its end marker
    uint64_t produced = 0;

    State(std::istream& stream, uint64_t limit, CompressedFormat fmt, std::string file_name, std::string field_name)
        : in(stream), input_left(limit), format(fmt), file(std::move(file_name)), field(std::move(field_name))
    {
    }

    InputError error(const std::string& reason) const { return InputError(file, field, reason); }

    // Moves unread input to the buffer front and reads more, up to the input limit.
    void refill()
    {
        const size_t kept = z.avail_in;
        if (kept > 0) std::memmove(buffer.data(), z.next_in, kept);
        const size_t want = static_cast<size_t>(std::min<uint64_t>(buffer.size() - kept, input_left));
        size_t got = 0;
        if (want > 0 && in) {
            in.read(reinterpret_cast<char*>(buffer.data() + kept), static_cast<std::streamsize>(want));
            got = static_cast<size_t>(in.gcount());
            if (in.bad()) throw error("reading the compressed data failed");
        }
        input_left -= got;
        if (got == 0 || input_left == 0) input_done = true;
        z.next_in = buffer.data();
        z.avail_in = static_cast<uInt>(kept + got);
    }

    // After a gzip member ends, another may follow (concatenated gzip); anything else after it is ignored.
    bool startNextMember()
    {
        if (format != CompressedFormat::Gzip) return false;
        while (z.avail_in < 2 && !input_done) refill();
        if (z.avail_in < 2 || z.next_in[0] != 0x1f || z.next_in[1] != 0x8b) return false;
        if (inflateReset(&z) != Z_OK) throw error("cannot restart the decompressor");
        member_ended = false;
        return true;
    }

    // One inflate call into the current output window. Returns false once the whole stream has ended.
    bool advance()
    {
        if (member_ended && !startNextMember()) return false;
        if (z.avail_in == 0 && !input_done) refill();
        const uInt out_before = z.avail_out;
        const uInt in_before = z.avail_in;
        const int rc = ::inflate(&z, Z_NO_FLUSH);
        produced += out_before - z.avail_out;
        if (rc == Z_STREAM_END) {
            member_ended = true;
            return true;
        }
        if (rc != Z_OK && rc != Z_BUF_ERROR) {
            const std::string detail = z.msg != nullptr ? z.msg : "zlib error " + std::to_string(rc);
            throw error("the compressed data is corrupt (" + detail + ")");
        }
        const bool stuck = z.avail_out == out_before && z.avail_in == in_before;
        if (stuck && z.avail_in == 0 && input_done)
            throw error("the compressed data is truncated (it stops after " + std::to_string(produced) +
                        " decompressed bytes)");
        if (stuck && z.avail_in > 0) throw error("the compressed data is corrupt (no progress)");
        return true;
    }
};

Inflater::Inflater(std::istream& in, uint64_t input_limit, CompressedFormat format, std::string file, std::string field)
    : m_state(std::make_unique<State>(in, input_limit, format, std::move(file), std::move(field)))
{
    const int window_bits = format == CompressedFormat::Gzip ? 15 + 16 : 15;
    if (inflateInit2(&m_state->z, window_bits) != Z_OK) throw m_state->error("cannot start the decompressor");
}

Inflater::~Inflater() { inflateEnd(&m_state->z); }

void Inflater::read(uint8_t* out, size_t size)
{
    State& s = *m_state;
    const uint64_t needed = s.produced + size;
    while (size > 0) {
        const size_t chunk = std::min<size_t>(size, size_t{1} << 30);
        s.z.next_out = out;
        s.z.avail_out = static_cast<uInt>(chunk);
        while (s.z.avail_out > 0) {
            if (!s.advance())
                throw s.error("the compressed data ends after " + std::to_string(s.produced) +
                              " decompressed bytes; " + std::to_string(needed) + " are needed");
        }
        out += chunk;
        size -= chunk;
    }
}

void Inflater::skip(uint64_t size)
{
    std::array<uint8_t, 16 * 1024> scratch;
    while (size > 0) {
        const size_t chunk = static_cast<size_t>(std::min<uint64_t>(size, scratch.size()));
        read(scratch.data(), chunk);
        size -= chunk;
    }
}

void Inflater::finish()
{
    State& s = *m_state;
    uint8_t probe = 0;
    s.z.next_out = &probe;
    s.z.avail_out = 1;
    while (s.advance()) {
        if (s.z.avail_out == 0)
            throw s.error("the compressed data holds more than the " + std::to_string(s.produced - 1) +
                          " bytes the header claims");
    }
}

uint64_t Inflater::produced() const { return m_state->produced; }

void inflateExactlyInto(std::istream& in, uint64_t input_limit, uint8_t* out, size_t expected_size,
                        CompressedFormat format, const std::string& file, const std::string& field,
                        const Progress& progress)
{
    constexpr size_t kChunk = size_t{4} << 20;
    Inflater inflater(in, input_limit, format, file, field);
    for (size_t done = 0; done < expected_size;) {
        progress.report("read", 0.5 * static_cast<double>(done) / static_cast<double>(expected_size));
        const size_t chunk = std::min(kChunk, expected_size - done);
        inflater.read(out + done, chunk);
        done += chunk;
    }
    inflater.finish();
    progress.report("read", 0.5);
}

std::vector<uint8_t> inflateExactly(std::istream& in, uint64_t input_limit, size_t expected_size,
                                    CompressedFormat format, const std::string& file, const std::string& field,
                                    const Progress& progress)
{
    std::vector<uint8_t> bytes(expected_size);
    inflateExactlyInto(in, input_limit, bytes.data(), expected_size, format, file, field, progress);
    return bytes;
}

}  // namespace fp
