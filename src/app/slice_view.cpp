#include "app/slice_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLShaderProgram>
#include <QPainter>
#include <QLabel>
#include <QResizeEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "app/base_cut_overlay.h"
#include "app/placeholder_label.h"
#include "app/region_editor.h"
#include "app/volume_textures.h"

namespace fp::app {

QColor sliceAxisColour(SliceAxis axis)
{
    switch (axis) {
    case SliceAxis::Axial: return QColor(0x5e, 0xd0, 0x8a);     // green
    case SliceAxis::Coronal: return QColor(0xe0, 0x7b, 0xe8);   // magenta
    case SliceAxis::Sagittal: return QColor(0xf0, 0xd8, 0x4a);  // yellow
    }
    return Qt::white;
}

QString sliceAxisName(SliceAxis axis)
{
    switch (axis) {
    case SliceAxis::Axial: return SliceView::tr("Axial");
    case SliceAxis::Coronal: return SliceView::tr("Coronal");
    case SliceAxis::Sagittal: return SliceView::tr("Sagittal");
    }
    return {};
}

SliceView::SliceView(QWidget* parent) : QOpenGLWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(160, 160);
    m_placeholder = makePlaceholderLabel(this);
}

SliceView::~SliceView() { cleanup(); }

void SliceView::setDocument(ScanDocument* document, std::shared_ptr<VolumeTextures> textures)
{
    Q_ASSERT(!m_document && document && textures);
    m_document = document;
    m_textures = std::move(textures);
    auto repaint = [this] { update(); };
    connect(document, &ScanDocument::volumeChanged, this, &SliceView::resetView);
    connect(document, &ScanDocument::thresholdChanged, this, repaint);
    connect(document, &ScanDocument::cursorChanged, this, repaint);
    connect(document, &ScanDocument::printMaskChanged, this, repaint);
    connect(document, &ScanDocument::baseCutChanged, this, repaint);
}

void SliceView::setRegionEditor(RegionEditor* editor)
{
    Q_ASSERT(m_document && editor);
    m_region_tool.setEditor(editor);
    connect(m_document, &ScanDocument::regionChanged, this, [this] { update(); });
    connect(editor, &RegionEditor::toolChanged, this, [this](RegionEditor::Tool tool) {
        if (tool == RegionEditor::Tool::Scissors) setCursor(Qt::CrossCursor);
        else unsetCursor();
        update();
    });
}

void SliceView::setAxis(SliceAxis axis)
{
    if (axis == m_axis) return;
    m_axis = axis;
    update();
}

void SliceView::setZoom(double zoom)
{
    zoom = std::clamp(zoom, 0.25, 64.0);
    if (zoom == m_zoom) return;
    m_zoom = zoom;
    emit zoomChanged(m_zoom);
    update();
}

void SliceView::setPan(QPointF pan_mm)
{
    if (pan_mm == m_pan_mm) return;
    m_pan_mm = pan_mm;
    update();
}

void SliceView::resetView()
{
    setPan({0, 0});
    setZoom(1.0);
    update();
}

SliceGeometry SliceView::sliceGeometry() const
{
    SliceGeometry g;
    g.axes = sliceAxes(m_axis);
    if (m_document && m_document->hasVolume()) {
        g.dims = m_document->volume()->dims;
        g.spacing = m_document->volume()->spacing;
    }
    g.widget = QSizeF(std::max(1, width()), std::max(1, height()));
    g.zoom = m_zoom;
    g.pan_mm = m_pan_mm;
    return g;
}

void SliceView::initializeGL()
{
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &SliceView::cleanup);
    initializeOpenGLFunctions();
    m_program = new QOpenGLShaderProgram;
    if (!m_program->addShaderFromSourceFile(QOpenGLShader::Vertex, QStringLiteral(":/shaders/slice.vert")) ||
        !m_program->addShaderFromSourceFile(QOpenGLShader::Fragment, QStringLiteral(":/shaders/slice.frag")) ||
        !m_program->link())
        qWarning("slice view: shader program failed: %s", qPrintable(m_program->log()));
    m_program->bind();
    m_program->setUniformValue("u_volume", 0);
    m_program->setUniformValue("u_mask", 1);
    m_program->release();
    glGenVertexArrays(1, &m_vao);
    if (m_textures) {
        m_textures->attach();
        m_attached = true;
    }
}

void SliceView::cleanup()
{
    if (!m_program && !m_attached) return;
    makeCurrent();
    if (m_attached) m_textures->detach(*this);
    m_attached = false;
    if (m_vao) glDeleteVertexArrays(1, &m_vao);
    m_vao = 0;
    delete m_program;
    m_program = nullptr;
    doneCurrent();
}

void SliceView::paintGL()
{
    glClearColor(0.085f, 0.09f, 0.10f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!m_document || !m_document->hasVolume()) {
        showPlaceholder(tr("No scan loaded\n\nFile → Open, or drop a scan file on this window"));
        return;
    }
    m_textures->sync(*this);
    showPlaceholder(m_textures->error());
    if (!m_textures->error().isEmpty()) return;
    drawSlice();
    QPainter painter(this);
    m_region_tool.paint(painter);
    if (const auto& cut = m_document->baseCut()) paintBaseCut(painter, sliceGeometry(), *cut, m_document->slice(m_axis));
}

