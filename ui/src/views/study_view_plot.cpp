// StudyView: the design plot (every design a point, coloured by a metric in eight classes, the
// Pareto front of the two plotted metrics; or parallel coordinates, every design a polyline
// across all columns), the click that picks a design, and its export.
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <limits>

#include "plots/plot_chart.h"
#include "plots/plot_render.h"
#include "plots/plot_style.h"
#include "strutt/ui/plots/plot_view.h"
#include "strutt/ui/stability/chart_defaults.h"
#include "strutt/ui/views/study_view.h"

#include <QComboBox>

namespace strutt::ui {
namespace {

/// Eight classes of a sequential palette (viridis at 1/16, 3/16, ...): low is dark blue.
const QColor kClasses[8] = {QColor(70, 24, 110),  QColor(71, 56, 131), QColor(59, 88, 140), QColor(44, 116, 142),
                            QColor(33, 144, 140), QColor(53, 172, 124), QColor(120, 198, 88), QColor(199, 220, 40)};

bool isMetric(const QString& column) {
    static const QStringList metrics = {"unstable_fraction", "margin",  "max_sigma", "max_u_rms", "max_u_rms_fm",
                                        "contact_loss_fraction", "f1", "f2", "f3"};
    return metrics.contains(column);
}

/// Larger is better only for the margin; every other metric is minimised.
bool maximised(const QString& column) { return column == QLatin1String("margin"); }

QString shortNumber(double v) { return QString::number(v, 'g', 3); }

/// Axis titles with units: the chart's names for scene paths, the metrics spelled out.
QString columnTitle(const QString& column, const Scene& scene) {
    const bool si = scene.units == Units::SI;
    const QString f = si ? QStringLiteral("Hz") : QStringLiteral("dimensionless");
    if (column == QLatin1String("unstable_fraction")) return QStringLiteral("unstable fraction of the f_m range");
    if (column == QLatin1String("margin")) return QStringLiteral("margin to the nearest unstable f_m (%1)").arg(f);
    if (column == QLatin1String("max_sigma"))
        return QStringLiteral("largest Floquet exponent \u03c3 (%1)").arg(si ? QStringLiteral("1/s") : QStringLiteral("per time unit"));
    if (column == QLatin1String("max_u_rms")) return QStringLiteral("largest u_rms (%1)").arg(si ? QStringLiteral("m") : QStringLiteral("dimensionless"));
    if (column == QLatin1String("max_u_rms_fm")) return QStringLiteral("f_m of the largest u_rms (%1)").arg(f);
    if (column == QLatin1String("contact_loss_fraction")) return QStringLiteral("contact-loss time fraction");
    if (column.size() == 2 && column[0] == QLatin1Char('f')) return QStringLiteral("natural frequency %1 (%2)").arg(column, f);
    ChartAxis axis;
    axis.name = column.toStdString();
    return axisLabel(axis, scene);
}

}  // namespace

std::vector<long long> StudyView::paretoFront() const {
    std::vector<long long> front;
    if (!m_result) return front;
    const QString xc = m_xColumn->currentText(), yc = m_yColumn->currentText();
    if (!isMetric(xc) || !isMetric(yc) || xc == yc) return front;
    struct P {
        double x, y;
        long long d;
    };
    std::vector<P> points;
    for (const StudyRow& row : m_result->rows) {
        const auto x = columnValue(row, xc), y = columnValue(row, yc);
        // Minimise both: a maximised metric enters negated.
        if (x && y) points.push_back({maximised(xc) ? -*x : *x, maximised(yc) ? -*y : *y, row.design});
    }
    std::sort(points.begin(), points.end(), [](const P& a, const P& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    double best = std::numeric_limits<double>::infinity();
    for (const P& p : points)
        if (p.y < best) {
            front.push_back(p.d);
            best = p.y;
        }
    return front;
}

StudyView::PlotKind StudyView::plotKind() const {
    return m_plotKind != nullptr && m_plotKind->currentIndex() == 1 ? PlotKind::ParallelCoordinates : PlotKind::Scatter;
}

void StudyView::setPlotKind(PlotKind kind) { m_plotKind->setCurrentIndex(kind == PlotKind::ParallelCoordinates ? 1 : 0); }

int StudyView::colourClass(const StudyRow& row, double lo, double hi) const {
    const auto c = columnValue(row, m_colourColumn->currentText());
    if (!c) return -1;
    return hi > lo ? std::clamp(static_cast<int>(std::floor((*c - lo) / (hi - lo) * 8.0)), 0, 7) : 0;
}

StudyView::ParallelColumns StudyView::parallelColumns() const {
    ParallelColumns out;
    if (!m_result) return out;
    // Every column with at least one value, in plotColumns() order (varied paths, then metrics).
    for (const QString& column : plotColumns()) {
        detail::Extent e;
        for (const StudyRow& row : m_result->rows)
            if (const auto v = columnValue(row, column)) e.add(*v);
        if (e.empty()) continue;
        out.columns << column;
        out.lo.push_back(e.lo);
        out.hi.push_back(e.hi);
    }
    for (const StudyRow& row : m_result->rows) {
        std::vector<double> scaled;
        for (qsizetype k = 0; k < out.columns.size(); ++k) {
            const auto v = columnValue(row, out.columns[k]);
            const double lo = out.lo[static_cast<std::size_t>(k)], hi = out.hi[static_cast<std::size_t>(k)];
            scaled.push_back(!v ? std::numeric_limits<double>::quiet_NaN() : hi > lo ? (*v - lo) / (hi - lo) : 0.5);
        }
        out.designs.push_back(row.design);
        out.scaled.push_back(std::move(scaled));
    }
    return out;
}

detail::PlotChart* StudyView::buildParallelChart() const {
    using detail::Extent;
    const ParallelColumns pc = parallelColumns();
    if (pc.columns.size() < 2) return new detail::PlotChart(tr("Parallel coordinates need two columns with values"));
    const QString cc = m_colourColumn->currentText();
    detail::AxisSpec xs = detail::axis(QString());
    for (const QString& column : pc.columns) xs.categories.push_back(column);
    Extent ex, ey;
    ex.add(0.75), ex.add(pc.columns.size() + 0.25);
    ey.add(0.0), ey.add(1.0);
    auto* chart = new detail::PlotChart(
        tr("Design study: %1 designs across %2 columns, colour: %3").arg(pc.designs.size()).arg(pc.columns.size()).arg(columnTitle(cc, m_resultScene)),
        xs, ex, detail::axis(tr("value scaled to the column's range (0 = its min, 1 = its max)"), false, false, true), ey);
    // Each column's range at its ends; the axes themselves as thin vertical lines.
    for (qsizetype k = 0; k < pc.columns.size(); ++k) {
        const double x = static_cast<double>(k + 1);
        chart->addVerticalLine(x, detail::seriesPen(QColor(120, 120, 120), 0.8));
        chart->addText(x, 1.0, shortNumber(pc.hi[static_cast<std::size_t>(k)]), QPointF(3, -2), QColor(60, 60, 60));
        chart->addText(x, 0.0, shortNumber(pc.lo[static_cast<std::size_t>(k)]), QPointF(3, -14), QColor(60, 60, 60));
    }
    // One series per colour class (a polyline per design, NaN between designs).
    Extent ec;
    for (const StudyRow& row : m_result->rows)
        if (const auto c = columnValue(row, cc)) ec.add(*c);
    QVector<double> lx[9], ly[9];
    for (std::size_t r = 0; r < pc.designs.size(); ++r) {
        const int k = colourClass(m_result->rows[r], ec.lo, ec.hi);  // pc's rows are the result's
        QVector<double>& x = lx[k < 0 ? 8 : k];
        QVector<double>& y = ly[k < 0 ? 8 : k];
        for (qsizetype j = 0; j < pc.columns.size(); ++j) {
            x << static_cast<double>(j + 1);
            y << pc.scaled[r][static_cast<std::size_t>(j)];
        }
        x << static_cast<double>(pc.columns.size()), y << std::numeric_limits<double>::quiet_NaN();
    }
    QVector<detail::LegendItem> legend;
    const double width = pc.designs.size() > 2000 ? 0.6 : 1.2;
    if (!lx[8].isEmpty()) {
        chart->addCurve(lx[8], ly[8], detail::seriesPen(QColor(170, 170, 170), width));
        legend.push_back({tr("no colour value"), QColor(170, 170, 170), detail::LegendItem::Box});
    }
    for (int k = 0; k < 8; ++k) {
        if (lx[k].isEmpty()) continue;
        chart->addCurve(lx[k], ly[k], detail::seriesPen(kClasses[k], width));
        const double a = ec.lo + (ec.hi - ec.lo) * k / 8.0, b = ec.lo + (ec.hi - ec.lo) * (k + 1) / 8.0;
        legend.push_back({QStringLiteral("%1 … %2").arg(shortNumber(a), shortNumber(b)), kClasses[k], detail::LegendItem::Box});
    }
    chart->setLegendOutside(legend);
    return chart;
}

detail::PlotChart* StudyView::buildChart() const {
    using detail::Extent;
    if (!m_result) return new detail::PlotChart(tr("Choose what to vary and press Run"));
    if (plotKind() == PlotKind::ParallelCoordinates) return buildParallelChart();
    const QString xc = m_xColumn->currentText(), yc = m_yColumn->currentText(), cc = m_colourColumn->currentText();
    Extent ex, ey, ec;
    for (const StudyRow& row : m_result->rows) {
        if (const auto x = columnValue(row, xc)) ex.add(*x);
        if (const auto y = columnValue(row, yc)) ey.add(*y);
        if (const auto c = columnValue(row, cc)) ec.add(*c);
    }
    if (ex.empty() || ey.empty()) return new detail::PlotChart(tr("No design has values of %1 and %2").arg(xc, yc));
    auto* chart = new detail::PlotChart(tr("Design study: %1 designs, colour: %2").arg(m_result->rows.size()).arg(columnTitle(cc, m_resultScene)),
                                        detail::axis(columnTitle(xc, m_resultScene)), ex,
                                        detail::axis(columnTitle(yc, m_resultScene)), ey);
    QVector<detail::LegendItem> legend;
    // Designs without a value of the colour metric (failed, invalid, or margin = inf): grey.
    QVector<double> gx, gy, cx[8], cy[8];
    const double lo = ec.lo, hi = ec.hi;
    for (const StudyRow& row : m_result->rows) {
        const auto x = columnValue(row, xc), y = columnValue(row, yc);
        if (!x || !y) continue;
        const int k = colourClass(row, lo, hi);
        if (k < 0) {
            gx << *x, gy << *y;
            continue;
        }
        cx[k] << *x, cy[k] << *y;
    }
    const double size = m_result->rows.size() > 2000 ? 6.0 : 9.0;
    for (int k = 0; k < 8; ++k) {
        if (cx[k].isEmpty()) continue;
        chart->addMarkers(cx[k], cy[k], kClasses[k], size);
        const double a = lo + (hi - lo) * k / 8.0, b = lo + (hi - lo) * (k + 1) / 8.0;
        legend.push_back({QStringLiteral("%1 … %2").arg(shortNumber(a), shortNumber(b)), kClasses[k],
                          detail::LegendItem::Box});
    }
    if (!gx.isEmpty()) {
        chart->addMarkers(gx, gy, QColor(170, 170, 170), size);
        legend.push_back({tr("no value (not ok, or none in range)"), QColor(170, 170, 170), detail::LegendItem::Box});
    }
    const std::vector<long long> front = paretoFront();
    if (!front.empty()) {
        QVector<double> fx, fy;
        for (long long d : front) {
            const StudyRow& row = m_result->rows[static_cast<std::size_t>(d)];
            fx << *columnValue(row, xc), fy << *columnValue(row, yc);
        }
        chart->addCurve(fx, fy, detail::seriesPen(Qt::black, 1.2, Qt::DashLine));
        chart->addMarkers(fx, fy, Qt::black, size + 7, QPen(Qt::black, 1.6), false);
        legend.push_back({tr("Pareto front (%1 x, %2 y)").arg(maximised(xc) ? tr("max") : tr("min"), maximised(yc) ? tr("max") : tr("min")),
                          Qt::black, detail::LegendItem::Marker});
    }
    chart->setLegendOutside(legend);
    return chart;
}

void StudyView::refreshPlot() {
    if (m_plot == nullptr) return;
    m_plot->setPlotChart(buildChart());
}

long long StudyView::designNear(QPointF value) const {
    const detail::PlotChart* chart = m_plot->plotChart();
    if (!m_result || chart == nullptr || chart->isMessage()) return -1;
    const QString xc = m_xColumn->currentText(), yc = m_yColumn->currentText();
    const QPointF at = chart->toPixel(value.x(), value.y());
    long long best = -1;
    double bestDistance = 12.0;  // pixels: a click beside every design picks none
    if (plotKind() == PlotKind::ParallelCoordinates) {  // the nearest vertex of a design's line
        const ParallelColumns pc = parallelColumns();
        for (std::size_t r = 0; r < pc.designs.size(); ++r)
            for (std::size_t j = 0; j < pc.scaled[r].size(); ++j) {
                if (!std::isfinite(pc.scaled[r][j])) continue;
                const QPointF q = chart->toPixel(static_cast<double>(j + 1), pc.scaled[r][j]);
                const double d = std::hypot(q.x() - at.x(), q.y() - at.y());
                if (d < bestDistance) bestDistance = d, best = pc.designs[r];
            }
        return best;
    }
    for (const StudyRow& row : m_result->rows) {
        const auto x = columnValue(row, xc), y = columnValue(row, yc);
        if (!x || !y) continue;
        const QPointF q = chart->toPixel(*x, *y);
        const double d = std::hypot(q.x() - at.x(), q.y() - at.y());
        if (d < bestDistance) bestDistance = d, best = row.design;
    }
    return best;
}

void StudyView::paintExport(QPainter& painter, const QRectF& target) const {
    std::unique_ptr<detail::PlotChart> chart(buildChart());
    if (const detail::PlotChart* shown = m_plot->plotChart(); shown != nullptr && !shown->isMessage() && !chart->isMessage()) {
        chart->axisX()->setRange(shown->axisX()->min(), shown->axisX()->max());
        chart->axisY()->setRange(shown->axisY()->min(), shown->axisY()->max());
    }
    painter.fillRect(target, Qt::white);
    detail::paintChart(painter, target, *chart);
}

}  // namespace strutt::ui
