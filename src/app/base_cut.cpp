#include "app/base_cut.h"

#include <QSettings>
#include <QStringList>

#include <algorithm>
#include <cassert>
#include <cmath>

#include "app/scan_memory.h"
#include "core/segmentation/crop_mask.h"

namespace fp::app {
namespace {

const QString kBaseCuts = QStringLiteral("scans/baseCuts");  // "key|axis|depth|keep" or "key|none", newest first

}  // namespace

double baseCutMaxDepthMm(int axis, const fp::Volume& volume)
{
    assert(axis >= 0 && axis < 3 && volume.dims[axis] > 0);
    return static_cast<double>(volume.dims[axis] - 1) * volume.spacing[axis];
}

double baseCutSlice(const BaseCut& cut, const std::array<double, 3>& spacing)
{
    return cut.depth_mm / spacing[static_cast<size_t>(cut.axis)];
}

bool baseCutRemoves(const BaseCut& cut, const std::array<double, 3>& spacing, double index)
{
    const double slice = baseCutSlice(cut, spacing);
    return cut.keep_upper ? index < slice : index > slice;
}

fp::CutPlane cutPlaneFor(const BaseCut& cut, const fp::Volume& volume)
{
    std::array<double, 3> at{};
    for (int a = 0; a < 3; ++a) at[a] = static_cast<double>(volume.dims[a] - 1) / 2.0;
    at[cut.axis] = baseCutSlice(cut, volume.spacing);
    fp::CutPlane plane;
    plane.point = volume.toPhysical(at[0], at[1], at[2]);
    std::array<double, 3> step = at;
    step[cut.axis] += cut.keep_upper ? 1.0 : -1.0;
    const std::array<double, 3> next = volume.toPhysical(step[0], step[1], step[2]);
    for (size_t a = 0; a < 3; ++a) plane.normal[a] = next[a] - plane.point[a];
    return plane;
}

BaseCut defaultBaseCut(int axis, const fp::Volume& volume, const fp::BinaryMask* mask)
{
    double first = 0.0;
    double last = static_cast<double>(volume.dims[axis] - 1);
    if (mask) {
        if (const std::optional<fp::CropBox> box = fp::maskBoundingBox(*mask)) {
            first = static_cast<double>(box->first[axis]);
            last = static_cast<double>(box->last[axis]);
        }
    }
    BaseCut cut;
    cut.axis = axis;
    cut.depth_mm = std::round(first + 0.1 * (last - first)) * volume.spacing[axis];
    return cut;
}

std::optional<std::optional<BaseCut>> recallBaseCut(const QString& key)
{
    if (key.isEmpty()) return std::nullopt;
    for (const QString& entry : QSettings().value(kBaseCuts).toStringList()) {
        const QStringList parts = entry.split(QLatin1Char('|'));
        if (parts.value(0) != key) continue;
        if (parts.size() == 2 && parts[1] == QLatin1String("none")) return std::optional<BaseCut>{};
        if (parts.size() != 4) return std::nullopt;
        bool ok_axis = false, ok_depth = false;
        BaseCut cut;
        cut.axis = parts[1].toInt(&ok_axis);
        cut.depth_mm = parts[2].toDouble(&ok_depth);
        cut.keep_upper = parts[3] != QLatin1String("0");
        if (!ok_axis || !ok_depth || cut.axis < 0 || cut.axis > 2 || !std::isfinite(cut.depth_mm) || cut.depth_mm < 0)
            return std::nullopt;
        return std::optional<BaseCut>{cut};
    }
    return std::nullopt;
}

void rememberBaseCut(const QString& key, const std::optional<BaseCut>& cut)
{
    if (key.isEmpty()) return;
    QSettings q;
    QStringList entries = q.value(kBaseCuts).toStringList();
    const QString prefix = key + QLatin1Char('|');
    entries.erase(std::remove_if(entries.begin(), entries.end(), [&](const QString& e) { return e.startsWith(prefix); }),
                  entries.end());
    entries.prepend(cut ? prefix + QStringLiteral("%1|%2|%3").arg(cut->axis).arg(cut->depth_mm, 0, 'g', 17).arg(cut->keep_upper ? 1 : 0)
                        : prefix + QStringLiteral("none"));
    while (entries.size() > kMaxRememberedScans) entries.removeLast();
    q.setValue(kBaseCuts, entries);
}

}  // namespace fp::app
