#include "gl/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "gl/gl_error.h"

namespace fp {
namespace {

bool hasExtension(const char* list, const char* name)
{
    if (list == nullptr) return false;
    const size_t length = std::strlen(name);
    for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + length, name))
        if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0')) return true;
    return false;
}

std::string eglErrorText()
{
    char text[32];
    std::snprintf(text, sizeof text, "EGL error 0x%04x", static_cast<unsigned>(eglGetError()));
    return text;
}

struct Candidate {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string platform;
    bool software_device = false;
    bool surfaceless = false;
};

// Mesa's surfaceless platform renders on a GPU only through a DRM render node; without one it can only offer
// a software renderer, which is found out without loading the driver (and libLLVM with it).
bool hasRenderNode()
{
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator("/dev/dri", ec))
        if (entry.path().filename().string().rfind("renderD", 0) == 0) return true;
    return false;
}

std::vector<Candidate> candidateDisplays()
{
    std::vector<Candidate> found;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr) return found;
    if (hasExtension(client, "EGL_EXT_platform_device")) {
        const auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        const auto query_string =
            reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
        EGLint count = 0;
        if (query_devices != nullptr && query_devices(0, nullptr, &count) && count > 0) {
            std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
            query_devices(count, devices.data(), &count);
            for (EGLint i = 0; i < count; ++i) {
                Candidate c;
                c.display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<size_t>(i)], nullptr);
                c.platform = "EGL device " + std::to_string(i);
                const char* device_extensions =
                    query_string != nullptr ? query_string(devices[static_cast<size_t>(i)], EGL_EXTENSIONS) : nullptr;
                c.software_device = hasExtension(device_extensions, "EGL_MESA_device_software");
                if (c.display != EGL_NO_DISPLAY) found.push_back(c);
            }
        }
    }
    if (hasExtension(client, "EGL_MESA_platform_surfaceless")) {
        Candidate c;
        c.display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        c.platform = "EGL surfaceless";
        c.surfaceless = true;
        if (c.display != EGL_NO_DISPLAY) found.push_back(c);
    }
    return found;
}

// A current core 4.3+ context on display, or EGL_NO_CONTEXT (display left initialised for the caller to end).
EGLContext makeCoreContext(EGLDisplay display, std::string& why_not)
{
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why_not = "no desktop OpenGL (" + eglErrorText() + ")";
        return EGL_NO_CONTEXT;
    }
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
        why_not = "no EGL_KHR_surfaceless_context";
        return EGL_NO_CONTEXT;
    }
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
        const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint n = 0;
        if (!eglChooseConfig(display, wanted, &config, 1, &n) || n < 1) {
            why_not = "no OpenGL config";
            return EGL_NO_CONTEXT;
        }
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
    if (context == EGL_NO_CONTEXT) {
        why_not = "no OpenGL 4.3 core context (" + eglErrorText() + ")";
        return EGL_NO_CONTEXT;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        why_not = "eglMakeCurrent failed (" + eglErrorText() + ")";
        eglDestroyContext(display, context);
        return EGL_NO_CONTEXT;
    }
    return context;
}

std::string glString(GLenum which)
{
    const auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(eglGetProcAddress("glGetString"));
    const GLubyte* text = get_string != nullptr ? get_string(which) : nullptr;
    return text != nullptr ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace

std::unique_ptr<EglContext> EglContext::create(Renderer renderer, std::string* why_not)
{
    const bool hardware_only = renderer == Renderer::HardwareOnly;
    std::string reasons;
    auto note = [&](const std::string& platform, const std::string& reason) {
        reasons += (reasons.empty() ? "" : "; ") + platform + ": " + reason;
    };
    // Hardware devices first, then the surfaceless platform (Mesa picks a GPU there when it has one), then
    // software devices.
    std::vector<Candidate> candidates = candidateDisplays();
    std::stable_partition(candidates.begin(), candidates.end(), [](const Candidate& c) { return !c.software_device; });
    for (const Candidate& c : candidates) {
        if (hardware_only && c.software_device) {
            note(c.platform, "software device");
            continue;
        }
        if (hardware_only && c.surfaceless && !hasRenderNode()) {
            note(c.platform, "no DRM render node in /dev/dri, so software only");
            continue;
        }
        EGLint major = 0;
        EGLint minor = 0;
        if (!eglInitialize(c.display, &major, &minor)) {
            note(c.platform, "eglInitialize failed (" + eglErrorText() + ")");
            continue;
        }
        std::string reason;
        EGLContext context = makeCoreContext(c.display, reason);
        if (context == EGL_NO_CONTEXT) {
            note(c.platform, reason);
            eglTerminate(c.display);
            continue;
        }
        const std::string name = glString(GL_RENDERER);
        if (hardware_only && isSoftwareRenderer(name)) {
            note(c.platform, "software renderer " + name);
            eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroyContext(c.display, context);
            eglTerminate(c.display);
            continue;
        }
        std::unique_ptr<EglContext> result(new EglContext());
        result->m_display = c.display;
        result->m_context = context;
        result->m_renderer = name;
        result->m_description = name + ", OpenGL " + glString(GL_VERSION) + " via " + c.platform;
        return result;
    }
    if (why_not != nullptr)
        *why_not = reasons.empty() ? std::string(hardware_only ? "EGL lists no hardware device" : "EGL lists no device")
                                   : reasons;
    return nullptr;
}

EglContext::~EglContext()
{
    if (eglGetCurrentContext() == m_context) eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m_display, m_context);
    eglTerminate(m_display);
    eglReleaseThread();
}

void EglContext::makeCurrent()
{
    if (eglGetCurrentContext() == m_context) return;
    if (!eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_context))
        throw GlError("context", "eglMakeCurrent failed (" + eglErrorText() + ")");
}

GlLoader EglContext::loader()
{
    return [](const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); };
}

}  // namespace fp
