#include "strutt/ui/plots/exportable_view.h"

#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <cmath>

#include "plots/export_checks.h"

namespace strutt::ui {
namespace {

using detail::fail;
QString checkSize(QSize s, double dpi) { return detail::checkExportSize(s, dpi); }

}  // namespace

QImage renderExportImage(const ExportableView& view, QSize size, double dpi) {
    if (!checkSize(size, dpi).isEmpty()) return {};
    QImage image(size, QImage::Format_RGB32);
    if (image.isNull()) return {};
    const int dotsPerMeter = static_cast<int>(std::lround(dpi / 0.0254));
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    image.fill(Qt::white);
    QPainter painter(&image);
    view.paintExport(painter, QRectF(QPointF(0, 0), QSizeF(size)));
    painter.end();
    return image;
}

bool writeExportPng(const QString& file, const ExportableView& view, QSize size, double dpi, QString* error) {
    if (const QString why = checkSize(size, dpi); !why.isEmpty())
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, why));
    const QImage image = renderExportImage(view, size, dpi);
    if (image.isNull()) return fail(error, QStringLiteral("cannot write %1: out of memory for the image").arg(file));
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly))
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, out.errorString()));
    if (!image.save(&out, "PNG")) {
        out.cancelWriting();
        return fail(error, QStringLiteral("cannot write %1: PNG encoding failed (%2)").arg(file, out.errorString()));
    }
    if (!out.commit()) return fail(error, QStringLiteral("cannot write %1: %2").arg(file, out.errorString()));
    return true;
}

bool writeExportSvg(const QString& file, const ExportableView& view, QSize size, QString* error) {
    if (const QString why = checkSize(size, 96); !why.isEmpty())
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, why));
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly))
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, out.errorString()));
    QSvgGenerator generator;
    generator.setOutputDevice(&out);
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(0, 0), size));
    generator.setResolution(96);
    // QSvgGenerator writes title and description verbatim into the XML.
    generator.setTitle(QStringLiteral("Strutt %1").arg(view.exportName()).toHtmlEscaped());
    generator.setDescription(QStringLiteral("Strutt result view"));
    QPainter painter;
    if (!painter.begin(&generator)) {
        out.cancelWriting();
        return fail(error, QStringLiteral("cannot write %1: SVG painter did not start").arg(file));
    }
    view.paintExport(painter, QRectF(QPointF(0, 0), QSizeF(size)));
    painter.end();
    if (!out.commit()) return fail(error, QStringLiteral("cannot write %1: %2").arg(file, out.errorString()));
    return true;
}

bool writeExportCsv(const QString& file, const ExportableView& view, QString* error) {
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly))
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, out.errorString()));
    const QByteArray bytes = view.csvText().toUtf8();
    if (out.write(bytes) != bytes.size()) {
        out.cancelWriting();
        return fail(error, QStringLiteral("cannot write %1: %2").arg(file, out.errorString()));
    }
    if (!out.commit()) return fail(error, QStringLiteral("cannot write %1: %2").arg(file, out.errorString()));
    return true;
}

}  // namespace strutt::ui
