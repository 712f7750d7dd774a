#pragma once
// The Strutt main window: wires the scene editor, the result tabs (Stability first, then the
// views the lead adds), the chart job runner, files, autosave and export.

#include <QElapsedTimer>
#include <QList>
#include <QMainWindow>
#include <QMetaType>
#include <QString>
#include <functional>
#include <memory>

#include "strutt/stability/chart.h"
#include "strutt/scene/scene.h"
#include "strutt/ui/stability/chart_defaults.h"

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QSettings;
class QTabWidget;
class QTimer;
class QUndoStack;

namespace strutt::ui {

class AutosaveSlot;
class ChartAxisPanel;
class ChartJobRunner;
struct ChartResult;
class ExportableView;
class SceneEditor;
class StabilityChartView;
class StabilityTab;

/// The answer to "save the changes?" before close / open / preset.
enum class UnsavedChoice { Save, Discard, Cancel };

/// Scene editor on the left (scroll area), result tabs on the right, status bar with the hover
/// read-out, progress and cancel. Every scene or axis change reruns the stability chart after a
/// short debounce, cancelling the previous run; the coarse preview is shown first.
///
/// Dialogs that would block (unsaved changes, recovery) go through injectable decision
/// functions, so tests never wait on a modal box. GUI thread only.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    using UnsavedDecider = std::function<UnsavedChoice(const QString& action)>;
    using RecoveryDecider = std::function<bool(const QString& autosaveFile, const QString& sourceFile)>;

    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // --- Result views -------------------------------------------------------------------
    /// Adds a result tab. view must also implement ExportableView (then it takes part in
    /// File > Export and Edit > Copy image); the window takes ownership. Returns false (and adds
    /// nothing) for a view that is not an ExportableView.
    bool addResultView(QWidget* view, const QString& title);
    /// The tab widgets in order; index 0 is the Stability tab.
    [[nodiscard]] QList<QWidget*> resultViews() const;
    /// The ExportableView of the current tab (never null: Stability at least).
    [[nodiscard]] ExportableView* currentExportableView() const;
    [[nodiscard]] QTabWidget* tabs() const { return m_tabs; }
    [[nodiscard]] StabilityTab* stabilityTab() const { return m_stability; }

    // --- Scene and chart ----------------------------------------------------------------
    /// Delay between the last edit and the start of the full chart (each edit restarts it).
    static constexpr int kChartDebounceMs = 150;
    /// Live previews during a slider drag (issue #15 item 6): at most this many cells (the
    /// 100 x 50 preview of the 400 x 200 chart), computed like the full chart (same tolerance
    /// and method) without the coarse pass, boundaries, tongue labels or refinement.
    static constexpr int kPreviewCells = 100 * 50;
    /// A drag step arriving while a preview computes cancels and restarts it when that preview
    /// started less than this long ago; an older one finishes and the newest value (only the
    /// newest: nothing is queued) starts the moment it is shown. So a preview is shown at least
    /// every kPreviewRestartMs + one preview's time, however fast the slider moves: with the
    /// budget below and its 1.5x overrun, 6 + 22.5 ms < 33 ms (at 12 it was 34.5 ms, and 34.7 ms
    /// was measured; docs/PERFORMANCE.md "Slider drag and event-loop latency, 2026-12-25").
    static constexpr int kPreviewRestartMs = 6;
    /// What one live preview may cost to compute: its cell count is this over the measured
    /// cost of a cell (the last previews', at first the last full chart's), so that previews
    /// keep up with the drag on a slow machine too; at least kMinPreviewCells.
    static constexpr double kPreviewBudgetSeconds = 0.015;
    static constexpr int kMinPreviewCells = 20 * 10;
    /// The spec of the live previews of a chart spec: the same axes and settings, the counts
    /// scaled by one factor to at most maxCells cells (at least 2 per axis), no coarse pass, no
    /// boundaries, no tongue identification, no narrow-tongue probe, refinement off.
    [[nodiscard]] static strutt::ChartSpec previewSpec(strutt::ChartSpec full, int maxCells = kPreviewCells);
    /// The cell count of the next live preview (kMinPreviewCells ... kPreviewCells). Chosen at
    /// the start of a drag; during it, it only shrinks (a preview over 1.5x its budget), so that
    /// the preview grid, and with it the axes, stays the same from preview to preview.
    [[nodiscard]] int previewCells() const { return m_previewCells; }
    /// Live previews shown since the window was created.
    [[nodiscard]] int previewsShown() const { return m_previewsShown; }
    /// Chart grid size (tests use small ones); applies from the next run.
    void setChartResolution(ChartResolution resolution);
    /// Shows the scene (not undoable: clears the undo stack), resets the chart axes and reruns.
    void setScene(const strutt::Scene& scene);
    /// Returns false (and shows a message) for an unknown preset. No unsaved-changes prompt.
    bool loadPreset(const QString& name);
    /// Returns false, shows a message naming the problem and keeps the scene on failure. No
    /// unsaved-changes prompt; adds the file to the recent files.
    bool openFile(const QString& path);
    /// Atomic save (core saveScene: temporary file + fsync + rename); returns false, shows a
    /// message and leaves the previous file byte-identical on failure.
    bool saveFile(const QString& path);
    /// As the menu actions: ask about unsaved changes first (false when cancelled or failed).
    bool requestOpenFile(const QString& path);
    bool requestPreset(const QString& name);

