#pragma once
// A compute-shader program owned by RAII, with uniforms set by name.
#include <string>
#include <string_view>
#include <unordered_map>

#include "gl/gl_functions.h"

namespace fp {

class ShaderProgram {
public:
    /// Compiles and links one compute shader. name (e.g. "classify_rows.comp") appears in errors.
    /// Precondition: gl's context is current and outlives this program.
    /// Throws GlError(name, reason + the driver's info log) when compiling or linking fails.
    ShaderProgram(const GlFunctions& gl, std::string name, std::string_view source);
    ~ShaderProgram();
    ShaderProgram(ShaderProgram&& other) noexcept;
    ShaderProgram& operator=(ShaderProgram&&) = delete;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    /// Makes this the current program (glUseProgram).
    void use() const;
    /// Sets a uint uniform of the current program. Precondition: use() was called; the uniform exists.
    void setUint(const char* uniform, unsigned int value);
    /// Sets a uvec3 uniform of the current program. Precondition: use() was called; the uniform exists.
    void setUint3(const char* uniform, unsigned int x, unsigned int y, unsigned int z);

    unsigned int id() const { return m_id; }
    const std::string& name() const { return m_name; }

private:
    int location(const char* uniform);

    const GlFunctions* m_gl = nullptr;
    std::string m_name;
    unsigned int m_id = 0;
    std::unordered_map<std::string, int> m_locations;
};

}  // namespace fp
