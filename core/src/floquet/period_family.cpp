// PeriodFamily (period_family.h): the chart cells of a line along fm from power series in the
// period T whose coefficients are formed once per line.
//
// Piece p of segment i covers the unit system's local time [q h_i / P_i, (q + 1) h_i / P_i]; with
// v in [0, 1] over it and hp = h_i / P_i the balanced state x = [y; y' / s] of the system at
// period T obeys dx/dv = T F(v) x,
//     F(v) = hp [[0, s I], [-A(v) / s, -B]],  A(v) = sum_j At_j v^j,
// At_j = the unit system's coefficients shifted to the piece's start and scaled by hp^j
// (shiftCoefficients, floquet_kernels.h). Expanding x(v; T) = sum_m T^m Phi_m(v) gives
// Phi_m' = F Phi_{m-1}, Phi_0 = I: Phi_m is a matrix polynomial in v of degrees m .. m (d + 1),
// its coefficients phi_{m,k+1} = (1 / (k + 1)) sum_j F_j phi_{m-1,k-j} (F_0 = hp [[0, s I],
// [-At_0 / s, -B]], F_j = hp [[0, 0], [-At_j / s, 0]]), and D_m = Phi_m(1) = sum_k phi_{m,k}.
//
// The preparation keeps m up to where the series at the longest covered period has converged
// 1000x below the tolerance, and drops a coefficient phi_{m,k} whose ||.||_inf T^m is below
// 1e-6 tol e^(-theta) at that period (on the gear model the coefficients with several factors
// of the small friction and stiffness slopes F_j, j >= 1: ~5, at most 7, of each order's m d + 1
// are kept).
// A dropped coefficient changes the computed transition by the solution of dE/dv = T F E + its
// derivative, so ||E(1)||_inf <= e^(T max ||F||_inf) T^m ||phi_{m,k}||_inf (variation of
// constants; int_0^1 k v^(k-1) dv = 1): that bound is part of each cell's estimate.
//
// Levels: level k holds the pieces for the periods up to covered / 4^k, ceil(||G|| h T_k / theta)
// per segment, down to one piece per segment (the Sec. 5 line fm 1 .. 13: 8 and 3 pieces); a cell
// takes the coarsest level that covers its period.
//
// A cell at period T then sums each piece's series to the tolerance (the Taylor kernel's stopping
// test and seriesError, floquet_methods.cpp), multiplies the pieces with computeMonodromy's
// scaling and error propagation, and analyses the product as the chart cells' fast path does
// (cell_analysis.h).
#include "strutt/floquet/period_family.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "floquet/cell_analysis.h"
#include "floquet/fixed_system.h"
#include "floquet/floquet_internal.h"
#include "floquet/floquet_kernels.h"

namespace strutt {
namespace {

using detail::kEps;

constexpr int kMaxOrder = 64;     ///< D_m stored for m <= kMaxOrder
using detail::kMaxDegree;         ///< stiffness polynomial degree of a segment (fixed_system.h)
constexpr double kBuildMargin = 1e-3;  ///< the prepared series converge this far below tol
constexpr double kDropFactor = 1e-6;   ///< dropped coefficients: below this x tol x e^-theta
/// Level k covers covered / 4^k: a quarter of the period per level keeps the preparation at
/// <= 4/3 of the finest level's (halving: <= 2x) at a few more pieces per cell in between
/// (Sec. 5, fm 1 .. 13: 8 and 3 pieces; with halving 8, 4, 3 and 30 % more preparation).
constexpr int kLevelShift = 2;
constexpr int kMaxLevels = 24;

struct FamilyBase {
    virtual ~FamilyBase() = default;
    [[nodiscard]] virtual std::optional<FloquetSummary> summary(double period) const = 0;
    double covered = 0.0;
    int pieces = 0;
    long long terms = 0;
    std::size_t bytes = 0;
};

template <int D>
struct Family final : FamilyBase {
    static constexpr int N = 2 * D;
    using MatD = Eigen::Matrix<double, D, D>;
    using MatDN = Eigen::Matrix<double, D, N>;
    using MatN = Eigen::Matrix<double, N, N>;

