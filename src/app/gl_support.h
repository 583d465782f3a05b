#pragma once
// The OpenGL the application asks for (4.3 core: compute shaders for the GPU extractor) and the check that
// the machine provides it, made once at start-up before any window exists.
#include <QString>
#include <QSurfaceFormat>

namespace fp::app {

inline constexpr int kGlMajor = 4;
inline constexpr int kGlMinor = 3;

/// The default surface format: OpenGL 4.3 core profile, 24-bit depth, no multisampling.
QSurfaceFormat requestedSurfaceFormat();

/// Creates a throw-away context with the default format. Empty when it is 4.3 core or newer, else a
/// user-facing explanation naming what the machine offers. Precondition: a QGuiApplication exists.
QString checkOpenGlSupport();

}  // namespace fp::app
