#include "app/volume_textures.h"

#include "app/scan_document.h"

namespace fp::app {
namespace {

GLuint makeTexture(QOpenGLExtraFunctions& gl, const std::array<int64_t, 3>& dims, const void* data)
{
    GLuint texture = 0;
    gl.glGenTextures(1, &texture);
    gl.glBindTexture(GL_TEXTURE_3D, texture);
    // Nearest: each voxel is drawn as the value the threshold is compared with, as the status bar reports it.
    gl.glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        gl.glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.glTexImage3D(GL_TEXTURE_3D, 0, GL_R8, static_cast<GLsizei>(dims[0]), static_cast<GLsizei>(dims[1]),
                    static_cast<GLsizei>(dims[2]), 0, GL_RED, GL_UNSIGNED_BYTE, data);
    gl.glBindTexture(GL_TEXTURE_3D, 0);
    return texture;
}

}  // namespace

void VolumeTextures::detach(QOpenGLExtraFunctions& gl)
{
    if (--m_users == 0) deleteTextures(gl);
}

void VolumeTextures::sync(QOpenGLExtraFunctions& gl)
{
    if (m_document->volumeGeneration() != m_volume_generation) uploadVolume(gl);
    const bool want_mask = m_document->printMask() != nullptr && m_volume != 0;
    if (!want_mask) {
        m_mask_current = false;
    } else if (m_document->printMaskGeneration() != m_mask_generation || !m_mask_current) {
        uploadMask(gl);
    }
}

void VolumeTextures::uploadVolume(QOpenGLExtraFunctions& gl)
{
    deleteTextures(gl);
    m_volume_generation = m_document->volumeGeneration();
    m_error.clear();
    const auto volume = m_document->volume();
    if (!volume) return;
    GLint max_size = 0;
    gl.glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
    for (int64_t d : volume->dims) {
        if (d > max_size) {
            m_error = QObject::tr("This volume (%1 × %2 × %3 voxels) is larger than this graphics card can show "
                                  "(%4 per side). It can still be exported.")
                          .arg(volume->dims[0]).arg(volume->dims[1]).arg(volume->dims[2]).arg(max_size);
            return;
        }
    }
    while (gl.glGetError() != GL_NO_ERROR) {
    }
    m_volume = makeTexture(gl, volume->dims, volume->voxels.data());
    if (gl.glGetError() == GL_OUT_OF_MEMORY) {
        deleteTextures(gl);
        m_error = QObject::tr("The graphics card has too little memory to show this volume. It can still be exported.");
        return;
    }
    ++m_volume_uploads;
}

void VolumeTextures::uploadMask(QOpenGLExtraFunctions& gl)
{
    const auto mask = m_document->printMask();
    m_mask_generation = m_document->printMaskGeneration();
    if (m_mask == 0) {
        m_mask = makeTexture(gl, mask->dims, mask->data.data());
    } else {
        gl.glBindTexture(GL_TEXTURE_3D, m_mask);
        gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl.glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, static_cast<GLsizei>(mask->dims[0]),
                           static_cast<GLsizei>(mask->dims[1]), static_cast<GLsizei>(mask->dims[2]), GL_RED,
                           GL_UNSIGNED_BYTE, mask->data.data());
        gl.glBindTexture(GL_TEXTURE_3D, 0);
    }
    m_mask_current = true;
    ++m_mask_uploads;
}

void VolumeTextures::deleteTextures(QOpenGLExtraFunctions& gl)
{
    for (GLuint* texture : {&m_volume, &m_mask}) {
        if (*texture != 0) gl.glDeleteTextures(1, texture);
        *texture = 0;
    }
    m_mask_current = false;
}

}  // namespace fp::app