    struct Piece {
        std::vector<MatN> Dm;          ///< D_0 = I .. D_M
        std::vector<double> norm;      ///< max |D_m (i, j)|
        std::vector<double> absSum;    ///< sum_k max |phi_{m,k}|: what D_m's rounding is relative to
        std::vector<double> dropped;   ///< sum of the dropped ||phi_{m,k}||_inf of order m
        double rate = 0.0;             ///< bound of ||T F(v)||_inf / T over the piece
    };

    using Segment = detail::FixedSegment<D>;

    FloquetSettings settings;
    double theta = 3.0;
    detail::FixedSystem<D> fs;  ///< the unit-period system (h_i, A_ij, B, s and the norms)
    /// The pieces of one level, in time order, for the periods up to `period`.
    struct Level {
        double period = 0.0;
        std::vector<Piece> parts;
    };
    std::vector<Level> levels;  ///< periods covered / 4^k, k = 0, 1, ..: finest first

    /// The segments of the unit system.
    [[nodiscard]] std::span<const Segment> segments() const {
        return {fs.segs.data(), static_cast<std::size_t>(fs.count)};
    }

    /// The pieces of segment g at period T: ceil(||G|| h T / theta), at least 1.
    [[nodiscard]] double piecesAt(const Segment& g, double T) const {
        const double x = fs.normBound(g, g.h) * g.h * T / theta;
        return std::isfinite(x) ? std::max(1.0, std::ceil(x)) : 1e300;
    }

    [[nodiscard]] double totalPieces(double T) const {
        double n = 0.0;
        for (const Segment& g : segments()) n += piecesAt(g, T);
        return n;
    }

