#include "app/print_report_text.h"

#include <QLocale>
#include <QObject>

#include <algorithm>
#include <cmath>

namespace fp::app {
namespace {

// Small prints get a decimal, so a 10 mm test print does not read "0 g".
int decimalsFor(double value, int usual) { return value < 10.0 ? usual + 1 : usual; }

QString thinPartLine(const fp::ThinPartWarning& w)
{
    const fp::ThinPart& p = w.part;
    return QObject::tr("%1 mm thick over %2 × %3 × %4 mm, in the scan at %5, %6, %7 mm")
        .arg(p.median_thickness_mm, 0, 'f', 2)
        .arg(p.size_mm[0], 0, 'f', 1)
        .arg(p.size_mm[1], 0, 'f', 1)
        .arg(p.size_mm[2], 0, 'f', 1)
        .arg(w.scan_centroid_mm[0], 0, 'f', 1)
        .arg(w.scan_centroid_mm[1], 0, 'f', 1)
        .arg(w.scan_centroid_mm[2], 0, 'f', 1);
}

QString thinPartsHeading(const fp::PrintReport& report)
{
    const int count = static_cast<int>(report.thin_parts.size());
    const QString limit = QLocale().toString(fp::ThinPartOptions{}.min_thickness_mm, 'f', 1);
    return count == 1 ? QObject::tr("Warning: 1 part is thinner than %1 mm and may break or not print:").arg(limit)
                      : QObject::tr("Warning: %1 parts are thinner than %2 mm and may break or not print:")
                            .arg(count)
                            .arg(limit);
}

}  // namespace

QStringList printSummaryLines(const fp::PrintReport& report, const SummaryFile& file)
{
    const QLocale locale;
    const fp::PrintSummary& s = report.summary;
    const fp::FilamentModel filament;
    QStringList lines;
    lines << QObject::tr("Size %1 × %2 × %3 mm, volume %4 cm³")
                 .arg(s.size_mm[0], 0, 'f', 1)
                 .arg(s.size_mm[1], 0, 'f', 1)
                 .arg(s.size_mm[2], 0, 'f', 1)
                 .arg(s.volume_cm3, 0, 'f', decimalsFor(s.volume_cm3, 1));
    lines << QObject::tr("PLA about %1 g at %2 % infill (%3 g solid)")
                 .arg(s.filament_infill_g, 0, 'f', decimalsFor(s.filament_infill_g, 0))
                 .arg(filament.infill * 100.0, 0, 'f', 0)
                 .arg(s.filament_solid_g, 0, 'f', decimalsFor(s.filament_solid_g, 0));
    const QString triangles = locale.toString(static_cast<qlonglong>(s.triangles));
    const auto megabytes = [](qint64 bytes) { return QString::number(static_cast<double>(bytes) / 1e6, 'f', 1); };
    if (file.written_bytes >= 0)
        lines << QObject::tr("%1 triangles, %2 file %3 MB")
                     .arg(triangles, file.format == ExportFormat::Threemf ? QStringLiteral("3MF") : QStringLiteral("STL"),
                          megabytes(file.written_bytes));
    else if (file.format == ExportFormat::Threemf)
        lines << QObject::tr("%1 triangles, 3MF file (zipped: under the %2 MB of an STL)").arg(triangles, megabytes(s.stl_bytes));
    else
        lines << QObject::tr("%1 triangles, STL file %2 MB").arg(triangles, megabytes(s.stl_bytes));
    if (report.base) {
        const double scale = report.frame.scale;
        lines << QObject::tr("Stands on a flat base of %1 cm²").arg(report.base->area_mm2 * scale * scale / 100.0, 0, 'f', 1);
        if (report.base->dropped_pieces > 0)
            lines << (report.base->dropped_pieces == 1
                          ? QObject::tr("The cut left 1 loose piece; only the largest piece prints.")
                          : QObject::tr("The cut left %1 loose pieces; only the largest piece prints.")
                                .arg(report.base->dropped_pieces));
    }
    if (report.frame.printer_frame) {
        lines << (report.overhang.triangles > 0
                      ? QObject::tr("Needs support under %1 cm² that faces down").arg(report.overhang.area_mm2 / 100.0, 0, 'f', 1)
                      : QObject::tr("Needs no support"));
    }
    return lines;
}

QStringList thinPartLines(const fp::PrintReport& report, int max_shown)
{
    if (!report.thin_parts_checked) return {QObject::tr("Thin parts were not looked for.")};
    if (report.thin_parts.empty())
        return {QObject::tr("No part is thinner than %1 mm.").arg(QLocale().toString(fp::ThinPartOptions{}.min_thickness_mm, 'f', 1))};
    QStringList lines{thinPartsHeading(report)};
    const int count = static_cast<int>(report.thin_parts.size());
    for (int i = 0; i < std::min(count, max_shown); ++i)
        lines << QStringLiteral("• ") + thinPartLine(report.thin_parts[static_cast<size_t>(i)]);
    if (count > max_shown) lines << QObject::tr("… and %1 more").arg(count - max_shown);
    return lines;
}

QString printReportHtml(const fp::PrintReport& report, int max_shown, const SummaryFile& file)
{
    QStringList html;
    for (const QString& line : printSummaryLines(report, file)) html << line.toHtmlEscaped();
    if (!report.thin_parts_checked || report.thin_parts.empty()) {
        html << thinPartLines(report, max_shown).front().toHtmlEscaped();
        return html.join(QStringLiteral("<br>"));
    }
    html << QStringLiteral("<span style='color:#e0a020'><b>%1</b></span>").arg(thinPartsHeading(report).toHtmlEscaped());
    const int count = static_cast<int>(report.thin_parts.size());
    for (int i = 0; i < std::min(count, max_shown); ++i) {
        html << QStringLiteral("• %1 <a href='thin:%2'>%3</a>")
                    .arg(thinPartLine(report.thin_parts[static_cast<size_t>(i)]).toHtmlEscaped())
                    .arg(i)
                    .arg(QObject::tr("Show"));
    }
    if (count > max_shown) html << QObject::tr("… and %1 more").arg(count - max_shown).toHtmlEscaped();
    return html.join(QStringLiteral("<br>"));
}

Voxel nearestVoxel(const fp::Volume& volume, const std::array<double, 3>& mm)
{
    // Solve origin + D (spacing ∘ i) = mm for i with D's inverse (the adjugate over the determinant).
    const auto& d = volume.direction;
    const double det = d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) +
                       d[2] * (d[3] * d[7] - d[4] * d[6]);
    const std::array<double, 9> inv{(d[4] * d[8] - d[5] * d[7]) / det, (d[2] * d[7] - d[1] * d[8]) / det,
                                    (d[1] * d[5] - d[2] * d[4]) / det, (d[5] * d[6] - d[3] * d[8]) / det,
                                    (d[0] * d[8] - d[2] * d[6]) / det, (d[2] * d[3] - d[0] * d[5]) / det,
                                    (d[3] * d[7] - d[4] * d[6]) / det, (d[1] * d[6] - d[0] * d[7]) / det,
                                    (d[0] * d[4] - d[1] * d[3]) / det};
    const std::array<double, 3> rel{mm[0] - volume.origin[0], mm[1] - volume.origin[1], mm[2] - volume.origin[2]};
    Voxel v{};
    for (int a = 0; a < 3; ++a) {
        const double along = inv[3 * a] * rel[0] + inv[3 * a + 1] * rel[1] + inv[3 * a + 2] * rel[2];
        const double index = std::isfinite(along) ? std::round(along / volume.spacing[a]) : 0.0;
        v[a] = static_cast<int>(std::clamp(index, 0.0, static_cast<double>(volume.dims[a] - 1)));
    }
    return v;
}

}  // namespace fp::app
