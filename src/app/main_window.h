#pragma once
// The main window, the controller between the document and the widgets: the four-up views (ui/main_window.ui),
// the threshold and surface settings, opening (menu, recent files, drag and drop, command line) with the read
// off the GUI thread, and the export with its per-stage progress, Cancel and result. Keeps what it shows in step
// with the document: the status bar, the 3D preview marked out of date, Export disabled with the reason; remembers
// the choices per scan (by content) and the window geometry.
#include <QMainWindow>

#include <memory>
#include <optional>

#include "app/app_settings.h"
#include "app/background_task.h"
#include "app/scan_document.h"

class QProgressBar;
class QTimer;

namespace Ui {
class MainWindow;
}

namespace fp::app {

class ElidedLabel;
class AutomaticPrintCheck;
class ExportController;
struct ExportOutcome;
class MeshView;
class PrintMaskPreview;
class PrintPrepPanel;
class RegionEditor;
class ScanPanel;
class SliceView;
class UserDialogs;
class VolumeTextures;
class VoxelSource;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a volume file as File → Open, a recent file, a drop or the command line do: read on a worker
    /// thread; on failure an error dialog, and the previous volume stays loaded.
    void openFile(const QString& path);
    /// Presses Export.
    void startExport();
    /// Why Export is disabled ("Open a scan first", "Nothing would print: …"); empty when it is enabled.
    QString exportBlockedReason() const;
    /// True while the 3D preview shows an export made with other settings than the current ones.
    bool previewOutOfDate() const;
    /// The content key of the loaded scan (scan_memory.h); empty before one is loaded.
    QString scanKey() const { return m_scan_key; }
    /// Replaces the dialogs (tests answer them without a modal loop).
    void setDialogs(std::unique_ptr<UserDialogs> dialogs);

    ScanDocument* document() const { return m_document; }
    SliceView* sliceView(SliceAxis axis) const;
    MeshView* meshView() const;
    ExportController* exporter() const { return m_exporter; }
    AutomaticPrintCheck* automaticPrintCheck() const { return m_automatic_check; }
    PrintMaskPreview* printMaskPreview() const { return m_preview; }
    RegionEditor* regionEditor() const { return m_region_editor; }
    PrintPrepPanel* printPrepPanel() const { return m_prep_panel; }
    VoxelSource* voxelSource() const { return m_voxel_source; }
    ScanPanel* scanPanel() const { return m_scan_panel; }
    const VolumeTextures& textures() const { return *m_textures; }
    bool loading() const { return m_load_task->running(); }

signals:
    void volumeLoaded(const QString& path);
    void loadFailed(const QString& path, const QString& message);
    void exportFinished(const QString& stl_path);
    void exportFailed(const QString& message);
    void exportCancelled();

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

private:
    void setUpViews();
    void setUpSidePanel();
    void setUpStatusBar();
    void setUpMenus();
    void setUpPrintPreparation();
    void setUpScanPanel();
    void fitSidePanel();
    /// The status bar's message (right side; the left shows the voxel under the mouse).
    void showMessage(const QString& text);
    void chooseFile();
    void chooseScanFolder();
    void chooseExportFolder();
    void showExportFolder();
    void onVolumeRead(const QString& path, std::shared_ptr<const fp::Volume> volume, const QString& key);
    void applyRememberedChoices();
    void rememberChoices();
    void updatePreviewStale();
    void onVolumeChanged();
    void onCursorChanged();
    void showVoxelInfo(std::optional<Voxel> voxel);
    void refreshVoxelInfo();
    void onSmoothingMethodChosen();
    void saveSurfaceSettings();
    void updateRecentMenu();
    void updateBusy();
    void onExportFinished(const ExportOutcome& outcome);
    void onWriteFailed(const QString& path, const QString& message);

    std::unique_ptr<Ui::MainWindow> m_ui;
    ScanDocument* m_document;
    std::shared_ptr<VolumeTextures> m_textures;
    PrintMaskPreview* m_preview;
    ExportController* m_exporter;
    AutomaticPrintCheck* m_automatic_check = nullptr;
    BackgroundTask* m_load_task;
    struct LoadResult;  // filled on the pool thread
    std::shared_ptr<LoadResult> m_load_result;
    QString m_loading_path;
    QString m_queued_path;
    std::unique_ptr<UserDialogs> m_dialogs;
    AppSettings m_settings;
    ElidedLabel* m_voxel_label = nullptr;
    ElidedLabel* m_message_label = nullptr;
    QProgressBar* m_load_progress = nullptr;
    RegionEditor* m_region_editor = nullptr;
    PrintPrepPanel* m_prep_panel = nullptr;
    VoxelSource* m_voxel_source = nullptr;  // the 4D frame and speckle filter of the shown voxels
    ScanPanel* m_scan_panel = nullptr;
    std::optional<Voxel> m_hovered;       // the voxel under the mouse, if any
    QString m_scan_key;                   // scanContentKey() of the loaded scan
    QTimer* m_remember_timer = nullptr;   // coalesces per-scan saves while the slider moves
    QString m_nothing_to_print;           // the preview's plain reason, empty while something would print
    QString m_last_export_folder;
    struct ExportedWith {                 // what the mesh in the 3D preview was built from
        quint64 volume_generation;
        fp::PipelineOptions options;
    };
    std::optional<ExportedWith> m_exported_with;   // of the mesh shown
    std::optional<ExportedWith> m_exporting_with;  // of the export running
};

}  // namespace fp::app
