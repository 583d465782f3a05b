#include "gl/gl_functions.h"

#include <algorithm>
#include <cctype>

#include "gl/gl_error.h"

namespace fp {

GlFunctions GlFunctions::load(const GlLoader& loader)
{
    GlFunctions gl;
    std::string missing;
#define FP_GL_LOAD(type, member, name)                              \
    gl.member = reinterpret_cast<type>(loader(#name));              \
    if (gl.member == nullptr) missing += (missing.empty() ? "" : ", ") + std::string(#name);
    FP_GL_FUNCTION_LIST(FP_GL_LOAD)
#undef FP_GL_LOAD
    if (!missing.empty()) throw GlError("context", "the GL driver lacks " + missing);
    GLint major = 0;
    GLint minor = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major < 4 || (major == 4 && minor < 3))
        throw GlError("context", "compute shaders need OpenGL 4.3 or later; the context is " + std::to_string(major) +
                                     "." + std::to_string(minor) + " (" + gl.version() + ", " + gl.renderer() + ")");
    return gl;
}

std::string GlFunctions::renderer() const
{
    const GLubyte* text = GetString(GL_RENDERER);
    return text != nullptr ? reinterpret_cast<const char*>(text) : "";
}

std::string GlFunctions::version() const
{
    const GLubyte* text = GetString(GL_VERSION);
    return text != nullptr ? reinterpret_cast<const char*>(text) : "";
}

bool isSoftwareRenderer(const std::string& renderer)
{
    std::string lower(renderer);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "software rasterizer", "lavapipe", "swiftshader"})
        if (lower.find(name) != std::string::npos) return true;
    return false;
}

}  // namespace fp
