// strutt-cli chart images through strutt_ui (offscreen), so the CLI and the GUI draw the same
// picture.
#include <QApplication>
#include <memory>

#include "chart_image.h"
#include "strutt/ui/stability/chart_export.h"
#include "strutt/ui/plots/line_plot.h"

namespace strutt::cli {
namespace {

QString axisLabel(const ChartAxis& a, const Scene& scene) {
    const bool si = scene.units == Units::SI;
    if (a.isFm()) return si ? QStringLiteral("mesh frequency f_m (Hz)") : QStringLiteral("mesh frequency f_m (dimensionless)");
    static const std::pair<const char*, const char*> names[] = {
        {"mesh.epsilon", "mesh stiffness variation \u03b5"}, {"friction.mu", "friction coefficient \u03bc"},
        {"friction.beta", "friction bending factor \u03b2"}, {"mesh.contact_ratio", "contact ratio c"},
        {"damping.zeta", "modal damping ratio \u03b6"},      {"mesh.alpha", "load share \u03b1"},
        {"mesh.gamma", "double-contact start \u03b3"},       {"hill.a", "a"},
        {"hill.q", "q"},                                     {"hill.b", "b"}};
    for (const auto& [path, label] : names)
        if (a.name == path) return QString::fromUtf8(label);
    return QString::fromStdString(a.name);
}

/// A QApplication, not a QGuiApplication: a QChart under QGuiApplication segfaults (QT-CHARTS.md
/// §2); offscreen it needs no display.
void ensureGuiApplication() {
    if (QCoreApplication::instance() != nullptr) return;
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "strutt-cli";
    static char* argv[] = {name, nullptr};
    static std::unique_ptr<QApplication> app = std::make_unique<QApplication>(argc, argv);
}

}  // namespace

bool writeChartImage(const StabilityChart& chart, const Scene& scene, const std::vector<OverlayCurve>& overlays,
                     const std::string& file, ImageFormat format,
                     std::string* error) {
    ensureGuiApplication();
    ui::ChartRenderOptions options;
    options.title = QString::fromStdString(scene.name.empty() ? std::string("stability chart") : scene.name) +
                    QStringLiteral(": Floquet exponent \u03c3 = ln r / T");
    options.xLabel = axisLabel(chart.x, scene);
    options.yLabel = axisLabel(chart.y, scene);
    for (const auto& c : overlays) {
        ui::ChartOverlayCurve curve;
        curve.label = QString::fromStdString(c.label);
        for (std::size_t i = 0; i < c.x.size(); ++i) curve.points.push_back(QPointF(c.x[i], c.y[i]));
        options.overlays.push_back(curve);
    }
    QString message;
    const QString path = QString::fromStdString(file);
    const bool ok = format == ImageFormat::Png ? ui::writeChartPng(path, chart, options, &message)
                                               : ui::writeChartSvg(path, chart, options, &message);
    if (!ok) *error = message.toStdString();
    return ok;
}

bool writeLinePlot(const std::vector<PlotCurve>& curves, const PlotStyle& style, const std::string& file,
                   std::string* error) {
    ensureGuiApplication();
    QVector<ui::PlotSeries> series;
    for (const auto& c : curves) {
        ui::PlotSeries s;
        s.name = QString::fromStdString(c.name);
        s.x = QVector<double>(c.x.begin(), c.x.end());
        s.y = QVector<double>(c.y.begin(), c.y.end());
        series.push_back(s);
    }
    ui::LinePlotOptions o;
    o.title = QString::fromStdString(style.title);
    o.xLabel = QString::fromStdString(style.xLabel);
    o.yLabel = QString::fromStdString(style.yLabel);
    o.logX = style.logX;
    o.logY = style.logY;
    o.size = QSize(1350, 900);
    o.dpi = 144;
    QString message;
    const bool ok = ui::writeLinePlotPng(QString::fromStdString(file), series, o, &message);
    if (!ok) *error = message.toStdString();
    return ok;
}

}  // namespace strutt::cli
