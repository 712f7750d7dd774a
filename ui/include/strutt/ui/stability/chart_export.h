#pragma once
// Stability chart pictures as QImage, PNG and SVG, all painted by StabilityChartRenderer.

#include <QImage>
#include <QString>

#include "strutt/stability/chart.h"
#include "strutt/ui/stability/chart_render_options.h"

namespace strutt::ui {

/// options.size pixels (RGB32, opaque white background) with options.dpi stored as the
/// image resolution. A null image when the size is empty or cannot be allocated.
[[nodiscard]] QImage renderChartImage(const StabilityChart& chart, const ChartRenderOptions& options);

/// Writes a PNG atomically (QSaveFile: the previous file stays intact on failure). Returns
/// false and sets *error (when given) to a message naming the file on failure.
bool writeChartPng(const QString& file, const StabilityChart& chart,
                   const ChartRenderOptions& options, QString* error = nullptr);

/// Writes an SVG (QSvgGenerator, same painting as the PNG) atomically; as writeChartPng.
bool writeChartSvg(const QString& file, const StabilityChart& chart,
                   const ChartRenderOptions& options, QString* error = nullptr);

}  // namespace strutt::ui
