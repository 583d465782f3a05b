#pragma once
// --screenshots DIR: a deterministic walk through the window for looking at it (scripts/screenshot.sh):
// wait for the scan, set the threshold through the spin box, wait for the print mask, save before.png; press
// Export, wait for it, save after.png (the window) and after-screen.png (the screen, with the result message);
// then quit. Exit code 0 on success, 1 when a step fails or takes longer than the time limit.
#include <QObject>
#include <QString>
#include <QTimer>

#include <optional>

namespace fp::app {

class MainWindow;

class ScreenshotTour : public QObject {
    Q_OBJECT
public:
    static constexpr int kTimeLimitMs = 300000;

    /// threshold: the value to type into the spin box; empty keeps the suggested one.
    ScreenshotTour(MainWindow* window, const QString& folder, std::optional<int> threshold);
    /// Begins once the event loop runs.
    void start();

private:
    void onLoaded();
    void whenPreviewIdle();
    void shootBefore();
    void onExported();
    void save(const QString& name, bool whole_screen);
    void fail(const QString& why);

    MainWindow* m_window;
    QString m_folder;
    std::optional<int> m_threshold;
    QTimer m_time_limit;
};

}  // namespace fp::app
