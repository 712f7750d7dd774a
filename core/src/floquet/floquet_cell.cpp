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

#include "floquet/floquet_kernels.h"
#include "floquet/small_eigen.h"
#include "strutt/floquet/floquet.h"

namespace strutt {
namespace {

using detail::kEps;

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

/// segmentWork (Expm) of a segment over a length h, from the fixed data.
template <int D>
double segmentWork(const FixedSystem<D>& fs, const FixedSegment<D>& g, double h, double theta) {
    if (g.constant) {  // constantExponentialWork
        double maxCoeff = std::max(fs.s, g.maxA0 / fs.s);
        maxCoeff = std::max(maxCoeff, fs.bMax);
        const double rho = maxCoeff * 2.0 * static_cast<double>(D);
        const double pieces = rho * h / detail::kExpmStepNorm;
        if (!(pieces <= detail::kMaxLinearPieces))
            return std::isfinite(pieces) ? std::ceil(std::log2(pieces)) + 1.0 : 1e300;
        return std::max(1.0, std::ceil(pieces));
    }
    const double x = fs.normBound(g, h) * h / theta;  // subStepCount
    return std::isfinite(x) ? std::max(1.0, std::ceil(x)) : 1e300;
}

/// ScaledProduct with a fixed-size matrix (same arithmetic).
template <int N>
struct FixedProduct {
    Eigen::Matrix<double, N, N> phi = Eigen::Matrix<double, N, N>::Identity();
    double logScale = 0.0;
    double relError = 0.0;

