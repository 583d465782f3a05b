// The app tests' main: one QApplication configured as fetalprint's main() does (shared GL contexts, GL 4.3
// core), settings in a scratch folder, then every registered QTest class, or only the one named first:
//   fetalprint_app_tests [ClassName [QTest options]]
#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>

#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "app/gl_support.h"
#include "app_test_support.h"

namespace fp::app::test {

std::map<std::string, TestFactory>& registry()
{
    static std::map<std::string, TestFactory> tests;
    return tests;
}

}  // namespace fp::app::test

int main(int argc, char** argv)
{
    QTemporaryDir config;
    qputenv("XDG_CONFIG_HOME", config.path().toLocal8Bit());  // never the user's own settings
    QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QSurfaceFormat::setDefaultFormat(fp::app::requestedSurfaceFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("FetalPrintTests"));
    QApplication::setApplicationName(QStringLiteral("FetalPrintTests"));
    QApplication::setApplicationVersion(QStringLiteral(FETALPRINT_VERSION_FOR_TESTS));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, config.path());

    const QString gl_problem = fp::app::checkOpenGlSupport();
    if (!gl_problem.isEmpty()) {
        std::fprintf(stderr, "app tests need OpenGL 4.3 core (run under xvfb-run -a): %s\n", qPrintable(gl_problem));
        return 1;
    }

    auto& tests = fp::app::test::registry();
    std::vector<char*> args(argv, argv + argc);
    std::vector<std::string> selected;
    if (argc > 1 && tests.count(argv[1])) {
        selected.push_back(argv[1]);
        args.erase(args.begin() + 1);
    } else {
        for (const auto& [name, factory] : tests) selected.push_back(name);
    }
    int failures = 0;
    for (const std::string& name : selected) {
        const std::unique_ptr<QObject> test = tests[name]();
        failures += QTest::qExec(test.get(), static_cast<int>(args.size()), args.data());
    }
    return failures == 0 ? 0 : 1;
}
