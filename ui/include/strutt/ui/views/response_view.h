#pragma once
// Response view (issue #5): a transient of Eq. (13) (core simulateResponse, in the background)
// with the dynamic transmission error u(t) or another chosen DOF, the growth envelope
// x_s +- a e^{sigma t} with the Floquet exponent sigma of the linear system at the same fm (core
// computeFloquet; drawn only when sigma > 0, x_s the static solution the run started from, a
// chosen so that the line touches the largest peak of |x - x_s| e^{-sigma t} in the second half
// of the record, where the dominant Floquet solution has outgrown the rest), shading where the
// pairs are out of drive contact (gap / back contact), and the Hann-windowed amplitude spectrum
// of the signal with the mesh harmonics k fm and the natural frequencies marked. Both plots are
// Qt Charts (issue #14) in PlotViews: zoom, pan, hover read-out of the nearest sample / bin.

#include <QPointF>
#include <QString>
#include <QVector>
#include <QWidget>
#include <optional>

#include "strutt/floquet/floquet.h"
#include "strutt/model/model.h"
#include "strutt/response/response.h"
#include "strutt/scene/scene.h"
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

class ResponseView : public QWidget, public ExportableView {
    Q_OBJECT

public:
    /// Signals the combo box offers (Mesh deflection = u + y1 - y2, MeshForce = sum P_i).
    enum class Signal { U = 0, X1 = 1, Y1 = 2, X2 = 3, Y2 = 4, Delta = 5, MeshForce = 6 };

    /// Everything one run produced (the transient, the Floquet exponent, the spectra).
    struct Run {
        strutt::Scene scene;
        strutt::ResponseSpec spec;
        strutt::ResponseResult response;
        std::optional<strutt::FloquetResult> floquet;  ///< absent when it could not be computed
        std::vector<double> naturalFrequencies;       ///< rotational modes, cycles per time unit
        /// Per Signal: single-sided amplitude spectrum of the signal minus its mean, Hann window
        /// over the whole record; amplitude[j] at j * resolution.
        QVector<QVector<double>> spectra;
        double resolution = 0.0;
    };

    explicit ResponseView(QWidget* parent = nullptr);
    ~ResponseView() override;

    /// Inputs of the next runs except fm and periods (defaults: strutt-cli response's: model
    /// from effects.contact_loss, static load on, static solution + perturbation, 50 samples
    /// per period, rtol 1e-10). When the scene has no load torque and the template perturbs
    /// nothing, u starts at 1e-3 x the pinion base radius (else the response is identically 0).
    void setSpecTemplate(const strutt::ResponseSpec& spec) { m_template = spec; }
    [[nodiscard]] const strutt::ResponseSpec& specTemplate() const { return m_template; }
    /// The spec a run with these inputs uses (what showTransient passes to simulateResponse).
    [[nodiscard]] strutt::ResponseSpec specFor(const strutt::Scene& scene, double fm, double periods) const;

    /// Starts the transient in the background; a run still going is superseded (its result is
    /// dropped). Clears the shown result.
    void showTransient(const strutt::Scene& scene, double fm, double periods);
    void cancel();
    [[nodiscard]] bool isRunning() const;
    [[nodiscard]] int runsInFlight() const;

    void setSignal(Signal signal);
    [[nodiscard]] Signal signal() const { return m_signal; }
    [[nodiscard]] QComboBox* signalBox() const { return m_signalBox; }

    [[nodiscard]] const std::optional<Run>& run() const { return m_run; }
    [[nodiscard]] QString message() const { return m_message; }

    /// The transient (top) and spectrum (bottom) plots on screen.
    [[nodiscard]] PlotView* timeView() const { return m_timeView; }
    [[nodiscard]] PlotView* spectrumView() const { return m_spectrumView; }
    /// Fresh charts of the shown result (what the screen and the export draw): the transient
    /// (a message chart without a result) and the spectrum (nullptr without a result).
    [[nodiscard]] detail::PlotChart* buildTimeChart() const;
    [[nodiscard]] detail::PlotChart* buildSpectrumChart() const;

    // ExportableView
    [[nodiscard]] QString exportName() const override { return QStringLiteral("response"); }
    [[nodiscard]] bool hasExportableResult() const override { return m_run.has_value(); }
    void paintExport(QPainter& painter, const QRectF& target) const override;
    /// "t,u,x1,y1,x2,y2,c1,c2[,c3],delta,mesh_force" as strutt-cli response.
    [[nodiscard]] QString csvText() const override;

signals:
    void finished();
    void failed(const QString& message);
    void runningChanged(bool running);
    /// "Export…" in a plot's context menu.
    void exportRequested();

private:
    void setRunning(bool running);
    void refresh();
    /// New charts into the views; keepZoom when only the signal changed.
    void rebuildCharts(bool keepZoom);
    [[nodiscard]] QString timeReadout(const detail::PlotChart& chart, QPointF value) const;
    [[nodiscard]] QString spectrumReadout(const detail::PlotChart& chart, QPointF value) const;

    strutt::ResponseSpec m_template;
    Signal m_signal = Signal::U;
    std::optional<Run> m_run;
    QString m_message = QStringLiteral("No transient computed yet");
    detail::ViewJob<Run>* m_job = nullptr;
    QComboBox* m_signalBox = nullptr;
    QLabel* m_status = nullptr;
    QProgressBar* m_busy = nullptr;
    QPushButton* m_cancel = nullptr;
    PlotView* m_timeView = nullptr;
    PlotView* m_spectrumView = nullptr;
    double m_scales[3] = {1, 1, 1};  ///< unit factors of t, the signal and the spectrum (read-outs)
};

}  // namespace strutt::ui
