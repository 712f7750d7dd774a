#pragma once
// strutt-cli's line plots (work-precision diagrams, sweeps, `plot` of a CSV column against
// another): a Qt Charts PlotChart (issue #14) rendered by paintChart, the one render path of the
// GUI's exports, offscreen under the CLI's QApplication (a QChart needs one, QT-CHARTS.md §2).

#include <QImage>
#include <QPainter>
#include <QString>
#include <QVector>

namespace strutt::ui {

struct PlotSeries {
    QString name;
    QVector<double> x, y;  ///< points with non-finite or (on a log axis) non-positive values are skipped
};

struct LinePlotOptions {
    QString title, xLabel, yLabel;
    bool logX = false, logY = false;
    QSize size{900, 600};
    double dpi = 96;
};

/// Paints axes, grid, one coloured line per series (with markers up to 150 points) and the boxed
/// legend into target; text and pens scale with the painter's device DPI (options.dpi is the
/// resolution renderLinePlot gives its image).
void paintLinePlot(QPainter& painter, const QRectF& target, const QVector<PlotSeries>& series,
                   const LinePlotOptions& options);
[[nodiscard]] QImage renderLinePlot(const QVector<PlotSeries>& series, const LinePlotOptions& options);
/// Atomic PNG (QSaveFile); false with *error naming the file on failure.
bool writeLinePlotPng(const QString& file, const QVector<PlotSeries>& series, const LinePlotOptions& options,
                      QString* error = nullptr);

}  // namespace strutt::ui
