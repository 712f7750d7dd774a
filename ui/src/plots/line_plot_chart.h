#pragma once
// The chart of strutt-cli's line plots (line_plot.h): a PlotChart with one coloured line per
// series (markers up to 150 points), the boxed legend, and the axes over the drawn points. Tests
// read its value <-> pixel mapping.

#include <QVector>
#include <memory>

#include "strutt/ui/plots/line_plot.h"

namespace strutt::ui::detail {

class PlotChart;

[[nodiscard]] std::unique_ptr<PlotChart> linePlotChart(const QVector<PlotSeries>& series,
                                                       const LinePlotOptions& options);

}  // namespace strutt::ui::detail
