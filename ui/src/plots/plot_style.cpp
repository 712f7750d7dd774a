#include "plots/plot_style.h"

#include <QAbstractAxis>
#include <QChart>
#include <QGraphicsLayout>
#include <QGuiApplication>
#include <QLegend>
#include <algorithm>
#include <cmath>

namespace strutt::ui::detail {
namespace {

const QColor kPalette[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44), QColor(255, 127, 14),
                           QColor(148, 103, 189), QColor(140, 86, 75), QColor(23, 190, 207), QColor(127, 127, 127)};

}  // namespace

QFont plotFont(double pointSize, bool bold) {
    QFont f = QGuiApplication::font();
    f.setFamilies({QStringLiteral("DejaVu Sans"), f.family()});
    f.setStyleHint(QFont::SansSerif);
    // Pixel size, so that the layout is the same on every paint device (scene pixels at 96 dpi).
    f.setPixelSize(std::max(1, static_cast<int>(std::lround(pointSize * 96.0 / 72.0))));
    f.setBold(bold);
    return f;
}

QColor seriesColor(int index) { return kPalette[((index % 8) + 8) % 8]; }

QPen seriesPen(const QColor& color, double width, Qt::PenStyle style) {
    QPen pen(color, width, style, Qt::FlatCap, Qt::MiterJoin);
    return pen;
}

QPen gridPen() { return QPen(QColor(228, 228, 228), 1.0); }
QPen framePen() { return QPen(Qt::black, 1.0); }
QColor messageColor() { return QColor(110, 110, 110); }

void applyPlotStyle(QChart& chart) {
    chart.setTheme(QChart::ChartThemeLight);
    chart.setAnimationOptions(QChart::NoAnimation);
    chart.setDropShadowEnabled(false);
    chart.setBackgroundRoundness(0);
    chart.setBackgroundBrush(Qt::white);
    chart.setBackgroundPen(Qt::NoPen);
    chart.setPlotAreaBackgroundVisible(false);
    chart.setMargins(QMargins(6, 6, 14, 6));
    chart.layout()->setContentsMargins(0, 0, 0, 0);
    chart.setTitleFont(plotFont(kPlotTitlePt, true));
    chart.setTitleBrush(Qt::black);
    chart.legend()->setVisible(false);
}

void styleAxis(QAbstractAxis& axis) {
    axis.setLabelsFont(plotFont(kPlotTextPt));
    axis.setLabelsColor(Qt::black);
    axis.setTitleFont(plotFont(kPlotAxisTitlePt));
    axis.setTitleBrush(Qt::black);
    axis.setGridLinePen(gridPen());
    axis.setLinePen(framePen());
    axis.setMinorGridLineVisible(false);
    axis.setShadesVisible(false);
}

}  // namespace strutt::ui::detail
