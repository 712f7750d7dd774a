#include "strutt/floquet/floquet.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "floquet/floquet_internal.h"
#include "strutt/model/model.h"

namespace strutt {

std::string_view methodName(Method method) {
    switch (method) {
        case Method::Auto: return "auto";
        case Method::PeanoBaker: return "peano-baker";
        case Method::Hsu: return "hsu";
        case Method::Expm: return "expm";
        case Method::Reference: return "reference";
    }
    return "?";
}

std::optional<Method> parseMethod(std::string_view name) {
    for (Method m : {Method::Auto, Method::PeanoBaker, Method::Hsu, Method::Expm, Method::Reference})
        if (methodName(m) == name) return m;
    return std::nullopt;
}

std::vector<Method> allMethods() {
    return {Method::PeanoBaker, Method::Hsu, Method::Expm, Method::Reference};
}

std::string_view statusName(Status status) {
    switch (status) {
        case Status::Ok: return "ok";
        case Status::NotConverged: return "not-converged";
        case Status::Failed: return "failed";
        case Status::Cancelled: return "cancelled";
    }
    return "?";
}

std::string_view verdictName(Verdict verdict) {
    switch (verdict) {
        case Verdict::Stable: return "stable";
        case Verdict::Unstable: return "unstable";
        case Verdict::Marginal: return "marginal";
    }
    return "?";
}

std::vector<FieldError> FloquetSettings::validate() const {
    std::vector<FieldError> errors;
    auto fmt = [](double v) {
        std::ostringstream os;
        os << v;
        return os.str();
    };
    if (!(tol >= 1e-15 && tol <= 1e-2))
        errors.push_back({"tol", "tol = " + fmt(tol) + " is out of range: allowed 1e-15 <= tol <= 1e-2"});
    if (terms < 0 || terms > 400)
        errors.push_back({"terms", "terms = " + std::to_string(terms) + " is out of range: allowed 0 (automatic) or 1 <= terms <= 400"});
    if (divisions < 0 || divisions > (1 << 20))
        errors.push_back({"divisions", "divisions = " + std::to_string(divisions) +
                                           " is out of range: allowed 0 (automatic) or 1 <= divisions <= 1048576"});
    if (!(maxSteps >= 1.0 && maxSteps <= 1e12))
        errors.push_back({"max_steps", "max_steps = " + fmt(maxSteps) + " is out of range: allowed 1 <= max_steps <= 1e12"});
    if (!(maxStepNorm >= 0.0 && maxStepNorm <= 1e3))
        errors.push_back({"max_step_norm", "max_step_norm = " + fmt(maxStepNorm) +
                                               " is out of range: allowed 0 (automatic) or 0 < value <= 1000"});
    return errors;
}

namespace {

void checkSettings(const FloquetSettings& settings) {
    const auto errors = settings.validate();
    if (!errors.empty()) throw std::invalid_argument(formatErrors(errors));
}

Method resolve(Method m) { return m == Method::Auto ? Method::Expm : m; }

detail::SegmentTransition segmentBalanced(const PeriodicSystem& system, int segment, double s,
                                          const FloquetSettings& settings) {
    const auto& seg = system.segments[static_cast<std::size_t>(segment)];
    switch (resolve(settings.method)) {
        case Method::PeanoBaker: return detail::peanoBakerSegment(seg, system.B, s, settings);
        case Method::Hsu: return detail::hsuSegment(seg, system.B, s, settings);
        case Method::Reference: return detail::referenceSegment(seg, system.B, s, settings);
        default: return detail::expmSegment(seg, system.B, s, settings);
    }
}

}  // namespace

namespace {

/// Sub-steps of the period's product with settings (Auto as Expm).
double productWork(const PeriodicSystem& system, double s, const FloquetSettings& settings) {
    FloquetSettings resolved = settings;
    resolved.method = resolve(settings.method);
    double n = 0.0;
    for (const auto& seg : system.segments) n += detail::segmentWork(seg, system.B, s, resolved);
    return n;
}

std::string sci(double v) {
    std::ostringstream os;
    os.precision(2);
    os << v;
    return os.str();
}

}  // namespace

MonodromyWork estimateMonodromyWork(const PeriodicSystem& system, const FloquetSettings& settings) {
    MonodromyWork w;
    const double s = detail::balanceScale(system);
    w.monodromySteps = productWork(system, s, settings);
    // computeMonodromyFactors: segments cut to ||G'|| h <= 2 (at most 1e5 pieces each), each
    // piece a segment of its own.
    FloquetSettings resolved = settings;
    resolved.method = resolve(settings.method);
    for (const auto& seg : system.segments) {
        const double rho = detail::balancedNormBound(seg, system.B, s, seg.h);
        const double x = rho * seg.h / 2.0;
        const double k = std::isfinite(x) ? std::clamp(std::ceil(x), 1.0, 1e5) : 1e5;
        // Each piece: the segment's coefficients over h / k (the norm bound of a shifted piece
        // of equal length, to first order).
        w.splitSteps += k * detail::segmentWork(seg, system.B, s, resolved, seg.h / k);
    }
    return w;
}

Monodromy computeMonodromy(const PeriodicSystem& system, const FloquetSettings& settings) {
    checkSettings(settings);
    const auto start = std::chrono::steady_clock::now();
    const double s = detail::balanceScale(system);
    Monodromy out;
    const Method method = resolve(settings.method);
    if (method == Method::Reference) {
        out = detail::referenceMonodromy(system, s, settings);
    } else {
        // Long periods: N sub-steps each within tol would sum to N tol; ask each for less.
        FloquetSettings step = settings;
        const double work = method == Method::Expm ? productWork(system, s, settings) : 0.0;
        step.tol = detail::stepTolerance(settings.tol, work);
        auto pass = [&](const FloquetSettings& st) {
            detail::ScaledProduct product(system.stateSize());
            out.status = Status::Ok;
            for (int i = 0; i < static_cast<int>(system.segments.size()); ++i) {
                const auto t = segmentBalanced(system, i, s, st);
                product.leftMultiply(t);
                out.cost.matrixProducts += t.cost.matrixProducts + 1;
                out.cost.steps += t.cost.steps;
                if (t.status != Status::Ok) out.status = t.status;
            }
            out.phi = product.matrix();
            out.logScale = product.logScale();
            out.errorEstimate = product.relError();
        };
        pass(step);
        // Up to two more passes while the sum misses tol (at most three times the work;
        // estimateMonodromyWork counts one pass); useless once the sub-steps are at round-off:
        // then not-converged.
        detail::retryWhileMissingTol(settings.tol, step.tol, out.errorEstimate, [&] {
            pass(step);
            return true;
        });
        out.method = method;
    }
    if (!out.phi.allFinite()) {
        out.status = Status::Failed;
        out.message = "the monodromy matrix is not finite";
    } else if (out.status == Status::NotConverged) {
        out.message = std::string(methodName(method)) +
                      " did not reach the requested tolerance with its limits; the error estimate says how far it got";
    } else if (method == Method::Expm && !(out.errorEstimate <= settings.tol)) {
        // Every sub-step converged, but their sum (forward error propagation over the period,
        // with round-off ~ n eps per sub-step) does not meet tol: say so, never "ok". (expm /
        // auto, the charts' method; Peano-Baker and Hsu keep their own convergence status, as
        // their fixed-order / fixed-division modes are used to reproduce the paper.)
        out.status = Status::NotConverged;
        out.message = "the monodromy error estimate " + sci(out.errorEstimate) + " exceeds the requested tol " +
                      sci(settings.tol) + ": " + sci(static_cast<double>(out.cost.steps)) +
                      " sub-steps over the period (cost and round-off grow as 1 / fm); a looser tol or a higher fm meets it";
    }
    out.cost.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

Eigen::MatrixXd segmentTransition(const PeriodicSystem& system, int segment,
                                  const FloquetSettings& settings) {
    checkSettings(settings);
    const double s = detail::balanceScale(system);
    const auto t = segmentBalanced(system, segment, s, settings);
    // Balanced state y' = D y with D = diag(I, I / s): Phi = D^-1 Phi' D.
    const int n = system.dofs;
    Eigen::MatrixXd phi = t.phi * std::exp(t.logScale);
    phi.topRightCorner(n, n) /= s;
    phi.bottomLeftCorner(n, n) *= s;
    return phi;
}

std::complex<double> Multiplier::value() const { return std::polar(std::exp(logModulus), argument); }

std::optional<double> FloquetResult::spectralRadius() const {
    if (logSpectralRadius > 709.0 || logSpectralRadius < -745.0) return std::nullopt;
    return std::exp(logSpectralRadius);
}

namespace {

template <int N>
Eigen::VectorXcd fixedEigenvalues(const Eigen::MatrixXd& phi) {
    const Eigen::Matrix<double, N, N> m = phi;
    return Eigen::EigenSolver<Eigen::Matrix<double, N, N>>(m, false).eigenvalues();
}

/// Eigenvalues only (no Schur vectors), fixed-size for the common state sizes.
Eigen::VectorXcd eigenvaluesOf(const Eigen::MatrixXd& phi) {
    switch (phi.rows()) {
        case 2: return fixedEigenvalues<2>(phi);
        case 6: return fixedEigenvalues<6>(phi);
        case 10: return fixedEigenvalues<10>(phi);
        default: return Eigen::EigenSolver<Eigen::MatrixXd>(phi, false).eigenvalues();
    }
}

/// Condition number ||x|| ||y|| / |y^H x| of the eigenvalue lambda of phi, with the right and
/// left eigenvectors from two steps of inverse iteration shifted slightly off lambda.
double eigenvalueCondition(const Eigen::MatrixXd& phi, std::complex<double> lambda) {
    const auto n = phi.rows();
    const std::complex<double> shift = lambda + std::complex<double>(1.0, 0.7) * (1e-10 * (std::abs(lambda) + phi.norm() * 1e-6));
    const Eigen::MatrixXcd A = phi.cast<std::complex<double>>() - shift * Eigen::MatrixXcd::Identity(n, n);
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(A);
    Eigen::VectorXcd x = Eigen::VectorXcd::Ones(n), y = Eigen::VectorXcd::Ones(n);
    for (Eigen::Index i = 0; i < n; ++i) {  // a fixed, generic start vector
        x(i) = y(i) = std::complex<double>(1.0 + 0.37 * static_cast<double>(i), 0.11 * static_cast<double>(i * i % 7));
    }
    for (int it = 0; it < 2; ++it) {
        x = lu.solve(x);
        x.normalize();
        y = lu.adjoint().solve(y);  // (A^H) y = y_prev
        y.normalize();
    }
    if (!x.allFinite() || !y.allFinite()) return std::numeric_limits<double>::infinity();
    const double overlap = std::abs(y.dot(x));
    return overlap > 0 ? 1.0 / overlap : std::numeric_limits<double>::infinity();
}

}  // namespace

FloquetResult analyzeMonodromy(const Monodromy& mono, double period) {
    FloquetResult r;
    r.status = mono.status;
    r.message = mono.message;
    r.method = mono.method;
    r.stateSize = static_cast<int>(mono.phi.rows());
    r.period = period;
    r.cost = mono.cost;
    r.monodromyError = mono.errorEstimate;
    if (mono.status == Status::Failed || !mono.phi.allFinite()) {
        r.status = Status::Failed;
        r.verdict = Verdict::Marginal;
        r.stable = false;
        r.logSpectralRadius = std::numeric_limits<double>::quiet_NaN();
        r.floquetExponent = r.logSpectralRadius;
        r.errorEstimate = std::numeric_limits<double>::infinity();
        if (r.message.empty()) r.message = "monodromy computation failed";
        return r;
    }
    const int n = r.stateSize;
    const Eigen::VectorXcd lambda = eigenvaluesOf(mono.phi);

    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(lambda(a)) > std::abs(lambda(b)); });
    for (int i : order) {
        Multiplier m;
        const double mod = std::abs(lambda(i));
        m.logModulus = (mod > 0 ? std::log(mod) : -std::numeric_limits<double>::infinity()) + mono.logScale;
        m.argument = std::arg(lambda(i));
        r.multipliers.push_back(m);
    }
    const double rScaled = std::abs(lambda(order[0]));
    r.logSpectralRadius = r.multipliers[0].logModulus;
    r.floquetExponent = r.logSpectralRadius / period;

