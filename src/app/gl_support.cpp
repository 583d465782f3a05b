#include "app/gl_support.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>

namespace fp::app {

QSurfaceFormat requestedSurfaceFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(kGlMajor, kGlMinor);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    return format;
}

QString checkOpenGlSupport()
{
    QOpenGLContext context;
    context.setFormat(QSurfaceFormat::defaultFormat());
    const QString needed = QObject::tr("FetalPrint needs OpenGL %1.%2 (core profile) to show the scan.")
                               .arg(kGlMajor)
                               .arg(kGlMinor);
    if (!context.create())
        return needed + QObject::tr("\n\nThis computer could not create an OpenGL context at all. Update the "
                                    "graphics driver, or run the command-line tool fetalprint-cli instead.");
    const QSurfaceFormat got = context.format();
    QString renderer = QObject::tr("unknown");
    QOffscreenSurface surface;
    surface.setFormat(got);
    surface.create();
    if (context.makeCurrent(&surface)) {
        renderer = QString::fromLatin1(reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER)));
        context.doneCurrent();
    }
    const bool new_enough = got.version() >= qMakePair(kGlMajor, kGlMinor);
    const bool core = got.profile() == QSurfaceFormat::CoreProfile;
    if (new_enough && core) return {};
    return needed + QObject::tr("\n\nThis computer offers OpenGL %1.%2%3 (%4). Update the graphics driver, or run "
                                "the command-line tool fetalprint-cli instead.")
                        .arg(got.majorVersion())
                        .arg(got.minorVersion())
                        .arg(core ? QObject::tr(" core") : QString())
                        .arg(renderer);
}

}  // namespace fp::app
