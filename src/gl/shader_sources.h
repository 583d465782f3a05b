#pragma once
// The compute shaders of shaders/, embedded at build time (src/gl/embed_shaders.cmake) with their includes
// expanded, so the app, the command line and the tests run one source.
#include <string_view>

namespace fp {

/// The source of shaders/<name> ("classify_rows.comp"), includes expanded.
/// Precondition: name is one of the embedded shaders (listed in src/gl/CMakeLists.txt).
std::string_view embeddedShader(std::string_view name);

}  // namespace fp
