#include "app_test_support.h"

#include <QAbstractScrollArea>
#include <QDir>
#include <QElapsedTimer>
#include <QFontMetrics>
#include <QLabel>
#include <QLayout>
#include <QScreen>
#include <QScrollArea>
#include <QSignalSpy>
#include <QTest>
#include <QTextDocument>

#include <cmath>
#include <map>

#include "app/automatic_print_check.h"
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

namespace {

QString recorded(const QString& title, const QString& text, const QString& details)
{
    return title + QStringLiteral(": ") + text + (details.isEmpty() ? QString() : QStringLiteral("\n\n") + details);
}

}  // namespace

void RecordingDialogs::showError(QWidget*, const QString& title, const QString& text, const QString& details)
{
    m_shared->errors << recorded(title, text, details);
    m_shared->error_texts << text;
}

void RecordingDialogs::showResult(QWidget*, const QString& title, const QString& text, const QString& details)
{
    m_shared->results << recorded(title, text, details);
    m_shared->result_texts << text;
}

bool RecordingDialogs::confirm(QWidget*, const QString& title, const QString& text, const QString&)
{
    m_shared->confirmations << title + QStringLiteral(": ") + text;
    return m_shared->confirm_answer;
}

QString RecordingDialogs::askFolder(QWidget*, const QString&, const QString&) { return m_shared->folder_answer; }

QString RecordingDialogs::askSaveAs(QWidget*, const QString& reason, const QString&)
{
    m_shared->save_as_reasons << reason;
    return m_shared->save_as_answer;
}

namespace {

QString describe(const QWidget* w)
{
    const QString name = w->objectName().isEmpty() ? QString::fromLatin1(w->metaObject()->className()) : w->objectName();
    const QWidget* parent = w->parentWidget();
    return parent ? describe(parent) + QLatin1Char('/') + name : name;
}

// The room the label's text needs, measured with its font the way QLabel lays it out.
QSize textNeeds(const QLabel* label, int width)
{
    QString text = label->text();
    const bool rich = label->textFormat() == Qt::RichText ||
                      (label->textFormat() == Qt::AutoText && Qt::mightBeRichText(text));
    if (rich) {
        QTextDocument doc;
        doc.setDefaultFont(label->font());
        doc.setDocumentMargin(0);
        doc.setHtml(text);
        if (label->wordWrap()) doc.setTextWidth(width);
        return {static_cast<int>(std::ceil(label->wordWrap() ? doc.idealWidth() : doc.size().width())),
                static_cast<int>(std::ceil(doc.size().height()))};
    }
    if (label->buddy()) text.remove(u'&');
    const QFontMetrics fm(label->font());
    if (label->wordWrap()) return fm.boundingRect(QRect(0, 0, width, 100000), Qt::TextWordWrap, text).size();
    int widest = 0;
    const QStringList lines = text.split(u'\n');
    for (const QString& line : lines) widest = std::max(widest, fm.horizontalAdvance(line));
    return {widest, static_cast<int>(lines.size()) * fm.lineSpacing()};
}

void checkLabel(const QLabel* label, QStringList& problems)
{
    if (label->text().isEmpty()) return;
    const QRect room = label->contentsRect().adjusted(label->margin(), label->margin(), -label->margin(), -label->margin());
    const QSize needs = textNeeds(label, room.width());
    if (needs.width() > room.width() + 1 || needs.height() > room.height() + 1)
        problems << QStringLiteral("%1: text needs %2×%3, has %4×%5: \"%6\"")
                        .arg(describe(label)).arg(needs.width()).arg(needs.height())
                        .arg(room.width()).arg(room.height()).arg(label->text().left(60));
}

bool inLayout(const QWidget* w)
{
    const QWidget* parent = w->parentWidget();
    return parent && parent->layout() && parent->layout()->indexOf(const_cast<QWidget*>(w)) >= 0;
}

void checkTree(const QWidget* w, QStringList& problems)
{
    QList<const QWidget*> children;
    for (const QObject* o : w->children()) {
        const auto* child = qobject_cast<const QWidget*>(o);
        if (child && child->isVisible() && !child->isWindow()) children << child;
    }
    const auto* scroll = qobject_cast<const QAbstractScrollArea*>(w->parentWidget());
    const bool is_viewport = scroll && scroll->viewport() == w;
    for (qsizetype i = 0; i < children.size(); ++i) {
        const QWidget* c = children[i];
        const QRect g = c->geometry();
        // A scroll area's content may be taller than its viewport (it scrolls), never wider.
        const bool cut = is_viewport ? g.left() < 0 || g.right() > w->rect().right()
                                     : !w->rect().contains(g) && !g.isEmpty();
        if (cut) problems << QStringLiteral("%1: cut by its parent (%2 in %3×%4)")
                                 .arg(describe(c)).arg(QDebug::toString(g)).arg(w->width()).arg(w->height());
        // The minimum a layout honours: an explicit minimum size, else the hint, within the maximum size.
        const QSize hint = c->minimumSizeHint();
        const QSize min = QSize(c->minimumWidth() > 0 ? c->minimumWidth() : hint.width(),
                                c->minimumHeight() > 0 ? c->minimumHeight() : hint.height())
                              .boundedTo(c->maximumSize());
        const QSizePolicy policy = c->sizePolicy();
        if (inLayout(c) && min.isValid() &&
            ((policy.horizontalPolicy() != QSizePolicy::Ignored && c->width() < min.width()) ||
             (policy.verticalPolicy() != QSizePolicy::Ignored && c->height() < min.height())))
            problems << QStringLiteral("%1: squeezed to %2×%3, below its minimum %4×%5")
                            .arg(describe(c)).arg(c->width()).arg(c->height()).arg(min.width()).arg(min.height());
        for (qsizetype j = i + 1; j < children.size(); ++j)
            if (g.intersects(children[j]->geometry()))
                problems << QStringLiteral("%1 overlaps %2").arg(describe(c), children[j]->objectName());
        if (const auto* label = qobject_cast<const QLabel*>(c)) checkLabel(label, problems);
        checkTree(c, problems);
    }
}

}  // namespace

QStringList layoutProblems(const QWidget& window)
{
    QStringList problems;
    checkTree(&window, problems);
    return problems;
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
    // Off unless a test turns it on: the tests drive Check print and exports themselves, and a check running by
    // itself would take over their work (automatic_print_check_test covers it).
    window->automaticPrintCheck()->setEnabled(false);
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

void shootWindow(MainWindow& w, const QString& name, QWidget* focus)
{
    const QString folder = qEnvironmentVariable("FETALPRINT_TEST_SCREENSHOTS");
    if (folder.isEmpty()) return;
    w.resize(1024, 700);
    QTest::qWait(300);
    if (auto* scroll = w.findChild<QScrollArea*>(QStringLiteral("sidePanelScroll"))) scroll->ensureWidgetVisible(focus, 0, 0);
    QTest::qWait(300);
    QDir().mkpath(folder);
    w.screen()->grabWindow(0).copy(w.frameGeometry()).save(QDir(folder).filePath(name + QStringLiteral(".png")));
}

}  // namespace fp::app::test
