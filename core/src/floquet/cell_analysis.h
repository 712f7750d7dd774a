#pragma once
// What the chart cells' fast paths share once they have a monodromy (floquet_cell.cpp, for one
// system; period_family.cpp, for a line of systems along the period): the fixed-size running
// product with computeMonodromy's scaling and error propagation, and analyzeMonodromy's
// dominant multiplier, its error estimate, verdict and pair indicator, from the fixed-size
// eigenvalue solver (small_eigen.h). Not installed.
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Dense>

#include "floquet/floquet_kernels.h"
#include "floquet/small_eigen.h"
#include "strutt/floquet/floquet.h"

namespace strutt::detail {

/// ScaledProduct with a fixed-size matrix: the same product and scaling, and the same forward
/// error propagation rel += rel_t max(1, ||Phi_t|| ||P_before|| / ||P_after||) + eps formed from
/// the max norms directly instead of through their logarithms (ScaledProduct takes three logs
/// and an exp per factor: 8 % of a chart cell of 8 pieces; the two agree to rounding).
template <int N>
struct FixedProduct {
    Eigen::Matrix<double, N, N> phi = Eigen::Matrix<double, N, N>::Identity();
    double logScale = 0.0;
    double relError = 0.0;

    void leftMultiply(const detail::FixedTransition<N>& t) {
        static const double kMaxAmplification = std::exp(700.0);
        const double before = phi.cwiseAbs().maxCoeff();
        phi = (t.phi * phi).eval();
        logScale += t.logScale;
        const double pn = phi.cwiseAbs().maxCoeff();
        double after = pn;  // max |P_after| without the log scales, which cancel
        if (pn > 1e100 || pn < 1e-100) {
            phi /= pn;
            logScale += std::log(pn);
            after = pn * phi.cwiseAbs().maxCoeff();
        }
        double amplification = t.phi.cwiseAbs().maxCoeff() * before / after;
        if (!(amplification <= kMaxAmplification)) amplification = kMaxAmplification;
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

inline FloquetSummary failedSummary() {
    FloquetSummary out;
    out.status = Status::Failed;
    out.verdict = Verdict::Marginal;
    out.logSpectralRadius = out.floquetExponent = std::numeric_limits<double>::quiet_NaN();
    out.errorEstimate = std::numeric_limits<double>::infinity();
    return out;
}

/// analyzeMonodromy's r, sigma, estimate and verdict.
template <int N>
FloquetSummary analyzeCell(const FixedMonodromy<N>& mono, double period) {
    if (mono.status == Status::Failed || !mono.phi.allFinite()) {
        FloquetSummary out = failedSummary();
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
        eigenvaluesOf<N>(mono.phi, &converged);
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

}  // namespace strutt::detail