    void leftMultiply(const detail::FixedTransition<N>& t) {
        const double before = std::log(phi.cwiseAbs().maxCoeff()) + logScale;
        phi = (t.phi * phi).eval();
        logScale += t.logScale;
        const double pn = phi.cwiseAbs().maxCoeff();
        if (pn > 1e100 || pn < 1e-100) {
            phi /= pn;
            logScale += std::log(pn);
        }
        const double after = std::log(phi.cwiseAbs().maxCoeff()) + logScale;
        const double segNorm = std::log(t.phi.cwiseAbs().maxCoeff()) + t.logScale;
        const double amplification = std::exp(std::min(segNorm + before - after, 700.0));
        relError = relError + t.relError * std::max(amplification, 1.0) + kEps;
    }
};

template <int N>
struct FixedMonodromy {
    Eigen::Matrix<double, N, N> phi;
    double logScale = 0.0;
    double errorEstimate = 0.0;
    Status status = Status::Ok;
};

/// computeMonodromy (Expm) on the fixed system; work = its productWork.
template <int D>
FixedMonodromy<2 * D> monodromy(const FixedSystem<D>& fs, const FloquetSettings& settings,
                                double work) {
    constexpr int N = 2 * D;
    using MatN = Eigen::Matrix<double, N, N>;
    using Coeffs = std::array<Eigen::Matrix<double, D, D>, kMaxDegree + 1>;
    FloquetSettings step = settings;
    if (work > detail::kStepsWithinTol)
        step.tol = std::max(settings.tol * detail::kStepsWithinTol / work, detail::kStepTolFloor);
    FixedMonodromy<N> out;
    Coeffs shifted;
    auto pass = [&](const FloquetSettings& st) {
        FixedProduct<N> product;
        out.status = Status::Ok;
        for (int i = 0; i < fs.count; ++i) {
            const FixedSegment<D>& g = fs.segs[static_cast<std::size_t>(i)];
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
    // computeMonodromy's retries, same conditions.
    double previous = std::numeric_limits<double>::infinity();
    for (int retry = 0; retry < detail::kMaxRetries && settings.tol > 1e3 * kEps &&
                        !(out.errorEstimate <= settings.tol) && step.tol > detail::kStepTolFloor &&
                        std::isfinite(out.errorEstimate) && out.errorEstimate < 0.5 * previous;
         ++retry) {
        previous = out.errorEstimate;
        step.tol =
            std::max(step.tol * 0.25 * settings.tol / out.errorEstimate, detail::kStepTolFloor);
        pass(step);
    }
    if (!out.phi.allFinite())
        out.status = Status::Failed;
    else if (out.status != Status::NotConverged && !(out.errorEstimate <= settings.tol))
        out.status = Status::NotConverged;
    return out;
}

/// |Re z| + |Im z|: LAPACK's CABS1, the pivot measure of zgetf2 (izamax), without hypot.
inline double cabs1(std::complex<double> z) { return std::abs(z.real()) + std::abs(z.imag()); }

/// 1 / z by scaling with max(|Re z|, |Im z|) first (no overflow of |z|^2 for any finite z != 0),
/// one real division instead of libgcc's __divdc3 per use.
inline std::complex<double> reciprocal(std::complex<double> z) {
    const double s = std::max(std::abs(z.real()), std::abs(z.imag()));
    const double re = z.real() / s, im = z.imag() / s;
    const double d = 1.0 / (s * (re * re + im * im));
    return {re * d, -im * d};
}

/// eigenvalueCondition of floquet.cpp (same shift, start vectors and two steps of inverse
/// iteration for x and y) with a fixed-size complex LU of its own: partial pivoting by CABS1
/// (zgetf2), the pivots' reciprocals formed once, no norm of the matrix. Eigen's PartialPivLU
/// took ~2.6k instructions per call, mostly hypot (|z| in its pivot search and its L1 norm) and
/// complex division.
template <int N>
double eigenvalueCondition(const Eigen::Matrix<double, N, N>& phi, double phiNorm,
                           std::complex<double> lambda) {
    using C = std::complex<double>;
    const C shift = lambda + C(1.0, 0.7) * (1e-10 * (std::abs(lambda) + phiNorm * 1e-6));
    // PA = LU in place: a[i][j] row-major, unit L below the diagonal, U on and above it.
    std::array<std::array<C, N>, N> a;
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) a[i][j] = C(phi(i, j), 0.0) - (i == j ? shift : C(0.0, 0.0));
    std::array<int, N> piv;
    std::array<C, N> invDiag;
    for (int k = 0; k < N; ++k) {
        int p = k;
        for (int i = k + 1; i < N; ++i)
            if (cabs1(a[i][k]) > cabs1(a[p][k])) p = i;
        piv[k] = p;
        if (p != k) std::swap(a[p], a[k]);
        if (!(cabs1(a[k][k]) > 0.0) || !std::isfinite(cabs1(a[k][k])))
            return std::numeric_limits<double>::infinity();
        invDiag[k] = reciprocal(a[k][k]);
        for (int i = k + 1; i < N; ++i) {
            const C l = a[i][k] * invDiag[k];
            a[i][k] = l;
            for (int j = k + 1; j < N; ++j) a[i][j] -= l * a[k][j];
        }
    }
    // A x = b: b <- P b, L z = b, U x = z.
    auto solve = [&](std::array<C, N>& v) {
        for (int k = 0; k < N; ++k)
            if (piv[k] != k) std::swap(v[k], v[piv[k]]);
        for (int i = 1; i < N; ++i)
            for (int j = 0; j < i; ++j) v[i] -= a[i][j] * v[j];
        for (int i = N - 1; i >= 0; --i) {
            for (int j = i + 1; j < N; ++j) v[i] -= a[i][j] * v[j];
            v[i] *= invDiag[i];
        }
    };
    // A^H y = c with A = P^T L U: U^H w = c, L^H u = w, y = P^T u.
    auto solveAdjoint = [&](std::array<C, N>& v) {
        for (int i = 0; i < N; ++i) {
            for (int j = 0; j < i; ++j) v[i] -= std::conj(a[j][i]) * v[j];
            v[i] *= std::conj(invDiag[i]);
        }
        for (int i = N - 1; i >= 0; --i)
            for (int j = i + 1; j < N; ++j) v[i] -= std::conj(a[j][i]) * v[j];
        for (int k = N - 1; k >= 0; --k)
            if (piv[k] != k) std::swap(v[k], v[piv[k]]);
    };
    auto normalize = [](std::array<C, N>& v) {
        double ss = 0.0;
        for (const C& z : v) ss += std::norm(z);
        const double inv = 1.0 / std::sqrt(ss);
        for (C& z : v) z *= inv;
    };
    std::array<C, N> x, y;
    for (int i = 0; i < N; ++i)  // a fixed, generic start vector
        x[i] = y[i] = C(1.0 + 0.37 * static_cast<double>(i), 0.11 * static_cast<double>(i * i % 7));
    for (int it = 0; it < 2; ++it) {
        solve(x);
        normalize(x);
        solveAdjoint(y);
        normalize(y);
    }
    C dot(0.0, 0.0);  // y^H x
    bool finite = true;
    for (int i = 0; i < N; ++i) {
        finite = finite && std::isfinite(x[i].real()) && std::isfinite(x[i].imag()) &&
                 std::isfinite(y[i].real()) && std::isfinite(y[i].imag());
        dot += std::conj(y[i]) * x[i];
    }
    if (!finite) return std::numeric_limits<double>::infinity();
    const double overlap = std::abs(dot);
    return overlap > 0 ? 1.0 / overlap : std::numeric_limits<double>::infinity();
}

FloquetSummary failed() {
    FloquetSummary out;
    out.status = Status::Failed;
    out.verdict = Verdict::Marginal;
    out.logSpectralRadius = out.floquetExponent = std::numeric_limits<double>::quiet_NaN();
    out.errorEstimate = std::numeric_limits<double>::infinity();
    return out;
}

/// analyzeMonodromy's r, sigma, estimate and verdict.
template <int N>
FloquetSummary analyze(const FixedMonodromy<N>& mono, double period) {
    if (mono.status == Status::Failed || !mono.phi.allFinite()) {
        FloquetSummary out = failed();
        out.monodromyError = mono.errorEstimate;
        return out;
    }
    FloquetSummary out;
    out.status = mono.status;
    out.monodromyError = mono.errorEstimate;
    // The multipliers from the fixed-size Hessenberg-QR (small_eigen.h); Eigen's solver only
    // when that did not converge within its iteration cap.
    bool converged = false;
    const std::array<std::complex<double>, N> small =
        detail::eigenvaluesOf<N>(mono.phi, &converged);
    Eigen::Matrix<std::complex<double>, N, 1> lambda;
    if (converged)
        for (int i = 0; i < N; ++i) lambda(i) = small[static_cast<std::size_t>(i)];
    else
        lambda = Eigen::EigenSolver<Eigen::Matrix<double, N, N>>(mono.phi, false).eigenvalues();
    double rScaled = 0.0;
    for (int i = 0; i < N; ++i) rScaled = std::max(rScaled, std::abs(lambda(i)));
    out.logSpectralRadius =
        (rScaled > 0 ? std::log(rScaled) : -std::numeric_limits<double>::infinity()) +
        mono.logScale;
    out.floquetExponent = out.logSpectralRadius / period;
    // First-order perturbation kappa ||dPhi|| of every multiplier of (nearly) the largest
    // modulus, capped by the Jordan-block bound (analyzeMonodromy).
    const double eps = std::max(mono.errorEstimate, N * kEps);
    const double phiNorm = mono.phi.norm();
    const double dPhi = eps * phiNorm;
    const double jordan = std::sqrt(eps) * phiNorm;
    double err = 0.0;
    for (int i = 0; i < N; ++i) {
        if (rScaled - std::abs(lambda(i)) > jordan) continue;
        // Phi is real: the conjugate of a complex multiplier has the conjugate eigenvectors and
        // so the same condition number; both solvers return both members of a pair, so the
        // one with Im < 0 is skipped (analyzeMonodromy estimates both, equal to ~1e-9).
        if (lambda(i).imag() < 0.0) continue;
        err = std::max(
            err, std::min(eigenvalueCondition<N>(mono.phi, phiNorm, lambda(i)) * dPhi, jordan));
    }
    const double relErr = rScaled > 0 ? err / rScaled : std::numeric_limits<double>::infinity();
    const bool representable = !(out.logSpectralRadius > 709.0 || out.logSpectralRadius < -745.0);
    out.errorEstimate = representable ? relErr * std::exp(out.logSpectralRadius) : relErr;
    const double lo = relErr < 1.0 ? out.logSpectralRadius + std::log1p(-relErr)
                                   : -std::numeric_limits<double>::infinity();
    const double hi = out.logSpectralRadius + std::log1p(relErr);
    out.verdict = lo > 0.0 ? Verdict::Unstable : hi < 0.0 ? Verdict::Stable : Verdict::Marginal;
    if (representable) {
        std::array<Multiplier, N> mu;
        for (int i = 0; i < N; ++i)
            mu[static_cast<std::size_t>(i)] = {0.5 * std::log(std::norm(lambda(i))) + mono.logScale,
                                               std::arg(lambda(i))};
        out.pairIndicator = pairIndicator(mu, 1.0 + out.errorEstimate);
    }
    return out;
}

template <int D>
std::optional<FloquetSummary> fastSummary(const PeriodicSystem& system,
                                          const FloquetSettings& settings) {
    FixedSystem<D> fs;
    if (!load(system, fs)) return std::nullopt;
    FloquetSettings cell = settings;  // the sub-step norm for the tolerance, unless one is set
    if (!(settings.maxStepNorm > 0)) cell.maxStepNorm = detail::cellTaylorStepNorm(settings.tol);
    // estimateMonodromyWork: the period's product, and the factored product the split path
    // may need (segments cut to ||G'|| h <= 2, at most 1e5 pieces each).
    const double theta = cell.maxStepNorm;
    double work = 0.0, split = 0.0;
    for (int i = 0; i < fs.count; ++i) {
        const FixedSegment<D>& g = fs.segs[static_cast<std::size_t>(i)];
        work += segmentWork(fs, g, g.h, theta);
    }
    for (int i = 0; i < fs.count; ++i) {
        const FixedSegment<D>& g = fs.segs[static_cast<std::size_t>(i)];
        const double x = fs.normBound(g, g.h) * g.h / 2.0;
        const double k = std::isfinite(x) ? std::clamp(std::ceil(x), 1.0, 1e5) : 1e5;
        split += k * segmentWork(fs, g, g.h / k, theta);
    }
    if (!(work + split <= settings.maxSteps)) return failed();
    return analyze<2 * D>(monodromy(fs, cell, work), system.period);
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