    [[nodiscard]] const strutt::Scene& scene() const;
    [[nodiscard]] SceneEditor* sceneEditor() const { return m_editor; }
    [[nodiscard]] StabilityChartView* chartView() const;
    [[nodiscard]] ChartAxisPanel* axisPanel() const;
    [[nodiscard]] QUndoStack* undoStack() const { return m_undoStack; }
    /// The scene file ("" for a preset or an untitled scene).
    [[nodiscard]] QString currentFile() const { return m_file; }
    /// Unsaved changes (edits since the last save or load, or a recovered autosave).
    [[nodiscard]] bool isModified() const;
    /// True when the chart shown is the finished chart of the current scene.
    [[nodiscard]] bool isChartCurrent() const { return m_chartCurrent; }
    /// The text of the last error message shown (file, preset or chart errors).
    [[nodiscard]] QString lastError() const { return m_lastError; }
    [[nodiscard]] QString statusText() const;
    /// The scene of the chart cell (ix, iy) of the chart shown (the axis values applied) and
    /// its mesh frequency.
    [[nodiscard]] std::pair<strutt::Scene, double> sceneAtCell(int ix, int iy) const;
    /// The point the hover read-out reports for the axis coordinates (x, y) of the chart shown
    /// (core units): each coordinate rounded to the digits it is printed with (in the shown
    /// unit), so that the read-out, a click and `strutt-cli floquet` all use the same numbers.
    struct ReadoutPoint {
        double x = 0.0, y = 0.0;  ///< core units (fm in Hz)
        QString xText, yText;     ///< "f_m = 11.393 Hz", "mesh.epsilon = 0.19834"
    };
    [[nodiscard]] ReadoutPoint readoutPoint(double x, double y) const;
    /// "; nearest boundary along f_m at … (+x %); n1 = … rpm, T1 = … N·m, P = … kW" for the read-out.
    [[nodiscard]] QString operatingPointText(const ReadoutPoint& point) const;
    /// "; design point f_m = …, ε = …: σ = … (stable), nearest boundary along f_m …" for a scene
    /// with an operating f_m (load.operating_fm) on a chart over f_m; empty otherwise.
    [[nodiscard]] QString designPointText() const;
    /// overlays plus the operating-speed line of the edited scene (load.operating_fm).
    [[nodiscard]] QVector<ChartOverlayCurve> withOperatingLine(QVector<ChartOverlayCurve> overlays) const;
    /// The scene and fm at a read-out point (the axis values applied to the scene shown).
    [[nodiscard]] std::pair<strutt::Scene, double> sceneAtPoint(const ReadoutPoint& point) const;

    // --- Session: settings, recent files, prompts, autosave ---------------------------------
    /// Settings file (INI) instead of the default QSettings location; for tests.
    void setSettingsFile(const QString& iniFile);
    [[nodiscard]] std::unique_ptr<QSettings> settings() const;
    [[nodiscard]] QStringList recentFiles() const;
    /// Default: a modal Save / Discard / Cancel box.
    void setUnsavedChangesDecider(UnsavedDecider decider) { m_unsavedDecider = std::move(decider); }
    /// Asks (when modified) and saves if so chosen; true when the action may go on.
    bool maybeSave(const QString& action);
    /// Autosave directory (default AppDataLocation/autosave); for tests. Call before edits.
    void setAutosaveDirectory(const QString& dir);
    /// Autosave period while modified (default 60 s), besides the autosave after each edit.
    void setAutosaveInterval(int milliseconds);
    /// Delay of the autosave after each edit (debounced: restarted by every edit; default 2 s).
    void setAutosaveDelay(int milliseconds);
    /// The autosave file of this window (exists only while there are unsaved changes).
    [[nodiscard]] QString autosaveFile() const;
    /// Writes the autosave now if modified (atomic); returns whether a file was written.
    bool autosaveNow();
    /// Default: a modal Recover / Discard box.
    void setRecoveryDecider(RecoveryDecider decider) { m_recoveryDecider = std::move(decider); }
    /// Looks for autosaves of crashed sessions; offers the newest. Returns true when a scene was
    /// restored. Every crashed autosave is removed afterwards (the restored scene is this
    /// window's, autosaved by it).
    bool offerRecovery();
    /// Tests: behave as if the process died now (the autosave file stays and counts as crashed).
    void simulateCrashForTesting();

