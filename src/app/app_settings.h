#pragma once
// What the application remembers between runs (QSettings): pipeline choices, the last folder, the export
// folder, recent files.
#include <QString>
#include <QStringList>

#include "core/segmentation/connected_components.h"
#include "core/mesh/smoothing.h"

namespace fp::app {

struct AppSettings {
    static constexpr int kMaxRecentFiles = 8;

    fp::SmoothingMethod smoothing_method = fp::SmoothingMethod::Laplacian;
    int smoothing_iterations = fp::defaultSmoothing(fp::SmoothingMethod::Laplacian).iterations;
    fp::Connectivity connectivity = fp::Connectivity::Six;
    QString last_folder;
    QString export_folder;     ///< chosen by the user, or when the program's folder is not writable; empty: none
    QStringList recent_files;  ///< most recent first, at most kMaxRecentFiles
    bool automatic_check = true;  ///< "Check print" runs by itself when the settings rest (AutomaticPrintCheck)

    /// Reads the settings; values that are missing or out of range fall back to the thesis defaults.
    static AppSettings load();
    void save() const;
    /// Puts path first in recent_files (removing an older entry for it) and trims the list.
    void addRecentFile(const QString& path);
};

}  // namespace fp::app
