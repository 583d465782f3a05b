#include "gl/osmesa_context.h"

#include <GL/osmesa.h>

#include "gl/gl_error.h"

namespace fp {
namespace {

constexpr int kBufferSide = 4;  // compute work needs no framebuffer, but OSMesaMakeCurrent wants one

OSMesaContext createCore(int major, int minor)
{
    const int attributes[] = {OSMESA_FORMAT,        OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                              OSMESA_PROFILE,       OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, major, OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
    return OSMesaCreateContextAttribs(attributes, nullptr);
}

}  // namespace

OsMesaContext::OsMesaContext() : m_buffer(kBufferSide * kBufferSide * 4)
{
    m_context = createCore(4, 5);
    if (m_context == nullptr) m_context = createCore(4, 3);
    if (m_context == nullptr)
        throw GlError("context", "OSMesa cannot create an OpenGL 4.3 core-profile context (OSMesaCreateContextAttribs failed)");
    try {
        makeCurrent();
    } catch (...) {
        OSMesaDestroyContext(m_context);
        throw;
    }
}

OsMesaContext::~OsMesaContext()
{
    if (OSMesaGetCurrentContext() == m_context) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(m_context);
}

void OsMesaContext::makeCurrent()
{
    if (!OSMesaMakeCurrent(m_context, m_buffer.data(), GL_UNSIGNED_BYTE, kBufferSide, kBufferSide))
        throw GlError("context", "OSMesaMakeCurrent failed");
}

GlLoader OsMesaContext::loader()
{
    return [](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); };
}

std::string OsMesaContext::description() const
{
    const auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(OSMesaGetProcAddress("glGetString"));
    if (get_string == nullptr) return "OSMesa";
    auto text = [&](GLenum which) {
        const GLubyte* s = get_string(which);
        return std::string(s != nullptr ? reinterpret_cast<const char*>(s) : "?");
    };
    return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

}  // namespace fp
