// The chart cells' fast path, computeFloquetSummary (floquet.h): the computation of
// computeFloquet with Method Expm -- the work bound of estimateMonodromyWork, the passes and
// retries of computeMonodromy, the dominant multiplier of analyzeMonodromy with its error
// estimate -- on fixed-size copies of the system (D = 1, 3, 5 degrees of freedom):
//   - no heap allocation: segment coefficients, products and the LU of the condition estimate
//     are fixed-size Eigen types;
//   - each segment's norm bound is formed once and serves the work estimate, the sub-step
//     count and the split estimate (computeFloquet forms it five times);
//   - the multipliers come from a fixed-size Hessenberg + Francis double-shift QR
//     (small_eigen.h), with Eigen::EigenSolver only as the fallback when it does not converge;
//   - only the near-dominant multipliers get a condition number (as analyzeMonodromy), one
//     per complex-conjugate pair; no sorted multiplier list, no messages, no split path (it
//     never changes r, its estimate or the verdict: withSplitMultipliers keeps the dominant
//     multiplier of the formed product);
//   - unless settings.maxStepNorm is set, Taylor sub-steps of ||G|| h <= cellTaylorStepNorm(tol)
//     (3 .. 8, by the tolerance; floquet_internal.h) instead of the reference's 3: fewer terms
//     for the same tolerance, the round-off counted in the estimate as before.
// The segment kernels are those of the reference (floquet_kernels.h, same arithmetic). With the
// same sub-step norm the results differ from computeFloquet only by the round-off of the
// fixed-size outer products, LU and eigenvalue solver, and the estimate by the one condition
// number per pair; with the longer sub-steps, r differs from the reference's within the two
// error estimates (tests/core/floquet/test_floquet_cell.cpp, test_small_eigen.cpp).
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "floquet/cell_analysis.h"
#include "floquet/fixed_system.h"
#include "floquet/floquet_kernels.h"
#include "strutt/floquet/floquet.h"

namespace strutt {
namespace {

using detail::kEps;

/// computeMonodromy (Expm) on the fixed system; work = its productWork.
template <int D>
detail::FixedMonodromy<2 * D> monodromy(const detail::FixedSystem<D>& fs, const FloquetSettings& settings,
                                double work) {
    constexpr int N = 2 * D;
    using MatN = Eigen::Matrix<double, N, N>;
    using Coeffs = std::array<Eigen::Matrix<double, D, D>, detail::kMaxDegree + 1>;
    FloquetSettings step = settings;
    step.tol = detail::stepTolerance(settings.tol, work);
    detail::FixedMonodromy<N> out;
    Coeffs shifted;
    auto pass = [&](const FloquetSettings& st) {
        detail::FixedProduct<N> product;
        out.status = Status::Ok;
        for (int i = 0; i < fs.count; ++i) {
            const detail::FixedSegment<D>& g = fs.segs[static_cast<std::size_t>(i)];
            detail::FixedTransition<N> t;
            if (g.constant) {
                MatN G = MatN::Zero();
                G.template topRightCorner<D, D>().setIdentity();
                G.template topRightCorner<D, D>() *= fs.s;
                G.template bottomLeftCorner<D, D>() = -g.A[0] / fs.s;
                G.template bottomRightCorner<D, D>() = -fs.B;
                t = detail::constantExponential<N>(G, g.h);
            } else {
                t = detail::blockTaylor<D>(g.A, g.deg, g.h, fs.B, fs.s, fs.normBound(g, g.h), st,
                                           shifted);
            }
            product.leftMultiply(t);
            if (t.status != Status::Ok) out.status = t.status;
        }
        out.phi = product.phi;
        out.logScale = product.logScale;
        out.errorEstimate = product.relError;
    };
    pass(step);
    detail::retryWhileMissingTol(settings.tol, step.tol, out.errorEstimate, [&] {
        pass(step);
        return true;
    });
    if (!out.phi.allFinite())
        out.status = Status::Failed;
    else if (out.status != Status::NotConverged && !(out.errorEstimate <= settings.tol))
        out.status = Status::NotConverged;
    return out;
}

template <int D>
std::optional<FloquetSummary> fastSummary(const PeriodicSystem& system,
                                          const FloquetSettings& settings) {
    detail::FixedSystem<D> fs;
    if (!detail::load(system, fs)) return std::nullopt;
    FloquetSettings cell = settings;  // the sub-step norm for the tolerance, unless one is set
    cell.maxStepNorm = detail::cellStepNorm(settings);
    const detail::FixedWork work = detail::monodromyWork(fs, cell.maxStepNorm);
    if (!(work.product + work.split <= settings.maxSteps)) return detail::failedSummary();
    return detail::analyzeCell<2 * D>(monodromy(fs, cell, work.product), system.period);
}

}  // namespace

double pairIndicator(std::span<const Multiplier> mu, double radius) {
    const double lnR = std::log(radius);
    double best = std::numeric_limits<double>::infinity();
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < mu.size(); ++i)
        for (std::size_t j = i + 1; j < mu.size(); ++j) {
            if (!std::isfinite(mu[i].logModulus) || !std::isfinite(mu[j].logModulus)) continue;
            // Arguments lie in (-pi, pi]: one turn wraps the difference into [-pi, pi].
            double da = mu[i].argument - mu[j].argument;
            if (da > std::numbers::pi) da -= 2.0 * std::numbers::pi;
            if (da < -std::numbers::pi) da += 2.0 * std::numbers::pi;
            const double dl = mu[i].logModulus - mu[j].logModulus;
            const double d = dl * dl + da * da;  // squared distance: the order is the same
            if (d < best) {
                best = d;
                bi = i;
                bj = j;
            }
        }
    if (!std::isfinite(best) || !(lnR >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
    const double l1 = mu[bi].logModulus - lnR, l2 = mu[bj].logModulus - lnR;
    if (l1 > 300.0 || l2 > 300.0) return std::numeric_limits<double>::infinity();
    const std::complex<double> z1 = std::polar(std::exp(l1), mu[bi].argument);
    const std::complex<double> z2 = std::polar(std::exp(l2), mu[bj].argument);
    const std::complex<double> s = z1 + z2, p = z1 * z2;
    return std::abs(s - std::conj(s) * p) - (1.0 - std::norm(p));
}

FloquetSummary summaryOf(const FloquetResult& r) {
    FloquetSummary out;
    out.status = r.status;
    out.logSpectralRadius = r.logSpectralRadius;
    out.floquetExponent = r.floquetExponent;
    out.errorEstimate = r.errorEstimate;
    out.monodromyError = r.monodromyError;
    out.verdict = r.verdict;
    if (r.logSpectralRadius <= 709.0 && r.logSpectralRadius >= -745.0)
        out.pairIndicator = pairIndicator(r.multipliers, 1.0 + r.errorEstimate);
    return out;
}

FloquetSummary computeFloquetSummary(const PeriodicSystem& system,
                                     const FloquetSettings& settings) {
    if (const auto errors = settings.validate(); !errors.empty())
        throw std::invalid_argument(formatErrors(errors));
    std::optional<FloquetSummary> fast;
    if (settings.method == Method::Auto || settings.method == Method::Expm) {
        switch (system.dofs) {
            case 1:
                fast = fastSummary<1>(system, settings);
                break;
            case 3:
                fast = fastSummary<3>(system, settings);
                break;
            case 5:
                fast = fastSummary<5>(system, settings);
                break;
            default:
                break;
        }
    }
    return fast ? *fast : summaryOf(computeFloquet(system, settings));
}

}  // namespace strutt