void SliceView::drawSlice()
{
    const SliceGeometry g = sliceGeometry();
    const SliceAxes axes = g.axes;
    const Voxel cursor = m_document->cursor();
    const auto& dims = m_document->volume()->dims;
    auto axisColour = [](int axis) {
        const QColor c = sliceAxisColour(static_cast<SliceAxis>(axis));
        return QVector3D(c.redF(), c.greenF(), c.blueF());
    };

    m_program->bind();
    m_program->setUniformValue("u_frag_to_tex", g.fragmentToTexture(devicePixelRatioF(), cursor[axes.n]));
    m_program->setUniformValue("u_threshold", static_cast<GLfloat>(m_document->threshold()));
    m_program->setUniformValue("u_show_mask", m_textures->maskCurrent());
    glUniform2i(m_program->uniformLocation("u_plane_axes"), axes.u, axes.v);
    m_program->setUniformValue("u_cursor", QVector2D((cursor[axes.u] + 0.5f) / static_cast<float>(dims[axes.u]),
                                                     (cursor[axes.v] + 0.5f) / static_cast<float>(dims[axes.v])));
    m_program->setUniformValue("u_line_u_colour", axisColour(axes.u));
    m_program->setUniformValue("u_line_v_colour", axisColour(axes.v));
    m_program->setUniformValue("u_pixel_ratio", static_cast<GLfloat>(devicePixelRatioF()));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, m_textures->volumeTexture());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_3D, m_textures->maskCurrent() ? m_textures->maskTexture() : 0);
    glBindVertexArray(m_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_3D, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, 0);
    m_program->release();
}

void SliceView::showPlaceholder(const QString& text)
{
    if (m_placeholder->text() == text && m_placeholder->isVisibleTo(this) == !text.isEmpty()) return;
    // Not from inside paintGL(): showing a child widget there would re-enter painting.
    QMetaObject::invokeMethod(this, [this, text] {
        m_placeholder->setText(text);
        m_placeholder->setVisible(!text.isEmpty());
    }, Qt::QueuedConnection);
}

void SliceView::resizeEvent(QResizeEvent* event)
{
    QOpenGLWidget::resizeEvent(event);
    m_placeholder->setGeometry(rect().adjusted(16, 16, -16, -16));
}

void SliceView::moveSlice(int steps)
{
    if (!m_document || steps == 0) return;
    m_document->setSlice(m_axis, m_document->slice(m_axis) + steps);
}

void SliceView::zoomAbout(double factor, QPointF widget_pos)
{
    if (!m_document || !m_document->hasVolume()) return;
    const QPointF anchor = sliceGeometry().planeMm(widget_pos);
    setZoom(m_zoom * factor);
    setPan(sliceGeometry().panKeeping(anchor, widget_pos));
}

void SliceView::moveCursorTo(QPointF widget_pos)
{
    if (!m_document || !m_document->hasVolume()) return;
    if (const auto voxel = sliceGeometry().voxelAt(widget_pos, m_document->slice(m_axis))) m_document->setCursor(*voxel);
}

void SliceView::wheelEvent(QWheelEvent* event)
{
    m_wheel_remainder += event->angleDelta().y();
    const int steps = m_wheel_remainder / 120;
    m_wheel_remainder -= steps * 120;
    if (event->modifiers() & Qt::ControlModifier)
        zoomAbout(std::pow(1.2, steps), event->position());
    else
        moveSlice(steps);
    event->accept();
}

void SliceView::keyPressEvent(QKeyEvent* event)
{
    if (m_region_tool.keyPress(event)) {
        event->accept();
        return;
    }
    const int step = (event->modifiers() & Qt::ShiftModifier) ? 10 : 1;
    const QPointF centre(width() / 2.0, height() / 2.0);
    switch (event->key()) {
    case Qt::Key_PageUp:
    case Qt::Key_Up:
    case Qt::Key_Right: moveSlice(step); break;
    case Qt::Key_PageDown:
    case Qt::Key_Down:
    case Qt::Key_Left: moveSlice(-step); break;
    case Qt::Key_Plus:
    case Qt::Key_Equal: zoomAbout(1.25, centre); break;
    case Qt::Key_Minus: zoomAbout(1 / 1.25, centre); break;
    case Qt::Key_0:
    case Qt::Key_Home: resetView(); break;
    default: QOpenGLWidget::keyPressEvent(event); return;
    }
    event->accept();
}

void SliceView::mousePressEvent(QMouseEvent* event)
{
    m_last_mouse = event->position();
    if (m_region_tool.mousePress(event)) {
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton) {
        m_drag = Drag::Cursor;
        moveCursorTo(event->position());
    } else if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
        m_drag = Drag::Pan;
        setCursor(Qt::ClosedHandCursor);
    }
    event->accept();
}

void SliceView::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    const bool used = m_region_tool.mouseMove(event);
    if (!used && m_drag == Drag::Cursor) {
        moveCursorTo(pos);
    } else if (!used && m_drag == Drag::Pan) {
        const double s = sliceGeometry().pixelsPerMm();
        setPan(m_pan_mm + (pos - m_last_mouse) / s);
    }
    m_last_mouse = pos;
    if (m_document && m_document->hasVolume())
        emit hovered(sliceGeometry().voxelAt(pos, m_document->slice(m_axis)));
}

void SliceView::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_region_tool.mouseRelease(event)) {
        event->accept();
        return;
    }
    if (m_drag == Drag::Pan) unsetCursor();
    m_drag = Drag::None;
    event->accept();
}

void SliceView::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (m_region_tool.mouseDoubleClick(event)) event->accept();
    else QOpenGLWidget::mouseDoubleClickEvent(event);
}

void SliceView::leaveEvent(QEvent* event)
{
    emit hovered(std::nullopt);
    QOpenGLWidget::leaveEvent(event);
}

}  // namespace fp::app
