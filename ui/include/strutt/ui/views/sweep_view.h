#pragma once
// Sweep view (issue #5): speed sweeps up and down in mesh frequency (core runSweep, Liu & Parker
// Sec. 5.6 / Fig. 12) in the background with progress and cancel: RMS DTE over fm for both
// directions (jumps and hysteresis), the contact-loss fraction, and a Campbell diagram
// (response frequency vs mesh frequency, amplitude as marker size and colour) with the lines
// k fm and the natural frequencies of the mesh-averaged system. The plots are Qt Charts (issue
// #14) in PlotViews: RMS (or peak-to-peak) over contact loss share the x zoom, plot lefts aligned.

#include <QString>
#include <QWidget>
#include <atomic>
#include <memory>
#include <optional>

#include "strutt/scene/scene.h"
#include "strutt/response/sweep.h"
#include "strutt/ui/plots/exportable_view.h"

class QComboBox;
class QPainter;
class QLabel;
class QProgressBar;
class QPushButton;

namespace strutt::ui {

class PlotView;

namespace detail {
template <class Result>
class ViewJob;
class PlotChart;
}

class SweepView : public QWidget, public ExportableView {
    Q_OBJECT

public:
    struct Result {
        strutt::Scene scene;
        strutt::SweepSpec spec;   ///< as given (direction ignored)
        strutt::SweepResult up;   ///< fmStart -> fmEnd
        strutt::SweepResult down; ///< fmEnd -> fmStart
    };

    explicit SweepView(QWidget* parent = nullptr);
    ~SweepView() override;

    /// Runs spec upwards, then downwards (spec.direction is ignored), in the background. A run
    /// still going is stopped (its cancel flag set) and its result dropped. Clears the result.
    void startSweep(const strutt::Scene& scene, const strutt::SweepSpec& spec);
    /// Stops the current run (core cancel flag); no finished()/failed() follows for it.
    void cancel();
    [[nodiscard]] bool isRunning() const;
    [[nodiscard]] int runsInFlight() const;

    /// Which sweep's spectra the Campbell diagram shows (default: down, as Liu & Parker).
    void setCampbellDirection(strutt::SweepDirection direction);
    [[nodiscard]] strutt::SweepDirection campbellDirection() const { return m_campbell; }

    /// What the top plot shows over fm: u_rms (Eq. 55, default) or the peak-to-peak u_max - u_min.
    enum class Measure { Rms = 0, PeakToPeak = 1 };
    void setMeasure(Measure measure);
    [[nodiscard]] Measure measure() const { return m_measure; }

    /// The plots on screen: u_rms (or peak-to-peak), contact loss, Campbell diagram.
    [[nodiscard]] PlotView* amplitudeView() const { return m_amplitudeView; }
    [[nodiscard]] PlotView* contactView() const { return m_contactView; }
    [[nodiscard]] PlotView* campbellView() const { return m_campbellView; }
    /// Fresh charts of the shown result (what the screen and the export draw); without a result
    /// the amplitude chart is a message chart and the others are nullptr.
    [[nodiscard]] detail::PlotChart* buildAmplitudeChart() const;
    [[nodiscard]] detail::PlotChart* buildContactChart() const;
    [[nodiscard]] detail::PlotChart* buildCampbellChart() const;

    [[nodiscard]] const std::optional<Result>& result() const { return m_result; }
    [[nodiscard]] QString message() const { return m_message; }

    // ExportableView
    [[nodiscard]] QString exportName() const override { return QStringLiteral("sweep"); }
    [[nodiscard]] bool hasExportableResult() const override { return m_result.has_value(); }
    void paintExport(QPainter& painter, const QRectF& target) const override;
    /// "direction,index,fm,u_rms,u_mean,u_max,u_min,contact_loss_fraction,rms_change,
    /// period_residual,steady,status,h1..hK": one row per speed, up sweep then down sweep, in
    /// visiting order; hk = |U(k fm)|.
    [[nodiscard]] QString csvText() const override;

signals:
    void finished();
    void failed(const QString& message);
    /// Fraction of both sweeps done, in [0, 1] (current run only).
    void progress(double fraction);
    void runningChanged(bool running);
    /// "Export…" in a plot's context menu.
    void exportRequested();
    /// A click on the amplitude or contact-loss plot: the swept speed nearest to it (the main
    /// window then shows the transient there).
    void speedPicked(double fm);

private:
    void setRunning(bool running);
    void refresh();
    /// New charts into the views; keepZoom keeps the zoom of the panels whose axes stay.
    void rebuildCharts(bool keepZoom);

    std::optional<Result> m_result;
    strutt::SweepDirection m_campbell = strutt::SweepDirection::Down;
    Measure m_measure = Measure::Rms;
    QString m_message = QStringLiteral("No speed sweep computed yet");
    detail::ViewJob<Result>* m_job = nullptr;
    std::shared_ptr<std::atomic<bool>> m_cancelFlag;
    QComboBox* m_direction = nullptr;
    QComboBox* m_measureBox = nullptr;
    QLabel* m_status = nullptr;
    QProgressBar* m_progress = nullptr;
    QPushButton* m_cancel = nullptr;
    PlotView* m_amplitudeView = nullptr;
    PlotView* m_contactView = nullptr;
    PlotView* m_campbellView = nullptr;
};

}  // namespace strutt::ui
