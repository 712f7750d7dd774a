#pragma once
// strutt-cli chart: a stability chart as CSV (+ boundary polylines; PNG/SVG through strutt_ui).

#include <iosfwd>
#include <string>

#include "cli_commands.h"

namespace strutt::cli {

struct ChartOptions {
    SceneOptions scene;
    std::string x, y;  ///< NAME:MIN:MAX:COUNT
    std::optional<double> fm;
    std::string method = "auto";
    double tol = 1e-8;
    int threads = 0;  ///< 0: all cores
    std::string csv, png, svg, boundaries;
    std::string overlay;  ///< perturbation CSV (y,label,type,p,q,s,fm_low,fm_high) drawn over images
    bool noBoundaries = false;
    double boundaryTol = 1e-9;  ///< crossing tolerance, a fraction of the axis span
    std::string refine = "off";  ///< auto | off (ChartSpec::refine)
};

int runChart(const ChartOptions& options, std::ostream& out);

}  // namespace strutt::cli
