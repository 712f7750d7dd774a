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

#include "plots/view_canvas.h"
#include "jobs/view_job.h"
#include "plots/view_plot.h"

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

/// Amplitude colour: light yellow (small) -> dark purple (large), t in [0, 1].
QColor amplitudeColor(double t) {
    t = std::clamp(t, 0.0, 1.0);
    const QColor stops[] = {QColor(245, 205, 70), QColor(245, 140, 60), QColor(200, 50, 90), QColor(90, 20, 120),
                            QColor(20, 10, 60)};
    const double x = t * 4.0;
    const int i = std::min(3, static_cast<int>(x));
    const double f = x - i;
    auto mix = [&](int a, int b) { return static_cast<int>(std::lround(a + (b - a) * f)); };
    return QColor(mix(stops[i].red(), stops[i + 1].red()), mix(stops[i].green(), stops[i + 1].green()),
                  mix(stops[i].blue(), stops[i + 1].blue()));
}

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
    bar->addWidget(new QLabel(tr("Campbell diagram of the"), this));
    m_direction = new QComboBox(this);
    m_direction->addItem(tr("down sweep"), static_cast<int>(SweepDirection::Down));
    m_direction->addItem(tr("up sweep"), static_cast<int>(SweepDirection::Up));
    connect(m_direction, &QComboBox::currentIndexChanged, this, [this](int index) {
        setCampbellDirection(static_cast<SweepDirection>(m_direction->itemData(index).toInt()));
    });
    bar->addWidget(m_direction);
    m_status = new QLabel(m_message, this);
    // Long status lines never widen the window (900 px, issue #13): cut, whole in the tooltip.
    m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_status->setMinimumWidth(80);
    bar->addWidget(m_status, 1);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setMaximumWidth(200);
    m_progress->setVisible(false);
    bar->addWidget(m_progress);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setVisible(false);
    connect(m_cancel, &QPushButton::clicked, this, &SweepView::cancel);
    bar->addWidget(m_cancel);
    layout->addLayout(bar);
    m_canvas = new detail::ViewCanvas([this](QPainter& p, const QRectF& r) { paintExport(p, r); }, this);
    layout->addWidget(m_canvas, 1);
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
    m_canvas->update();
}

void SweepView::setRunning(bool running) {
    m_progress->setVisible(running);
    m_cancel->setVisible(running);
    emit runningChanged(running);
}

void SweepView::refresh() {
    m_status->setText(m_message);
    m_status->setToolTip(m_message);
    m_canvas->update();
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

void SweepView::paintExport(QPainter& painter, const QRectF& target) const {
    if (!m_result) {
        detail::paintMessage(painter, target, m_message);
        return;
    }
    painter.save();
    painter.fillRect(target, Qt::white);
    const double w = target.width() * 0.5;
    const double h1 = target.height() * 0.62;
    paintRms(painter, QRectF(target.left(), target.top(), w, h1));
    paintContactLoss(painter, QRectF(target.left(), target.top() + h1, w, target.height() - h1));
    paintCampbell(painter, QRectF(target.left() + w, target.top(), target.width() - w, target.height()));
    if (const QString why = unloadedNote(m_result->scene); !why.isEmpty()) {
        // Zeros need a reason on the picture itself (issue #13, as the Mesh tab does).
        painter.setFont(detail::plotFont(painter));
        const QFontMetricsF fm(painter.font(), painter.device());
        const QRectF band(target.left() + 0.16 * w, target.top() + target.height() * 0.2, 0.8 * w, 3 * fm.height());
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(255, 255, 255, 230));
        painter.drawRect(band);
        painter.setPen(QColor(90, 90, 90));
        painter.drawText(band, Qt::AlignCenter | Qt::TextWordWrap, why);
    }
    painter.restore();
}

namespace {

struct Curve {
    QVector<double> fm, y;
};

Curve curveOf(const SweepResult& r, double (*get)(const SweepPoint&), double factor) {
    Curve c;
    for (const auto& p : r.points) {
        c.fm.push_back(p.fm);
        c.y.push_back(get(p) / factor);
    }
    return c;
}

}  // namespace

