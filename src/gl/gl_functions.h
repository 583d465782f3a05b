#pragma once
// The GL 4.3 core entry points the compute-shader extractor uses, filled from an injected loader
// (OSMesaGetProcAddress, eglGetProcAddress, QOpenGLContext::getProcAddress). This library never creates a
// context and never links libGL: the caller owns the context and makes it current before calling in.
#include <GL/glcorearb.h>

#include <functional>
#include <string>

namespace fp {

/// Resolves a GL entry point by name ("glDispatchCompute"); returns null when the driver lacks it.
using GlLoader = std::function<void*(const char* name)>;

// One line per entry point: its type, the member name, the GL name. Used to declare and to load.
#define FP_GL_FUNCTION_LIST(X)                                           \
    X(PFNGLGETERRORPROC, GetError, glGetError)                           \
    X(PFNGLGETSTRINGPROC, GetString, glGetString)                        \
    X(PFNGLGETINTEGERVPROC, GetIntegerv, glGetIntegerv)                  \
    X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v, glGetIntegeri_v)            \
    X(PFNGLGETINTEGER64VPROC, GetInteger64v, glGetInteger64v)            \
    X(PFNGLFINISHPROC, Finish, glFinish)                                 \
    X(PFNGLCREATESHADERPROC, CreateShader, glCreateShader)               \
    X(PFNGLSHADERSOURCEPROC, ShaderSource, glShaderSource)               \
    X(PFNGLCOMPILESHADERPROC, CompileShader, glCompileShader)            \
    X(PFNGLGETSHADERIVPROC, GetShaderiv, glGetShaderiv)                  \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog, glGetShaderInfoLog)   \
    X(PFNGLDELETESHADERPROC, DeleteShader, glDeleteShader)               \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram, glCreateProgram)            \
    X(PFNGLATTACHSHADERPROC, AttachShader, glAttachShader)               \
    X(PFNGLDETACHSHADERPROC, DetachShader, glDetachShader)               \
    X(PFNGLLINKPROGRAMPROC, LinkProgram, glLinkProgram)                  \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv, glGetProgramiv)               \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog, glGetProgramInfoLog) \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram, glDeleteProgram)            \
    X(PFNGLUSEPROGRAMPROC, UseProgram, glUseProgram)                     \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation, glGetUniformLocation) \
    X(PFNGLUNIFORM1UIPROC, Uniform1ui, glUniform1ui)                     \
    X(PFNGLUNIFORM3UIPROC, Uniform3ui, glUniform3ui)                     \
    X(PFNGLGENBUFFERSPROC, GenBuffers, glGenBuffers)                     \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers, glDeleteBuffers)            \
    X(PFNGLBINDBUFFERPROC, BindBuffer, glBindBuffer)                     \
    X(PFNGLBUFFERDATAPROC, BufferData, glBufferData)                     \
    X(PFNGLBUFFERSUBDATAPROC, BufferSubData, glBufferSubData)            \
    X(PFNGLGETBUFFERSUBDATAPROC, GetBufferSubData, glGetBufferSubData)   \
    X(PFNGLBINDBUFFERBASEPROC, BindBufferBase, glBindBufferBase)         \
    X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute, glDispatchCompute)      \
    X(PFNGLMEMORYBARRIERPROC, MemoryBarrier, glMemoryBarrier)            \
    X(PFNGLPUSHDEBUGGROUPPROC, PushDebugGroup, glPushDebugGroup)         \
    X(PFNGLPOPDEBUGGROUPPROC, PopDebugGroup, glPopDebugGroup)

/// The function table. Members are named after the GL function without its "gl" prefix: gl.DispatchCompute(...).
struct GlFunctions {
#define FP_GL_DECLARE(type, member, name) type member = nullptr;
    FP_GL_FUNCTION_LIST(FP_GL_DECLARE)
#undef FP_GL_DECLARE

    /// Resolves every entry point through loader and checks that the current context is GL 4.3 or later.
    /// Precondition: a context is current on this thread. Throws GlError naming the missing entry points, or
    /// the version found when it is below 4.3.
    static GlFunctions load(const GlLoader& loader);

    /// GL_RENDERER of the current context ("llvmpipe (LLVM 15.0.6, 256 bits)", "NVIDIA H100 PCIe/PCIe/SSE2").
    std::string renderer() const;
    /// GL_VERSION of the current context.
    std::string version() const;
};

/// True when the renderer string names a software rasteriser (llvmpipe, softpipe, swrast, lavapipe).
bool isSoftwareRenderer(const std::string& renderer);

}  // namespace fp
