// The Stability tab's runs: the debounced full chart after an edit, and the live previews
// while a slider is dragged (issue #15 item 6). Split from main_window.cpp.
#include <QElapsedTimer>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <algorithm>
#include <cmath>

#include "strutt/scene/scene_paths.h"
#include "strutt/ui/editor/scene_editor.h"
#include "strutt/ui/stability/chart_axis_panel.h"
#include "strutt/ui/stability/chart_job_runner.h"
#include "strutt/ui/stability/stability_tab.h"
#include "strutt/ui/window/main_window.h"
#include "stability/tongue_overlays.h"

namespace strutt::ui {
namespace {

constexpr int kProgressSteps = 1000;

/// The cells a live preview can have at a measured wall time per cell.
int budgetCells(double secondsPerCell) {
    return static_cast<int>(std::clamp(MainWindow::kPreviewBudgetSeconds / secondsPerCell,
                                       static_cast<double>(MainWindow::kMinPreviewCells),
                                       static_cast<double>(MainWindow::kPreviewCells)));
}

}  // namespace

// --- Chart ------------------------------------------------------------------------------------

void MainWindow::onSceneEdited(const strutt::Scene& scene) {
    axisPanel()->setScene(scene);
    m_autosaveDirty = true;
    if (!m_crashed) m_autosaveDelayTimer->start();
    // Edits the Floquet analysis never reads (load, backlash, contact loss, name) keep the chart.
    const bool sameChart = (m_chartCurrent || m_runner->isRunning()) &&
                           stabilityInputs(scene) == stabilityInputs(m_chartScene);
    if (!sameChart) {
        scheduleChart();
        if (m_editor->isDragging()) schedulePreview();
    }
    if (sameChart && scene.load.operatingFm != m_shownOperatingFm) {
        // The operating speed is read by no analysis: the chart stays, its line and the status move.
        m_stability->setOverlays(withOperatingLine(m_baseOverlays));
        if (m_chartCurrent) setMessage(m_chartMessage + designPointText());
    }
    m_shownOperatingFm = scene.load.operatingFm;
    emit sceneChanged(scene);
}

void MainWindow::scheduleChart() {
    m_chartCurrent = false;
    m_runner->cancel();
    setRunning(true);
    m_rerunTimer->start();
    updateTitle();
}

void MainWindow::runChart() {
    m_chartScene = scene();
    m_chartSpec = axisPanel()->spec(m_resolution);
    if (const auto errors = m_chartSpec.validate(m_chartScene); !errors.empty()) {
        onFailed(QString::fromStdString(formatErrors(errors)));
        return;
    }
    // The multiple-scales tongues, then the design point: the scene's own value of each axis
    // that is a scene field, as a solid line labelled "scene ..." (issue #13: how far the
    // design is from the nearest tongue). Last, so the hover's tongue pairs stay intact.
    QVector<ChartOverlayCurve> overlays = tongueOverlays(m_chartScene, m_chartSpec);
    for (const ChartAxis* axis : {&m_chartSpec.x, &m_chartSpec.y}) {
        if (axis->isFm()) continue;
        const auto value = numericField(m_chartScene, axis->name);
        const ChartAxis& other = axis == &m_chartSpec.x ? m_chartSpec.y : m_chartSpec.x;
        if (!value || *value < std::min(axis->min, axis->max) || *value > std::max(axis->min, axis->max)) continue;
        ChartOverlayCurve line;
        line.label = tr("scene %1 = %2").arg(QString::fromStdString(axis->name)).arg(*value, 0, 'g', 6);
        line.dashed = false;
        for (const double t : {other.min, other.max})
            line.points.push_back(axis == &m_chartSpec.y ? QPointF(t, *value) : QPointF(*value, t));
        overlays.push_back(line);
    }
    m_baseOverlays = overlays;
    m_stability->setOverlaysForNextChart(withOperatingLine(overlays));
    m_progressBar->setValue(0);
    setMessage(tr("Computing %1 x %2 cells...").arg(m_chartSpec.x.count).arg(m_chartSpec.y.count));
    m_runner->start(m_chartScene, m_chartSpec);
}

QVector<ChartOverlayCurve> MainWindow::withOperatingLine(QVector<ChartOverlayCurve> overlays) const {
    // The design's operating speed (load.operating_fm) as a solid line across an fm axis; with
    // the scene's value of the other axis it marks the design point (issue #13).
    const double fmOp = scene().load.operatingFm;
    for (const ChartAxis* axis : {&m_chartSpec.x, &m_chartSpec.y}) {
        if (!axis->isFm() || !(fmOp > 0.0) || fmOp < std::min(axis->min, axis->max) || fmOp > std::max(axis->min, axis->max))
            continue;
        const ChartAxis& other = axis == &m_chartSpec.x ? m_chartSpec.y : m_chartSpec.x;
        ChartOverlayCurve line;
        const FrequencyUnit unit = axisPanel()->frequencyUnit();
        line.label = unit == FrequencyUnit::Rpm ? tr("operating n1 = %1 rpm").arg(fmOp * frequencyFactor(unit, scene()), 0, 'g', 6)
                                                : tr("operating f_m = %1").arg(fmOp, 0, 'g', 6);
        line.dashed = false;
        for (const double t : {other.min, other.max})
            line.points.push_back(axis == &m_chartSpec.x ? QPointF(fmOp, t) : QPointF(t, fmOp));
        overlays.push_back(line);
    }
    return overlays;
}

void MainWindow::onPartial(std::shared_ptr<const strutt::StabilityChart> chart) {
    m_shownScene = m_chartScene;
    m_shownSpec = m_chartSpec;
    m_stability->showChart(std::move(chart), m_chartScene, true);
}

void MainWindow::onFinished(const strutt::ui::ChartResult& result) {
    const std::shared_ptr<const strutt::StabilityChart> shared = result.chart;  // outlives the call
    const strutt::StabilityChart& chart = *shared;
    m_shownScene = m_chartScene;
    m_shownSpec = m_chartSpec;
    m_stability->showChart(shared, m_chartScene, false, result.cellImage);
    setRunning(false);
    m_progressBar->setValue(kProgressSteps);
    m_chartCurrent = chart.status != Status::Cancelled;
    if (m_chartCurrent && chart.computedCells > 0 && chart.seconds > 0.0)
        m_secondsPerCell = chart.seconds / chart.computedCells;  // the first preview plans with it
    m_chartMessage = tr("Chart: %1 cells in %2 s (boundaries %3 s)")
                         .arg(chart.computedCells)
                         .arg(chart.seconds, 0, 'f', 2)
                         .arg(chart.boundarySeconds, 0, 'f', 2);
    setMessage(m_chartMessage + designPointText());
    if (m_chartCurrent) emit chartFinished();
}

void MainWindow::onFailed(const QString& message) {
    setRunning(false);
    m_lastError = message;
    setMessage(tr("Chart failed: %1").arg(message));
}

void MainWindow::onProgress(double fraction) {
    m_progressBar->setValue(static_cast<int>(std::lround(fraction * kProgressSteps)));
}

void MainWindow::setRunning(bool running) {
    m_cancelButton->setEnabled(running);
    if (running) m_progressBar->setValue(0);
}

// --- Live previews of a slider drag (issue #15 item 6) ---------------------------------------

strutt::ChartSpec MainWindow::previewSpec(strutt::ChartSpec spec, int maxCells) {
    maxCells = std::max(4, maxCells);
    const double cells = static_cast<double>(spec.x.count) * spec.y.count;
    if (cells > maxCells) {
        const double f = std::sqrt(maxCells / cells);
        spec.x.count = std::max(2, static_cast<int>(std::floor(spec.x.count * f)));
        spec.y.count = std::max(2, static_cast<int>(std::floor(spec.y.count * f)));
        // A very elongated grid (2 x 10^5) keeps at most maxCells all the same.
        while (static_cast<double>(spec.x.count) * spec.y.count > maxCells)
            (spec.x.count >= spec.y.count ? spec.x.count : spec.y.count) -= 1;
    }
    spec.coarseStride = 1;
    spec.boundaries = false;
    spec.identifyTongues = false;
    spec.probeNarrowTongues = false;
    spec.refine = strutt::ChartRefine::Off;
    spec.workOrder.clear();
    return spec;
}

void MainWindow::onDragStarted() {
    // Plan the drag's previews with the measured cost of a cell (the last full chart's or the
    // last previews').
    m_previewCells = m_secondsPerCell > 0.0 ? budgetCells(m_secondsPerCell) : kPreviewCells;
}

void MainWindow::wirePreview() {
    m_previewRunner = new ChartJobRunner(this);
    connect(m_previewRunner, &ChartJobRunner::finishedResult, this, &MainWindow::onPreviewFinished);
    // A preview that cannot run (the spec rejects the dragged value) shows nothing; the full
    // chart's run reports the error.
    connect(m_previewRunner, &ChartJobRunner::failed, this, [this](const QString&) {
        if (m_previewPending && m_editor->isDragging()) startPreview();
    });
    connect(m_editor, &SceneEditor::sliderDragStarted, this, &MainWindow::onDragStarted);
    connect(m_editor, &SceneEditor::sliderDragFinished, this, &MainWindow::onDragFinished);
}

void MainWindow::schedulePreview() {
    // Cancel and restart a young preview (it has done little work on a value now stale); let an
    // older one finish, and start the newest value when it is shown. Never more than one
    // preview runs or waits.
    if (!m_previewRunner->isRunning() || m_previewClock.elapsed() < kPreviewRestartMs) {
        startPreview();
    } else {
        m_previewPending = true;
    }
}

void MainWindow::startPreview() {
    m_previewPending = false;
    m_previewScene = scene();
    m_previewSpec = previewSpec(axisPanel()->spec(m_resolution), previewCells());
    if (!m_previewSpec.validate(m_previewScene).empty()) {
        m_previewRunner->cancel();
        return;
    }
    m_previewClock.start();
    m_previewRunner->start(m_previewScene, m_previewSpec);  // cancels the one running
}

void MainWindow::onPreviewFinished(const strutt::ui::ChartResult& result) {
    // The full chart (or its coarse pass) of a newer scene wins over a late preview.
    if (m_chartCurrent || !m_editor->isDragging()) return;
    m_shownScene = m_previewScene;
    m_shownSpec = m_previewSpec;
    const strutt::StabilityChart& chart = *result.chart;
    if (chart.computedCells > 0 && chart.seconds > 0.0) {  // the cost the next drag plans with
        const double perCell = chart.seconds / chart.computedCells;
        m_secondsPerCell = m_secondsPerCell > 0.0 ? 0.5 * (m_secondsPerCell + perCell) : perCell;
        if (chart.seconds > 1.5 * kPreviewBudgetSeconds)  // too slow for this drag: only ever shrink
            m_previewCells = std::min(m_previewCells, budgetCells(perCell));
    }
    m_stability->showChart(result.chart, m_previewScene, true, result.cellImage);
    ++m_previewsShown;
    emit previewShown(result.chart->seconds);
    if (m_previewPending) startPreview();
}

void MainWindow::onDragFinished() {
    // The drag ends: no more previews; the full chart of the released value starts now.
    m_previewPending = false;
    m_previewRunner->cancel();
    if (m_rerunTimer->isActive()) {
        m_rerunTimer->stop();
        runChart();
    }
}

}  // namespace strutt::ui
