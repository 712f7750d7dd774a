#include "plots/plot_panels.h"

#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QTextDocumentFragment>
#include <algorithm>
#include <cmath>
#include <map>

#include "plots/plot_chart.h"
#include "plots/plot_render.h"
#include "strutt/ui/plots/plot_view.h"

namespace strutt::ui::detail {

void copyZoom(const PlotView* shown, PlotChart& fresh) {
    const PlotChart* s = shown != nullptr ? shown->plotChart() : nullptr;
    if (s == nullptr || s->isMessage() || fresh.isMessage()) return;
    const auto same = [](const TickAxis* a, const TickAxis* b) {
        return a->homeMin() == b->homeMin() && a->homeMax() == b->homeMax();
    };
    if (!same(s->axisX(), fresh.axisX()) || !same(s->axisY(), fresh.axisY())) return;
    fresh.axisX()->setRange(s->axisX()->min(), s->axisX()->max());
    fresh.axisY()->setRange(s->axisY()->min(), s->axisY()->max());
}

namespace {

/// font at the largest of 100 %, 95 %, ..., 75 % of size (pixels) at which text fits length.
QFont fitted(QFont font, double size, const QString& text, double length) {
    for (double k = 1.0; k >= 0.74; k -= 0.05) {
        font.setPixelSize(std::max(1, static_cast<int>(std::lround(size * k))));
        if (QFontMetricsF(font).horizontalAdvance(text) <= length) break;
    }
    return font;
}

}  // namespace

void fitTitles(PlotChart& chart) {
    const QFont title = chart.titleFont(), label = chart.isMessage() ? QFont() : chart.axisX()->titleFont();
    const double titleSize = title.pixelSize(), labelSize = label.pixelSize();
    auto fit = [&chart, title, label, titleSize, labelSize] {
        const QSizeF size = chart.size();
        if (size.width() < 10) return;
        const QString plainTitle = QTextDocumentFragment::fromHtml(chart.title()).toPlainText();
        if (!plainTitle.isEmpty()) chart.setTitleFont(fitted(title, titleSize, plainTitle, size.width() - 20));
        if (chart.isMessage()) return;
        // The axis titles run along the plot: about the chart's size less the other axis' labels.
        chart.axisX()->setTitleFont(fitted(label, labelSize, chart.axisX()->spec().label, size.width() - 70));
        chart.axisY()->setTitleFont(fitted(label, labelSize, chart.axisY()->spec().label, size.height() - 100));
    };
    QObject::connect(&chart, &QGraphicsWidget::geometryChanged, &chart, fit);
    fit();
}

void settle(PlotView* view) {
    PlotChart* chart = view != nullptr ? view->plotChart() : nullptr;
    if (chart == nullptr || !view->isVisible()) return;
    for (int pass = 0; pass < 3; ++pass) {
        chart->layout()->invalidate();
        chart->layout()->activate();
    }
}

void paintPanels(QPainter& painter, const std::vector<PlotPanel>& panels) {
    const double s = deviceScale(painter);
    std::map<int, double> left;  // per column: the largest plot left (logical pixels in the panel)
    for (const PlotPanel& p : panels) {
        if (p.chart == nullptr || p.column < 0 || p.chart->isMessage()) continue;
        layOutChart(*p.chart, p.rect.size() / s);
        const double l = p.chart->plotArea().left();
        auto [it, fresh] = left.emplace(p.column, l);
        if (!fresh) it->second = std::max(it->second, l);
    }
    for (const PlotPanel& p : panels) {
        if (p.chart == nullptr || p.column < 0 || p.chart->isMessage()) continue;
        const double shift = left[p.column] - p.chart->plotArea().left();
        if (shift < 0.5) continue;
        QMargins m = p.chart->margins();
        m.setLeft(m.left() + qRound(shift));
        p.chart->setMargins(m);
    }
    for (const PlotPanel& p : panels)
        if (p.chart != nullptr) paintChart(painter, p.rect, *p.chart);
}

}  // namespace strutt::ui::detail
