#pragma once
// The print summary in words a clinic user reads before saving: size at print scale, volume, PLA filament
// (solid and at 15 % infill), triangles and file size, the flat base and what still needs support, and the parts
// thinner than a nozzle can print, each with where it is in the scan.
#include <QString>
#include <QStringList>

#include <optional>

#include "app/export_naming.h"
#include "app/scan_document.h"
#include "core/mesh/print_preparation.h"
#include "core/volume.h"

namespace fp::app {

/// The file the summary's size line is about: the format it is (or will be) saved in, and its size on disk once
/// saved (-1 before). An STL's size is known in advance; a 3MF is zipped, so only an upper bound is.
struct SummaryFile {
    ExportFormat format = ExportFormat::Stl;
    qint64 written_bytes = -1;
};

/// The summary lines (plain text): size and volume, filament, triangles and file size, base, support.
QStringList printSummaryLines(const fp::PrintReport& report, const SummaryFile& file = {});

/// One line per thin part (plain text, largest first, at most max_shown and a line for the rest); a single
/// line saying none were found, or that they were not looked for.
QStringList thinPartLines(const fp::PrintReport& report, int max_shown = 5);

/// Both, as rich text for the panel; each thin part ends in a link "thin:N" (N its index) to show it.
QString printReportHtml(const fp::PrintReport& report, int max_shown = 5, const SummaryFile& file = {});

/// The voxel nearest to a point in the scan's mm frame, clamped into the volume.
Voxel nearestVoxel(const fp::Volume& volume, const std::array<double, 3>& mm);

}  // namespace fp::app
