#include "gl/osmesa_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <string>

#include "gl/gl_error.h"

namespace fp {
namespace {

constexpr int kBufferSide = 4;  // compute work needs no framebuffer, but OSMesaMakeCurrent wants one

// libOSMesa is opened on first use, not linked: it pulls in libLLVM, whose half a million relocations cost a
// process about 0.1 s and 60 MB at start-up even when it never makes a context (the command line on the CPU).
// Opened once, never closed (Mesa does not support being unloaded).
struct OsMesaLibrary {
    decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
    decltype(&OSMesaDestroyContext) destroy_context = nullptr;
    decltype(&OSMesaMakeCurrent) make_current = nullptr;
    decltype(&OSMesaGetCurrentContext) get_current_context = nullptr;
    decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
    std::string error;  ///< why it could not be loaded; empty when every entry point was found
};

template <typename Function>
bool resolve(void* handle, const char* name, Function& function, std::string& error)
{
    function = reinterpret_cast<Function>(::dlsym(handle, name));
    if (function == nullptr && error.empty()) error = std::string("libOSMesa has no ") + name;
    return function != nullptr;
}

const OsMesaLibrary& osmesa()
{
    static const OsMesaLibrary library = [] {
        OsMesaLibrary l;
        void* handle = nullptr;
        for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
            if ((handle = ::dlopen(name, RTLD_NOW | RTLD_LOCAL)) != nullptr) break;
        if (handle == nullptr) {
            const char* why = ::dlerror();
            l.error = std::string("cannot load libOSMesa.so.8 (") + (why != nullptr ? why : "not found") +
                      "; install libosmesa6)";
            return l;
        }
        resolve(handle, "OSMesaCreateContextAttribs", l.create_context_attribs, l.error);
        resolve(handle, "OSMesaDestroyContext", l.destroy_context, l.error);
        resolve(handle, "OSMesaMakeCurrent", l.make_current, l.error);
        resolve(handle, "OSMesaGetCurrentContext", l.get_current_context, l.error);
        resolve(handle, "OSMesaGetProcAddress", l.get_proc_address, l.error);
        return l;
    }();
    return library;
}

OSMesaContext createCore(int major, int minor)
{
    const int attributes[] = {OSMESA_FORMAT,        OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                              OSMESA_PROFILE,       OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, major, OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
    return osmesa().create_context_attribs(attributes, nullptr);
}

}  // namespace

OsMesaContext::OsMesaContext() : m_buffer(kBufferSide * kBufferSide * 4)
{
    if (!osmesa().error.empty()) throw GlError("context", osmesa().error);
    m_context = createCore(4, 5);
    if (m_context == nullptr) m_context = createCore(4, 3);
    if (m_context == nullptr)
        throw GlError("context", "OSMesa cannot create an OpenGL 4.3 core-profile context (OSMesaCreateContextAttribs failed)");
    try {
        makeCurrent();
    } catch (...) {
        osmesa().destroy_context(m_context);
        throw;
    }
}

OsMesaContext::~OsMesaContext()
{
    if (osmesa().get_current_context() == m_context) osmesa().make_current(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    osmesa().destroy_context(m_context);
}

void OsMesaContext::makeCurrent()
{
    if (!osmesa().make_current(m_context, m_buffer.data(), GL_UNSIGNED_BYTE, kBufferSide, kBufferSide))
        throw GlError("context", "OSMesaMakeCurrent failed");
}

GlLoader OsMesaContext::loader()
{
    return [](const char* name) {
        const OsMesaLibrary& l = osmesa();
        return l.get_proc_address != nullptr ? reinterpret_cast<void*>(l.get_proc_address(name)) : nullptr;
    };
}

std::string OsMesaContext::description() const
{
    const auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(osmesa().get_proc_address("glGetString"));
    if (get_string == nullptr) return "OSMesa";
    auto text = [&](GLenum which) {
        const GLubyte* s = get_string(which);
        return std::string(s != nullptr ? reinterpret_cast<const char*>(s) : "?");
    };
    return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

}  // namespace fp
