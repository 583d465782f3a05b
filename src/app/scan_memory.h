#pragma once
// The choices made for each scan (threshold, connectivity, smoothing, speckle filter), remembered in QSettings under a key
// from the scan's content, so the same scan reopened from another path or a copy gets them back.
#include <QString>

#include <optional>

#include "core/segmentation/connected_components.h"
#include "core/mesh/smoothing.h"
#include "core/segmentation/speckle_filter.h"
#include "core/volume.h"

namespace fp::app {

struct ScanChoices {
    int threshold = 128;
    fp::Connectivity connectivity = fp::Connectivity::Six;
    fp::SmoothingMethod smoothing_method = fp::SmoothingMethod::Laplacian;
    int smoothing_iterations = 40;
    fp::SpeckleFilter speckle_filter;  ///< None unless one was chosen
};

/// A hex SHA-256 of the voxels, their dimensions and spacing. Slow for big volumes: call it off the GUI thread.
QString scanContentKey(const fp::Volume& volume);

/// The choices remembered for key, if any (values out of range are dropped).
std::optional<ScanChoices> recallScanChoices(const QString& key);
/// Remembers choices for key; keeps the most recent kMaxRememberedScans scans.
void rememberScanChoices(const QString& key, const ScanChoices& choices);

constexpr int kMaxRememberedScans = 200;

}  // namespace fp::app