void SweepView::paintRms(QPainter& painter, const QRectF& r) const {
    const Result& res = *m_result;
    const bool si = res.scene.units == Units::SI;
    double peak = 0;
    for (const auto* s : {&res.up, &res.down})
        for (const auto& p : s->points) peak = std::max(peak, p.uRms);
    const auto u = si ? detail::unitScale(peak) : detail::UnitScale{};
    const Curve up = curveOf(res.up, [](const SweepPoint& p) { return p.uRms; }, u.factor);
    const Curve down = curveOf(res.down, [](const SweepPoint& p) { return p.uRms; }, u.factor);
    Extent ex, ey;
    ex.add(res.spec.fmStart);
    ex.add(res.spec.fmEnd);
    ey.add(up.y);
    ey.add(down.y);
    ey.add(0.0);
    if (!ey.empty()) ey.add(ey.hi * 1.25);  // headroom for the legend
    const QString fUnit = si ? QStringLiteral("Hz") : QStringLiteral("1 / time unit");
    const QString name = res.scene.name.empty() ? QStringLiteral("scene") : QString::fromStdString(res.scene.name);
    const auto f = detail::paintFrame(
        painter, r, QStringLiteral("Speed sweep: %1").arg(name),
        detail::axis(QStringLiteral("mesh frequency fm (%1)").arg(fUnit), false, false, true), ex,
        detail::axis(QStringLiteral("RMS DTE u_rms (%1)").arg(si ? u.prefix + QStringLiteral("m") : QStringLiteral("dimensionless")),
                     false, true),
        ey);
    detail::drawCurve(painter, f, up.fm, up.y, QPen(upColor(), 1.8 * f.scale), 2.6);
    detail::drawCurve(painter, f, down.fm, down.y, QPen(downColor(), 1.8 * f.scale, Qt::DashLine), 2.6);
    detail::drawLegend(painter, f,
                       {{QStringLiteral("increasing speed (up)"), upColor(), LegendItem::Line},
                        {QStringLiteral("decreasing speed (down)"), downColor(), LegendItem::Dashed}});
}

void SweepView::paintContactLoss(QPainter& painter, const QRectF& r) const {
    const Result& res = *m_result;
    const bool si = res.scene.units == Units::SI;
    const Curve up = curveOf(res.up, [](const SweepPoint& p) { return 100.0 * p.contactLossFraction; }, 1.0);
    const Curve down = curveOf(res.down, [](const SweepPoint& p) { return 100.0 * p.contactLossFraction; }, 1.0);
    Extent ex, ey;
    ex.add(res.spec.fmStart);
    ex.add(res.spec.fmEnd);
    ey.add(up.y);
    ey.add(down.y);
    ey.add(0.0);
    ey.add(std::max(1.0, ey.hi * 1.3));
    const auto f = detail::paintFrame(
        painter, r, QString(),
        detail::axis(QStringLiteral("mesh frequency fm (%1)").arg(si ? QStringLiteral("Hz") : QStringLiteral("1 / time unit")),
                     false, false, true),
        ex, detail::axis(QStringLiteral("contact lost (% of time)"), false, true), ey);
    detail::drawCurve(painter, f, up.fm, up.y, QPen(upColor(), 1.6 * f.scale), 2.2);
    detail::drawCurve(painter, f, down.fm, down.y, QPen(downColor(), 1.6 * f.scale, Qt::DashLine), 2.2);
    detail::drawLegend(painter, f,
                       {{QStringLiteral("up"), upColor(), LegendItem::Line},
                        {QStringLiteral("down"), downColor(), LegendItem::Dashed}},
                       true);
}

