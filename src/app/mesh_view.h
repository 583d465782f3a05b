#pragma once
// The 3D preview: the exported mesh with lit shading. Left drag orbits, the wheel zooms, double-click resets.
// The mesh is uploaded once per export (vertex buffer with per-vertex normals, index buffer).
#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>

#include <memory>

#include "core/mesh/triangle_mesh.h"

class QLabel;
class QOpenGLShaderProgram;

namespace fp::app {

class MeshView : public QOpenGLWidget, protected QOpenGLExtraFunctions {
    Q_OBJECT
public:
    explicit MeshView(QWidget* parent = nullptr);
    ~MeshView() override;

    /// Shows this mesh (millimetres) framed in the view; null or empty shows the placeholder text.
    void setMesh(std::shared_ptr<const fp::TriangleMesh> mesh);
    /// The text shown while there is no mesh.
    void setPlaceholderText(const QString& text);
    bool hasMesh() const { return m_mesh && !m_mesh->empty(); }

    /// Orbit angles in degrees and the zoom factor (1 = whole mesh in view).
    void setOrbit(float yaw_degrees, float pitch_degrees);
    void setZoom(float zoom);
    float zoom() const { return m_zoom; }

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void cleanup();
    void uploadMesh();

    std::shared_ptr<const fp::TriangleMesh> m_mesh;
    bool m_mesh_dirty = false;
    QLabel* m_placeholder = nullptr;
    float m_centre[3] = {0, 0, 0};
    float m_radius = 1.0f;
    float m_yaw = 35.0f;
    float m_pitch = 20.0f;
    float m_zoom = 1.0f;
    QPointF m_last_mouse;

    QOpenGLShaderProgram* m_program = nullptr;
    GLuint m_vao = 0;
    GLuint m_vertex_buffer = 0;
    GLuint m_index_buffer = 0;
    GLsizei m_index_count = 0;
};

}  // namespace fp::app