    // --- Export ---------------------------------------------------------------------------
    /// The export dialog for the current tab (not shown; exec()/open() it, or drive it).
    [[nodiscard]] class ExportDialog* createExportDialog();
    /// Edit > Copy image: the current view at the remembered export size and DPI.
    bool copyImage();
    /// File > Export all tabs: <exportName>.png (remembered size and DPI) and .csv of every tab
    /// with a result into folder (created if missing); returns the files written, in tab order.
    /// On a failure, error names it and the files written so far are returned.
    QStringList exportAllTabs(const QString& folder, QString* error = nullptr);

signals:
    /// The chart of the current scene has finished and is shown.
    void chartFinished();
    /// The user clicked a chart cell: the scene with the cell's axis values applied, and the
    /// mesh frequency (the x value when x is fm, else the panel's fm). For the Response view.
    void pointActivated(const strutt::Scene& sceneAtPoint, double fm);
    /// The edited scene changed (edit, undo, open, preset); for the result views.
    void sceneChanged(const strutt::Scene& scene);
    /// A live preview of a slider drag is shown; seconds: its computation (worker wall time).
    void previewShown(double seconds);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void buildMenus();
    void buildStatusBar();
    void rebuildRecentMenu();
    void scheduleChart();
    void runChart();
    void onSceneEdited(const strutt::Scene& scene);
    void onPartial(std::shared_ptr<const strutt::StabilityChart> chart);
    void onFinished(const strutt::ui::ChartResult& result);
    void onFailed(const QString& message);
    void onProgress(double fraction);
    void wirePreview();
    void schedulePreview();
    void startPreview();
    void onPreviewFinished(const strutt::ui::ChartResult& result);
    void onDragStarted();
    void onDragFinished();
    void onCellHovered(double x, double y, const strutt::ChartCell& cell);
    void onPointClicked(double x, double y);
    void setRunning(bool running);
    void setMessage(const QString& text);
    void showError(const QString& title, const QString& text);
    void openFileDialog();
    bool saveFileAs();
    bool save();
    void exportDialog();
    void exportAllTabsDialog();
    void updateTitle();
    void updateAutosave();
    void addRecent(const QString& path);

    QUndoStack* m_undoStack = nullptr;
    SceneEditor* m_editor = nullptr;
    QTabWidget* m_tabs = nullptr;
    StabilityTab* m_stability = nullptr;
    struct View {
        QWidget* widget;
        ExportableView* exportable;
    };
    QList<View> m_views;
    ChartJobRunner* m_runner = nullptr;
    ChartJobRunner* m_previewRunner = nullptr;  ///< live previews of a slider drag
    QElapsedTimer m_previewClock;               ///< since the running preview started
    bool m_previewPending = false;  ///< a drag step arrived after the running preview started
    int m_previewsShown = 0;
    double m_secondsPerCell = 0.0;  ///< measured wall time per chart cell (0: not yet)
    int m_previewCells = kPreviewCells;
    strutt::Scene m_previewScene;  ///< the scene and spec of the preview in flight
    strutt::ChartSpec m_previewSpec;
    QTimer* m_rerunTimer = nullptr;
    QTimer* m_autosaveTimer = nullptr;
    QTimer* m_autosaveDelayTimer = nullptr;  ///< debounced autosave after each edit
    QAction* m_resetZoomAction = nullptr;
    QMenu* m_recentMenu = nullptr;
    QLabel* m_messageLabel = nullptr;
    QLabel* m_statusLabel = nullptr;  ///< hover read-out
    QProgressBar* m_progressBar = nullptr;
    QPushButton* m_cancelButton = nullptr;
    ChartResolution m_resolution;
    strutt::Scene m_chartScene;  ///< the scene of the run in flight / shown
    strutt::ChartSpec m_chartSpec;
    strutt::Scene m_shownScene;  ///< the scene of the chart shown
    strutt::ChartSpec m_shownSpec;
    QString m_file;
    QString m_lastError;
    QString m_rejectionShown;  ///< the editor's rejection shown in the status bar, if any
    QString m_settingsFile;
    bool m_chartCurrent = false;
    bool m_recovered = false;  ///< restored from an autosave, not saved since
    bool m_autosaveDirty = false;  ///< edits since the last autosave
    bool m_crashed = false;        ///< simulateCrashForTesting(): leave the autosave behind
    QVector<ChartOverlayCurve> m_baseOverlays;  ///< tongues and scene lines of the shown chart
    QString m_chartMessage;                      ///< "Chart: N cells in …" of the shown chart
    double m_shownOperatingFm = 0.0;
    std::unique_ptr<AutosaveSlot> m_autosave;
    UnsavedDecider m_unsavedDecider;
    RecoveryDecider m_recoveryDecider;
};

}  // namespace strutt::ui

