// fetalprint: the desktop application. Asks for OpenGL 4.3 core before any window exists and says clearly when
// the machine cannot provide it; then opens the main window, with the scan named on the command line if any.
#include <QApplication>
#include <QCommandLineParser>
#include <QLocale>
#include <QMessageBox>
#include <QSurfaceFormat>

#include <cstdio>
#include <cstring>
#include <optional>

#include "app/gl_support.h"
#include "app/main_window.h"
#include "app/screenshot_tour.h"
#include "app/translations.h"

int main(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {  // answered before any window system is needed (installed, headless, ssh)
        if (std::strcmp(argv[i], "--version") == 0 || std::strcmp(argv[i], "-v") == 0) {
            std::printf("FetalPrint %s\n", FETALPRINT_VERSION);
            return 0;
        }
    }
    QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);  // one share group: the volume uploads once
    QSurfaceFormat::setDefaultFormat(fp::app::requestedSurfaceFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("FetalPrint"));
    QApplication::setApplicationName(QStringLiteral("FetalPrint"));
    QApplication::setApplicationVersion(QStringLiteral(FETALPRINT_VERSION));
    fp::app::installTranslations(QLocale());

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Turns a fetal 3D ultrasound volume into a printable STL."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("scan"), QStringLiteral("The volume file to open."), QStringLiteral("[scan]"));
    const QCommandLineOption screenshots(QStringLiteral("screenshots"),
                                         QStringLiteral("Save screenshots before and after an export into <dir>, then quit."),
                                         QStringLiteral("dir"));
    const QCommandLineOption threshold(QStringLiteral("threshold"),
                                       QStringLiteral("With --screenshots: the threshold to set (0-255)."),
                                       QStringLiteral("value"));
    parser.addOption(screenshots);
    parser.addOption(threshold);
    parser.process(app);

    const QString gl_problem = fp::app::checkOpenGlSupport();
    if (!gl_problem.isEmpty()) {
        std::fprintf(stderr, "fetalprint: %s\n", qPrintable(gl_problem));
        if (!parser.isSet(screenshots)) QMessageBox::critical(nullptr, QStringLiteral("FetalPrint cannot start"), gl_problem);
        return 1;
    }

    fp::app::MainWindow window;
    window.show();
    const QStringList scans = parser.positionalArguments();
    if (!scans.isEmpty()) window.openFile(scans.front());
    if (parser.isSet(screenshots)) {
        std::optional<int> value;
        if (parser.isSet(threshold)) value = parser.value(threshold).toInt();
        auto* tour = new fp::app::ScreenshotTour(&window, parser.value(screenshots), value);
        tour->start();
    }
    return app.exec();
}
