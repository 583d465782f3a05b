#pragma once
// Where an export goes and what it is called: next to the program, named after the volume and the date, never
// overwriting.
#include <QDate>
#include <QString>

namespace fp::app {

/// The folder exports go to: $FETALPRINT_EXPORT_DIR when set, else the program's own folder.
QString defaultExportFolder();

/// The volume's file name without its volume extension(s): "scan.nii.gz" -> "scan", "a.b.mha" -> "a.b".
QString exportBaseName(const QString& volume_path);

/// The name an export gets before ".stl": the volume's base name and the date, "scan-2026-12-16".
QString exportFileBase(const QString& volume_path, const QDate& date = QDate::currentDate());

/// The first of folder/base.stl, folder/base-2.stl, folder/base-3.stl, ... that does not exist yet (with
/// extension instead of ".stl" when given, e.g. ".3mf").
QString uniqueExportPath(const QString& folder, const QString& base_name, const QString& extension = QStringLiteral(".stl"));

/// The file formats an export writes: binary STL, or 3MF (millimetres, the object named after the scan).
enum class ExportFormat { Stl, Threemf };
/// ".stl" or ".3mf".
QString exportExtension(ExportFormat format);
/// The format a path's extension names (".3mf", any case: 3MF; anything else: STL).
ExportFormat exportFormatOf(const QString& path);

/// True when a file can be created in folder (it exists, is a folder and is writable).
bool folderIsWritable(const QString& folder);

}  // namespace fp::app
