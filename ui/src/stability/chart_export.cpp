#include "strutt/ui/stability/chart_export.h"

#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <cmath>

#include "strutt/ui/stability/stability_chart_renderer.h"

#include "plots/export_checks.h"

namespace strutt::ui {
namespace {

using detail::fail;

/// Empty string when the options can be drawn, else the reason.
QString checkOptions(const ChartRenderOptions& options) {
    return detail::checkExportSize(options.size, options.dpi);
}

}  // namespace

QImage renderChartImage(const StabilityChart& chart, const ChartRenderOptions& options) {
    if (!checkOptions(options).isEmpty()) return {};
    QImage image(options.size, QImage::Format_RGB32);
    if (image.isNull()) return {};
    const int dotsPerMeter = static_cast<int>(std::lround(options.dpi / 0.0254));
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    image.fill(Qt::white);
    QPainter painter(&image);
    StabilityChartRenderer().paint(painter, QRectF(QPointF(0, 0), QSizeF(options.size)), chart, options);
    painter.end();
    return image;
}

bool writeChartPng(const QString& file, const StabilityChart& chart,
                   const ChartRenderOptions& options, QString* error) {
    if (const QString why = checkOptions(options); !why.isEmpty())
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, why));
    const QImage image = renderChartImage(chart, options);
    if (image.isNull())
        return fail(error, QStringLiteral("cannot write %1: out of memory for the image").arg(file));
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly))
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, out.errorString()));
    if (!image.save(&out, "PNG")) {
        out.cancelWriting();
        return fail(error, QStringLiteral("cannot write %1: PNG encoding failed (%2)").arg(file, out.errorString()));
    }
    if (!out.commit())
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, out.errorString()));
    return true;
}

bool writeChartSvg(const QString& file, const StabilityChart& chart,
                   const ChartRenderOptions& options, QString* error) {
    if (const QString why = checkOptions(options); !why.isEmpty())
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, why));
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly))
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, out.errorString()));
    QSvgGenerator generator;
    generator.setOutputDevice(&out);
    generator.setSize(options.size);
    generator.setViewBox(QRect(QPoint(0, 0), options.size));
    generator.setResolution(static_cast<int>(std::lround(options.dpi)));
    // QSvgGenerator writes title and description verbatim into the XML.
    generator.setTitle((options.title.isEmpty() ? QStringLiteral("Stability chart") : options.title).toHtmlEscaped());
    generator.setDescription(QStringLiteral("Strutt stability chart"));
    QPainter painter;
    if (!painter.begin(&generator)) {
        out.cancelWriting();
        return fail(error, QStringLiteral("cannot write %1: SVG painter did not start").arg(file));
    }
    StabilityChartRenderer().paint(painter, QRectF(QPointF(0, 0), QSizeF(options.size)), chart, options);
    painter.end();
    if (!out.commit())
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, out.errorString()));
    return true;
}

}  // namespace strutt::ui