    /// The D_m of one piece, prepared to period Tc; false when its series does not converge
    /// within kMaxOrder terms.
    bool build(const std::array<MatD, kMaxDegree + 1>& At, int d, double hp, double Tc, double dropTol,
               Piece& out) const {
        std::array<MatD, kMaxDegree + 1> Ah;
        const double s = fs.s;
        for (int j = 0; j <= d; ++j) Ah[static_cast<std::size_t>(j)] = -(hp / s) * At[static_cast<std::size_t>(j)];
        const MatD Bh = -hp * fs.B;
        const double sh = s * hp;
        double rate = 0.0;  // ||F||_inf bound: max(s hp, hp (sum_j ||At_j|| / s + ||B||))
        {
            double a = 0.0;
            for (int j = 0; j <= d; ++j) a += At[static_cast<std::size_t>(j)].cwiseAbs().rowwise().sum().maxCoeff();
            rate = std::max(s, a / s + fs.bNorm) * hp;
        }
        out.rate = rate;
        // Row m - 1 of the coefficients: phi_{m-1,k} for k = lo .. hi (its first and last kept
        // entry; a row has up to m d + 1 entries, of which ~5 survive the drop test on the gear
        // model), stored at index k - base, live where kept. Two rows' buffers, swapped per order.
        const std::size_t capacity = static_cast<std::size_t>(kMaxOrder * d + d + 2);
        std::vector<MatDN> top(capacity), bottom(capacity), nextTop(capacity), nextBottom(capacity);
        std::vector<char> live(capacity, 0), nextLive(capacity, 0);
        top[0].setZero();
        top[0].template leftCols<D>().setIdentity();
        bottom[0].setZero();
        bottom[0].template rightCols<D>().setIdentity();
        live[0] = 1;
        int lo = 0, hi = 0, base = 0;
        out.Dm.reserve(kMaxOrder + 1);
        out.Dm.assign(1, MatN::Identity());
        out.norm.assign(1, 1.0);
        out.absSum.assign(1, 1.0);
        out.dropped.assign(1, 0.0);
        MatN sum = MatN::Identity();  // the series at Tc
        double sumBound = 1.0;        // sum of the terms' max |.|: >= max |sum|
        double tp = 1.0;
        for (int m = 1; m <= kMaxOrder; ++m) {
            // phi_{m,k1} draws on phi_{m-1,k1-1-j}, j = 0 .. d: k1 in lo + 1 .. hi + 1 + d.
            const int nlo = lo + 1, nhi = hi + 1 + d;
            auto isLive = [&](int k) { return k >= lo && k <= hi && live[static_cast<std::size_t>(k - base)]; };
            tp *= Tc;
            MatN Dm = MatN::Zero();
            double absSum = 0.0, dropped = 0.0;
            int liveLo = -1, liveHi = -1;
            for (int k1 = nlo; k1 <= nhi; ++k1) {
                const int k = k1 - 1;
                const auto idx = static_cast<std::size_t>(k1 - nlo);
                nextLive[idx] = 0;
                MatDN& P = nextTop[idx];
                MatDN& Q = nextBottom[idx];
                bool any = false;
                if (isLive(k)) {
                    const auto o = static_cast<std::size_t>(k - base);
                    P = sh * bottom[o];
                    Q.noalias() = Ah[0] * top[o];
                    Q.noalias() += Bh * bottom[o];
                    any = true;
                } else {
                    P.setZero();
                    Q.setZero();
                }
                for (int j = 1; j <= d; ++j) {
                    const int kk = k - j;
                    if (!isLive(kk)) continue;
                    Q.noalias() += Ah[static_cast<std::size_t>(j)] * top[static_cast<std::size_t>(kk - base)];
                    any = true;
                }
                if (!any) continue;
                const double inv = 1.0 / k1;
                P *= inv;
                Q *= inv;
                const auto absP = P.cwiseAbs().eval();
                const auto absQ = Q.cwiseAbs().eval();
                const double infNorm = std::max(absP.rowwise().sum().maxCoeff(), absQ.rowwise().sum().maxCoeff());
                if (!std::isfinite(infNorm)) return false;
                if (infNorm * tp <= dropTol) {
                    dropped += infNorm;
                    continue;
                }
                nextLive[idx] = 1;
                if (liveLo < 0) liveLo = k1;
                liveHi = k1;
                Dm.template topRows<D>() += P;
                Dm.template bottomRows<D>() += Q;
                absSum += std::max(absP.maxCoeff(), absQ.maxCoeff());
            }
            out.Dm.push_back(Dm);
            out.norm.push_back(Dm.cwiseAbs().maxCoeff());
            out.absSum.push_back(absSum);
            out.dropped.push_back(dropped);
            sum += tp * Dm;
            const double last = tp * out.norm.back();
            const double previous = tp / Tc * out.norm[out.norm.size() - 2];
            sumBound += last;
            if (liveLo < 0) break;  // every further coefficient is zero or dropped
            // The stopping test against the cheap bound of max |sum| first (it is an upper one).
            const double target = kBuildMargin * settings.tol;
            if (m >= 2 && last + previous <= target * sumBound * (1.0 + 1e-12) &&
                last + previous <= target * sum.cwiseAbs().maxCoeff())
                break;
            if (m == kMaxOrder) return false;
            top.swap(nextTop);
            bottom.swap(nextBottom);
            live.swap(nextLive);
            lo = liveLo;
            hi = liveHi;
            base = nlo;
        }
        out.Dm.shrink_to_fit();
        return true;
    }

    /// Pieces of every level for the covered period T: level k covers T / 4^k, down to the level
    /// of one piece per segment.
    [[nodiscard]] double allLevelPieces(double T) const {
        double n = 0.0;
        for (int k = 0; k < kMaxLevels; ++k) {
            const double nk = totalPieces(std::ldexp(T, -kLevelShift * k));
            n += nk;
            if (nk <= static_cast<double>(fs.count)) break;
        }
        return n;
    }

