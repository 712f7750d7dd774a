#include "plots/plot_stack.h"

#include <QChart>
#include <QGraphicsLayout>
#include <QPointer>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <memory>

#include "plots/plot_chart.h"
#include "plots/plot_render.h"

namespace strutt::ui::detail {
namespace {

const char* const kBaseLeft = "struttBaseLeftMargin";

int baseLeft(QChart& c) {
    const QVariant v = c.property(kBaseLeft);
    if (v.isValid()) return v.toInt();
    c.setProperty(kBaseLeft, c.margins().left());
    return c.margins().left();
}

}  // namespace

void alignPlotLefts(const std::vector<QChart*>& charts) {
    // Natural left edge = where the plot would start with the base margin.
    std::vector<double> natural;
    double left = 0;
    for (QChart* c : charts) {
        const double n = c->plotArea().left() - (c->margins().left() - baseLeft(*c));
        natural.push_back(n);
        left = std::max(left, n);
    }
    for (std::size_t i = 0; i < charts.size(); ++i) {
        QChart* c = charts[i];
        QMargins m = c->margins();
        const int want = baseLeft(*c) + static_cast<int>(std::lround(left - natural[i]));
        if (m.left() == want) continue;
        m.setLeft(want);
        c->setMargins(m);
        c->layout()->invalidate();
        c->layout()->activate();
    }
}

void keepPlotLeftsAligned(const std::vector<QChart*>& charts) {
    auto busy = std::make_shared<bool>(false);
    std::vector<QPointer<QChart>> guarded(charts.begin(), charts.end());
    auto align = [guarded, busy] {
        if (*busy) return;
        std::vector<QChart*> live;
        for (const auto& g : guarded)
            if (!g.isNull() && g->plotArea().width() > 1) live.push_back(g.data());
        if (live.size() < 2) return;
        *busy = true;
        alignPlotLefts(live);
        *busy = false;
    };
    for (QChart* c : charts) QObject::connect(c, &QChart::plotAreaChanged, c, align);
    // The charts may be laid out already (a view lays out a chart when it is set): align now,
    // and once more when the pending layout requests have run.
    align();
    if (!charts.empty()) QTimer::singleShot(0, charts.front(), align);
}

void shareX(PlotChart& a, PlotChart& b) {
    if (a.isMessage() || b.isMessage()) return;
    TickAxis* xa = a.axisX();
    TickAxis* xb = b.axisX();
    // setRange emits only on a change: no loop.
    QObject::connect(xa, &QCategoryAxis::rangeChanged, xb, [xb](qreal lo, qreal hi) { xb->setRange(lo, hi); });
    QObject::connect(xb, &QCategoryAxis::rangeChanged, xa, [xa](qreal lo, qreal hi) { xa->setRange(lo, hi); });
}

void paintColumn(QPainter& painter, const QRectF& target, const std::vector<std::pair<QChart*, double>>& charts) {
    double total = 0;
    for (const auto& [c, w] : charts) total += w;
    if (!(total > 0) || target.isEmpty()) return;
    const double s = deviceScale(painter);
    std::vector<QRectF> rects;
    double top = target.top();
    for (const auto& [c, w] : charts) {
        const double h = target.height() * w / total;
        rects.emplace_back(target.left(), top, target.width(), h);
        top += h;
    }
    // Lay out at the export's logical sizes, align, then paint (paintChart lays out again at
    // the same size and margins).
    std::vector<QChart*> all;
    for (std::size_t i = 0; i < charts.size(); ++i) {
        layOutChart(*charts[i].first, rects[i].size() / s);
        all.push_back(charts[i].first);
    }
    for (int pass = 0; pass < 2; ++pass) {
        alignPlotLefts(all);
        for (std::size_t i = 0; i < charts.size(); ++i) layOutChart(*charts[i].first, rects[i].size() / s);
    }
    for (std::size_t i = 0; i < charts.size(); ++i) paintChart(painter, rects[i], *charts[i].first);
}

}  // namespace strutt::ui::detail
