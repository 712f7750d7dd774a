#include "strutt/stability/boundary_search.h"

#include <cmath>

#include "stability/crossing.h"

namespace strutt {

std::optional<BoundaryPoint> locateBoundary(const std::function<ChartCell(double)>& evalAt, double a, double b,
                                            double relativeTol) {
    if (!(std::isfinite(a) && std::isfinite(b)) || a == b || !(relativeTol > 0.0)) return std::nullopt;
    const ChartCell ca = evalAt(a), cb = evalAt(b);
    if (ca.status == Status::Failed || cb.status == Status::Failed) return std::nullopt;
    const bool ua = ca.verdict == Verdict::Unstable, ub = cb.verdict == Verdict::Unstable;
    if (ua == ub) return std::nullopt;
    const detail::Crossing c =
        detail::locateCrossing(ca, cb, [&](double t) { return evalAt(a + (b - a) * t); }, relativeTol);
    return BoundaryPoint{a + (b - a) * c.t, 0.5 * std::abs(b - a) * relativeTol, c.evaluations + 2};
}

}  // namespace strutt
