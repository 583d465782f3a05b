#pragma once
// The print summary in words a clinic user reads before saving: size at print scale, volume, PLA filament
// (solid and at 15 % infill), triangles and file size, the flat base and what still needs support, and the parts
// thinner than a nozzle can print, each with where it is in the scan.
#include <QString>
#include <QStringList>

#include <optional>

#include "app/scan_document.h"
#include "core/mesh/print_preparation.h"
#include "core/volume.h"

namespace fp::app {

/// The summary lines (plain text): size and volume, filament, triangles and STL size, base, support.
QStringList printSummaryLines(const fp::PrintReport& report);

/// One line per thin part (plain text, largest first, at most max_shown and a line for the rest); a single
/// line saying none were found, or that they were not looked for.
QStringList thinPartLines(const fp::PrintReport& report, int max_shown = 5);

/// Both, as rich text for the panel; each thin part ends in a link "thin:N" (N its index) to show it.
QString printReportHtml(const fp::PrintReport& report, int max_shown = 5);

/// The voxel nearest to a point in the scan's mm frame, clamped into the volume.
Voxel nearestVoxel(const fp::Volume& volume, const std::array<double, 3>& mm);

}  // namespace fp::app
