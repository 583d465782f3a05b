#include "app_test_support.h"

#include <QDir>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <map>

#include "app/main_window.h"
#include "app/print_mask_preview.h"
#include "app/slice_geometry.h"
#include "app/slice_view.h"
#include "core/io/metaimage_writer.h"
#include "phantom/fetal_phantom.h"

namespace fp::app::test {

std::map<std::string, TestFactory>& registry();

int registerAppTest(const char* name, TestFactory factory)
{
    registry()[name] = std::move(factory);
    return 0;
}

void RecordingDialogs::showError(QWidget*, const QString& title, const QString& text)
{
    m_shared->errors << title + QStringLiteral(": ") + text;
}

void RecordingDialogs::showResult(QWidget*, const QString& title, const QString& text)
{
    m_shared->results << title + QStringLiteral(": ") + text;
}

QString RecordingDialogs::askSaveAs(QWidget*, const QString& reason, const QString&)
{
    m_shared->save_as_reasons << reason;
    return m_shared->save_as_answer;
}

QString samplePath() { return QStringLiteral(FETALPRINT_SOURCE_DIR "/data/sample-fetus.mha"); }

QString writeSmallPhantom(const QString& folder, const QString& name, int size)
{
    fp::PhantomOptions options;
    options.size = size;
    options.seed = 4;
    const fp::Phantom phantom = fp::makeFetalPhantom(options);
    const QString path = QDir(folder).filePath(name);
    fp::writeMetaImage(path.toStdString(), phantom.volume, true);
    return path;
}

TestWindow::TestWindow()
    : window(std::make_unique<MainWindow>()), dialogs(std::make_shared<RecordingDialogs::Shared>())
{
    window->setDialogs(std::make_unique<RecordingDialogs>(dialogs));
    window->resize(1200, 800);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) qWarning("test window was not exposed");
}

TestWindow::~TestWindow() = default;

bool openAndWait(MainWindow& window, const QString& path, int timeout_ms)
{
    QSignalSpy loaded(&window, &MainWindow::volumeLoaded);
    QSignalSpy failed(&window, &MainWindow::loadFailed);
    window.openFile(path);
    QElapsedTimer clock;
    clock.start();
    while (loaded.isEmpty() && failed.isEmpty() && clock.elapsed() < timeout_ms) QTest::qWait(20);
    return !loaded.isEmpty();
}

bool waitForPrintMask(MainWindow& window, int timeout_ms)
{
    QElapsedTimer clock;
    clock.start();
    while ((!window.document()->printMask() || window.printMaskPreview()->busy()) && clock.elapsed() < timeout_ms)
        QTest::qWait(20);
    return window.document()->printMask() != nullptr;
}

QColor pixelAt(const QImage& frame, const SliceView& view, const Voxel& voxel)
{
    const QPointF p = view.sliceGeometry().widgetPosOf(voxel) * view.devicePixelRatioF();
    return frame.pixelColor(static_cast<int>(p.x()), static_cast<int>(p.y()));
}

bool looksBlue(const QColor& c) { return c.blue() > c.red() + 60 && c.blue() > c.green() + 30; }

bool looksAmber(const QColor& c)
{
    return c.red() > c.blue() + 60 && c.green() > c.blue() + 20 && c.green() > 0.45 * c.red();
}

std::optional<Voxel> findVoxelOnSlice(const MainWindow& window, SliceAxis axis, int radius,
                                      const std::function<bool(const Voxel&)>& pred)
{
    const ScanDocument& doc = *window.document();
    const SliceAxes axes = sliceAxes(axis);
    const Voxel cursor = doc.cursor();
    const auto& dims = doc.volume()->dims;
    for (int v = radius; v < dims[axes.v] - radius; ++v) {
        for (int u = radius; u < dims[axes.u] - radius; ++u) {
            if (std::abs(u - cursor[axes.u]) < radius + 12 || std::abs(v - cursor[axes.v]) < radius + 12) continue;
            bool all = true;
            for (int dv = -radius; dv <= radius && all; ++dv) {
                for (int du = -radius; du <= radius && all; ++du) {
                    Voxel voxel = cursor;
                    voxel[axes.u] = u + du;
                    voxel[axes.v] = v + dv;
                    all = pred(voxel);
                }
            }
            if (all) {
                Voxel voxel = cursor;
                voxel[axes.u] = u;
                voxel[axes.v] = v;
                return voxel;
            }
        }
    }
    return std::nullopt;
}

}  // namespace fp::app::test