    // Error of r: first-order eigenvalue perturbation kappa ||dPhi|| for every multiplier of
    // (nearly) the largest modulus, capped by the Jordan-block bound sqrt(||dPhi|| ||Phi||).
    const double eps = std::max(mono.errorEstimate, n * detail::kEps);
    const double phiNorm = mono.phi.norm();
    const double dPhi = eps * phiNorm;
    const double jordan = std::sqrt(eps) * phiNorm;
    double err = 0.0;
    for (int i : order) {
        const double mod = std::abs(lambda(i));
        if (rScaled - mod > jordan) break;
        err = std::max(err, std::min(eigenvalueCondition(mono.phi, lambda(i)) * dPhi, jordan));
    }
    const double relErr = rScaled > 0 ? err / rScaled : std::numeric_limits<double>::infinity();
    const auto radius = r.spectralRadius();
    r.errorEstimate = radius ? relErr * *radius : relErr;
    const double lo = relErr < 1.0 ? r.logSpectralRadius + std::log1p(-relErr) : -std::numeric_limits<double>::infinity();
    const double hi = r.logSpectralRadius + std::log1p(relErr);
    if (lo > 0.0)
        r.verdict = Verdict::Unstable;
    else if (hi < 0.0)
        r.verdict = Verdict::Stable;
    else
        r.verdict = Verdict::Marginal;
    r.stable = r.verdict != Verdict::Unstable;
    return r;
}

