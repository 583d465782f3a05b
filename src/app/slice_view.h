#pragma once
// One slice view (axial, coronal or sagittal): draws the slice through the document's cursor from the shared
// 3-D textures, entirely in the fragment shader (slice, zoom, pan, threshold and print-mask tints, crosshair).
// Wheel / Page Up / Page Down / arrow keys move the slice; a left click moves the cursor (and so the other two
// views); Ctrl+wheel or +/- zoom; right or middle drag pans; 0 or Home resets the view.
#include <QColor>
#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>

#include <memory>
#include <optional>

#include "app/scan_document.h"
#include "app/slice_geometry.h"
#include "app/slice_region_tool.h"

class QLabel;
class QOpenGLShaderProgram;

namespace fp::app {

class RegionEditor;
class VolumeTextures;

/// The identity colour of each view: its title bar and the crosshair line that marks its slice elsewhere.
QColor sliceAxisColour(SliceAxis axis);
/// "Axial", "Coronal", "Sagittal".
QString sliceAxisName(SliceAxis axis);

class SliceView : public QOpenGLWidget, protected QOpenGLExtraFunctions {
    Q_OBJECT
public:
    explicit SliceView(QWidget* parent = nullptr);
    ~SliceView() override;

    /// Connects the view to the document and the shared textures. Call once, before the view is shown.
    void setDocument(ScanDocument* document, std::shared_ptr<VolumeTextures> textures);
    /// Shows the crop box and scissors cuts and lets the mouse edit them (see SliceRegionTool).
    void setRegionEditor(RegionEditor* editor);
    ScanDocument* document() const { return m_document; }
    const SliceRegionTool& regionTool() const { return m_region_tool; }
    void setAxis(SliceAxis axis);
    SliceAxis axis() const { return m_axis; }

    double zoom() const { return m_zoom; }
    /// Clamped to [0.25, 64].
    void setZoom(double zoom);
    QPointF pan() const { return m_pan_mm; }
    void setPan(QPointF pan_mm);
    /// Back to fit-to-view, centred.
    void resetView();

    /// The current mapping between widget pixels and the volume (valid once a volume is loaded).
    SliceGeometry sliceGeometry() const;

signals:
    /// The voxel under the mouse, or none when the mouse is outside the volume or left the view.
    void hovered(std::optional<fp::app::Voxel> voxel);
    void zoomChanged(double zoom);

protected:
    void initializeGL() override;
    void paintGL() override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void cleanup();
    void drawSlice();
    void showPlaceholder(const QString& text);
    void moveSlice(int steps);
    void zoomAbout(double factor, QPointF widget_pos);
    void moveCursorTo(QPointF widget_pos);

    ScanDocument* m_document = nullptr;
    std::shared_ptr<VolumeTextures> m_textures;
    SliceAxis m_axis = SliceAxis::Axial;
    double m_zoom = 1.0;
    QPointF m_pan_mm{0, 0};

    QLabel* m_placeholder = nullptr;
    QOpenGLShaderProgram* m_program = nullptr;
    GLuint m_vao = 0;
    bool m_attached = false;

    enum class Drag { None, Cursor, Pan };
    Drag m_drag = Drag::None;
    QPointF m_last_mouse;
    int m_wheel_remainder = 0;  // eighths of a degree not yet turned into a slice step
    SliceRegionTool m_region_tool{*this};
};

}  // namespace fp::app