void SweepView::paintCampbell(QPainter& painter, const QRectF& r) const {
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
    const auto f = detail::paintFrame(painter, r, title,
                                      detail::axis(QStringLiteral("mesh frequency fm (%1)").arg(fUnit), false, false, true), ex,
                                      detail::axis(QStringLiteral("response frequency (%1)").arg(fUnit), false, false, true), ey);
    painter.save();
    painter.setClipRect(f.plot);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setFont(detail::plotFont(painter, 0.9));
    const QFontMetricsF fm(painter.font(), painter.device());
    // Lines k fm through the origin and the natural frequencies.
    for (int k = 1; k <= harmonics; ++k) {
        painter.setPen(QPen(QColor(150, 150, 150), 1.0 * f.scale, Qt::DotLine));
        const double x0 = f.xLeft(), x1 = f.xRight();
        painter.drawLine(f.map(x0, k * x0), f.map(x1, k * x1));
        // Label where the line leaves the plot (right edge or top).
        const double xe = std::min(x1, f.yTop() / k);
        const QPointF q = f.map(xe, k * xe);
        painter.setPen(QColor(110, 110, 110));
        const QString t = k == 1 ? QStringLiteral("fm") : QStringLiteral("%1fm").arg(k);
        painter.drawText(QPointF(std::min(q.x(), f.plot.right() - fm.horizontalAdvance(t) - 2 * f.scale) - 2 * f.scale,
                                 std::max(q.y() + fm.ascent() + 2 * f.scale, f.plot.top() + fm.ascent() + 2 * f.scale)),
                         t);
    }
    for (std::size_t i = 0; i < sweep.naturalFrequencies.size(); ++i) {
        const double y = f.py(sweep.naturalFrequencies[i]);
        painter.setPen(QPen(QColor(44, 160, 44), 1.3 * f.scale, Qt::DashLine));
        painter.drawLine(QPointF(f.plot.left(), y), QPointF(f.plot.right(), y));
        painter.setPen(QColor(30, 120, 30));
        painter.drawText(QPointF(f.plot.left() + 4 * f.scale, y - 3 * f.scale), QStringLiteral("f%1").arg(i + 1));
    }
    // Spectrum markers: area ~ amplitude, colour ~ log amplitude over 3 decades; small first.
    struct Mark {
        double fm, freq, a;
    };
    std::vector<Mark> marks;
    const double aFloor = amax * 1e-3;
    for (const auto& p : sweep.points)
        for (std::size_t j = 1; j < p.spectrum.size(); ++j) {
            const double freq = static_cast<double>(j) * p.spectrumResolution;
            if (freq > yMax) break;
            if (p.spectrum[j] >= aFloor && aFloor > 0) marks.push_back({p.fm, freq, p.spectrum[j]});
        }
    std::sort(marks.begin(), marks.end(), [](const Mark& a, const Mark& b) { return a.a < b.a; });
    const double rMax = std::clamp(0.35 * f.plot.width() / std::max<double>(1.0, static_cast<double>(sweep.points.size())),
                                   2.0 * f.scale, 9.0 * f.scale);
    painter.setPen(Qt::NoPen);
    for (const Mark& m : marks) {
        const double t = std::log10(m.a / aFloor) / 3.0;
        painter.setBrush(amplitudeColor(t));
        const double rad = std::max(0.9 * f.scale, rMax * std::sqrt(m.a / amax));
        painter.drawEllipse(f.map(m.fm, m.freq), rad, rad);
    }
    painter.restore();
    const bool siUnits = si;
    const auto u = siUnits ? detail::unitScale(amax) : detail::UnitScale{};
    detail::drawLegend(painter, f,
                       {{QStringLiteral("|U(f)|, max %1 %2 (area, colour: 3 decades)")
                             .arg(amax / u.factor, 0, 'g', 3)
                             .arg(siUnits ? u.prefix + QStringLiteral("m") : QString()),
                         amplitudeColor(0.8), LegendItem::Box},
                        {QStringLiteral("k·fm"), QColor(150, 150, 150), LegendItem::Dashed},
                        {QStringLiteral("natural frequencies"), QColor(44, 160, 44), LegendItem::Dashed}});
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
