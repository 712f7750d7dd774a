// MeshView's gear drawing for geometry scenes: both gears' involute teeth in mesh, true to
// scale (one scale for x and y), the base and pitch circles, the line of action T1 T2 with
// the points A-E of core spurGeometry and the single-contact zone B-D.
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "strutt/ui/views/mesh_view.h"
#include "plots/plot_render.h"
#include "plots/plot_style.h"

namespace strutt::ui {
namespace {

using geometry::SpurPairDesign;
using geometry::SpurPairGeometry;

constexpr int kFlankPoints = 16;
constexpr int kArcPoints = 6;

/// Outline of gear i about its centre (metres, y up), one tooth centred on angle theta0.
/// Flanks: psi(r) of core halfThicknessAngle (ISO 21771 Eq. 4.22 form) from the start of the
/// involute max(r_b, r_Ff) to r_a; below it the flank goes radially down to the root circle
/// (the trochoid fillet is not drawn).
QPainterPath gearOutline(const SpurPairDesign& d, const SpurPairGeometry& g, int i, double theta0) {
    const auto k = static_cast<std::size_t>(i);
    const int z = d.teeth[k];
    const double ra = g.tipRadius[k], rf = g.rootRadius[k];
    const double r0 = std::min(ra, std::max(g.baseRadius[k], g.formRadius[k]));
    const auto psi = [&](double r) {
        return geometry::halfThicknessAngle(d, g, i, std::max(r, g.baseRadius[k]));
    };
    const double psiStart = psi(r0), psiTip = psi(ra);
    const auto at = [](double r, double a) { return QPointF(r * std::cos(a), r * std::sin(a)); };
    QPainterPath path;
    for (int t = 0; t < z; ++t) {
        const double c = theta0 + 2.0 * std::numbers::pi * t / z;
        if (t == 0)
            path.moveTo(at(rf, c - psiStart));
        else
            path.lineTo(at(rf, c - psiStart));
        for (int j = 0; j <= kFlankPoints; ++j) {  // rising flank
            const double r = r0 + (ra - r0) * j / kFlankPoints;
            path.lineTo(at(r, c - psi(r)));
        }
        for (int j = 1; j <= kArcPoints; ++j)  // tip land
            path.lineTo(at(ra, c - psiTip + 2.0 * psiTip * j / kArcPoints));
        for (int j = kFlankPoints; j >= 0; --j) {  // falling flank
            const double r = r0 + (ra - r0) * j / kFlankPoints;
            path.lineTo(at(r, c + psi(r)));
        }
        const double next = c + 2.0 * std::numbers::pi / z - psiStart;
        for (int j = 1; j <= kArcPoints; ++j)  // root land
            path.lineTo(at(rf, c + psiStart + (next - c - psiStart) * j / kArcPoints));
    }
    path.closeSubpath();
    return path;
}

}  // namespace

void MeshView::paintGears(QPainter& painter, const QRectF& target) const {
    const auto& g = *m_gears;
    const auto& d = m_scene.geometry->design;
    const double aw = g.workingPressureAngle, a = g.centreDistance;
    const double rw1 = g.baseRadius[0] / std::cos(aw), rw2 = g.baseRadius[1] / std::cos(aw);

    // Drawn in 96-dpi scene pixels like the charts beside it (plot_style.h fonts and pens), the
    // painter scaled to the device (PNG at any DPI, SVG, screen).
    const double scale = detail::deviceScale(painter);
    painter.save();
    painter.translate(target.topLeft());
    painter.scale(scale, scale);
    const QRectF r(QPointF(0, 0), target.size() / scale);
    painter.setRenderHint(QPainter::Antialiasing);
    // Title and subtitle as the charts' titles, elided in narrow panels.
    const QFont titleFont = detail::plotFont(detail::kPlotTitlePt, true);
    const QFont font = detail::plotFont(detail::kPlotLegendPt);
    const QFontMetricsF tm(titleFont), fm(font);
    painter.setPen(Qt::black);
    painter.setFont(titleFont);
    painter.drawText(QRectF(r.left(), r.top() + 6, r.width(), tm.height()), Qt::AlignCenter,
                     tm.elidedText(QStringLiteral("Gears in mesh (true to scale)"), Qt::ElideRight, r.width() - 8));
    painter.setFont(font);
    const QString sub = QStringLiteral("ε_α = %1, a = %2 mm, α_w = %3°")
                            .arg(g.contactRatio, 0, 'f', 3)
                            .arg(a * 1e3, 0, 'f', 2)
                            .arg(aw * 180.0 / std::numbers::pi, 0, 'f', 2);
    painter.drawText(QRectF(r.left(), r.top() + 6 + tm.height(), r.width(), fm.height()), Qt::AlignCenter,
                     fm.elidedText(sub, Qt::ElideRight, r.width() - 8));
    const double titleH = 8 + tm.height() + fm.height();

    // One scale for x and y: the whole pair (pinion centre at 0, gear centre at a) fits.
    const QRectF area = r.adjusted(8, titleH, -8, -8);
    const double left = -g.tipRadius[0], right = a + g.tipRadius[1];
    const double half = std::max(g.tipRadius[0], g.tipRadius[1]);
    const double px = std::min(area.width() / (right - left), area.height() / (2 * half));
    const QPointF origin(area.center().x() - px * (left + right) / 2, area.center().y());
    QTransform toView;
    toView.translate(origin.x(), origin.y());
    toView.scale(px, -px);  // metres, y up
    const auto view = [&](double x, double y) { return toView.map(QPointF(x, y)); };

    // Pair 1 at the pitch point C (phase 0): the pinion tooth's upper flank and the gear
    // tooth's flank both pass through C, whose normal is the line of action T1 T2.
    const double theta1 = -geometry::halfThicknessAngle(d, g, 0, rw1);
    const double theta2 = std::numbers::pi - geometry::halfThicknessAngle(d, g, 1, rw2);
    const QColor fill1(0xc6, 0xd8, 0xef), fill2(0xf3, 0xd9, 0xb8);
    const QColor line1(0x1f, 0x4e, 0x8c), line2(0x9a, 0x5b, 0x12);
    {
        QPainterPath p1 = toView.map(gearOutline(d, g, 0, theta1));
        QTransform gearAt;
        gearAt.translate(a, 0);
        QPainterPath p2 = toView.map(gearAt.map(gearOutline(d, g, 1, theta2)));
        painter.setPen(QPen(line1, 1.0));
        painter.setBrush(fill1);
        painter.drawPath(p1);
        painter.setPen(QPen(line2, 1.0));
        painter.setBrush(fill2);
        painter.drawPath(p2);
    }
    // Base circles (dashed) and working pitch circles (dotted).
    painter.setBrush(Qt::NoBrush);
    const auto circle = [&](double cx, double radius, Qt::PenStyle style, const QColor& color) {
        painter.setPen(QPen(color, 0.8, style));
        painter.drawEllipse(view(cx, 0), radius * px, radius * px);
    };
    circle(0, g.baseRadius[0], Qt::DashLine, line1);
    circle(a, g.baseRadius[1], Qt::DashLine, line2);
    circle(0, rw1, Qt::DotLine, Qt::darkGray);
    circle(a, rw2, Qt::DotLine, Qt::darkGray);
    painter.setPen(QPen(Qt::darkGray, 0.8, Qt::DashDotLine));
    painter.drawLine(view(0, 0), view(a, 0));

    // Line of action: T1 = r_b1 (cos α_w, sin α_w), direction u = (sin α_w, -cos α_w) toward
    // T2 = O2 - r_b2 (cos α_w, sin α_w); path point s (from C, positive toward E) at C + s u.
    const QPointF c(rw1, 0.0);
    const QPointF u(std::sin(aw), -std::cos(aw));
    const auto onPath = [&](double s) { return view(c.x() + s * u.x(), c.y() + s * u.y()); };
    const QPointF t1 = view(g.baseRadius[0] * std::cos(aw), g.baseRadius[0] * std::sin(aw));
    const QPointF t2 = view(a - g.baseRadius[1] * std::cos(aw), -g.baseRadius[1] * std::sin(aw));
    painter.setPen(QPen(Qt::black, 1.0));
    painter.drawLine(t1, t2);
    // The path of contact A-E (double contact A-B and D-E), the single-contact zone B-D bold.
    const auto& s = g.path;
    painter.setPen(QPen(QColor(0x2e, 0x7d, 0x32), 3.0, Qt::SolidLine, Qt::FlatCap));
    painter.drawLine(onPath(s.A), onPath(s.E));
    painter.setPen(QPen(QColor(0xc6, 0x28, 0x28), 5.0, Qt::SolidLine, Qt::FlatCap));
    painter.drawLine(onPath(s.B), onPath(s.D));
    // Labels beside the line (offset along its normal, away from the pinion).
    const QPointF normal(std::cos(aw), std::sin(aw));
    const double offset = 10;
    const auto mark = [&](const QPointF& p, const QString& text) {
        painter.setPen(Qt::NoPen);
        painter.setBrush(Qt::black);
        painter.drawEllipse(p, 2.2, 2.2);
        painter.setPen(Qt::black);
        const QPointF at = p + QPointF(normal.x() * offset, -normal.y() * offset);
        painter.drawText(QRectF(at.x() - 20, at.y() - fm.height() / 2, 40, fm.height()),
                         Qt::AlignCenter, text);
    };
    mark(onPath(s.A), QStringLiteral("A"));
    mark(onPath(s.B), QStringLiteral("B"));
    mark(onPath(s.C), QStringLiteral("C"));
    mark(onPath(s.D), QStringLiteral("D"));
    mark(onPath(s.E), QStringLiteral("E"));
    mark(t1, QStringLiteral("T1"));
    mark(t2, QStringLiteral("T2"));

    // Legend.
    const double lx = area.left() + 4, ly0 = area.bottom() - 3 * fm.height();
    const auto legend = [&](int row, const QPen& pen, const QString& text) {
        const double y = ly0 + row * fm.height();
        painter.setPen(pen);
        painter.drawLine(QPointF(lx, y), QPointF(lx + 18, y));
        painter.setPen(Qt::black);
        painter.drawText(QPointF(lx + 24, y + fm.ascent() / 2 - 1), text);
    };
    legend(0, QPen(QColor(0x2e, 0x7d, 0x32), 3.0),
           QStringLiteral("path of contact A–E (double contact A–B, D–E)"));
    legend(1, QPen(QColor(0xc6, 0x28, 0x28), 5.0), QStringLiteral("single contact B–D"));
    legend(2, QPen(Qt::darkGray, 0.8, Qt::DashLine),
           QStringLiteral("base circles; dotted: pitch circles"));
    painter.restore();
}

}  // namespace strutt::ui
