#include "app/screenshot_tour.h"

#include <QApplication>
#include <QDir>
#include <QGuiApplication>
#include <QPixmap>
#include <QScreen>
#include <QSpinBox>

#include <cstdio>

#include "app/main_window.h"
#include "app/print_mask_preview.h"

namespace fp::app {
namespace {

constexpr int kSettleAfterMs = 400;  // lets the views repaint before a grab

}  // namespace

ScreenshotTour::ScreenshotTour(MainWindow* window, const QString& folder, std::optional<int> threshold)
    : QObject(window), m_window(window), m_folder(folder), m_threshold(threshold)
{
    m_time_limit.setSingleShot(true);
    m_time_limit.setInterval(kTimeLimitMs);
    connect(&m_time_limit, &QTimer::timeout, this, [this] { fail(QStringLiteral("time limit reached")); });
}

void ScreenshotTour::start()
{
    QDir().mkpath(m_folder);
    m_time_limit.start();
    connect(m_window, &MainWindow::loadFailed, this, [this](const QString&, const QString& message) {
        fail(QStringLiteral("could not open the scan: ") + message);
    });
    if (m_window->document()->hasVolume() && !m_window->loading())
        QTimer::singleShot(0, this, &ScreenshotTour::onLoaded);
    else
        connect(m_window, &MainWindow::volumeLoaded, this, &ScreenshotTour::onLoaded, Qt::SingleShotConnection);
}

void ScreenshotTour::onLoaded()
{
    if (m_threshold) {
        auto* spin = m_window->findChild<QSpinBox*>(QStringLiteral("thresholdSpin"));
        spin->setValue(*m_threshold);
    }
    QTimer::singleShot(PrintMaskPreview::kSettleMs + 50, this, &ScreenshotTour::whenPreviewIdle);
}

void ScreenshotTour::whenPreviewIdle()
{
    if (m_window->printMaskPreview()->busy()) {
        connect(m_window->printMaskPreview(), &PrintMaskPreview::idle, this, &ScreenshotTour::whenPreviewIdle,
                Qt::SingleShotConnection);
        return;
    }
    QTimer::singleShot(kSettleAfterMs, this, &ScreenshotTour::shootBefore);
}

void ScreenshotTour::shootBefore()
{
    save(QStringLiteral("before.png"), false);
    connect(m_window, &MainWindow::exportFinished, this, [this] {
        QTimer::singleShot(kSettleAfterMs * 2, this, &ScreenshotTour::onExported);
    });
    connect(m_window, &MainWindow::exportFailed, this, [this](const QString& message) {
        fail(QStringLiteral("export failed: ") + message);
    });
    m_window->startExport();
    QTimer::singleShot(200, this, [this] { save(QStringLiteral("during.png"), false); });
}

void ScreenshotTour::onExported()
{
    save(QStringLiteral("after-screen.png"), true);
    for (QWidget* top : QApplication::topLevelWidgets())  // the result message, so the window grab is unobstructed
        if (top != m_window && top->isVisible() && top->objectName() == QLatin1String("exportResultBox")) top->close();
    QTimer::singleShot(kSettleAfterMs, this, [this] {
        save(QStringLiteral("after.png"), false);
        std::fprintf(stderr, "screenshots: saved in %s\n", qPrintable(QDir::toNativeSeparators(m_folder)));
        QApplication::exit(0);
    });
}

void ScreenshotTour::save(const QString& name, bool whole_screen)
{
    const QPixmap pixmap = whole_screen ? m_window->screen()->grabWindow(0) : m_window->grab();
    const QString path = QDir(m_folder).filePath(name);
    if (!pixmap.save(path)) fail(QStringLiteral("could not save ") + path);
}

void ScreenshotTour::fail(const QString& why)
{
    std::fprintf(stderr, "screenshots: %s\n", qPrintable(why));
    QApplication::exit(1);
}

}  // namespace fp::app
