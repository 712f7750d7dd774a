#pragma once
// Accuracy view (issue #5): the work-precision diagram of the current scene at one mesh
// frequency (core computeWorkPrecision: every Floquet method over its accuracy range, true
// relative monodromy error against the expm 1e-15 reference vs median seconds per monodromy,
// log-log, one curve per method, DiffEqDevTools style), computed in the background, with the
// Floquet setting in use (method + tol) marked on it. The diagram is a Qt Charts log-log plot
// (issue #14, QT-CHARTS.md §5) in a PlotView: zoom, pan, the nearest point's numbers on hover.

#include <QString>
#include <QWidget>
#include <memory>
#include <optional>

#include "strutt/floquet/floquet.h"
#include "strutt/scene/scene.h"
#include "strutt/ui/plots/exportable_view.h"
#include "strutt/accuracy/work_precision.h"

class QLabel;
class QProgressBar;
class QPushButton;

namespace strutt::ui {

class PlotView;
namespace detail {
template <class Result>
class ViewJob;
class PlotChart;
}  // namespace detail

class AccuracyView : public QWidget, public ExportableView {
    Q_OBJECT

public:
    explicit AccuracyView(QWidget* parent = nullptr);
    ~AccuracyView() override;

    /// Methods, timing budget (defaults: all four methods + auto, 0.02 s per setting).
    void setOptions(const strutt::WorkPrecisionOptions& options) { m_options = options; }
    [[nodiscard]] const strutt::WorkPrecisionOptions& options() const { return m_options; }
    /// The Floquet setting the application uses; marked on the chart (repaint only).
    void setSettingInUse(const strutt::FloquetSettings& settings);
    [[nodiscard]] const strutt::FloquetSettings& settingInUse() const { return m_inUse; }

    /// Starts computing the diagram for scene at fm (ignored by Hill scenes) in the background;
    /// a run still going is superseded (its result is dropped). Clears the shown result.
    void start(const strutt::Scene& scene, double fm);
    /// Drops the current run's result; no finished()/failed() follows for it.
    void cancel();
    [[nodiscard]] bool isRunning() const;
    /// Runs whose worker has not returned yet (superseded / cancelled included).
    [[nodiscard]] int runsInFlight() const;

    [[nodiscard]] const std::optional<strutt::WorkPrecisionResult>& result() const { return m_result; }
    [[nodiscard]] double resultMeshFrequency() const { return m_resultFm; }
    /// The point marked as the setting in use (index into result()->points), or -1.
    [[nodiscard]] int markedPoint() const;
    [[nodiscard]] QString message() const { return m_message; }
    /// The diagram on screen.
    [[nodiscard]] PlotView* plotView() const { return m_plot; }
    /// A fresh chart of the result (home zoom): one line with markers per method, the requested
    /// tol dashed, the setting in use ringed and labelled; a message chart without a result.
    [[nodiscard]] std::unique_ptr<detail::PlotChart> buildChart() const;

    // ExportableView
    [[nodiscard]] QString exportName() const override { return QStringLiteral("work-precision"); }
    [[nodiscard]] bool hasExportableResult() const override { return m_result.has_value(); }
    void paintExport(QPainter& painter, const QRectF& target) const override;
    /// "method,setting,error,seconds,error_estimate,radius_error,matrix_products,status" as
    /// strutt-cli work-precision.
    [[nodiscard]] QString csvText() const override;

signals:
    void finished();
    void failed(const QString& message);
    void runningChanged(bool running);

private:
    void setRunning(bool running);
    void refresh();
    QString readout(const detail::PlotChart& chart, QPointF value) const;

    strutt::WorkPrecisionOptions m_options;
    strutt::FloquetSettings m_inUse;
    strutt::Scene m_resultScene;
    std::optional<strutt::WorkPrecisionResult> m_result;
    double m_resultFm = 0.0;
    QString m_message = QStringLiteral("No work-precision diagram computed yet");
    detail::ViewJob<strutt::WorkPrecisionResult>* m_job = nullptr;
    QLabel* m_status = nullptr;
    QProgressBar* m_busy = nullptr;
    QPushButton* m_cancel = nullptr;
    PlotView* m_plot = nullptr;
};

}  // namespace strutt::ui
