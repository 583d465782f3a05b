#include "gl/gl_buffer.h"

#include <cassert>
#include <utility>

#include "gl/gl_error.h"

namespace fp {

void throwOnGlError(const GlFunctions& gl, const std::string& stage)
{
    const GLenum first = gl.GetError();
    if (first == GL_NO_ERROR) return;
    // A lost context reports its error forever; stop after a few so this cannot spin.
    for (int i = 0; i < 16 && gl.GetError() != GL_NO_ERROR; ++i) {
    }
    throw GlError(stage, glErrorName(first));
}

GlBuffer::GlBuffer(const GlFunctions& gl, std::string name) : m_gl(&gl), m_name(std::move(name))
{
    m_gl->GenBuffers(1, &m_id);
}

GlBuffer::~GlBuffer()
{
    if (m_id != 0) m_gl->DeleteBuffers(1, &m_id);
}

GlBuffer::GlBuffer(GlBuffer&& other) noexcept
    : m_gl(other.m_gl), m_name(std::move(other.m_name)), m_id(std::exchange(other.m_id, 0)),
      m_capacity(std::exchange(other.m_capacity, 0))
{
}

GlBuffer& GlBuffer::operator=(GlBuffer&& other) noexcept
{
    if (this != &other) {
        if (m_id != 0) m_gl->DeleteBuffers(1, &m_id);
        m_gl = other.m_gl;
        m_name = std::move(other.m_name);
        m_id = std::exchange(other.m_id, 0);
        m_capacity = std::exchange(other.m_capacity, 0);
    }
    return *this;
}

void GlBuffer::reserve(size_t bytes)
{
    if (bytes <= m_capacity) return;
    throwOnGlError(*m_gl, "before allocating " + m_name);
    m_gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, m_id);
    m_gl->BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_COPY);
    m_gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    m_capacity = 0;
    throwOnGlError(*m_gl, "allocating " + std::to_string(bytes) + " bytes for " + m_name);
    m_capacity = bytes;
}

void GlBuffer::upload(size_t offset, size_t bytes, const void* data)
{
    assert(offset + bytes <= m_capacity);
    m_gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, m_id);
    m_gl->BufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
    m_gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void GlBuffer::download(size_t offset, size_t bytes, void* data) const
{
    assert(offset + bytes <= m_capacity);
    m_gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, m_id);
    m_gl->GetBufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
    m_gl->BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void GlBuffer::bindStorage(unsigned int index) const
{
    m_gl->BindBufferBase(GL_SHADER_STORAGE_BUFFER, index, m_id);
}

}  // namespace fp
