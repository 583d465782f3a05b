#pragma once
// The volume and the print mask as 3-D textures (GL_R8), uploaded once into the GL share group and drawn by
// all three slice views: a new volume uploads once, a new print mask uploads once, and nothing else (threshold,
// slice, zoom) uploads at all. Views hold it through a shared_ptr; the last to detach frees the textures.
#include <QOpenGLExtraFunctions>
#include <QString>

namespace fp::app {

class ScanDocument;

class VolumeTextures {
public:
    explicit VolumeTextures(const ScanDocument* document) : m_document(document) {}
    VolumeTextures(const VolumeTextures&) = delete;
    VolumeTextures& operator=(const VolumeTextures&) = delete;

    /// A view starts using the textures (call in its initializeGL()).
    void attach() { ++m_users; }
    /// A view stops using them, with its context current; the last one deletes the textures.
    void detach(QOpenGLExtraFunctions& gl);

    /// Uploads whatever the document changed since the last call (volume, print mask). Call with a context of
    /// the share group current, before drawing. Cheap when nothing changed.
    void sync(QOpenGLExtraFunctions& gl);

    GLuint volumeTexture() const { return m_volume; }
    GLuint maskTexture() const { return m_mask; }
    /// True when the mask texture holds the document's current print mask.
    bool maskCurrent() const { return m_mask_current; }
    /// Why the volume could not be uploaded (too large for this GPU); empty when it was.
    const QString& error() const { return m_error; }

    /// Upload counters, for tests that check that only new data is uploaded.
    int volumeUploads() const { return m_volume_uploads; }
    int maskUploads() const { return m_mask_uploads; }

private:
    void uploadVolume(QOpenGLExtraFunctions& gl);
    void uploadMask(QOpenGLExtraFunctions& gl);
    void deleteTextures(QOpenGLExtraFunctions& gl);

    const ScanDocument* m_document;
    int m_users = 0;
    GLuint m_volume = 0;
    GLuint m_mask = 0;
    quint64 m_volume_generation = 0;  // of the document, at the last upload
    quint64 m_mask_generation = 0;
    bool m_mask_current = false;
    QString m_error;
    int m_volume_uploads = 0;
    int m_mask_uploads = 0;
};

}  // namespace fp::app
