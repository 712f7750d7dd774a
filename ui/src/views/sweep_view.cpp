#include "strutt/ui/views/sweep_view.h"

#include <QComboBox>
#include <QFontMetricsF>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include <QGraphicsSimpleTextItem>
#include <QLineF>
#include <functional>
#include <memory>

#include "jobs/view_job.h"
#include "plots/campbell_marks_item.h"
#include "plots/plot_chart.h"
#include "plots/plot_note_item.h"
#include "plots/plot_render.h"
#include "plots/plot_stack.h"
#include "plots/plot_style.h"
#include "strutt/ui/plots/plot_view.h"

namespace strutt::ui {
namespace {

/// Why a sweep of this scene is all zeros, or empty: a gear pair without load torque starts at
/// rest in its static solution (zero), and a linear or nonlinear response from rest stays zero.
QString unloadedNote(const Scene& scene) {
    if (scene.model != ModelKind::GearPair || scene.load.torque != 0.0) return {};
    return QStringLiteral("no load torque (T1 = 0): the gear pair stays at rest, every u_rms is 0; "
                          "set load.torque for a loaded sweep");
}


using detail::Extent;
using detail::LegendItem;

/// Shared between the worker (writes) and the GUI's progress timer (reads).
struct SweepProgressState {
    std::atomic<int> done{0};
    std::atomic<int> total{1};
};

QColor upColor() { return detail::seriesColor(0); }
QColor downColor() { return detail::seriesColor(1); }

QString statusText(ResponseStatus s) {
    const auto n = responseStatusName(s);
    return QString::fromLatin1(n.data(), static_cast<int>(n.size()));
}

}  // namespace

SweepView::SweepView(QWidget* parent) : QWidget(parent), m_job(new detail::ViewJob<Result>(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(6, 4, 6, 0);
    bar->addWidget(new QLabel(tr("Campbell:"), this));
    m_direction = new QComboBox(this);
    m_direction->addItem(tr("down sweep"), static_cast<int>(SweepDirection::Down));
    m_direction->addItem(tr("up sweep"), static_cast<int>(SweepDirection::Up));
    connect(m_direction, &QComboBox::currentIndexChanged, this, [this](int index) {
        setCampbellDirection(static_cast<SweepDirection>(m_direction->itemData(index).toInt()));
    });
    m_direction->setToolTip(tr("The sweep whose spectra the Campbell diagram shows"));
    bar->addWidget(m_direction);
    // Short texts: the bar must fit a 900 px window at 200 % with the progress bar shown.
    m_measureBox = new QComboBox(this);
    m_measureBox->addItem(tr("u_rms"), static_cast<int>(Measure::Rms));
    m_measureBox->addItem(tr("peak-to-peak"), static_cast<int>(Measure::PeakToPeak));
    m_measureBox->setToolTip(tr("The top plot: u_rms (Eq. 55) or the peak-to-peak u_max − u_min of the DTE"));
    connect(m_measureBox, &QComboBox::currentIndexChanged, this,
            [this](int index) { setMeasure(static_cast<Measure>(m_measureBox->itemData(index).toInt())); });
    bar->addWidget(m_measureBox);
    m_status = new QLabel(m_message, this);
    // Long status lines never widen the window (900 px, issue #13): cut, whole in the tooltip.
    m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_status->setMinimumWidth(80);
    bar->addWidget(m_status, 1);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setMaximumWidth(160);
    m_progress->setMinimumWidth(60);  // shrinks before it widens the window
    m_progress->setVisible(false);
    bar->addWidget(m_progress);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setVisible(false);
    connect(m_cancel, &QPushButton::clicked, this, &SweepView::cancel);
    bar->addWidget(m_cancel);
    layout->addLayout(bar);
    // Amplitude over contact loss (62 : 38, shared x) beside the Campbell diagram, as exported.
    auto* plots = new QHBoxLayout;
    plots->setContentsMargins(0, 0, 0, 0);
    plots->setSpacing(0);
    auto* column = new QVBoxLayout;
    column->setSpacing(0);
    m_amplitudeView = new PlotView(this);
    m_amplitudeView->setObjectName(QStringLiteral("sweepAmplitudePlot"));
    m_contactView = new PlotView(this);
    m_contactView->setObjectName(QStringLiteral("sweepContactPlot"));
    m_campbellView = new PlotView(this);
    m_campbellView->setObjectName(QStringLiteral("sweepCampbellPlot"));
    for (PlotView* v : {m_amplitudeView, m_contactView, m_campbellView}) {
        v->setMinimumSize(200, 110);
        connect(v, &PlotView::exportRequested, this, &SweepView::exportRequested);
    }
    // Pick: the nearest swept speed (both sweeps visit the same speeds).
    for (PlotView* v : {m_amplitudeView, m_contactView})
        connect(v, &PlotView::picked, this, [this](QPointF value) {
            if (!m_result || m_result->up.points.empty()) return;
            const SweepPoint* best = &m_result->up.points.front();
            for (const auto& p : m_result->up.points)
                if (std::abs(p.fm - value.x()) < std::abs(best->fm - value.x())) best = &p;
            emit speedPicked(best->fm);
        });
    column->addWidget(m_amplitudeView, 62);
    column->addWidget(m_contactView, 38);
    plots->addLayout(column, 1);
    plots->addWidget(m_campbellView, 1);
    layout->addLayout(plots, 1);
    rebuildCharts(false);
}

SweepView::~SweepView() {
    if (m_cancelFlag) m_cancelFlag->store(true);  // the worker stops within a mesh period
    delete m_job;
}

bool SweepView::isRunning() const { return m_job->isRunning(); }
int SweepView::runsInFlight() const { return m_job->inFlight(); }

void SweepView::setCampbellDirection(SweepDirection direction) {
    m_campbell = direction;
    const int index = m_direction->findData(static_cast<int>(direction));
    if (index >= 0 && index != m_direction->currentIndex()) m_direction->setCurrentIndex(index);
    rebuildCharts(true);
}

void SweepView::setMeasure(Measure measure) {
    m_measure = measure;
    const int index = m_measureBox->findData(static_cast<int>(measure));
    if (index >= 0 && index != m_measureBox->currentIndex()) m_measureBox->setCurrentIndex(index);
    rebuildCharts(true);
}

void SweepView::setRunning(bool running) {
    m_progress->setVisible(running);
    m_cancel->setVisible(running);
    emit runningChanged(running);
}

void SweepView::refresh() {
    m_status->setText(m_message);
    m_status->setToolTip(m_message);
    rebuildCharts(false);
}

void SweepView::startSweep(const Scene& scene, const SweepSpec& spec) {
    if (m_cancelFlag) m_cancelFlag->store(true);
    m_result.reset();
    auto flag = std::make_shared<std::atomic<bool>>(false);
    m_cancelFlag = flag;
    auto state = std::make_shared<SweepProgressState>();
    state->total.store(2 * std::max(1, spec.count));
    m_message = QStringLiteral("Sweeping fm %1 … %2 up and down (%3 speeds each)…")
                    .arg(spec.fmStart)
                    .arg(spec.fmEnd)
                    .arg(spec.count);
    const quint64 generation = m_job->start(
        [scene, spec, flag, state] {
            Result r;
            r.scene = scene;
            r.spec = spec;
            SweepSpec up = spec, down = spec;
            up.direction = SweepDirection::Up;
            down.direction = SweepDirection::Down;
            const int count = std::max(1, spec.count);
            r.up = runSweep(scene, up, flag.get(), [&](int done, int, const SweepPoint&) { state->done.store(done); });
            if (!flag->load())
                r.down = runSweep(scene, down, flag.get(),
                                  [&](int done, int, const SweepPoint&) { state->done.store(count + done); });
            return r;
        },
        [this](const detail::ViewJob<Result>::Outcome& outcome) {
            setRunning(false);
            if (!outcome.error.isEmpty()) {
                m_message = QStringLiteral("Sweep failed: %1").arg(outcome.error);
                refresh();
                emit failed(outcome.error);
                return;
            }
            m_result = outcome.result;
            const auto& u = m_result->up;
            const auto& d = m_result->down;
            m_message = QStringLiteral("%1 + %2 speeds, %3 s; status up %4, down %5")
                            .arg(u.points.size())
                            .arg(d.points.size())
                            .arg(u.cost.seconds + d.cost.seconds, 0, 'g', 3)
                            .arg(statusText(u.status), statusText(d.status));
            if (const QString why = unloadedNote(m_result->scene); !why.isEmpty())
                m_message += QStringLiteral("; ") + why;
            refresh();
            emit finished();
        });
    // Progress: polled from the worker's atomics (the worker never calls into the view).
    auto* timer = new QTimer(this);
    timer->setInterval(100);
    connect(timer, &QTimer::timeout, this, [this, timer, state, generation] {
        if (generation != m_job->generation() || !m_job->isRunning()) {
            timer->deleteLater();
            return;
        }
        const double fraction = std::clamp(static_cast<double>(state->done.load()) / state->total.load(), 0.0, 1.0);
        m_progress->setValue(static_cast<int>(std::lround(fraction * 1000)));
        emit progress(fraction);
    });
    timer->start();
    m_progress->setValue(0);
    setRunning(true);
    refresh();
}

void SweepView::cancel() {
    if (!m_job->isRunning()) return;
    if (m_cancelFlag) m_cancelFlag->store(true);
    m_job->cancel();
    m_message = QStringLiteral("Sweep cancelled");
    setRunning(false);
    refresh();
}

namespace {

struct Curve {
    QVector<double> fm, y;
};

Curve curveOf(const SweepResult& r, const std::function<double(const SweepPoint&)>& get, double factor) {
    Curve c;
    for (const auto& p : r.points) {
        c.fm.push_back(p.fm);
        c.y.push_back(get(p) / factor);
    }
    return c;
}

double peakToPeak(const SweepPoint& p) { return p.uMax - p.uMin; }

QString number(double v) { return QString::number(v, 'g', 6); }

/// The sweep point nearest to fm (points in visiting order), or nullptr.
const SweepPoint* nearest(const SweepResult& r, double fm) {
    const SweepPoint* best = nullptr;
    for (const auto& p : r.points)
        if (best == nullptr || std::abs(p.fm - fm) < std::abs(best->fm - fm)) best = &p;
    return best;
}

/// Zoom of `from` onto `to` when both plot the same home ranges.
void copyZoom(detail::PlotChart* to, const detail::PlotChart* from) {
    if (to == nullptr || from == nullptr || to->isMessage() || from->isMessage()) return;
    if (to->axisX()->homeMin() != from->axisX()->homeMin() || to->axisX()->homeMax() != from->axisX()->homeMax() ||
        to->axisY()->homeMin() != from->axisY()->homeMin() || to->axisY()->homeMax() != from->axisY()->homeMax())
        return;
    to->axisX()->setRange(from->axisX()->min(), from->axisX()->max());
    to->axisY()->setRange(from->axisY()->min(), from->axisY()->max());
}

}  // namespace

void SweepView::rebuildCharts(bool keepZoom) {
    auto show = [keepZoom](PlotView* view, detail::PlotChart* chart) {
        view->setVisible(chart != nullptr);
        if (chart == nullptr) return;
        view->setPlotChart(chart, keepZoom);
    };
    detail::PlotChart* amplitude = buildAmplitudeChart();
    detail::PlotChart* contact = buildContactChart();
    detail::PlotChart* campbell = buildCampbellChart();
    show(m_amplitudeView, amplitude);
    show(m_contactView, contact);
    show(m_campbellView, campbell);
    if (contact != nullptr) {
        contact->axisX()->setRange(amplitude->axisX()->min(), amplitude->axisX()->max());
        detail::shareX(*amplitude, *contact);
        detail::keepPlotLeftsAligned({amplitude, contact});
    }
    const Result* res = m_result ? &*m_result : nullptr;
    const bool si = res != nullptr && res->scene.units == Units::SI;
    m_amplitudeView->setReadout([this, si](const detail::PlotChart& chart, QPointF v) -> QString {
        if (!m_result || chart.isMessage()) return {};
        const SweepPoint* up = nearest(m_result->up, v.x());
        const SweepPoint* down = nearest(m_result->down, v.x());
        if (up == nullptr) return {};
        const double f = chart.axisY()->property("factor").toDouble();
        auto get = [this](const SweepPoint& p) { return m_measure == Measure::Rms ? p.uRms : peakToPeak(p); };
        const QString unit = si ? chart.axisY()->property("unit").toString() : QString();
        QString text = QStringLiteral("fm = %1%2\nup: %3 %4").arg(number(up->fm), si ? QStringLiteral(" Hz") : QString(),
                                                                  number(get(*up) / f), unit);
        if (down != nullptr) text += QStringLiteral("\ndown: %1 %2").arg(number(get(*down) / f), unit);
        return text;
    });
    m_contactView->setReadout([this, si](const detail::PlotChart& chart, QPointF v) -> QString {
        if (!m_result || chart.isMessage()) return {};
        const SweepPoint* up = nearest(m_result->up, v.x());
        const SweepPoint* down = nearest(m_result->down, v.x());
        if (up == nullptr) return {};
        QString text = QStringLiteral("fm = %1%2\nup: %3 % of time").arg(number(up->fm), si ? QStringLiteral(" Hz") : QString(),
                                                                        number(100.0 * up->contactLossFraction));
        if (down != nullptr) text += QStringLiteral("\ndown: %1 % of time").arg(number(100.0 * down->contactLossFraction));
        return text;
    });
    m_campbellView->setReadout([this, si](const detail::PlotChart& chart, QPointF v) -> QString {
        if (!m_result || chart.isMessage()) return {};
        const QString hz = si ? QStringLiteral(" Hz") : QString();
        QString text = QStringLiteral("fm = %1%2\nf = %3%2").arg(number(v.x()), hz, number(v.y()));
        // The mark under the cursor (within its radius + 3 px), the largest if several.
        const QPointF at = chart.toPixel(v.x(), v.y());
        const detail::CampbellMarksItem* item = nullptr;
        for (QGraphicsItem* child : chart.childItems())
            if (auto* m = dynamic_cast<detail::CampbellMarksItem*>(child)) item = m;
        if (item == nullptr) return text;
        const detail::CampbellMark* hit = nullptr;
        for (const auto& m : item->marks()) {
            const QPointF q = chart.toPixel(m.x, m.y);
            const double r = item->radiusOf(m) + 3;
            if (std::abs(q.x() - at.x()) <= r && std::abs(q.y() - at.y()) <= r && QLineF(q, at).length() <= r) hit = &m;
        }
        if (hit != nullptr)
            text += QStringLiteral("\n|U| = %1%2 at fm = %3, f = %4")
                        .arg(number(hit->amplitude), si ? QStringLiteral(" m") : QString(), number(hit->x), number(hit->y));
        return text;
    });
}

void SweepView::paintExport(QPainter& painter, const QRectF& target) const {
    // Fresh charts with the zoom of those on screen, painted as the screen shows them.
    std::unique_ptr<detail::PlotChart> amplitude(buildAmplitudeChart());
    std::unique_ptr<detail::PlotChart> contact(buildContactChart());
    std::unique_ptr<detail::PlotChart> campbell(buildCampbellChart());
    painter.save();
    painter.fillRect(target, Qt::white);
    if (contact == nullptr || campbell == nullptr) {
        detail::paintChart(painter, target, *amplitude);
        painter.restore();
        return;
    }
    copyZoom(amplitude.get(), m_amplitudeView->plotChart());
    copyZoom(contact.get(), m_contactView->plotChart());
    copyZoom(campbell.get(), m_campbellView->plotChart());
    const double w = target.width() * 0.5;
    detail::paintColumn(painter, QRectF(target.left(), target.top(), w, target.height()),
                        {{amplitude.get(), 0.62}, {contact.get(), 0.38}});
    detail::paintChart(painter, QRectF(target.left() + w, target.top(), target.width() - w, target.height()), *campbell);
    painter.restore();
}

detail::PlotChart* SweepView::buildAmplitudeChart() const {
    if (!m_result) return new detail::PlotChart(m_message);
    const Result& res = *m_result;
    const bool si = res.scene.units == Units::SI;
    const bool rms = m_measure == Measure::Rms;
    const std::function<double(const SweepPoint&)> get = rms ? [](const SweepPoint& p) { return p.uRms; } : peakToPeak;
    double peak = 0;
    for (const auto* s : {&res.up, &res.down})
        for (const auto& p : s->points) peak = std::max(peak, std::abs(get(p)));
    const auto u = si ? detail::unitScale(peak) : detail::UnitScale{};
    const Curve up = curveOf(res.up, get, u.factor);
    const Curve down = curveOf(res.down, get, u.factor);
    Extent ex, ey;
    ex.add(res.spec.fmStart);
    ex.add(res.spec.fmEnd);
    ey.add(up.y);
    ey.add(down.y);
    ey.add(0.0);
    if (!ey.empty()) ey.add(ey.hi * 1.25);  // headroom for the legend
    const QString fUnit = si ? QStringLiteral("Hz") : QStringLiteral("1 / time unit");
    const QString name = res.scene.name.empty() ? QStringLiteral("scene") : QString::fromStdString(res.scene.name);
    const QString yUnit = si ? u.prefix + QStringLiteral("m") : QStringLiteral("dimensionless");
    auto* chart = new detail::PlotChart(
        QStringLiteral("Speed sweep: %1").arg(name),
        detail::axis(QStringLiteral("mesh frequency fm (%1)").arg(fUnit), false, false, true), ex,
        detail::axis((rms ? QStringLiteral("RMS DTE u_rms (%1)") : QStringLiteral("peak-to-peak DTE u_max − u_min (%1)")).arg(yUnit),
                     false, true),
        ey);
    chart->axisY()->setProperty("factor", u.factor);
    chart->axisY()->setProperty("unit", yUnit);
    chart->addCurve(up.fm, up.y, detail::seriesPen(upColor(), 1.8), 2.6);
    chart->addCurve(down.fm, down.y, detail::seriesPen(downColor(), 1.8, Qt::DashLine), 2.6);
    chart->setLegendItems({{QStringLiteral("increasing speed (up)"), upColor(), LegendItem::Line},
                           {QStringLiteral("decreasing speed (down)"), downColor(), LegendItem::Dashed}});
    // Zeros need a reason on the picture itself (issue #13, as the Mesh tab does).
    if (const QString why = unloadedNote(res.scene); !why.isEmpty()) new detail::PlotNoteItem(chart, why);
    return chart;
}

detail::PlotChart* SweepView::buildContactChart() const {
    if (!m_result) return nullptr;
    const Result& res = *m_result;
    const bool si = res.scene.units == Units::SI;
    const auto loss = [](const SweepPoint& p) { return 100.0 * p.contactLossFraction; };
    const Curve up = curveOf(res.up, loss, 1.0);
    const Curve down = curveOf(res.down, loss, 1.0);
    Extent ex, ey;
    ex.add(res.spec.fmStart);
    ex.add(res.spec.fmEnd);
    ey.add(up.y);
    ey.add(down.y);
    ey.add(0.0);
    ey.add(std::max(1.0, ey.hi * 1.3));
    auto* chart = new detail::PlotChart(
        QString(),
        detail::axis(QStringLiteral("mesh frequency fm (%1)").arg(si ? QStringLiteral("Hz") : QStringLiteral("1 / time unit")),
                     false, false, true),
        ex, detail::axis(QStringLiteral("contact lost (% of time)"), false, true), ey);
    chart->addCurve(up.fm, up.y, detail::seriesPen(upColor(), 1.6), 2.2);
    chart->addCurve(down.fm, down.y, detail::seriesPen(downColor(), 1.6, Qt::DashLine), 2.2);
    chart->setLegendItems({{QStringLiteral("up"), upColor(), LegendItem::Line}, {QStringLiteral("down"), downColor(), LegendItem::Dashed}},
                          true);
    return chart;
}

detail::PlotChart* SweepView::buildCampbellChart() const {
    if (!m_result) return nullptr;
    const Result& res = *m_result;
    const SweepResult& sweep = m_campbell == SweepDirection::Up ? res.up : res.down;
    const bool si = res.scene.units == Units::SI;
    const QString fUnit = si ? QStringLiteral("Hz") : QStringLiteral("1 / time unit");
    double fMaxNat = 0;
    for (double f : sweep.naturalFrequencies) fMaxNat = std::max(fMaxNat, f);
    const int harmonics = std::max(1, res.spec.harmonics);
    double yMax = std::max(1.3 * fMaxNat, std::min(harmonics, 3) * res.spec.fmEnd * 1.05);
    double nyquist = 0;
    double amax = 0;
    for (const auto& p : sweep.points) {
        nyquist = std::max(nyquist, (static_cast<double>(p.spectrum.size()) - 1) * p.spectrumResolution);
        for (std::size_t j = 1; j < p.spectrum.size(); ++j) amax = std::max(amax, p.spectrum[j]);
    }
    if (nyquist > 0) yMax = std::min(yMax, nyquist);
    Extent ex, ey;
    ex.add(res.spec.fmStart);
    ex.add(res.spec.fmEnd);
    ey.add(0.0);
    ey.add(yMax);
    const QString title = QStringLiteral("Campbell diagram (%1 sweep)")
                              .arg(m_campbell == SweepDirection::Up ? QStringLiteral("up") : QStringLiteral("down"));
    auto* chart = new detail::PlotChart(title, detail::axis(QStringLiteral("mesh frequency fm (%1)").arg(fUnit), false, false, true),
                                        ex, detail::axis(QStringLiteral("response frequency (%1)").arg(fUnit), false, false, true), ey);
    const double x0 = chart->axisX()->homeMin(), x1 = chart->axisX()->homeMax();
    // Rays k fm through the origin, labelled where they leave the plot (right edge or top).
    for (int k = 1; k <= harmonics; ++k) {
        chart->addSegment(x0, k * x0, x1, k * x1, detail::seriesPen(QColor(150, 150, 150), 1.0, Qt::DotLine));
        auto* label = new QGraphicsSimpleTextItem(k == 1 ? QStringLiteral("fm") : QStringLiteral("%1fm").arg(k), chart);
        label->setFont(detail::plotFont(detail::kPlotLegendPt));
        label->setBrush(QColor(110, 110, 110));
        label->setZValue(5);
        chart->addPlacer([chart, label, k] {
            const double xl = chart->axisX()->min(), xr = chart->axisX()->max(), yt = chart->axisY()->max();
            const double xe = std::min(xr, yt / k);
            const QRectF pa = chart->plotArea();
            const QSizeF size = label->boundingRect().size();
            label->setVisible(xe >= xl && k * xe >= chart->axisY()->min());
            const QPointF q = chart->toPixel(xe, k * xe);
            label->setPos(std::min(q.x(), pa.right() - size.width() - 2) - 2, std::max(q.y() + 2, pa.top() + 2));
        });
    }
    // Natural frequencies of the mesh-averaged system, labelled at the left.
    for (std::size_t i = 0; i < sweep.naturalFrequencies.size(); ++i) {
        const double f = sweep.naturalFrequencies[i];
        chart->addHorizontalLine(f, detail::seriesPen(QColor(44, 160, 44), 1.3, Qt::DashLine));
        auto* label = new QGraphicsSimpleTextItem(QStringLiteral("f%1").arg(i + 1), chart);
        label->setFont(detail::plotFont(detail::kPlotLegendPt));
        label->setBrush(QColor(30, 120, 30));
        label->setZValue(5);
        chart->addPlacer([chart, label, f] {
            const QRectF pa = chart->plotArea();
            const QPointF q = chart->toPixel(chart->axisX()->min(), f);
            label->setVisible(q.y() >= pa.top() && q.y() <= pa.bottom());
            label->setPos(pa.left() + 4, q.y() - 3 - label->boundingRect().height());
        });
    }
    // Spectrum marks: area ~ amplitude, colour ~ log amplitude over 3 decades; small first.
    std::vector<detail::CampbellMark> marks;
    const double aFloor = amax * 1e-3;
    for (const auto& p : sweep.points)
        for (std::size_t j = 1; j < p.spectrum.size(); ++j) {
            const double freq = static_cast<double>(j) * p.spectrumResolution;
            if (freq > yMax) break;
            if (p.spectrum[j] >= aFloor && aFloor > 0) marks.push_back({p.fm, freq, p.spectrum[j]});
        }
    new detail::CampbellMarksItem(chart, std::move(marks), static_cast<int>(sweep.points.size()));
    const auto u = si ? detail::unitScale(amax) : detail::UnitScale{};
    chart->setLegendItems({{QStringLiteral("|U(f)|, max %1 %2 (area, colour: 3 decades)")
                                .arg(amax / u.factor, 0, 'g', 3)
                                .arg(si ? u.prefix + QStringLiteral("m") : QString()),
                            detail::campbellColor(0.8), LegendItem::Box},
                           {QStringLiteral("k·fm"), QColor(150, 150, 150), LegendItem::Dashed},
                           {QStringLiteral("natural frequencies"), QColor(44, 160, 44), LegendItem::Dashed}});
    return chart;
}

QString SweepView::csvText() const {
    if (!m_result) return {};
    using detail::csvNumber;
    const int harmonics = std::max(0, m_result->spec.harmonics);
    QString s = QStringLiteral(
        "direction,index,fm,u_rms,u_mean,u_max,u_min,contact_loss_fraction,rms_change,period_residual,steady,status");
    for (int k = 1; k <= harmonics; ++k) s += QStringLiteral(",h%1").arg(k);
    s += '\n';
    for (const auto& [name, sweep] : {std::pair{QStringLiteral("up"), &m_result->up}, std::pair{QStringLiteral("down"), &m_result->down}})
        for (const auto& p : sweep->points) {
            s += name + ',' + QString::number(p.index) + ',' + csvNumber(p.fm) + ',' + csvNumber(p.uRms) + ',' +
                 csvNumber(p.uMean) + ',' + csvNumber(p.uMax) + ',' + csvNumber(p.uMin) + ',' +
                 csvNumber(p.contactLossFraction) + ',' + csvNumber(p.rmsChange) + ',' + csvNumber(p.periodResidual) + ',' +
                 (p.steady ? QStringLiteral("true") : QStringLiteral("false")) + ',' + statusText(p.status);
            for (int k = 0; k < harmonics; ++k)
                s += ',' + (static_cast<std::size_t>(k) < p.harmonicAmplitudes.size()
                                ? csvNumber(p.harmonicAmplitudes[static_cast<std::size_t>(k)])
                                : QString());
            s += '\n';
        }
    return s;
}

}  // namespace strutt::ui
