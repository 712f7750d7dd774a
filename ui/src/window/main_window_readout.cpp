// MainWindow: the hover read-out of the stability chart and the click at the same point
// (issue #13: the numbers on screen agree with each other and with `strutt-cli floquet`).
#include <algorithm>
#include <cmath>
#include <vector>
#include <exception>
#include <optional>

#include "strutt/floquet/floquet.h"
#include "strutt/model/model.h"
#include "strutt/stability/boundary_search.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/ui/stability/chart_axis_panel.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/stability/stability_tab.h"

#include <QLabel>

namespace strutt::ui {
namespace {

/// Significant digits of the hover read-out's coordinates (the point it reports).
constexpr int kReadoutDigits = 5;

/// Crossings of the horizontal line y = ys with the chart's boundary polylines (the boundaries
/// are located to --boundary-tol of the axis span, far finer than a cell).
std::vector<double> boundaryCrossings(const StabilityChart& chart, double ys) {
    std::vector<double> out;
    for (const Polyline& line : chart.boundaries) {
        const std::size_t n = std::min(line.x.size(), line.y.size());
        for (std::size_t i = 1; i < n + (line.closed ? 1 : 0); ++i) {
            const std::size_t a = i - 1, b = i % n;
            const double ya = line.y[a], yb = line.y[b];
            if (!((ya - ys) * (yb - ys) <= 0.0) || ya == yb) continue;
            out.push_back(line.x[a] + (line.x[b] - line.x[a]) * (ys - ya) / (yb - ya));
        }
    }
    return out;
}

QString verdictText(Verdict verdict) {
    const auto name = verdictName(verdict);
    return QString::fromUtf8(name.data(), static_cast<int>(name.size()));
}

}  // namespace

MainWindow::ReadoutPoint MainWindow::readoutPoint(double x, double y) const {
    const StabilityChart& chart = m_stability->chart();
    const FrequencyUnit unit = axisPanel()->frequencyUnit();
    ReadoutPoint p;
    const auto one = [&](const ChartAxis& axis, double v, double& out, QString& text) {
        // Five significant digits in the shown unit; the point is the printed number itself.
        const double factor = axis.isFm() ? frequencyFactor(unit, m_shownScene) : 1.0;
        const QString shown = QString::number(v * factor, 'g', kReadoutDigits);
        out = shown.toDouble() / factor;
        if (!axis.isFm())
            text = QStringLiteral("%1 = %2").arg(QString::fromStdString(axis.name), shown);
        else if (unit == FrequencyUnit::Rpm)
            text = tr("n1 = %1 rpm").arg(shown);
        else if (m_shownScene.units == Units::SI)
            text = tr("f_m = %1 Hz").arg(shown);
        else
            text = tr("f_m = %1").arg(shown);
    };
    one(chart.x, x, p.x, p.xText);
    one(chart.y, y, p.y, p.yText);
    return p;
}

std::pair<strutt::Scene, double> MainWindow::sceneAtPoint(const ReadoutPoint& point) const {
    const StabilityChart& chart = m_stability->chart();
    Scene s = m_shownScene;
    double fm = m_shownSpec.fm;
    for (const auto& [axis, v] : {std::pair{&chart.x, point.x}, std::pair{&chart.y, point.y}}) {
        if (axis->isFm())
            fm = v;
        else
            setNumericField(s, axis->name, v);
    }
    return {s, fm};
}

void MainWindow::onCellHovered(double x, double y, const strutt::ChartCell& /*cell*/) {
    // The read-out is computed at the printed point with the settings of `strutt-cli floquet`
    // (FloquetSettings{}): one monodromy, well under a millisecond for the gear pair.
    const ReadoutPoint point = readoutPoint(x, y);
    QString text = point.xText + QStringLiteral(", ") + point.yText + QStringLiteral(": ");
    const auto [at, fmAt] = sceneAtPoint(point);
    const auto errors = validate(at);
    if (!errors.empty()) {
        text += tr("no valid scene here (%1)").arg(QString::fromStdString(errors.front().message));
        m_statusLabel->setText(text);
        m_statusLabel->setToolTip(text);
        return;
    }
    try {
        const FloquetResult r = computeFloquet(periodicSystem(at, fmAt), FloquetSettings{});
        text += QStringLiteral("\u03c3 = %1 (%2)")
                    .arg(r.floquetExponent, 0, 'g', 4)
                    .arg(verdictText(r.verdict));
        if (!r.multipliers.empty()) {
            const Multiplier& m = r.multipliers.front();
            text += QStringLiteral(", \u03bb\u2081 = %1\u00b7e^(%2 i)")
                        .arg(std::exp(m.logModulus), 0, 'g', 5)
                        .arg(m.argument, 0, 'f', 3);
        }
    } catch (const std::exception& e) {
        text += tr("Floquet analysis failed: %1").arg(QString::fromStdString(e.what()));
    }
    // The multiple-scales tongue the point lies in (the dashed overlays: low edge labelled,
    // high edge next).
    const auto& chart = m_stability->chart();
    const double xs = point.x, ys = point.y;
    const auto& overlays = m_stability->overlays();
    const auto edgeAt = [&](const ChartOverlayCurve& c, double& fmEdge) {
        for (int i = 1; i < c.points.size(); ++i) {
            const QPointF a = c.points[i - 1], b = c.points[i];
            if ((a.y() - ys) * (b.y() - ys) <= 0 && a.y() != b.y()) {
                fmEdge = a.x() + (b.x() - a.x()) * (ys - a.y()) / (b.y() - a.y());
                return true;
            }
        }
        return false;
    };
    for (int k = 0; chart.x.isFm() && k + 1 < overlays.size(); ++k) {
        if (overlays[k].label.isEmpty() || !overlays[k + 1].label.isEmpty()) continue;
        double lo = 0.0, hi = 0.0;
        if (edgeAt(overlays[k], lo) && edgeAt(overlays[k + 1], hi) && xs >= std::min(lo, hi) &&
            xs <= std::max(lo, hi)) {
            text += tr(", in %1 (theory)").arg(overlays[k].label);
            break;
        }
    }
    text += operatingPointText(point);
    m_statusLabel->setText(text);
    m_statusLabel->setToolTip(text);
}

QString MainWindow::operatingPointText(const ReadoutPoint& point) const {
    // Issue #13: how far the point is from the nearest stability boundary along f_m, and the
    // pinion speed, torque and power there (SI scenes; fm = z1 n1 / 60, P = T1 * 2 pi n1 / 60).
    const StabilityChart& chart = m_stability->chart();
    QString text;
    const bool fmOnX = chart.x.isFm(), fmOnY = chart.y.isFm();
    if (!fmOnX && !fmOnY) return text;
    const double fm = fmOnX ? point.x : point.y;
    const double other = fmOnX ? point.y : point.x;
    std::vector<double> crossings;
    if (fmOnX) {
        crossings = boundaryCrossings(chart, other);
    } else {
        StabilityChart swapped;
        for (const Polyline& line : chart.boundaries) swapped.boundaries.push_back({line.y, line.x, line.closed});
        crossings = boundaryCrossings(swapped, other);
    }
    const FrequencyUnit unit = axisPanel()->frequencyUnit();
    const double factor = frequencyFactor(unit, m_shownScene);
    if (!crossings.empty() && fm > 0.0) {
        const double guess = *std::min_element(crossings.begin(), crossings.end(), [fm](double a, double b) {
            return std::abs(a - fm) < std::abs(b - fm);
        });
        // The polylines join crossings of neighbouring grid rows by straight lines, so between
        // rows the boundary is located on the hovered line itself: march from the hovered side
        // (at most one cell before the guess) to one cell past it in quarter cells, then locate
        // the first verdict change to 1e-9 of its bracket (core locateBoundary; ~15 evaluations,
        // a few ms).
        const ChartAxis& fmAxis = fmOnX ? chart.x : chart.y;
        const double cell = (fmAxis.max - fmAxis.min) / std::max(1, fmAxis.count - 1);
        const double s = guess >= fm ? 1.0 : -1.0;
        const Scene at = sceneAtPoint(point).first;
        const auto evalAt = [&at](double f) {
            return evaluateCell([&at, f] { return periodicSystem(at, f); }, FloquetSettings{});
        };
        std::optional<BoundaryPoint> located;
        double a = std::abs(guess - fm) > cell ? guess - s * cell : fm;
        bool unstableA = evalAt(a).verdict == Verdict::Unstable;
        for (int k = 1; k <= 16 && !located; ++k) {
            const double b = a + s * 0.25 * cell;
            if (!(b > 0.0)) break;
            const bool unstableB = evalAt(b).verdict == Verdict::Unstable;
            if (unstableB != unstableA) located = locateBoundary(evalAt, a, b, 1e-9);
            a = b;
            unstableA = unstableB;
            if (s * (a - guess) >= cell) break;
        }
        const double nearest = located ? located->value : guess;
        const QString unitName = unit == FrequencyUnit::Rpm ? tr(" rpm")
                                 : m_shownScene.units == Units::SI ? tr(" Hz") : QString();
        text += tr("; nearest boundary along f_m %1 %2%3 (%4%5 %)")
                    .arg(located ? QStringLiteral("at") : QStringLiteral("\u2248"),
                         QString::number(nearest * factor, 'g', kReadoutDigits), unitName,
                         nearest >= fm ? QStringLiteral("+") : QStringLiteral("\u2212"))
                    .arg(QString::number(std::abs(nearest - fm) / fm * 100.0, 'f', 2));
    }
    if (m_shownScene.units == Units::SI && m_shownScene.pinion.teeth > 0 && fm > 0.0) {
        const double rpm = 60.0 * fm / m_shownScene.pinion.teeth;
        if (unit == FrequencyUnit::Rpm)
            text += tr("; f_m = %1 Hz").arg(QString::number(fm, 'g', kReadoutDigits));
        else
            text += tr("; n1 = %1 rpm").arg(QString::number(rpm, 'g', kReadoutDigits));
        if (m_shownScene.load.torque > 0.0) {
            const double power = m_shownScene.load.torque * 2.0 * std::acos(-1.0) * rpm / 60.0;
            text += tr(", T1 = %1 N\u00b7m, P = %2 kW")
                        .arg(QString::number(m_shownScene.load.torque, 'g', kReadoutDigits),
                             QString::number(power / 1e3, 'g', 4));
        }
    }
    return text;
}

QString MainWindow::designPointText() const {
    const Scene& edited = scene();
    const StabilityChart& chart = m_stability->chart();
    const double fmOp = edited.load.operatingFm;
    if (!(fmOp > 0.0) || chart.cells.empty() || (chart.x.isFm() == chart.y.isFm())) return {};
    const ChartAxis& other = chart.x.isFm() ? chart.y : chart.x;
    const auto value = numericField(edited, other.name);
    if (!value) return {};
    const ReadoutPoint point = chart.x.isFm() ? readoutPoint(fmOp, *value) : readoutPoint(*value, fmOp);
    const auto [at, fmAt] = sceneAtPoint(point);
    if (!validate(at).empty()) return {};
    QString text = tr("; design point %1, %2").arg(point.xText, point.yText);
    try {
        const FloquetResult r = computeFloquet(periodicSystem(at, fmAt), FloquetSettings{});
        text += QStringLiteral(": \u03c3 = %1 (%2)").arg(r.floquetExponent, 0, 'g', 4).arg(verdictText(r.verdict));
    } catch (const std::exception& e) {
        text += tr(": Floquet analysis failed: %1").arg(QString::fromStdString(e.what()));
    }
    return text + operatingPointText(point);
}

void MainWindow::onPointClicked(double x, double y) {
    const auto [sceneAt, fm] = sceneAtPoint(readoutPoint(x, y));
    emit pointActivated(sceneAt, fm);
}

}  // namespace strutt::ui
