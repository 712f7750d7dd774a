#pragma once
// Line plots (work-precision diagrams, harmonics against a parameter) painted with QPainter, so
// they render offscreen from the CLI (QGuiApplication) and in the GUI alike.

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

/// Paints axes, grid, one coloured polyline with markers per series and a legend into target.
void paintLinePlot(QPainter& painter, const QRectF& target, const QVector<PlotSeries>& series,
                   const LinePlotOptions& options);
[[nodiscard]] QImage renderLinePlot(const QVector<PlotSeries>& series, const LinePlotOptions& options);
/// Atomic PNG (QSaveFile); false with *error naming the file on failure.
bool writeLinePlotPng(const QString& file, const QVector<PlotSeries>& series, const LinePlotOptions& options,
                      QString* error = nullptr);

}  // namespace strutt::ui
