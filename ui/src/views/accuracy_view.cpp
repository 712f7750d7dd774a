#include "strutt/ui/views/accuracy_view.h"

#include <QFontMetricsF>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>

#include "strutt/model/model.h"
#include "plots/view_canvas.h"
#include "jobs/view_job.h"
#include "plots/view_plot.h"

namespace strutt::ui {
namespace {

using detail::AxisSpec;
using detail::Extent;
using detail::LegendItem;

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
    m_canvas = new detail::ViewCanvas([this](QPainter& p, const QRectF& r) { paintExport(p, r); }, this);
    layout->addWidget(m_canvas, 1);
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
    m_canvas->update();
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

void AccuracyView::paintExport(QPainter& painter, const QRectF& target) const {
    if (!m_result) {
        detail::paintMessage(painter, target, m_message);
        return;
    }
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
    const auto f = detail::paintFrame(painter, target, title,
                                      detail::axis(QStringLiteral("relative monodromy error ‖Φ − Φ_ref‖ / ‖Φ_ref‖ (vs expm at 1e-15)"), true),
                                      ex, detail::axis(QStringLiteral("seconds per monodromy (median wall time, s)"), true), ey);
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
        const QColor c = detail::seriesColor(static_cast<int>(i));
        const auto& [x, y] = curves[order[i]];
        detail::drawCurve(painter, f, x, y, QPen(c, 1.0 * f.scale, Qt::DashLine), 0.0);
        painter.save();
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setClipRect(f.plot.adjusted(-1, -1, 1, 1));
        painter.setPen(QPen(c, 1.2 * f.scale));
        painter.setBrush(Qt::NoBrush);
        for (qsizetype k = 0; k < std::min(x.size(), y.size()); ++k)
            if (f.okX(x[k]) && f.okY(y[k])) painter.drawEllipse(f.map(x[k], y[k]), 5 * f.scale, 5 * f.scale);
        painter.restore();
    }
    for (std::size_t i = 0; i < order.size(); ++i) {
        const QColor c = detail::seriesColor(static_cast<int>(i));
        if (same[i] != i) {
            legend.push_back({QStringLiteral("%1 (same errors as %2)").arg(methodText(order[i]), methodText(order[same[i]])),
                              c, LegendItem::Dashed});
            continue;
        }
        const auto& [x, y] = curves[order[i]];
        detail::drawCurve(painter, f, x, y, QPen(c, 1.8 * f.scale), 2.8);
        legend.push_back({methodText(order[i]), c, LegendItem::Line});
    }
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setFont(detail::plotFont(painter));
    const QFontMetricsF fm(painter.font(), painter.device());
    // Errors below the floor: said so at the floor (the plot's left edge), where they are drawn.
    if (anyBelow && f.okX(kErrorFloor)) {
        const double x = f.px(kErrorFloor);
        painter.setPen(QPen(QColor(90, 90, 90), 1.0 * f.scale, Qt::DotLine));
        painter.drawLine(QPointF(x, f.plot.top()), QPointF(x, f.plot.bottom()));
        const QString t = QStringLiteral("◀ below 1e-16");
        const QRectF box(x + 3 * f.scale, f.plot.top() + 3 * f.scale, fm.horizontalAdvance(t) + 4 * f.scale, fm.height());
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(255, 255, 255, 220));
        painter.drawRect(box);
        painter.setPen(QColor(60, 60, 60));
        painter.drawText(box, Qt::AlignCenter, t);
    }
    // The requested tolerance: a vertical line at error = tol.
    if (tolDriven(m_inUse) && f.okX(m_inUse.tol)) {
        const double x = f.px(m_inUse.tol);
        if (x >= f.plot.left() && x <= f.plot.right()) {
            painter.setPen(QPen(QColor(90, 90, 90), 1.2 * f.scale, Qt::DashLine));
            painter.drawLine(QPointF(x, f.plot.top()), QPointF(x, f.plot.bottom()));
            painter.setPen(QColor(60, 60, 60));
            const QString t = QStringLiteral("tol in use %1").arg(m_inUse.tol, 0, 'g', 3);
            const double w = fm.horizontalAdvance(t);
            const double tx = x + 4 * f.scale + w > f.plot.right() ? x - 4 * f.scale - w : x + 4 * f.scale;
            painter.drawText(QPointF(tx, f.plot.bottom() - 6 * f.scale), t);
        }
        legend.push_back({QStringLiteral("requested tol"), QColor(90, 90, 90), LegendItem::Dashed});
    }
    if (mark >= 0) {
        const auto& p = points[static_cast<std::size_t>(mark)];
        const double e = std::max(p.error, kErrorFloor);
        if (f.okX(e) && f.okY(p.seconds)) {
            const QPointF q = f.map(e, p.seconds);
            painter.setPen(QPen(Qt::black, 2.2 * f.scale));
            painter.setBrush(Qt::NoBrush);
            painter.drawEllipse(q, 8 * f.scale, 8 * f.scale);
            const QString error = belowFloor(p.error) ? QStringLiteral("below 1e-16") : QString::number(p.error, 'g', 2);
            const QString t = QStringLiteral("in use: %1 %2 → error %3, %4 s")
                                  .arg(methodText(m_inUse.method), settingText(m_inUse), error)
                                  .arg(p.seconds, 0, 'g', 2);
            const double w = fm.horizontalAdvance(t);
            double tx = q.x() + 12 * f.scale;
            if (tx + w > f.plot.right()) tx = q.x() - 12 * f.scale - w;
            tx = std::max(tx, f.plot.left() + 2 * f.scale);
            const double ty = std::clamp(q.y() - 10 * f.scale, f.plot.top() + fm.height(), f.plot.bottom() - 4 * f.scale);
            painter.setPen(Qt::NoPen);
            painter.setBrush(QColor(255, 255, 255, 220));
            painter.drawRect(QRectF(tx - 2 * f.scale, ty - fm.ascent(), w + 4 * f.scale, fm.height()));
            painter.setPen(Qt::black);
            painter.drawText(QPointF(tx, ty), t);
        }
        legend.push_back({QStringLiteral("setting in use"), Qt::black, LegendItem::Marker});
    }
    painter.restore();
    detail::drawLegend(painter, f, legend);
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
