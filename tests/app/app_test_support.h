#pragma once
// Shared by the app tests: the test registry (one QTest class per file, one ctest per class), dialogs that
// answer without a modal loop, scan files on disk, opening a scan the way the user does, and pixel checks.
#include <QColor>
#include <QImage>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <optional>

#include "app/scan_document.h"
#include "app/user_dialogs.h"

class QWidget;

namespace fp::app {
class MainWindow;
class SliceView;
}

namespace fp::app::test {

using TestFactory = std::function<std::unique_ptr<QObject>()>;
/// Adds a QTest class to the executable; FP_APP_TEST does this at static-initialisation time.
int registerAppTest(const char* name, TestFactory factory);

#define FP_APP_TEST(Class) \
    static const int fp_app_test_registered_##Class = \
        fp::app::test::registerAppTest(#Class, [] { return std::make_unique<Class>(); })

/// Records every message (as "title: text", the details after a blank line) and answers Save As with
/// save_as_answer, confirmations with confirm_answer and folder questions with folder_answer.
class RecordingDialogs : public UserDialogs {
public:
    struct Shared {
        QStringList errors;
        QStringList results;
        QStringList error_texts;  ///< the one-line text alone, without title and details
        QStringList result_texts;
        QStringList save_as_reasons;
        QString save_as_answer;
        QStringList confirmations;
        bool confirm_answer = false;
        QString folder_answer;
        QString open_answer;
    };
    explicit RecordingDialogs(std::shared_ptr<Shared> shared) : m_shared(std::move(shared)) {}
    void showError(QWidget*, const QString& title, const QString& text, const QString& details) override;
    void showResult(QWidget*, const QString& title, const QString& text, const QString& details) override;
    QString askSaveAs(QWidget*, const QString& reason, const QString& suggested_path) override;
    bool confirm(QWidget*, const QString& title, const QString& text, const QString& go_ahead) override;
    QString askFolder(QWidget*, const QString& title, const QString& start) override;
    QString askOpenFile(QWidget*, const QString&, const QString&, const QString&) override { return m_shared->open_answer; }

private:
    std::shared_ptr<Shared> m_shared;
};

/// What is wrong with window's layout: visible siblings that overlap, widgets squeezed below their minimum or cut
/// by their parent (a scroll area's content may only be taller), labels whose text does not fit (font metrics).
QStringList layoutProblems(const QWidget& window);

/// The bundled sample, data/sample-fetus.mha (128³).
QString samplePath();
/// Writes a small phantom scan (size³ voxels, default 40) as a .mha in folder and returns its path.
QString writeSmallPhantom(const QString& folder, const QString& name = QStringLiteral("phantom.mha"), int size = 40);

/// A main window with recording dialogs, shown and exposed, 1200×800.
/// A shown MainWindow (1200×800) with recording dialogs and the automatic print check off.
struct TestWindow {
    TestWindow();
    ~TestWindow();
    std::unique_ptr<MainWindow> window;
    std::shared_ptr<RecordingDialogs::Shared> dialogs;
};

/// Opens path through MainWindow::openFile (as File → Open does) and waits for it. False on failure or timeout.
bool openAndWait(MainWindow& window, const QString& path, int timeout_ms = 30000);
/// Waits until the print-mask preview has installed a mask in the document.
bool waitForPrintMask(MainWindow& window, int timeout_ms = 30000);
/// With $FETALPRINT_TEST_SCREENSHOTS set: the window at 1024×700 with focus scrolled into view, saved there as
/// name.png (taken from the screen: the slice views' painted overlays are not in QWidget::grab()). Else nothing.
void shootWindow(MainWindow& window, const QString& name, QWidget* focus);

/// The view's framebuffer (device pixels) and the colour drawn at a voxel's centre.
QColor pixelAt(const QImage& frame, const SliceView& view, const Voxel& voxel);
bool looksBlue(const QColor& c);
bool looksAmber(const QColor& c);

/// On the slice through the document's cursor, a voxel whose (2r+1)² in-plane neighbourhood all satisfies pred
/// and that keeps clear of the crosshair lines; empty when there is none.
std::optional<Voxel> findVoxelOnSlice(const MainWindow& window, SliceAxis axis, int radius,
                                      const std::function<bool(const Voxel&)>& pred);

}  // namespace fp::app::test
