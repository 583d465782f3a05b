#include "app/export_naming.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryFile>

namespace fp::app {

QString defaultExportFolder()
{
    const QString overridden = qEnvironmentVariable("FETALPRINT_EXPORT_DIR");
    if (!overridden.isEmpty()) return overridden;
    return QCoreApplication::applicationDirPath();
}

QString exportBaseName(const QString& volume_path)
{
    QString name = QFileInfo(volume_path).fileName();
    for (const char* ext : {".nii.gz", ".img.gz", ".mha", ".mhd", ".nrrd", ".nhdr", ".nii", ".hdr", ".img", ".vol",
                            ".raw"}) {
        const QString e = QString::fromLatin1(ext);
        if (name.size() > e.size() && name.endsWith(e, Qt::CaseInsensitive)) {
            name.chop(e.size());
            return name;
        }
    }
    const qsizetype dot = name.lastIndexOf(u'.');
    if (dot > 0) name.truncate(dot);
    return name.isEmpty() ? QStringLiteral("fetalprint") : name;
}

QString exportFileBase(const QString& volume_path, const QDate& date)
{
    return exportBaseName(volume_path) + QLatin1Char('-') + date.toString(Qt::ISODate);
}

QString uniqueExportPath(const QString& folder, const QString& base_name, const QString& extension)
{
    const QDir dir(folder);
    QString candidate = dir.filePath(base_name + extension);
    for (int n = 2; QFileInfo::exists(candidate); ++n)
        candidate = dir.filePath(QStringLiteral("%1-%2%3").arg(base_name).arg(n).arg(extension));
    return candidate;
}

QString exportExtension(ExportFormat format)
{
    return format == ExportFormat::Threemf ? QStringLiteral(".3mf") : QStringLiteral(".stl");
}

ExportFormat exportFormatOf(const QString& path)
{
    return path.endsWith(QLatin1String(".3mf"), Qt::CaseInsensitive) ? ExportFormat::Threemf : ExportFormat::Stl;
}

bool folderIsWritable(const QString& folder)
{
    const QFileInfo info(folder);
    if (!info.exists() || !info.isDir()) return false;
    // Permission bits lie for root and for read-only mounts: try creating a file.
    QTemporaryFile probe(QDir(folder).filePath(QStringLiteral(".fetalprint-write-test-XXXXXX")));
    return probe.open();
}

}  // namespace fp::app
