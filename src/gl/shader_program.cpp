#include "gl/shader_program.h"

#include <cassert>
#include <utility>
#include <vector>

#include "gl/gl_error.h"

namespace fp {
namespace {

std::string shaderLog(const GlFunctions& gl, GLuint shader)
{
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> text(static_cast<size_t>(length > 0 ? length : 1), '\0');
    gl.GetShaderInfoLog(shader, static_cast<GLsizei>(text.size()), nullptr, text.data());
    return text.data();
}

std::string programLog(const GlFunctions& gl, GLuint program)
{
    GLint length = 0;
    gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> text(static_cast<size_t>(length > 0 ? length : 1), '\0');
    gl.GetProgramInfoLog(program, static_cast<GLsizei>(text.size()), nullptr, text.data());
    return text.data();
}

std::string trimmed(std::string text)
{
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\r')) text.pop_back();
    return text.empty() ? "(the driver gave no info log)" : text;
}

}  // namespace

ShaderProgram::ShaderProgram(const GlFunctions& gl, std::string name, std::string_view source)
    : m_gl(&gl), m_name(std::move(name))
{
    const GLuint shader = gl.CreateShader(GL_COMPUTE_SHADER);
    if (shader == 0) throw GlError(m_name, "glCreateShader(GL_COMPUTE_SHADER) failed: " + glErrorName(gl.GetError()));
    const GLchar* text = source.data();
    const GLint length = static_cast<GLint>(source.size());
    gl.ShaderSource(shader, 1, &text, &length);
    gl.CompileShader(shader);
    GLint compiled = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    if (compiled != GL_TRUE) {
        const std::string log = trimmed(shaderLog(gl, shader));
        gl.DeleteShader(shader);
        throw GlError(m_name, "compute shader failed to compile:\n" + log);
    }
    m_id = gl.CreateProgram();
    gl.AttachShader(m_id, shader);
    gl.LinkProgram(m_id);
    gl.DetachShader(m_id, shader);
    gl.DeleteShader(shader);
    GLint linked = GL_FALSE;
    gl.GetProgramiv(m_id, GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
        const std::string log = trimmed(programLog(gl, m_id));
        gl.DeleteProgram(m_id);
        m_id = 0;
        throw GlError(m_name, "compute program failed to link:\n" + log);
    }
}

ShaderProgram::~ShaderProgram()
{
    if (m_id != 0) m_gl->DeleteProgram(m_id);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : m_gl(other.m_gl), m_name(std::move(other.m_name)), m_id(std::exchange(other.m_id, 0)),
      m_locations(std::move(other.m_locations))
{
}

void ShaderProgram::use() const { m_gl->UseProgram(m_id); }

void ShaderProgram::setUint(const char* uniform, unsigned int value) { m_gl->Uniform1ui(location(uniform), value); }

void ShaderProgram::setUint3(const char* uniform, unsigned int x, unsigned int y, unsigned int z)
{
    m_gl->Uniform3ui(location(uniform), x, y, z);
}

int ShaderProgram::location(const char* uniform)
{
    auto found = m_locations.find(uniform);
    if (found == m_locations.end()) found = m_locations.emplace(uniform, m_gl->GetUniformLocation(m_id, uniform)).first;
    // -1 means the name is misspelt or the compiler dropped the uniform; either is a programmer error.
    assert(found->second >= 0);
    return found->second;
}

}  // namespace fp
