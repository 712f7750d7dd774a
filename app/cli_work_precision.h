#pragma once
#include <iosfwd>
#include <optional>
#include <string>

#include "cli_commands.h"

namespace strutt::cli {

struct WorkPrecisionCliOptions {
    SceneOptions scene;
    std::optional<double> fm;
    std::string csv, png;
    /// Transient integrators: error of the end state after `periods` mesh periods vs cost.
    std::string transientCsv, transientPng;
    double periods = 20.0;
};

/// strutt-cli work-precision: method,setting,error,seconds (+ estimate, radius error, cost).
int runWorkPrecision(const WorkPrecisionCliOptions& options, std::ostream& out);

}  // namespace strutt::cli
