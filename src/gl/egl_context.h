#pragma once
// A headless OpenGL 4.3+ core-profile context through EGL, without a window system: one per EGL device
// (EGL_EXT_platform_device, how NVIDIA drivers run headless), else Mesa's surfaceless platform. Lives in its
// own library (fetalprint_egl, links libEGL); fetalprint_gl never links a GL implementation.
#include <memory>
#include <string>

#include "gl/gl_functions.h"

namespace fp {

class EglContext {
public:
    enum class Renderer {
        HardwareOnly,  ///< skip software devices and renderers (llvmpipe, softpipe)
        Any,           ///< hardware first, then software
    };

    /// Creates a core-profile GL 4.3+ context on the first EGL device that gives one and makes it current with
    /// no surface. Returns null when there is none and says why in *why_not (one line). Never throws.
    static std::unique_ptr<EglContext> create(Renderer renderer, std::string* why_not = nullptr);
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    /// Makes this context current on the calling thread. Throws GlError if EGL refuses.
    void makeCurrent();
    /// eglGetProcAddress, as the loader for GlFunctions::load().
    static GlLoader loader();
    /// GL_RENDERER and GL_VERSION, plus the EGL platform used.
    const std::string& description() const { return m_description; }
    /// GL_RENDERER alone.
    const std::string& renderer() const { return m_renderer; }

private:
    EglContext() = default;

    void* m_display = nullptr;
    void* m_context = nullptr;
    std::string m_renderer;
    std::string m_description;
};

}  // namespace fp
