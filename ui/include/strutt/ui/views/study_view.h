#pragma once
// Study tab (issue #16 item 5): a design study of the edited scene in the app. Up to two varied
// scene paths (full factorial, or random samples: uniform over the ranges or normal, seeded),
// an operating range of f_m, the metrics asked for (core runStudy:
// unstable fraction, margin to the nearest unstable interval, largest Floquet exponent, and from
// nonlinear speed sweeps the largest u_rms and the contact-loss fraction), run on the thread
// pool with progress and cancel. The plot shows every design as a point (x and y: a varied path
// or a metric; colour: a metric), the Pareto front of the two plotted metrics marked (both
// minimised, margin maximised), or as a polyline across every column (parallel coordinates); a click loads the nearest design into the editor as one undoable
// edit. PNG / SVG of the plot and the study CSV (the rows of strutt-cli study) export.

#include <QString>
#include <QWidget>
#include <atomic>
#include <memory>
#include <optional>
#include <stop_token>
#include <vector>

#include "strutt/scene/scene.h"
#include "strutt/study/study.h"
#include "strutt/ui/plots/exportable_view.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTimer;

namespace strutt::ui {

class PlotView;
namespace detail {
class PlotChart;
}

class StudyView : public QWidget, public ExportableView {
    Q_OBJECT

public:
    explicit StudyView(QWidget* parent = nullptr);
    ~StudyView() override;

    /// The base scene of the next study (the edited scene); resets the paths' ranges when the
    /// model kind changes.
    void setScene(const strutt::Scene& scene);
    /// The spec the controls describe (not validated).
    [[nodiscard]] strutt::StudySpec spec() const;
    /// Replaces the controls' values by spec's first two grid axes (or random axes, uniform or
    /// normal, with the samples and seed), fm range and metrics.
    void setSpec(const strutt::StudySpec& spec);
    /// Starts the study of the controls (false, with message(), when the spec is invalid).
    bool run();
    void cancel();
    [[nodiscard]] bool isRunning() const { return m_running; }
    [[nodiscard]] const std::optional<strutt::StudyResult>& result() const { return m_result; }
    [[nodiscard]] const strutt::StudySpec& resultSpec() const { return m_resultSpec; }
    [[nodiscard]] QString message() const;
    /// Plot choices: "design value" columns (varied paths) then metric columns.
    [[nodiscard]] QStringList plotColumns() const;
    void setPlotColumns(const QString& x, const QString& y, const QString& colour);
    /// The plot kind: every design a point over two columns, or (parallel coordinates) every
    /// design a polyline across all columns, each column scaled to its own min ... max.
    enum class PlotKind { Scatter, ParallelCoordinates };
    void setPlotKind(PlotKind kind);
    [[nodiscard]] PlotKind plotKind() const;
    /// Parallel coordinates: each plotted column with its range, and each design's scaled value
    /// (v - min) / (max - min) in [0, 1] per column (NaN where it has none; 0.5 for a column of
    /// one value). Rows in design order.
    struct ParallelColumns {
        QStringList columns;
        std::vector<double> lo, hi;
        std::vector<long long> designs;
        std::vector<std::vector<double>> scaled;  ///< [design row][column]
    };
    [[nodiscard]] ParallelColumns parallelColumns() const;
    /// The design indices on the Pareto front of the plotted x and y (empty unless both are metrics).
    [[nodiscard]] std::vector<long long> paretoFront() const;
    [[nodiscard]] PlotView* plotView() const { return m_plot; }
    /// The study's design nearest (in pixels) to a data point of the plot; -1 without one.
    [[nodiscard]] long long designNear(QPointF value) const;

    // ExportableView
    [[nodiscard]] QString exportName() const override { return QStringLiteral("study"); }
    [[nodiscard]] bool hasExportableResult() const override { return m_result.has_value(); }
    void paintExport(QPainter& painter, const QRectF& target) const override;
    /// The study CSV of strutt-cli study (header design, varied paths, metric columns, status).
    [[nodiscard]] QString csvText() const override;

signals:
    /// A click on the plot chose a design: its scene (base scene with the design's values).
    void designChosen(const strutt::Scene& scene, long long design);
    void resultChanged();
    void progressChanged(double fraction);

private:
    struct Axis {
        QComboBox* path = nullptr;
        QDoubleSpinBox* min = nullptr;  ///< grid / uniform: from; normal: the mean
        QDoubleSpinBox* max = nullptr;  ///< grid / uniform: to; normal: the standard deviation
        QSpinBox* count = nullptr;      ///< grid only
        QLabel* minLabel = nullptr;
        QLabel* maxLabel = nullptr;
    };
    void updateDesignKind();
    void buildControls();
    void fillPaths();
    void resetRange(Axis& axis);
    void onFinished(strutt::StudyResult result, quint64 generation);
    void refreshPlot();
    [[nodiscard]] detail::PlotChart* buildChart() const;
    [[nodiscard]] detail::PlotChart* buildParallelChart() const;
    [[nodiscard]] int colourClass(const strutt::StudyRow& row, double lo, double hi) const;
    [[nodiscard]] std::optional<double> columnValue(const strutt::StudyRow& row, const QString& column) const;

    strutt::Scene m_scene;
    std::string m_sceneKey;
    strutt::StudySpec m_resultSpec;
    strutt::Scene m_resultScene;
    std::optional<strutt::StudyResult> m_result;
    QString m_message;
    Axis m_axes[2];
    QDoubleSpinBox* m_fmMin = nullptr;
    QDoubleSpinBox* m_fmMax = nullptr;
    QSpinBox* m_fmCount = nullptr;
    QDoubleSpinBox* m_operatingFm = nullptr;
    QCheckBox* m_metricBoxes[5] = {};
    QComboBox* m_designKind = nullptr;  ///< full factorial | random uniform | random normal
    QSpinBox* m_samples = nullptr;
    QSpinBox* m_seed = nullptr;
    int m_shownKind = 0;  ///< the design kind the range boxes hold values for
    QPushButton* m_runButton = nullptr;
    QPushButton* m_cancelButton = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_status = nullptr;
    QComboBox* m_xColumn = nullptr;
    QComboBox* m_yColumn = nullptr;
    QComboBox* m_colourColumn = nullptr;
    QComboBox* m_plotKind = nullptr;
    PlotView* m_plot = nullptr;
    QTimer* m_progressTimer = nullptr;  ///< runs only while a study runs
    bool m_running = false;
    quint64 m_generation = 0;
    std::shared_ptr<std::stop_source> m_stop;
    std::shared_ptr<std::atomic<double>> m_fraction;
};

}  // namespace strutt::ui
