#include "plots/plot_bars.h"

#include <QBarSeries>
#include <QBarSet>
#include <QFontMetricsF>
#include <QGraphicsSimpleTextItem>
#include <QStackedBarSeries>
#include <algorithm>
#include <limits>

#include "plots/plot_chart.h"
#include "plots/plot_style.h"

namespace strutt::ui::detail {

double groupedBarCentre(int i, int g, int n, double width) {
    const double each = width / std::max(1, n);
    return i + 1.0 - width / 2 + (g + 0.5) * each;
}

QAbstractBarSeries* addBars(PlotChart& chart, const QVector<BarGroup>& groups, bool stacked,
                            double width) {
    if (chart.isMessage() || groups.isEmpty()) return nullptr;
    QAbstractBarSeries* series =
        stacked ? static_cast<QAbstractBarSeries*>(new QStackedBarSeries(&chart))
                : static_cast<QAbstractBarSeries*>(new QBarSeries(&chart));
    series->setBarWidth(width);
    QVector<QBarSet*> sets;
    for (const BarGroup& g : groups) {
        auto* set = new QBarSet(QString());
        set->append(
            0.0);  // category index 0 at x = 0: outside the plot, shifts the bars to x = i + 1
        for (double v : g.values) set->append(std::isfinite(v) ? v : 0.0);
        series->append(set);
        sets.push_back(set);
    }
    chart.addSeries(series);
    series->attachAxis(chart.axisX());
    series->attachAxis(chart.axisY());
    // After addSeries: the theme decorates a series when it is added.
    for (int k = 0; k < sets.size(); ++k) {
        sets[k]->setBrush(groups[k].color);
        sets[k]->setPen(Qt::NoPen);
    }
    // Invisible points up each bar (every quarter of its height) for the legend's placement.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    QVector<double> x, y;
    int categories = 0;
    for (const BarGroup& g : groups)
        categories = std::max(categories, static_cast<int>(g.values.size()));
    for (int i = 0; i < categories; ++i) {
        double base[2] = {0.0, 0.0};  // stacked: the tops of the positive and the negative stacks
        for (int k = 0; k < groups.size(); ++k) {
            if (i >= groups[k].values.size() || !std::isfinite(groups[k].values[i])) continue;
            const double v = groups[k].values[i];
            if (v == 0.0) continue;  // no bar: nothing for the legend to hide
            const double cx =
                stacked ? i + 1.0 : groupedBarCentre(i, k, static_cast<int>(groups.size()), width);
            double& b = base[v < 0 ? 1 : 0];
            const double y0 = stacked ? b : 0.0, y1 = y0 + v;
            if (stacked) b = y1;
            for (int q = 0; q <= 4; ++q) {
                x.push_back(cx);
                y.push_back(y0 + (y1 - y0) * q / 4.0);
            }
            x.push_back(cx);
            y.push_back(nan);
        }
    }
    chart.addCurve(x, y, QPen(Qt::NoPen));
    return series;
}

QGraphicsSimpleTextItem* addCornerText(PlotChart& chart, const QString& text, double inset) {
    if (chart.isMessage()) return nullptr;
    auto* item = new QGraphicsSimpleTextItem(text, &chart);
    item->setFont(plotFont(kPlotLegendPt));
    item->setBrush(Qt::black);
    item->setZValue(5);
    auto place = [&chart, item, text, inset] {
        const QRectF pa = chart.plotArea();
        // Elided in narrow plots (200 % scaling), never past the plot's right edge.
        item->setText(QFontMetricsF(item->font()).elidedText(text, Qt::ElideRight, std::max(0.0, pa.width() - 2 * inset)));
        item->setPos(pa.topLeft() + QPointF(inset, inset * 0.5));
    };
    QObject::connect(&chart, &QChart::plotAreaChanged, &chart, place);
    place();
    return item;
}

}  // namespace strutt::ui::detail
