#include "gl/gl_error.h"

#include <GL/glcorearb.h>

#include <cstdio>

namespace fp {

std::string glErrorName(unsigned int code)
{
    switch (code) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY (out of GPU memory)";
    case GL_CONTEXT_LOST: return "GL_CONTEXT_LOST (the GL context was lost)";
    default: break;
    }
    char text[32];
    std::snprintf(text, sizeof text, "GL error 0x%04x", code);
    return text;
}

}  // namespace fp