namespace {

/// Segments subdivided so that each has ||G'|| h <= theta.
PeriodicSystem refined(const PeriodicSystem& system, double s, double theta) {
    PeriodicSystem out = system;
    out.segments.clear();
    for (const auto& seg : system.segments) {
        const double rho = detail::balancedNormBound(seg, system.B, s, seg.h);
        const int k = static_cast<int>(std::clamp(std::ceil(rho * seg.h / theta), 1.0, 1e5));
        const double hs = seg.h / k;
        for (int i = 0; i < k; ++i) {
            PolySegment p;
            p.h = hs;
            p.A = i == 0 ? seg.A : detail::shiftedCoefficients(seg.A, i * hs);
            out.segments.push_back(std::move(p));
        }
    }
    return out;
}

double wrapAngle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Beyond this many decades between the largest and smallest multiplier (as ln), the formed
// product's small multipliers carry less than ~1e-9 relative accuracy.
constexpr double kSplitLogRange = 13.0;
constexpr int kMaxLiftedSize = 720;

}  // namespace

MonodromyFactors computeMonodromyFactors(const PeriodicSystem& system, const FloquetSettings& settings,
                                         double maxFactorNorm) {
    checkSettings(settings);
    const auto start = std::chrono::steady_clock::now();
    const double s = detail::balanceScale(system);
    const PeriodicSystem fine = refined(system, s, maxFactorNorm);
    MonodromyFactors out;
    for (int i = 0; i < static_cast<int>(fine.segments.size()); ++i) {
        auto t = segmentBalanced(fine, i, s, settings);
        const double nrm = t.phi.cwiseAbs().maxCoeff();
        out.factors.push_back(t.phi / nrm);
        out.logScales.push_back(t.logScale + std::log(nrm));
        out.cost.matrixProducts += t.cost.matrixProducts;
        out.cost.steps += t.cost.steps;
    }
    out.cost.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

std::vector<Multiplier> cyclicMultipliers(const MonodromyFactors& mf) {
    std::vector<Eigen::MatrixXd> F = mf.factors;
    std::vector<double> ls = mf.logScales;
    const int n = static_cast<int>(F.front().rows());
    // Keep the lifted matrix affordable: merge neighbours (later on the left) until it fits.
    while (static_cast<int>(F.size()) * n > kMaxLiftedSize) {
        std::vector<Eigen::MatrixXd> G;
        std::vector<double> gl;
        for (std::size_t i = 0; i < F.size(); i += 2) {
            if (i + 1 == F.size()) {
                G.push_back(F[i]);
                gl.push_back(ls[i]);
                continue;
            }
            Eigen::MatrixXd m = F[i + 1] * F[i];
            const double nrm = m.cwiseAbs().maxCoeff();
            G.push_back(m / nrm);
            gl.push_back(ls[i] + ls[i + 1] + std::log(nrm));
        }
        F = std::move(G);
        ls = std::move(gl);
    }
    const int k = static_cast<int>(F.size());
    double logSum = 0.0;
    for (double l : ls) logSum += l;
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(k * n, k * n);
    C.block(0, (k - 1) * n, n, n) = F[0];
    for (int i = 1; i < k; ++i) C.block(i * n, (i - 1) * n, n, n) = F[static_cast<std::size_t>(i)];
    const Eigen::VectorXcd mu = Eigen::EigenSolver<Eigen::MatrixXd>(C, false).eigenvalues();

    struct Root {
        double logModulus, angle;
    };
    std::vector<Root> roots;
    for (Eigen::Index i = 0; i < mu.size(); ++i)
        roots.push_back({k * std::log(std::abs(mu(i))) + logSum, wrapAngle(k * std::arg(mu(i)))});
    std::sort(roots.begin(), roots.end(), [](const Root& a, const Root& b) { return a.logModulus > b.logModulus; });
    // Each multiplier appears as k roots of equal modulus; a complex pair as 2k. Cluster by
    // modulus, split clusters by angle, average each group of k.
    std::vector<Multiplier> out;
    std::size_t i = 0;
    while (i < roots.size() && static_cast<int>(out.size()) < n) {
        std::size_t j = i + 1;
        const double tol = 1e-7 * (1.0 + std::abs(roots[i].logModulus));
        while (j < roots.size() && roots[i].logModulus - roots[j].logModulus <= tol) ++j;
        std::size_t size = j - i;
        if (size % static_cast<std::size_t>(k) != 0) size = std::min<std::size_t>(static_cast<std::size_t>(k), roots.size() - i);
        std::sort(roots.begin() + static_cast<std::ptrdiff_t>(i), roots.begin() + static_cast<std::ptrdiff_t>(i + size),
                  [](const Root& a, const Root& b) { return a.angle < b.angle; });
        for (std::size_t g = i; g + static_cast<std::size_t>(k) <= i + size; g += static_cast<std::size_t>(k)) {
            double lm = 0.0, sx = 0.0, sy = 0.0;
            for (std::size_t q = g; q < g + static_cast<std::size_t>(k); ++q) {
                lm += roots[q].logModulus;
                sx += std::cos(roots[q].angle);
                sy += std::sin(roots[q].angle);
            }
            out.push_back({lm / k, std::atan2(sy, sx)});
        }
        i += size;
    }
    return out;
}

FloquetResult detail::withSplitMultipliers(FloquetResult r, const std::function<MonodromyFactors()>& factorsOf) {
    if (r.status == Status::Failed || r.multipliers.size() < 2) return r;
    const double range = r.multipliers.front().logModulus - r.multipliers.back().logModulus;
    if (!(range > kSplitLogRange)) return r;
    const MonodromyFactors factors = factorsOf();
    std::vector<Multiplier> split = cyclicMultipliers(factors);
    if (split.size() != r.multipliers.size()) return r;
    // The dominant multiplier of the formed product is accurate; the rest come from the lift.
    split.front() = r.multipliers.front();
    r.multipliers = std::move(split);
    r.splitMultipliers = true;
    r.cost.matrixProducts += factors.cost.matrixProducts;
    r.cost.steps += factors.cost.steps;
    r.cost.seconds += factors.cost.seconds;
    return r;
}

std::string workLimitMessage(const PeriodicSystem& system, const FloquetSettings& settings, const MonodromyWork& work) {
    return "one period (T = " + sci(system.period) + ") needs ~" + sci(work.total()) + " sub-steps (monodromy " +
           sci(work.monodromySteps) + ", factored product " + sci(work.splitSteps) + "), above the work limit max_steps = " +
           sci(settings.maxSteps) + "; the work grows as the period, 1 / fm";
}

FloquetResult computeFloquet(const PeriodicSystem& system, const FloquetSettings& settings) {
    checkSettings(settings);
    if (const MonodromyWork work = estimateMonodromyWork(system, settings); !(work.total() <= settings.maxSteps)) {
        FloquetResult r;
        r.status = Status::Failed;
        r.message = workLimitMessage(system, settings, work);
        r.method = resolve(settings.method);
        r.stateSize = system.stateSize();
        r.period = system.period;
        r.verdict = Verdict::Marginal;
        r.stable = false;
        r.logSpectralRadius = r.floquetExponent = std::numeric_limits<double>::quiet_NaN();
        r.errorEstimate = std::numeric_limits<double>::infinity();
        return r;
    }
    return detail::withSplitMultipliers(analyzeMonodromy(computeMonodromy(system, settings), system.period),
                                        [&] { return computeMonodromyFactors(system, settings); });
}

FloquetResult computeFloquet(const Scene& scene, double fm, const FloquetSettings& settings) {
    return computeFloquet(periodicSystem(scene, fm), settings);
}

}  // namespace strutt