    /// Builds the level of period Tk; false when a piece's series does not converge.
    bool buildLevel(double Tk, Level& level) {
        level.period = Tk;
        double thetaK = 0.0;
        std::vector<int> counts;
        for (const Segment& g : segments()) {
            counts.push_back(static_cast<int>(piecesAt(g, Tk)));
            thetaK = std::max(thetaK, fs.normBound(g, g.h) * g.h / counts.back() * Tk);
        }
        const double dropTol = kDropFactor * settings.tol * std::exp(-thetaK);
        std::array<MatD, kMaxDegree + 1> shifted, At;
        for (std::size_t i = 0; i < counts.size(); ++i) {
            const Segment& g = fs.segs[i];
            const double hp = g.h / counts[i];
            for (int q = 0; q < counts[i]; ++q) {
                const double tau0 = q * hp;
                if (tau0 != 0.0) detail::shiftCoefficients(g.A, g.deg, tau0, shifted);
                const auto& c = tau0 == 0.0 ? g.A : shifted;
                double scale = 1.0;
                for (int j = 0; j <= g.deg; ++j) {
                    At[static_cast<std::size_t>(j)] = scale * c[static_cast<std::size_t>(j)];
                    scale *= hp;
                }
                Piece piece;
                if (!build(At, g.deg, hp, Tk, dropTol, piece)) return false;
                terms += static_cast<long long>(piece.Dm.size());
                bytes += piece.Dm.size() * (sizeof(MatN) + 3 * sizeof(double));  // <= kPieceBytes
                level.parts.push_back(std::move(piece));
            }
        }
        return true;
    }

    /// Prepares the levels for periods up to maxPeriod (fewer when they do not fit).
    void prepare(double maxPeriod, std::size_t byteBudget) {
        theta = detail::cellStepNorm(settings);
        // The finest level at most maxPieces(), all levels together as many as the budget holds
        // at kMaxOrder + 1 terms each.
        constexpr std::size_t kPieceBytes = (kMaxOrder + 1) * (sizeof(MatN) + 3 * sizeof(double));
        const double cap = static_cast<double>(PeriodFamily::maxPieces());
        const double capAll = static_cast<double>(byteBudget / kPieceBytes);
        if (capAll < static_cast<double>(fs.count)) return;
        auto fits = [&](double T) { return totalPieces(T) <= cap && allLevelPieces(T) <= capAll; };
        double Tc = maxPeriod;
        if (!fits(Tc)) {
            // The longest period whose pieces fit: the piece counts are monotone in T.
            double lo = 0.0, hi = Tc;
            for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
                const double mid = 0.5 * (lo + hi);
                (fits(mid) ? lo : hi) = mid;
            }
            Tc = lo;
        }
        if (!(Tc > 0)) return;
        for (int k = 0; k < kMaxLevels; ++k) {
            Level level;
            if (!buildLevel(std::ldexp(Tc, -kLevelShift * k), level)) {
                levels.clear();
                terms = 0;
                bytes = 0;
                return;
            }
            const bool last = level.parts.size() <= static_cast<std::size_t>(fs.count);
            levels.push_back(std::move(level));
            if (last) break;
        }
        pieces = static_cast<int>(levels.front().parts.size());
        covered = Tc;
    }

    /// The coarsest level that covers period T <= covered (level k covers covered / 4^k).
    [[nodiscard]] const Level& levelFor(double T) const {
        std::size_t k = 0;
        while (k + 1 < levels.size() && T <= levels[k + 1].period) ++k;
        return levels[k];
    }

    /// The monodromy at period T from the pieces' series, each summed to stepTol; false when a
    /// series does not reach it within the stored terms or the product is not finite.
    bool product(const Level& level, double T, double stepTol, detail::FixedMonodromy<N>& mono) const {
        detail::FixedProduct<N> prod;
        for (const Piece& p : level.parts) {
            detail::FixedTransition<N> t;
            MatN& S = t.phi;
            S = p.Dm[0];
            double tp = 1.0, last = 1.0, previous = 0.0, bound = 1.0, sumAbs = p.absSum[0], drop = 0.0;
            double sumNorm = 1.0;
            bool converged = false;
            const int M = static_cast<int>(p.Dm.size()) - 1;
            int stop = M;
            for (int m = 1; m <= M; ++m) {
                tp *= T;
                S.noalias() += tp * p.Dm[static_cast<std::size_t>(m)];
                previous = last;
                last = tp * p.norm[static_cast<std::size_t>(m)];
                bound += last;
                sumAbs += tp * p.absSum[static_cast<std::size_t>(m)];
                drop += tp * p.dropped[static_cast<std::size_t>(m)];
                // The Taylor kernel's test, against the cheap upper bound of max |S| first.
                if (m >= 2 && last + previous <= stepTol * bound * (1.0 + 1e-12)) {
                    sumNorm = S.cwiseAbs().maxCoeff();
                    if (last + previous <= stepTol * sumNorm) {
                        converged = true;
                        stop = m;
                        break;
                    }
                }
            }
            if (!converged) return false;  // the stored terms did not reach stepTol
            for (int m = stop + 1; m <= M; ++m) {  // the dropped coefficients of the orders not summed
                tp *= T;
                drop += tp * p.dropped[static_cast<std::size_t>(m)];
            }
            t.relError = detail::seriesError(last, previous, sumAbs, sumNorm, N) +
                         std::exp(p.rate * T) * drop / std::max(sumNorm, std::numeric_limits<double>::min());
            prod.leftMultiply(t);
        }
        mono.phi = prod.phi;
        mono.logScale = prod.logScale;
        mono.errorEstimate = prod.relError;
        mono.status = Status::Ok;
        return mono.phi.allFinite();
    }

