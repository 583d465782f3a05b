#include "app/mesh_view.h"

#include <QMouseEvent>
#include <QOpenGLShaderProgram>
#include <QLabel>
#include <QResizeEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "app/placeholder_label.h"

namespace fp::app {
namespace {

struct ShadedVertex {
    glm::vec3 position;
    glm::vec3 normal;
};

// Area-weighted vertex normals: the welded mesh shades smoothly, as the print will look.
std::vector<ShadedVertex> shadedVertices(const fp::TriangleMesh& mesh)
{
    std::vector<ShadedVertex> out(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const auto& v = mesh.vertices[i];
        out[i] = {glm::vec3(v[0], v[1], v[2]), glm::vec3(0.0f)};
    }
    for (const auto& t : mesh.triangles) {
        const glm::vec3 n = glm::cross(out[t[1]].position - out[t[0]].position, out[t[2]].position - out[t[0]].position);
        for (uint32_t i : t) out[i].normal += n;
    }
    for (auto& v : out) {
        const float length = glm::length(v.normal);
        v.normal = length > 0.0f ? v.normal / length : glm::vec3(0, 0, 1);
    }
    return out;
}

}  // namespace

MeshView::MeshView(QWidget* parent) : QOpenGLWidget(parent)
{
    setMinimumSize(160, 160);
    m_placeholder = makePlaceholderLabel(this);
    m_placeholder->setText(tr("Press Export to see the print here"));
    m_placeholder->show();
}

MeshView::~MeshView() { cleanup(); }

void MeshView::setMesh(std::shared_ptr<const fp::TriangleMesh> mesh)
{
    m_mesh = std::move(mesh);
    m_mesh_dirty = true;
    if (hasMesh()) {
        glm::vec3 lo(INFINITY), hi(-INFINITY);
        for (const auto& v : m_mesh->vertices) {
            lo = glm::min(lo, glm::vec3(v[0], v[1], v[2]));
            hi = glm::max(hi, glm::vec3(v[0], v[1], v[2]));
        }
        const glm::vec3 centre = (lo + hi) * 0.5f;
        std::copy_n(glm::value_ptr(centre), 3, m_centre);
        m_radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
        m_zoom = 1.0f;
    }
    m_placeholder->setVisible(!hasMesh());
    update();
}

void MeshView::setPlaceholderText(const QString& text) { m_placeholder->setText(text); }

void MeshView::setOrbit(float yaw_degrees, float pitch_degrees)
{
    m_yaw = std::fmod(yaw_degrees, 360.0f);
    m_pitch = std::clamp(pitch_degrees, -89.0f, 89.0f);
    update();
}

void MeshView::setZoom(float zoom)
{
    m_zoom = std::clamp(zoom, 0.2f, 20.0f);
    update();
}

void MeshView::initializeGL()
{
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &MeshView::cleanup);
    initializeOpenGLFunctions();
    m_program = new QOpenGLShaderProgram;
    if (!m_program->addShaderFromSourceFile(QOpenGLShader::Vertex, QStringLiteral(":/shaders/mesh.vert")) ||
        !m_program->addShaderFromSourceFile(QOpenGLShader::Fragment, QStringLiteral(":/shaders/mesh.frag")) ||
        !m_program->link())
        qWarning("3D preview: shader program failed: %s", qPrintable(m_program->log()));
    glGenVertexArrays(1, &m_vao);
    glGenBuffers(1, &m_vertex_buffer);
    glGenBuffers(1, &m_index_buffer);
    glBindVertexArray(m_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m_vertex_buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_index_buffer);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ShadedVertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(ShadedVertex),
                          reinterpret_cast<const void*>(offsetof(ShadedVertex, normal)));
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    m_mesh_dirty = true;
}

void MeshView::cleanup()
{
    if (!m_program) return;
    makeCurrent();
    glDeleteBuffers(1, &m_vertex_buffer);
    glDeleteBuffers(1, &m_index_buffer);
    glDeleteVertexArrays(1, &m_vao);
    m_vertex_buffer = m_index_buffer = m_vao = 0;
    delete m_program;
    m_program = nullptr;
    doneCurrent();
}

void MeshView::uploadMesh()
{
    m_mesh_dirty = false;
    m_index_count = 0;
    if (!hasMesh()) return;
    const std::vector<ShadedVertex> vertices = shadedVertices(*m_mesh);
    glBindBuffer(GL_ARRAY_BUFFER, m_vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(ShadedVertex)), vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindVertexArray(m_vao);  // the element buffer binding is VAO state
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m_mesh->triangles.size() * sizeof(m_mesh->triangles[0])),
                 m_mesh->triangles.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    m_index_count = static_cast<GLsizei>(m_mesh->triangles.size() * 3);
}

void MeshView::paintGL()
{
    if (m_mesh_dirty) uploadMesh();
    glClearColor(0.085f, 0.09f, 0.10f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (m_index_count == 0) return;
    const float aspect = static_cast<float>(std::max(1, width())) / static_cast<float>(std::max(1, height()));
    const float fov = glm::radians(30.0f);
    // Far enough that the bounding sphere fits the narrower side of the view at zoom 1.
    const float fit = m_radius / std::sin(0.5f * fov) / std::min(1.0f, aspect);
    const float distance = fit / m_zoom;
    const glm::vec3 centre(m_centre[0], m_centre[1], m_centre[2]);
    const float yaw = glm::radians(m_yaw), pitch = glm::radians(m_pitch);
    const glm::vec3 offset(std::cos(pitch) * std::sin(yaw), -std::cos(pitch) * std::cos(yaw), std::sin(pitch));
    const glm::vec3 eye = centre + distance * offset;
    const glm::mat4 view = glm::lookAt(eye, centre, glm::vec3(0, 0, 1));
    const glm::mat4 projection =
        glm::perspective(fov, aspect, std::max(1e-3f, distance - 2.0f * m_radius), distance + 2.0f * m_radius);

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);  // the mesh is closed and outward-wound
    m_program->bind();
    glUniformMatrix4fv(m_program->uniformLocation("u_view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(m_program->uniformLocation("u_projection"), 1, GL_FALSE, glm::value_ptr(projection));
    glBindVertexArray(m_vao);
    glDrawElements(GL_TRIANGLES, m_index_count, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    m_program->release();
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
}

void MeshView::resizeEvent(QResizeEvent* event)
{
    QOpenGLWidget::resizeEvent(event);
    m_placeholder->setGeometry(rect().adjusted(16, 16, -16, -16));
}

void MeshView::mousePressEvent(QMouseEvent* event) { m_last_mouse = event->position(); }

void MeshView::mouseMoveEvent(QMouseEvent* event)
{
    if (!(event->buttons() & Qt::LeftButton)) return;
    const QPointF delta = event->position() - m_last_mouse;
    m_last_mouse = event->position();
    setOrbit(m_yaw - 0.4f * static_cast<float>(delta.x()), m_pitch + 0.4f * static_cast<float>(delta.y()));
}

void MeshView::mouseDoubleClickEvent(QMouseEvent*)
{
    m_zoom = 1.0f;
    setOrbit(35.0f, 20.0f);
}

void MeshView::wheelEvent(QWheelEvent* event)
{
    setZoom(m_zoom * std::pow(1.15f, static_cast<float>(event->angleDelta().y()) / 120.0f));
    event->accept();
}

}  // namespace fp::app
