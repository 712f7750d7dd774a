#pragma once
// A periodic system in fixed-size storage, as the chart cells' fast paths hold it
// (floquet_cell.cpp: one system; period_family.cpp: the unit-period system of a line along fm),
// with computeFloquetSummary's work bound (estimateMonodromyWork, Expm) formed from the stored
// norms. Not installed.
#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "floquet/floquet_internal.h"
#include "strutt/model/periodic_system.h"

namespace strutt::detail {

constexpr int kMaxSegments = 32;
constexpr int kMaxDegree = 7;  // deg + 1 <= blockTaylor's fixed ring

template <int D>
struct FixedSegment {
    using MatD = Eigen::Matrix<double, D, D>;
    double h = 0.0;
    int deg = 0;
    bool constant = true;
    std::array<MatD, kMaxDegree + 1> A;
    std::array<double, kMaxDegree + 1> norms{};  ///< ||A_j||_inf, as balancedNormBound forms it
    double maxA0 = 0.0;                          ///< max |A_0 (i, j)|
};

template <int D>
struct FixedSystem {
    Eigen::Matrix<double, D, D> B;
    double bNorm = 0.0;  ///< ||B||_inf
    double bMax = 0.0;   ///< max |B(i, j)|
    double s = 1.0;      ///< balanceScale
    int count = 0;
    std::array<FixedSegment<D>, kMaxSegments> segs;

    /// balancedNormBound(seg, B, s, h), from the stored norms (same arithmetic).
    [[nodiscard]] double normBound(const FixedSegment<D>& g, double h) const {
        double a = 0.0, hp = 1.0;
        for (int j = 0; j <= g.deg; ++j) {
            a += g.norms[static_cast<std::size_t>(j)] * hp;
            hp *= h;
        }
        return std::max(s, a / s + bNorm);
    }
};

/// Copies the system into fixed storage; false when it does not fit (then the reference runs).
template <int D>
bool load(const PeriodicSystem& system, FixedSystem<D>& fs) {
    if (system.dofs != D || system.B.rows() != D || system.B.cols() != D ||
        system.segments.size() > static_cast<std::size_t>(kMaxSegments) || system.segments.empty())
        return false;
    fs.B = system.B;
    fs.bNorm = system.B.cwiseAbs().rowwise().sum().maxCoeff();
    fs.bMax = system.B.cwiseAbs().maxCoeff();
    double acc = 0.0;
    fs.count = static_cast<int>(system.segments.size());
    for (int i = 0; i < fs.count; ++i) {
        const PolySegment& seg = system.segments[static_cast<std::size_t>(i)];
        FixedSegment<D>& g = fs.segs[static_cast<std::size_t>(i)];
        if (seg.A.empty() || seg.degree() > kMaxDegree) return false;
        g.h = seg.h;
        g.deg = seg.degree();
        g.constant = seg.isConstant();
        for (int j = 0; j <= g.deg; ++j) {
            const Eigen::MatrixXd& Aj = seg.A[static_cast<std::size_t>(j)];
            if (Aj.rows() != D || Aj.cols() != D) return false;
            g.A[static_cast<std::size_t>(j)] = Aj;
            g.norms[static_cast<std::size_t>(j)] = Aj.cwiseAbs().rowwise().sum().maxCoeff();
        }
        g.maxA0 = seg.A[0].cwiseAbs().maxCoeff();
        acc = std::max(acc, g.norms[0]);  // balanceScale
    }
    const double s = std::sqrt(acc);
    fs.s = s > 0 && std::isfinite(s) ? s : 1.0;
    return true;
}

/// segmentWork (Expm) of a segment over a length h of the system time-scaled to period T
/// (segment lengths h T, coefficients A_j T^-j, so that ||A_j|| (h T)^j T^-j = ||A_j|| h^j; T = 1:
/// the stored system itself), from the fixed data.
template <int D>
double segmentWork(const FixedSystem<D>& fs, const FixedSegment<D>& g, double h, double theta,
                   double T = 1.0) {
    if (g.constant) {  // constantExponentialWork
        double maxCoeff = std::max(fs.s, g.maxA0 / fs.s);
        maxCoeff = std::max(maxCoeff, fs.bMax);
        const double rho = maxCoeff * 2.0 * static_cast<double>(D);
        const double pieces = rho * h / kExpmStepNorm;
        if (!(pieces <= kMaxLinearPieces))
            return std::isfinite(pieces) ? std::ceil(std::log2(pieces)) + 1.0 : 1e300;
        return std::max(1.0, std::ceil(pieces));
    }
    const double x = fs.normBound(g, h / T) * h / theta;  // subStepCount
    return std::isfinite(x) ? std::max(1.0, std::ceil(x)) : 1e300;
}

/// estimateMonodromyWork (Expm) of the system time-scaled to period T: the period's product with
/// Taylor sub-steps of ||G'|| h <= theta, and the factored product the split path may need
/// (segments cut to ||G'|| h <= 2, at most 1e5 pieces each).
struct FixedWork {
    double product = 0.0;
    double split = 0.0;
};

template <int D>
FixedWork monodromyWork(const FixedSystem<D>& fs, double theta, double T = 1.0) {
    FixedWork w;
    for (int i = 0; i < fs.count; ++i) {
        const FixedSegment<D>& g = fs.segs[static_cast<std::size_t>(i)];
        w.product += segmentWork(fs, g, g.h * T, theta, T);
    }
    for (int i = 0; i < fs.count; ++i) {
        const FixedSegment<D>& g = fs.segs[static_cast<std::size_t>(i)];
        const double hT = g.h * T;
        const double x = fs.normBound(g, hT / T) * hT / 2.0;
        const double k = std::isfinite(x) ? std::clamp(std::ceil(x), 1.0, 1e5) : 1e5;
        w.split += k * segmentWork(fs, g, hT / k, theta, T);
    }
    return w;
}

}  // namespace strutt::detail
