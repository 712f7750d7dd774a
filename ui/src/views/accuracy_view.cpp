#include "strutt/ui/views/accuracy_view.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "strutt/model/model.h"
#include "jobs/view_job.h"
#include "plots/plot_chart.h"
#include "plots/plot_panels.h"
#include "plots/plot_render.h"
#include "plots/plot_style.h"
#include "strutt/ui/plots/plot_view.h"

namespace strutt::ui {
namespace {

using detail::AxisSpec;
using detail::Extent;
using detail::LegendItem;
using detail::PlotChart;
using detail::seriesColor;

/// The axis floor: an error below it (exact agreement with the reference, error 0 included) is
/// drawn on the floor and said to be "below 1e-16", never given a made-up value (issue #13).
/// 1e-16 is about the double epsilon (2.2e-16) the relative monodromy error can resolve.
constexpr double kErrorFloor = 1e-16;
bool belowFloor(double error) { return std::isfinite(error) && error < kErrorFloor; }

QString methodText(Method m) { return QString::fromLatin1(methodName(m).data(), static_cast<int>(methodName(m).size())); }

bool tolDriven(const FloquetSettings& s) { return s.terms == 0 && s.divisions == 0; }

QString settingText(const FloquetSettings& s) {
    if (s.terms > 0) return QStringLiteral("terms=%1").arg(s.terms);
    if (s.divisions > 0) return QStringLiteral("divisions=%1").arg(s.divisions);
    return QStringLiteral("tol=%1").arg(s.tol, 0, 'g', 3);
}

/// The sweep point that stands for the setting in use: the same method and the same knob
/// (terms / divisions, or the nearest tol for the tol-driven methods); for Peano-Baker / Hsu
/// driven by tol, the cheapest point of the method whose true error meets tol.
int markFor(const WorkPrecisionResult& r, const FloquetSettings& in) {
    int best = -1;
    double bestScore = 1e300;
    for (std::size_t i = 0; i < r.points.size(); ++i) {
        const auto& p = r.points[i];
        if (p.method != in.method) continue;
        const auto& s = p.settings;
        double score = 1e300;
        if (in.terms > 0 && s.terms > 0)
            score = std::abs(s.terms - in.terms);
        else if (in.divisions > 0 && s.divisions > 0)
            score = std::abs(std::log2(static_cast<double>(s.divisions) / in.divisions));
        else if (tolDriven(in) && tolDriven(s))
            score = std::abs(std::log10(s.tol / in.tol));
        else if (tolDriven(in) && p.error <= in.tol && std::isfinite(p.seconds))
            score = 1e100 + p.seconds;  // cheapest meeting tol
        if (score < bestScore) bestScore = score, best = static_cast<int>(i);
    }
    return best;
}

}  // namespace

AccuracyView::AccuracyView(QWidget* parent)
    : QWidget(parent), m_job(new detail::ViewJob<WorkPrecisionResult>(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(6, 4, 6, 0);
    m_status = new QLabel(m_message, this);
    // Long status lines never widen the window (900 px, issue #13): cut, whole in the tooltip.
    m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_status->setMinimumWidth(80);
    m_busy = new QProgressBar(this);
    m_busy->setRange(0, 0);  // indeterminate: the core sweep reports no progress
    m_busy->setMaximumWidth(160);
    m_busy->setVisible(false);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setVisible(false);
    connect(m_cancel, &QPushButton::clicked, this, &AccuracyView::cancel);
    bar->addWidget(m_status, 1);
    bar->addWidget(m_busy);
    bar->addWidget(m_cancel);
    layout->addLayout(bar);
    m_plot = new PlotView(this);
    m_plot->setMinimumSize(160, 120);
    m_plot->setReadout([this](const PlotChart& chart, QPointF v) { return readout(chart, v); });
    layout->addWidget(m_plot, 1);
    m_plot->setPlotChart(buildChart().release());
}

AccuracyView::~AccuracyView() { delete m_job; }

bool AccuracyView::isRunning() const { return m_job->isRunning(); }
int AccuracyView::runsInFlight() const { return m_job->inFlight(); }

void AccuracyView::setSettingInUse(const FloquetSettings& settings) {
    m_inUse = settings;
    refresh();
}

int AccuracyView::markedPoint() const { return m_result ? markFor(*m_result, m_inUse) : -1; }

void AccuracyView::setRunning(bool running) {
    m_busy->setVisible(running);
    m_cancel->setVisible(running);
    emit runningChanged(running);
}

void AccuracyView::refresh() {
    m_status->setText(m_message);
    m_status->setToolTip(m_message);
    // A new result, or only the mark: the zoom stays where the home ranges stay.
    m_plot->setPlotChart(buildChart().release(), true);
    detail::settle(m_plot);
}

QString AccuracyView::readout(const PlotChart& chart, QPointF value) const {
    if (!m_result) return {};
    // The point nearest to the cursor on the plot (in pixels), with what it costs and gives.
    const QPointF cursor = chart.toPixel(value.x(), value.y());
    double best = 24.0 * 24.0;  // within 24 px
    int found = -1;
    for (std::size_t i = 0; i < m_result->points.size(); ++i) {
        const auto& p = m_result->points[i];
        if (!std::isfinite(p.error) || !(p.seconds > 0)) continue;
        const QPointF q = chart.toPixel(std::max(p.error, kErrorFloor), p.seconds);
        const double d = (q.x() - cursor.x()) * (q.x() - cursor.x()) + (q.y() - cursor.y()) * (q.y() - cursor.y());
        if (d < best) best = d, found = static_cast<int>(i);
    }
    if (found < 0) return {};
    const auto& p = m_result->points[static_cast<std::size_t>(found)];
    const QString error = belowFloor(p.error) ? QStringLiteral("below 1e-16") : QString::number(p.error, 'g', 3);
    return QStringLiteral("%1 %2\nerror %3 (estimate %4)\n%5 s per monodromy, %6 matrix products")
        .arg(methodText(p.method), QString::fromStdString(p.setting), error)
        .arg(QString::number(p.errorEstimate, 'g', 3))
        .arg(QString::number(p.seconds, 'g', 3))
        .arg(p.matrixProducts);
}

void AccuracyView::paintExport(QPainter& painter, const QRectF& target) const {
    auto chart = buildChart();
    detail::copyZoom(m_plot, *chart);
    painter.save();
    painter.fillRect(target, Qt::white);
    detail::paintChart(painter, target, *chart);
    painter.restore();
}

void AccuracyView::start(const Scene& scene, double fm) {
    m_result.reset();
    const double runFm = scene.model == ModelKind::GearPair ? fm : 0.0;
    m_message = scene.model == ModelKind::GearPair
                    ? QStringLiteral("Computing the work-precision diagram at fm = %1 (every method, timed)…").arg(fm)
                    : QStringLiteral("Computing the work-precision diagram (every method, timed)…");
    const WorkPrecisionOptions options = m_options;
    m_job->start(
        [scene, runFm, options] {
            if (scene.model == ModelKind::GearPair && !(runFm > 0 && std::isfinite(runFm)))
                throw std::invalid_argument("the mesh frequency must be positive and finite");
            return computeWorkPrecision(periodicSystem(scene, runFm), options);
        },
        [this, scene, runFm](const detail::ViewJob<WorkPrecisionResult>::Outcome& outcome) {
            setRunning(false);
            if (!outcome.error.isEmpty()) {
                m_message = QStringLiteral("Work-precision failed: %1").arg(outcome.error);
                refresh();
                emit failed(outcome.error);
                return;
            }
            m_result = outcome.result;
            m_resultScene = scene;
            m_resultFm = runFm;
            m_message = QStringLiteral("%1 points; reference expm tol 1e-15 (spread to Peano-Baker %2)")
                            .arg(m_result->points.size())
                            .arg(m_result->referenceSpread, 0, 'g', 2);
            refresh();
            emit finished();
        });
    setRunning(true);
    refresh();
}

void AccuracyView::cancel() {
    if (!m_job->isRunning()) return;
    m_job->cancel();
    m_message = QStringLiteral("Work-precision cancelled");
    setRunning(false);
    refresh();
}

namespace {

/// A text with a translucent white box over the plot (items owned by the chart), placed in
/// scene pixels from the chart's value <-> pixel mapping whenever the plot area or a range changes.
struct PlotLabel {
    QGraphicsRectItem* box = nullptr;
    QGraphicsSimpleTextItem* text = nullptr;
    [[nodiscard]] QSizeF size() const { return text->boundingRect().size(); }
    void setTopLeft(QPointF p, bool visible) const {
        text->setPos(p);
        box->setRect(QRectF(p, size()).adjusted(-2, 0, 2, 0));
        text->setVisible(visible);
        box->setVisible(visible);
    }
};

PlotLabel makeLabel(PlotChart& chart, const QString& text, const QColor& color, int boxAlpha) {
    PlotLabel l;
    l.box = new QGraphicsRectItem(&chart);
    l.box->setPen(Qt::NoPen);
    l.box->setBrush(QColor(255, 255, 255, boxAlpha));
    l.box->setZValue(4.8);  // above the series (4), below the legend (5.5)
    l.text = new QGraphicsSimpleTextItem(text, &chart);
    l.text->setFont(detail::plotFont(detail::kPlotLegendPt));
    l.text->setBrush(color);
    l.text->setZValue(4.9);
    return l;
}

void onLayout(PlotChart& chart, const std::function<void()>& place) {
    QObject::connect(&chart, &QChart::plotAreaChanged, &chart, place);
    QObject::connect(chart.axisX(), &QCategoryAxis::rangeChanged, &chart, place);
    QObject::connect(chart.axisY(), &QCategoryAxis::rangeChanged, &chart, place);
    place();
}

}  // namespace

std::unique_ptr<PlotChart> AccuracyView::buildChart() const {
    if (!m_result) return std::make_unique<PlotChart>(m_message);
    const auto& points = m_result->points;
    // One curve per method, in the order the methods first appear.
    std::vector<Method> order;
    std::map<Method, std::pair<QVector<double>, QVector<double>>> curves;
    Extent ex, ey;
    for (const auto& p : points) {
        if (std::find(order.begin(), order.end(), p.method) == order.end()) order.push_back(p.method);
        const double e = std::isfinite(p.error) ? std::max(p.error, kErrorFloor) : p.error;
        curves[p.method].first.push_back(e);
        curves[p.method].second.push_back(p.seconds);
        ex.add(e, true);
        ey.add(p.seconds, true);
    }
    const bool gear = m_resultScene.model == ModelKind::GearPair;
    const QString name = m_resultScene.name.empty() ? QStringLiteral("scene") : QString::fromStdString(m_resultScene.name);
    const QString title = QStringLiteral("Work-precision: %1%2").arg(name, gear ? QStringLiteral(", fm = %1").arg(m_resultFm) : QString());
    const int mark = markFor(*m_result, m_inUse);
    if (tolDriven(m_inUse)) ex.add(m_inUse.tol, true);
    auto chart = std::make_unique<PlotChart>(
        title, detail::axis(QStringLiteral("relative monodromy error ‖Φ − Φ_ref‖ / ‖Φ_ref‖ (vs expm at 1e-15)"), true), ex,
        detail::axis(QStringLiteral("seconds per monodromy (median wall time, s)"), true), ey);
    PlotChart* c = chart.get();
    // Room at the right for the last decade's label, centred on the plot's right edge.
    c->setMargins(c->margins() + QMargins(0, 0, 12, 0));
    QVector<LegendItem> legend;
    bool anyBelow = false;
    for (const auto& p : points) anyBelow = anyBelow || belowFloor(p.error);
    // A method whose errors equal an earlier one's (auto resolves to expm, so its points
    // coincide) is drawn first, dashed with open rings, and the earlier one solid over it, so
    // both stay visible (issue #13: auto, drawn last, hid the expm curve).
    std::vector<std::size_t> same(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        same[i] = i;
        for (std::size_t k = 0; k < i && same[i] == i; ++k)
            if (curves[order[k]].first == curves[order[i]].first) same[i] = k;
    }
    for (std::size_t i = 0; i < order.size(); ++i) {
        if (same[i] == i) continue;
        const QColor col = seriesColor(static_cast<int>(i));
        const auto& [x, y] = curves[order[i]];
        c->addCurve(x, y, detail::seriesPen(col, 1.0, Qt::DashLine));
        c->addMarkers(x, y, col, 10.0, QPen(col, 1.2), false);
    }
    for (std::size_t i = 0; i < order.size(); ++i) {
        const QColor col = seriesColor(static_cast<int>(i));
        if (same[i] != i) {
            legend.push_back({QStringLiteral("%1 (same errors as %2)").arg(methodText(order[i]), methodText(order[same[i]])),
                              col, LegendItem::Dashed});
            continue;
        }
        const auto& [x, y] = curves[order[i]];
        c->addCurve(x, y, detail::seriesPen(col, 1.8), 2.8);
        legend.push_back({methodText(order[i]), col, LegendItem::Line});
    }
    const QColor grey(90, 90, 90), dark(60, 60, 60);
    // Errors below the floor: said so at the floor (the plot's left edge), where they are drawn.
    if (anyBelow) {
        c->addVerticalLine(kErrorFloor, QPen(grey, 1.0, Qt::DotLine));
        const PlotLabel label = makeLabel(*c, QStringLiteral("◀ below 1e-16"), dark, 220);
        onLayout(*c, [c, label] {
            const QPointF q = c->toPixel(kErrorFloor, 1.0);
            const QRectF pa = c->plotArea();
            label.setTopLeft(QPointF(q.x() + 5, pa.top() + 3), q.x() >= pa.left() - 0.5 && q.x() <= pa.right());
        });
    }
    // The requested tolerance: a dashed vertical line at error = tol, labelled at the bottom.
    if (tolDriven(m_inUse) && m_inUse.tol > 0) {
        c->addVerticalLine(m_inUse.tol, QPen(grey, 1.2, Qt::DashLine));
        const PlotLabel label = makeLabel(*c, QStringLiteral("tol in use %1").arg(m_inUse.tol, 0, 'g', 3), dark, 0);
        const double tol = m_inUse.tol;
        onLayout(*c, [c, label, tol] {
            const QPointF q = c->toPixel(tol, 1.0);
            const QRectF pa = c->plotArea();
            const QSizeF sz = label.size();
            const double x = q.x() + 4 + sz.width() > pa.right() ? q.x() - 4 - sz.width() : q.x() + 4;
            label.setTopLeft(QPointF(x, pa.bottom() - 4 - sz.height()), q.x() >= pa.left() && q.x() <= pa.right());
        });
        legend.push_back({QStringLiteral("requested tol"), grey, LegendItem::Dashed});
    }
    // The setting in use: a black ring on its point, with what it costs and gives.
    if (mark >= 0) {
        const auto& p = points[static_cast<std::size_t>(mark)];
        const double e = std::max(p.error, kErrorFloor);
        // An item, not a QScatterSeries: Qt 6.4 places a scatter marker pen-width / 2 up and left
        // of its point (measured: 1.1 px for this 2.2 px pen).
        auto* ring = new QGraphicsEllipseItem(QRectF(-8, -8, 16, 16), c);
        ring->setPen(QPen(Qt::black, 2.2));
        ring->setBrush(Qt::NoBrush);
        ring->setZValue(4.7);
        const QString error = belowFloor(p.error) ? QStringLiteral("below 1e-16") : QString::number(p.error, 'g', 2);
        const QString t = QStringLiteral("in use: %1 %2 → error %3, %4 s")
                              .arg(methodText(m_inUse.method), settingText(m_inUse), error)
                              .arg(p.seconds, 0, 'g', 2);
        const PlotLabel label = makeLabel(*c, t, Qt::black, 220);
        const double seconds = p.seconds;
        onLayout(*c, [c, label, ring, e, seconds] {
            const QPointF q = c->toPixel(e, seconds);
            const QRectF pa = c->plotArea();
            const QSizeF sz = label.size();
            double x = q.x() + 12;
            if (x + sz.width() > pa.right()) x = q.x() - 12 - sz.width();
            x = std::max(x, pa.left() + 2);
            const double y = std::clamp(q.y() - 10 - sz.height() * 0.8, pa.top() + 2, pa.bottom() - 4 - sz.height());
            label.setTopLeft(QPointF(x, y), pa.adjusted(-1, -1, 1, 1).contains(q));
            ring->setPos(q);
            ring->setVisible(pa.adjusted(-1, -1, 1, 1).contains(q));
        });
        legend.push_back({QStringLiteral("setting in use"), Qt::black, LegendItem::Marker});
    }
    c->setLegendItems(legend);
    detail::fitTitles(*c);
    return chart;
}
QString AccuracyView::csvText() const {
    if (!m_result) return {};
    using detail::csvNumber;
    QString s = QStringLiteral("method,setting,error,seconds,error_estimate,radius_error,matrix_products,status\n");
    for (const auto& p : m_result->points)
        s += methodText(p.method) + ',' + QString::fromStdString(p.setting) + ',' + csvNumber(p.error) + ',' +
             csvNumber(p.seconds) + ',' + csvNumber(p.errorEstimate) + ',' + csvNumber(p.radiusError) + ',' +
             QString::number(p.matrixProducts) + ',' +
             QString::fromLatin1(statusName(p.status).data(), static_cast<int>(statusName(p.status).size())) + '\n';
    return s;
}

}  // namespace strutt::ui