    [[nodiscard]] std::optional<FloquetSummary> summary(double T) const override {
        if (!(T > 0) || !(T <= covered)) return std::nullopt;
        // computeFloquetSummary's work bound of the system at T, so that a cell the fast path
        // refuses is refused here too.
        const detail::FixedWork work = detail::monodromyWork(fs, theta, T);
        if (!(work.product + work.split <= settings.maxSteps)) return detail::failedSummary();
        // computeMonodromy's per-step tolerance for the level's pieces and its retries; where
        // they do not reach tol the cell is left to the caller's path, which reports that.
        const Level& level = levelFor(T);
        double stepTol = detail::stepTolerance(settings.tol, static_cast<double>(level.parts.size()));
        detail::FixedMonodromy<N> mono;
        bool ok = product(level, T, stepTol, mono);
        if (ok)
            detail::retryWhileMissingTol(settings.tol, stepTol, mono.errorEstimate,
                                         [&] { return ok = product(level, T, stepTol, mono); });
        if (!ok || !(mono.errorEstimate <= settings.tol)) return std::nullopt;
        return detail::analyzeCell<N>(mono, T);
    }
};

template <int D>
std::unique_ptr<FamilyBase> makeFamily(const PeriodicSystem& unit, double maxPeriod,
                                       const FloquetSettings& settings, std::size_t byteBudget) {
    auto f = std::make_unique<Family<D>>();
    f->settings = settings;
    if (detail::load(unit, f->fs)) f->prepare(maxPeriod, byteBudget);
    return f;
}

}  // namespace

struct PeriodFamily::Impl {
    std::unique_ptr<FamilyBase> family;
};

PeriodFamily::PeriodFamily(const PeriodicSystem& unit, double maxPeriod, const FloquetSettings& settings,
                           std::size_t byteBudget)
    : m_impl(std::make_unique<Impl>()) {
    if (!settings.validate().empty() || !(maxPeriod > 0) || !std::isfinite(maxPeriod)) return;
    if (settings.method != Method::Auto && settings.method != Method::Expm) return;
    switch (unit.dofs) {
        case 1:
            m_impl->family = makeFamily<1>(unit, maxPeriod, settings, byteBudget);
            break;
        case 3:
            m_impl->family = makeFamily<3>(unit, maxPeriod, settings, byteBudget);
            break;
        case 5:
            m_impl->family = makeFamily<5>(unit, maxPeriod, settings, byteBudget);
            break;
        default:
            break;
    }
}

PeriodFamily::~PeriodFamily() = default;
PeriodFamily::PeriodFamily(PeriodFamily&&) noexcept = default;
PeriodFamily& PeriodFamily::operator=(PeriodFamily&&) noexcept = default;

std::optional<FloquetSummary> PeriodFamily::summary(double period) const {
    if (!m_impl || !m_impl->family) return std::nullopt;
    return m_impl->family->summary(period);
}

double PeriodFamily::coveredPeriod() const { return m_impl && m_impl->family ? m_impl->family->covered : 0.0; }
int PeriodFamily::pieces() const { return m_impl && m_impl->family ? m_impl->family->pieces : 0; }
long long PeriodFamily::storedTerms() const { return m_impl && m_impl->family ? m_impl->family->terms : 0; }
std::size_t PeriodFamily::bytes() const { return m_impl && m_impl->family ? m_impl->family->bytes : 0; }

}  // namespace strutt
