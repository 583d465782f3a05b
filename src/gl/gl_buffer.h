#pragma once
// A shader storage buffer owned by RAII: created on construction, deleted on destruction, grown on demand.
#include <cstddef>
#include <cstdint>
#include <string>

#include "gl/gl_functions.h"

namespace fp {

class GlBuffer {
public:
    /// Creates the buffer name. Precondition: gl's context is current and outlives this buffer.
    GlBuffer(const GlFunctions& gl, std::string name);
    ~GlBuffer();
    GlBuffer(GlBuffer&& other) noexcept;
    GlBuffer& operator=(GlBuffer&& other) noexcept;
    GlBuffer(const GlBuffer&) = delete;
    GlBuffer& operator=(const GlBuffer&) = delete;

    /// Makes the buffer hold at least bytes (contents undefined after a grow). Throws GlError when the driver
    /// reports GL_OUT_OF_MEMORY or another error.
    void reserve(size_t bytes);
    /// Copies bytes from data into the buffer at offset. Precondition: offset + bytes <= capacity().
    void upload(size_t offset, size_t bytes, const void* data);
    /// Copies bytes at offset into data. Precondition: offset + bytes <= capacity(); the writes to read were
    /// made visible with glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT).
    void download(size_t offset, size_t bytes, void* data) const;
    /// Binds the whole buffer to shader storage binding point index.
    void bindStorage(unsigned int index) const;

    unsigned int id() const { return m_id; }
    size_t capacity() const { return m_capacity; }
    const std::string& name() const { return m_name; }

private:
    const GlFunctions* m_gl = nullptr;
    std::string m_name;
    unsigned int m_id = 0;
    size_t m_capacity = 0;
};

/// Throws GlError(stage, the error's name) when glGetError() reports an error; clears all pending errors.
void throwOnGlError(const GlFunctions& gl, const std::string& stage);

}  // namespace fp
