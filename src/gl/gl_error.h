#pragma once
// The error every GL failure raises: a shader that does not compile or link, a missing entry point, a context
// below 4.3, out of GPU memory, a lost context. Front ends catch it to fall back to the CPU reference.
#include <string>

#include "core/error.h"

namespace fp {

/// A GL problem; field() names the stage (a shader file, a pass, "context"), reason() says what went wrong and
/// includes the driver's info log where there is one.
class GlError : public Error {
public:
    GlError(std::string field, std::string reason) : Error("", std::move(field), std::move(reason)) {}
};

/// The name of a glGetError() code ("GL_OUT_OF_MEMORY"), or the code in hex when unknown.
std::string glErrorName(unsigned int code);

}  // namespace fp
