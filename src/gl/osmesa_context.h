#pragma once
// A headless OpenGL core-profile context from Mesa's OSMesa (llvmpipe on the CPU), for the tests and the
// command line on machines without a GPU. Lives in its own library (fetalprint_osmesa) so fetalprint_gl itself
// never links a GL implementation. libOSMesa is opened (dlopen) when the first context is made, not linked, so a
// binary that never makes one does not pay for loading it and libLLVM; never use it in a process that uses libGL.
#include <string>
#include <vector>

#include "gl/gl_functions.h"

struct osmesa_context;

namespace fp {

class OsMesaContext {
public:
    /// Creates an OSMesa core-profile context of GL 4.5, else 4.3, and makes it current on a small RGBA buffer.
    /// Throws GlError when libOSMesa cannot be loaded or cannot make a 4.3+ core context (too old a Mesa).
    OsMesaContext();
    ~OsMesaContext();
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    /// Makes this context current on the calling thread. Throws GlError if OSMesa refuses.
    void makeCurrent();
    /// OSMesaGetProcAddress, as the loader for GlFunctions::load().
    static GlLoader loader();
    /// GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6".
    std::string description() const;

private:
    osmesa_context* m_context = nullptr;
    std::vector<unsigned char> m_buffer;
};

}  // namespace fp
