// MainWindow: the hover read-out of the stability chart and the click at the same point
// (issue #13: the numbers on screen agree with each other and with `strutt-cli floquet`).
#include <cmath>
#include <exception>

#include "strutt/floquet/floquet.h"
#include "strutt/model/model.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/ui/stability/chart_axis_panel.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/stability/stability_tab.h"

#include <QLabel>

namespace strutt::ui {
namespace {

/// Significant digits of the hover read-out's coordinates (the point it reports).
constexpr int kReadoutDigits = 5;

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
    m_statusLabel->setText(text);
    m_statusLabel->setToolTip(text);
}

void MainWindow::onPointClicked(double x, double y) {
    const auto [sceneAt, fm] = sceneAtPoint(readoutPoint(x, y));
    emit pointActivated(sceneAt, fm);
}

}  // namespace strutt::ui
