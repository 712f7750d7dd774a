#include "strutt/ui/views/mesh_view.h"

#include <QFontMetricsF>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "strutt/model/model.h"
#include "plots/view_canvas.h"
#include "plots/view_plot.h"

namespace strutt::ui {
namespace {

using detail::AxisSpec;
using detail::Extent;
using detail::LegendItem;
using detail::seriesColor;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool isSi(const Scene& scene) { return scene.units == Units::SI; }

QString unitText(const Scene& scene, const detail::UnitScale& u, const char* siUnit) {
    return isSi(scene) ? u.prefix + QString::fromUtf8(siUnit) : QStringLiteral("dimensionless");
}

}  // namespace

MeshView::MeshView(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(new detail::ViewCanvas([this](QPainter& p, const QRectF& r) { paintExport(p, r); }, this));
}

void MeshView::setSamples(int samples) { m_samples = std::max(1, samples); }
void MeshView::setHarmonicCount(int count) { m_harmonicCount = std::max(1, count); }

void MeshView::setScene(const Scene& scene) {
    m_scene = scene;
    m_static.reset();
    m_harmonics.reset();
    m_gears.reset();
    m_message.clear();
    if (scene.model != ModelKind::GearPair) {
        m_message = QStringLiteral("The mesh view needs a gear-pair scene (this is a Hill equation).");
    } else {
        try {
            m_static = staticAnalysis(scene, m_samples);
            m_harmonics = meshHarmonics(GearPairModel(scene), m_harmonicCount);
            if (scene.geometry) {
                auto g = geometry::spurGeometry(scene.geometry->design);
                if (g.errors.empty()) m_gears = std::move(g);
            }
        } catch (const std::exception& e) {
            m_static.reset();
            m_harmonics.reset();
            m_message = QStringLiteral("Cannot analyse the mesh: %1").arg(QString::fromStdString(e.what()));
        }
    }
    emit resultChanged();
    update();
    for (QWidget* child : findChildren<QWidget*>()) child->update();
}

void MeshView::paintExport(QPainter& painter, const QRectF& target) const {
    if (!m_static) {
        detail::paintMessage(painter, target, m_message);
        return;
    }
    painter.save();
    painter.fillRect(target, Qt::white);
    const double w = target.width() / 2, h = target.height() / 2;
    if (m_gears) {
        // Geometry scenes: the gears in mesh with the per-pair stiffness under them (left),
        // arms, deflection and harmonics stacked on the right.
        const double hg = target.height() * 0.6, h3 = target.height() / 3;
        paintGears(painter, QRectF(target.left(), target.top(), w, hg));
        paintStiffness(painter, QRectF(target.left(), target.top() + hg, w, target.height() - hg));
        paintArms(painter, QRectF(target.left() + w, target.top(), w, h3));
        paintDeflection(painter, QRectF(target.left() + w, target.top() + h3, w, h3));
        paintHarmonics(painter, QRectF(target.left() + w, target.top() + 2 * h3, w, h3));
        painter.restore();
        return;
    }
    paintStiffness(painter, QRectF(target.left(), target.top(), w, h));
    paintArms(painter, QRectF(target.left() + w, target.top(), w, h));
    paintDeflection(painter, QRectF(target.left(), target.top() + h, w, h));
    paintHarmonics(painter, QRectF(target.left() + w, target.top() + h, w, h));
    painter.restore();
}

void MeshView::paintStiffness(QPainter& painter, const QRectF& r) const {
    const auto& samples = m_static->samples;
    const int pairs = m_static->pairCount;
    double maxK = 0;
    for (const auto& s : samples) maxK = std::max({maxK, s.k1 + s.k2 + s.k3});
    const auto u = isSi(m_scene) ? detail::unitScale(maxK) : detail::UnitScale{};
    QVector<double> phase;
    QVector<QVector<double>> k(pairs);
    QVector<double> km;
    Extent ey;
    for (const auto& s : samples) {
        phase.push_back(s.phase);
        const double ks[3] = {s.k1, s.k2, s.k3};
        for (int i = 0; i < pairs; ++i) k[i].push_back(ks[i] > 0 ? ks[i] / u.factor : kNaN);
        km.push_back((s.k1 + s.k2 + s.k3) / u.factor);
        ey.add(km.back());
    }
    ey.add(0.0);
    ey.add(1.3 * maxK / u.factor);  // headroom for the legend
    Extent ex;
    ex.add(0.0);
    ex.add(1.0);
    AxisSpec ax = detail::axis(QStringLiteral("mesh phase t / T"), false, false, true);
    AxisSpec ay = detail::axis(QStringLiteral("stiffness (%1)").arg(unitText(m_scene, u, "N/m")), false, true);
    const auto f = detail::paintFrame(painter, r, QStringLiteral("Tooth-pair stiffness with friction bending"), ax, ex,
                                      ay, ey);
    QVector<LegendItem> legend;
    for (int i = 0; i < pairs; ++i) {
        detail::drawCurve(painter, f, phase, k[i], QPen(seriesColor(i), 2.0 * f.scale));
        legend.push_back({QStringLiteral("k%1 (pair %1)").arg(i + 1), seriesColor(i), LegendItem::Line});
    }
    detail::drawCurve(painter, f, phase, km, QPen(Qt::black, 1.4 * f.scale, Qt::DashLine));
    legend.push_back({QStringLiteral("k_m = Σ k_i"), Qt::black, LegendItem::Dashed});
    detail::drawLegend(painter, f, legend);
}

void MeshView::paintArms(QPainter& painter, const QRectF& r) const {
    const auto& samples = m_static->samples;
    const int pairs = m_static->pairCount;
    double maxL = 0;
    for (const auto& s : samples) maxL = std::max({maxL, std::abs(s.l1), std::abs(s.l2), std::abs(s.l3)});
    const auto u = isSi(m_scene) ? detail::unitScale(maxL) : detail::UnitScale{};
    QVector<double> phase;
    QVector<QVector<double>> l(pairs);
    Extent ey;
    for (const auto& s : samples) {
        phase.push_back(s.phase);
        const double ks[3] = {s.k1, s.k2, s.k3}, ls[3] = {s.l1, s.l2, s.l3};
        for (int i = 0; i < pairs; ++i) {
            l[i].push_back(ks[i] > 0 ? ls[i] / u.factor : kNaN);
            ey.add(l[i].back());
        }
    }
    ey.add(0.0);
    ey.add(1.25 * maxL / u.factor);  // headroom for the legend
    Extent ex;
    ex.add(0.0);
    ex.add(1.0);
    AxisSpec ax = detail::axis(QStringLiteral("mesh phase t / T"), false, false, true);
    AxisSpec ay = detail::axis(QStringLiteral("friction arm l_i (%1)").arg(unitText(m_scene, u, "m")), false, true);
    const auto f = detail::paintFrame(painter, r, QStringLiteral("Friction moment arms (in contact)"), ax, ex, ay, ey);
    QVector<LegendItem> legend;
    for (int i = 0; i < pairs; ++i) {
        detail::drawCurve(painter, f, phase, l[i], QPen(seriesColor(i), 2.0 * f.scale));
        legend.push_back({QStringLiteral("l%1").arg(i + 1), seriesColor(i), LegendItem::Line});
    }
    detail::drawLegend(painter, f, legend);
}

void MeshView::paintDeflection(QPainter& painter, const QRectF& r) const {
    const auto& samples = m_static->samples;
    double maxW = 0;
    for (const auto& s : samples) maxW = std::max({maxW, std::abs(s.dWFriction), std::abs(s.dWNoBending)});
    const auto u = isSi(m_scene) ? detail::unitScale(maxW) : detail::UnitScale{};
    QVector<double> phase, wf, wn;
    Extent ey;
    for (const auto& s : samples) {
        phase.push_back(s.phase);
        wf.push_back(s.dWFriction / u.factor);
        wn.push_back(s.dWNoBending / u.factor);
    }
    ey.add(wf);
    ey.add(wn);
    ey.add(0.0);
    Extent ex;
    ex.add(0.0);
    ex.add(1.0);
    AxisSpec ax = detail::axis(QStringLiteral("mesh phase t / T"), false, false, true);
    AxisSpec ay = detail::axis(QStringLiteral("ΔW (%1)").arg(unitText(m_scene, u, "m")), false, true);
    const auto f = detail::paintFrame(painter, r, QStringLiteral("Mesh deflection variation (vs frictionless)"), ax, ex,
                                      ay, ey);
    if (maxW == 0.0 && m_scene.load.torque == 0.0) {
        painter.save();
        painter.setFont(detail::plotFont(painter));
        painter.setPen(QColor(90, 90, 90));
        painter.drawText(f.plot.adjusted(0, f.plot.height() * 0.55, 0, 0), Qt::AlignHCenter | Qt::AlignTop,
                         QStringLiteral("no load torque (T1 = 0): no static deflection"));
        painter.restore();
    }
    detail::drawCurve(painter, f, phase, wf, QPen(seriesColor(1), 2.0 * f.scale));
    detail::drawCurve(painter, f, phase, wn, QPen(seriesColor(0), 2.0 * f.scale, Qt::DashLine));
    detail::drawLegend(painter, f,
                       {{QStringLiteral("friction moment + bending"), seriesColor(1), LegendItem::Line},
                        {QStringLiteral("friction moment only (β = 0)"), seriesColor(0), LegendItem::Dashed}});
}

void MeshView::paintHarmonics(QPainter& painter, const QRectF& r) const {
    const MeshHarmonics& h = *m_harmonics;
    const int count = h.count();
    const double k = h.kMean > 0 ? h.kMean : 1.0;
    struct Group {
        const std::vector<std::complex<double>>* values;
        QString name;
    };
    QVector<Group> groups;
    if (!h.theta.empty()) groups.push_back({&h.theta, QStringLiteral("|Θ_s| / k̄ (stiffness, Eq. 30)")});
    if (!h.A.empty()) groups.push_back({&h.A, QStringLiteral("|A_s| / k̄ (friction moment)")});
    if (!h.chi.empty()) groups.push_back({&h.chi, QStringLiteral("|χ_s| / k̄ (friction force)")});
    Extent ex, ey;
    ex.add(0.5);
    ex.add(count + 0.5);
    ey.add(0.0);
    for (const auto& g : groups)
        for (int s = 1; s <= count; ++s) ey.add(std::abs((*g.values)[static_cast<std::size_t>(s)]) / k);
    AxisSpec ax = detail::axis(QStringLiteral("harmonic s (frequency s·fm)"), false, false, true);
    AxisSpec ay = detail::axis(QStringLiteral("|F_s| / k̄ (dimensionless)"), false, true);
    const auto f = detail::paintFrame(painter, r, QStringLiteral("Mesh-function harmonics"), ax, ex, ay, ey);
    if (groups.isEmpty()) {
        detail::paintMessage(painter, f.plot.adjusted(2, 2, -2, -2),
                             QStringLiteral("ε = 0 and μ = 0: the mesh functions are constant"));
        return;
    }
    painter.save();
    painter.setClipRect(f.plot);
    const double slot = (f.px(1.0) - f.px(0.0)) * 0.8;
    const double barW = slot / groups.size();
    QVector<LegendItem> legend;
    for (int g = 0; g < groups.size(); ++g) {
        const QColor c = seriesColor(g);
        painter.setPen(Qt::NoPen);
        painter.setBrush(c);
        for (int s = 1; s <= count; ++s) {
            const double v = std::abs((*groups[g].values)[static_cast<std::size_t>(s)]) / k;
            const double x = f.px(s) - slot / 2 + g * barW;
            painter.drawRect(QRectF(QPointF(x, f.py(v)), QPointF(x + barW * 0.92, f.py(0.0))));
            for (double yy = f.py(v); yy < f.py(0.0); yy += 4 * f.scale) f.noteDrawn(QPointF(x + barW * 0.46, yy));
        }
        legend.push_back({groups[g].name, c, LegendItem::Box});
    }
    painter.restore();
    detail::drawLegend(painter, f, legend);
}

QString MeshView::csvText() const {
    if (!m_static) return {};
    using detail::csvNumber;
    const int pairs = m_static->pairCount;
    QString s = pairs > 2 ? QStringLiteral("phase,k1,k2,k3,l1,l2,l3,dW_friction,dW_no_bending\n")
                          : QStringLiteral("phase,k1,k2,l1,l2,dW_friction,dW_no_bending\n");
    for (const auto& p : m_static->samples) {
        s += csvNumber(p.phase) + ',' + csvNumber(p.k1) + ',' + csvNumber(p.k2) + ',';
        if (pairs > 2) s += csvNumber(p.k3) + ',';
        s += csvNumber(p.l1) + ',' + csvNumber(p.l2) + ',';
        if (pairs > 2) s += csvNumber(p.l3) + ',';
        s += csvNumber(p.dWFriction) + ',' + csvNumber(p.dWNoBending) + '\n';
    }
    if (m_harmonics) {
        const MeshHarmonics& h = *m_harmonics;
        s += QStringLiteral("\ns,km_re,km_im,Lm_re,Lm_im,Lmu_re,Lmu_im,theta_abs,A_abs,chi_abs\n");
        auto absOf = [](const std::vector<std::complex<double>>& v, std::size_t i) {
            return i < v.size() ? csvNumber(std::abs(v[i])) : QString();
        };
        for (std::size_t i = 0; i < h.km.size(); ++i) {
            s += QString::number(i) + ',' + csvNumber(h.km[i].real()) + ',' + csvNumber(h.km[i].imag()) + ',' +
                 csvNumber(h.Lm[i].real()) + ',' + csvNumber(h.Lm[i].imag()) + ',' + csvNumber(h.Lmu[i].real()) + ',' +
                 csvNumber(h.Lmu[i].imag()) + ',' + absOf(h.theta, i) + ',' + absOf(h.A, i) + ',' + absOf(h.chi, i) +
                 '\n';
        }
    }
    return s;
}

}  // namespace strutt::ui
