// Exact piecewise propagator (see piecewise_response.h and docs/response-sweep.md).
//
// Kernel: the converged block Taylor recursion of the Floquet engine (floquet_methods.cpp,
// BlockTaylor: P_{k+1} = s h Q_k / (k+1), Q_{k+1} = (sum_j Ahat_j P_{k-j} + Bhat Q_k) / (k+1)),
// extended by the affine column of the augmented state: Q_1 gets h f / (s ell) times the
// constant component. Matrices (one-step maps, 3 x 7 blocks) and vectors (local expansions for
// events, 3-vectors) share the recursion.
#include "piecewise_response.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "strutt/mesh.h"

namespace strutt::detail {
namespace {

constexpr double kGaussNode[4] = {0.5 - 0.5 * 0.8611363115940526, 0.5 - 0.5 * 0.3399810435848563,
                                  0.5 + 0.5 * 0.3399810435848563, 0.5 + 0.5 * 0.8611363115940526};
constexpr double kGaussWeight[4] = {0.5 * 0.3478548451374538, 0.5 * 0.6521451548625461,
                                    0.5 * 0.6521451548625461, 0.5 * 0.3478548451374538};
constexpr int kMaxTerms = 64;
constexpr int kScanPoints = 16;
constexpr long long kMaxSubStepsPerPeriod = 4000000;

double maxAbs3(const Eigen::Vector3d& v) { return v.cwiseAbs().maxCoeff(); }

}  // namespace

Vec7 PiecewisePropagator::Expansion::at(double t) const {
    Vec7 r = c[static_cast<std::size_t>(terms - 1)];
    for (int k = terms - 2; k >= 0; --k) r = r * t + c[static_cast<std::size_t>(k)];
    return r;
}

Vec7 PiecewisePropagator::Expansion::rateAt(double t) const {
    Vec7 r = Vec7::Zero();
    for (int k = terms - 1; k >= 1; --k) r = r * t + static_cast<double>(k) * c[static_cast<std::size_t>(k)];
    return r;
}

PiecewisePropagator::PiecewisePropagator(const GearPairModel& model, const PiecewiseSettings& settings)
    : m_model(model), m_set(settings) {
    m_T = 1.0 / settings.fm;
    const PeriodicSystem sys = model.periodicSystem(settings.fm, Block::Rotational);
    m_Bm = sys.B;
    const Scene& sc = model.scene();
    const Eigen::MatrixXd& M = model.massMatrix();
    m_Agap.setZero();
    m_Agap(1, 1) = sc.pinion.ky / M(2, 2);
    m_Agap(2, 2) = sc.gear.ky / M(4, 4);
    const double F = settings.load ? sc.load.torque / model.geometry().r1 : 0.0;
    m_f = Eigen::Vector3d(F / M(0, 0), 0.0, 0.0);
    m_B = sc.load.backlash;
    double acc = 0.0;
    double t0 = 0.0;
    for (const auto& seg : sys.segments) {
        acc = std::max(acc, seg.A[0].cwiseAbs().rowwise().sum().maxCoeff());
        std::vector<Eigen::Matrix3d> A;
        for (const auto& Aj : seg.A) A.emplace_back(Aj);
        m_segA.push_back(std::move(A));
        m_segStart.push_back(t0);
        t0 += seg.h;
    }
    m_s = std::sqrt(acc) > 0 ? std::sqrt(acc) : 1.0;
    m_ell = std::max(m_B, std::abs(F) / sc.mesh.kMean);
    if (!(m_ell > 0)) m_ell = 1.0;
    m_shift.setZero();
    m_shift(0) = m_B;
    m_omegaMax = 0.0;
    for (int n = 0; n < 3; ++n) m_omegaMax = std::max(m_omegaMax, model.modes().omega[static_cast<std::size_t>(n)]);
    if (!(m_omegaMax > 0)) m_omegaMax = m_s;
    m_band = 1e-9 * m_ell;
    buildGrid();
}

void PiecewisePropagator::coefficients(int seg, double tau, bool gap, std::array<Eigen::Matrix3d, 3>& A,
                                       int& deg) const {
    if (gap) {
        A[0] = m_Agap;
        deg = 0;
        return;
    }
    const auto& S = m_segA[static_cast<std::size_t>(seg)];
    deg = static_cast<int>(S.size()) - 1;
    // Taylor shift to tau (degree <= 2).
    A[0] = S[0];
    if (deg >= 1) A[0] += tau * S[1];
    if (deg >= 2) A[0] += tau * tau * S[2];
    if (deg >= 1) A[1] = S[1];
    if (deg >= 2) {
        A[1] += 2.0 * tau * S[2];
        A[2] = S[2];
    }
}

PiecewisePropagator::Map PiecewisePropagator::buildMap(int seg, double tau0, double h, bool gap) const {
    using Blk = Eigen::Matrix<double, 3, 7>;
    std::array<Eigen::Matrix3d, 3> A;
    int deg = 0;
    coefficients(seg, tau0, gap, A, deg);
    std::array<Eigen::Matrix3d, 3> Ah;  // -(h / s) A_j h^j
    double hp = h / m_s;
    for (int j = 0; j <= deg; ++j) {
        Ah[static_cast<std::size_t>(j)] = -hp * A[static_cast<std::size_t>(j)];
        hp *= h;
    }
    const Eigen::Matrix3d Bh = -h * m_Bm;
    const Eigen::Vector3d fh = (h / (m_s * m_ell)) * m_f;
    std::array<Blk, 3> P;  // ring buffer
    Blk Q = Blk::Zero(), sumP, sumQ, Qn, Pn;
    P[0].setZero();
    P[0].leftCols<3>().setIdentity();
    Q.middleCols<3>(3).setIdentity();
    sumP = P[0];
    sumQ = Q;
    Map m;
    m.uRows.setZero();
    m.dRows.setZero();
    double tp[4] = {1, 1, 1, 1};
    auto addRows = [&](const Blk& Pk) {
        const Row7 ur = Pk.row(0);
        const Row7 dr = Pk.row(0) + Pk.row(1) - Pk.row(2);
        for (int q = 0; q < 4; ++q) {
            m.uRows.row(q) += tp[q] * ur;
            m.dRows.row(q) += tp[q] * dr;
            tp[q] *= kGaussNode[q];
        }
    };
    addRows(P[0]);
    double last = 1.0, previous = 0.0;
    int k = 0;
    for (; k < 400; ++k) {
        const double inv = 1.0 / (k + 1);
        const auto cur = static_cast<std::size_t>(k % (deg + 1));
        Qn.noalias() = Ah[0] * P[cur];
        for (int j = 1; j <= deg && j <= k; ++j)
            Qn.noalias() += Ah[static_cast<std::size_t>(j)] * P[static_cast<std::size_t>((k - j) % (deg + 1))];
        Qn.noalias() += Bh * Q;
        if (k == 0) Qn.col(6) += fh;
        Qn *= inv;
        Pn = (m_s * h * inv) * Q;
        P[static_cast<std::size_t>((k + 1) % (deg + 1))] = Pn;
        Q = Qn;
        sumP += Pn;
        sumQ += Qn;
        addRows(Pn);
        previous = last;
        last = std::max(Pn.cwiseAbs().maxCoeff(), Qn.cwiseAbs().maxCoeff());
        const double norm = std::max(sumP.cwiseAbs().maxCoeff(), sumQ.cwiseAbs().maxCoeff());
        if (k >= deg && last + previous <= m_set.taylorTol * norm) {
            m.err = (last + previous) / norm + 1e-16;
            break;
        }
    }
    if (k >= 400) throw std::runtime_error("piecewise response: Taylor series did not converge");
    m.phi.setZero();
    m.phi.topRows<3>() = sumP;
    m.phi.middleRows<3>(3) = sumQ;
    m.phi(6, 6) = 1.0;
    // delta'' = e^T (-A x - s Bm w2 + f w7 / ell) at both ends.
    auto ddRow = [&](double tau) {
        std::array<Eigen::Matrix3d, 3> Ae;
        int d = 0;
        coefficients(seg, tau, gap, Ae, d);
        const Eigen::RowVector3d e(1.0, 1.0, -1.0);
        Row7 r;
        r.head<3>() = -e * Ae[0];
        r.segment<3>(3) = -m_s * e * m_Bm;
        r(6) = e.dot(m_f) / m_ell;
        return r;
    };
    m.ddStart = ddRow(tau0);
    m.ddEnd = ddRow(tau0 + h);
    return m;
}

void PiecewisePropagator::buildGrid() {
    const MeshWaveform& wf = m_model.waveform();
    std::vector<double> nodes;
    for (const auto& seg : wf.segments) nodes.push_back(seg.phaseStart);
    const int spp = m_set.samplesPerPeriod;
    for (int k = 1; k < spp; ++k) nodes.push_back(static_cast<double>(k) / spp);
    nodes.push_back(1.0);
    std::sort(nodes.begin(), nodes.end());
    std::vector<double> merged;
    for (double p : nodes)
        if (merged.empty() || p - merged.back() > 1e-12) merged.push_back(p);
    merged.back() = 1.0;
    const double theta = m_set.maxStepNorm;
    std::map<std::pair<int, double>, int> constantCache;
    std::map<double, int> gapCache;
    long long total = 0;
    for (std::size_t i = 0; i + 1 < merged.size(); ++i) {
        const double pa = merged[i], pb = merged[i + 1];
        const double mid = 0.5 * (pa + pb);
        int seg = static_cast<int>(wf.segments.size()) - 1;
        for (std::size_t s = 0; s < wf.segments.size(); ++s)
            if (mid < wf.segments[s].phaseEnd) {
                seg = static_cast<int>(s);
                break;
            }
        const auto& A = m_segA[static_cast<std::size_t>(seg)];
        const double segLen = wf.segments[static_cast<std::size_t>(seg)].length() * m_T;
        double a = 0.0, hp = 1.0;
        for (const auto& Aj : A) {
            a += Aj.cwiseAbs().rowwise().sum().maxCoeff() * hp;
            hp *= segLen;
        }
        const double rho = std::max(m_s, a / m_s + m_Bm.cwiseAbs().rowwise().sum().maxCoeff() +
                                             maxAbs3(m_f) / (m_s * m_ell));
        const double hInt = (pb - pa) * m_T;
        const double x = rho * hInt / theta;
        if (!(x < 1e12)) throw std::runtime_error("piecewise response: sub-grid too fine");
        const long long nsub = std::max(1LL, static_cast<long long>(std::ceil(x)));
        const bool constant = A.size() == 1;
        total += constant ? 1 : nsub;
        if (total > kMaxSubStepsPerPeriod)
            throw std::runtime_error("piecewise response: more than 4e6 distinct sub-steps per period");
        const double h = hInt / static_cast<double>(nsub);
        const double tau0 = (pa - wf.segments[static_cast<std::size_t>(seg)].phaseStart) * m_T;
        int sample = -1;
        const double ks = pb * spp;
        if (std::abs(ks - std::round(ks)) < 1e-9) sample = static_cast<int>(std::round(ks));
        auto gapMap = [&]() {
            auto it = gapCache.find(h);
            if (it != gapCache.end()) return it->second;
            m_gapMaps.push_back(buildMap(seg, 0.0, h, true));
            ++m_cost.maps;
            gapCache[h] = static_cast<int>(m_gapMaps.size()) - 1;
            return static_cast<int>(m_gapMaps.size()) - 1;
        };
        if (constant) {
            Sub sub;
            sub.seg = seg;
            sub.tau0 = tau0;
            sub.h = h;
            sub.repeat = nsub;
            sub.sample = sample;
            const auto key = std::make_pair(seg, h);
            auto it = constantCache.find(key);
            if (it == constantCache.end()) {
                m_maps.push_back(buildMap(seg, 0.0, h, false));
                ++m_cost.maps;
                it = constantCache.emplace(key, static_cast<int>(m_maps.size()) - 1).first;
            }
            sub.map = it->second;
            sub.gapMap = m_set.nonlinear ? gapMap() : 0;
            m_subs.push_back(sub);
        } else {
            for (long long r = 0; r < nsub; ++r) {
                Sub sub;
                sub.seg = seg;
                sub.tau0 = tau0 + static_cast<double>(r) * h;
                sub.h = h;
                sub.repeat = 1;
                sub.sample = r + 1 == nsub ? sample : -1;
                m_maps.push_back(buildMap(seg, sub.tau0, h, false));
                ++m_cost.maps;
                sub.map = static_cast<int>(m_maps.size()) - 1;
                sub.gapMap = m_set.nonlinear ? gapMap() : 0;
                m_subs.push_back(sub);
            }
        }
    }
}

void PiecewisePropagator::setState(const double x[5], const double v[5]) {
    m_w(0) = x[0];
    m_w(1) = x[2];
    m_w(2) = x[4];
    m_w(3) = v[0] / m_s;
    m_w(4) = v[2] / m_s;
    m_w(5) = v[4] / m_s;
    m_w(6) = m_ell;
    double scale = m_ell;
    for (int i : {0, 2, 4}) scale = std::max({scale, std::abs(x[i]), std::abs(v[i]) / m_omegaMax});
    m_band = 1e-9 * scale;
    m_mode = m_set.nonlinear ? classifyState(m_w, kPwDrive) : kPwDrive;
}

void PiecewisePropagator::getState(double x[5], double v[5]) const {
    for (int i = 0; i < 5; ++i) x[i] = v[i] = 0.0;
    x[0] = m_w(0);
    x[2] = m_w(1);
    x[4] = m_w(2);
    v[0] = m_s * m_w(3);
    v[2] = m_s * m_w(4);
    v[4] = m_s * m_w(5);
}

double PiecewisePropagator::meshForce() const {
    if (m_mode == kPwGap) return 0.0;
    const double phase = m_t / m_T - std::floor(m_t / m_T + 1e-12);
    const MeshSample ms = sampleMesh(m_model.waveform(), m_model.geometry(), m_model.effectiveMu(), phase);
    const double stretch = m_mode == kPwDrive ? deflection() : deflection() + m_B;
    return ms.km * stretch;
}

int PiecewisePropagator::classifyState(const Vec7& w, int previous) const {
    const double d = w(0) + w(1) - w(2);
    const double dv = m_s * (w(3) + w(4) - w(5));
    const double band = m_band, B = m_B;
    if (d > band) return kPwDrive;
    if (d < -B - band) return kPwBack;
    const bool zeroWidth = B <= 2.0 * band;
    if (std::abs(d) <= band) {
        if (dv > 0) return kPwDrive;
        if (dv < 0) return zeroWidth ? kPwBack : kPwGap;
        return previous;
    }
    if (std::abs(d + B) <= band) {
        if (dv < 0) return kPwBack;
        if (dv > 0) return zeroWidth ? kPwDrive : kPwGap;
        return previous;
    }
    return kPwGap;
}

// Exit functions: inside the held state all of its g are >= 0. 0: drive (delta), 1: gap upper
// (-delta), 2: gap lower (delta + B), 3: back (-(delta + B)).
double PiecewisePropagator::gValue(const Vec7& w, int which) const {
    const double d = w(0) + w(1) - w(2);
    switch (which) {
        case 0: return d;
        case 1: return -d;
        case 2: return d + m_B;
        default: return -(d + m_B);
    }
}

Vec7 PiecewisePropagator::applyMap(const Map& m, const Vec7& w, int mode) const {
    if (mode == kPwBack) {
        const Vec7 ws = w + m_shift;
        return m.phi * ws - m_shift;
    }
    return m.phi * w;
}

void PiecewisePropagator::expand(const Vec7& w0in, int seg, double tau, double H, int mode, Expansion& e) {
    ++m_cost.expansions;
    const bool gap = mode == kPwGap;
    const Vec7 w0 = mode == kPwBack ? Vec7(w0in + m_shift) : w0in;
    std::array<Eigen::Matrix3d, 3> A;
    int deg = 0;
    coefficients(seg, tau, gap, A, deg);
    std::array<Eigen::Matrix3d, 3> Ah;
    double hp = H / m_s;
    for (int j = 0; j <= deg; ++j) {
        Ah[static_cast<std::size_t>(j)] = -hp * A[static_cast<std::size_t>(j)];
        hp *= H;
    }
    const Eigen::Matrix3d Bh = -H * m_Bm;
    const Eigen::Vector3d fh = (H / (m_s * m_ell)) * m_f * w0(6);
    std::array<Eigen::Vector3d, kMaxTerms> p, q;
    p[0] = w0.head<3>();
    q[0] = w0.segment<3>(3);
    Eigen::Vector3d sumP = p[0], sumQ = q[0];
    e.c[0] = w0;
    e.H = H;
    double last = 1e300, previous = 1e300;
    int k = 0;
    bool converged = false;
    for (; k + 1 < kMaxTerms; ++k) {
        const double inv = 1.0 / (k + 1);
        Eigen::Vector3d qn = Ah[0] * p[static_cast<std::size_t>(k)];
        for (int j = 1; j <= deg && j <= k; ++j)
            qn.noalias() += Ah[static_cast<std::size_t>(j)] * p[static_cast<std::size_t>(k - j)];
        qn.noalias() += Bh * q[static_cast<std::size_t>(k)];
        if (k == 0) qn += fh;
        qn *= inv;
        p[static_cast<std::size_t>(k + 1)] = (m_s * H * inv) * q[static_cast<std::size_t>(k)];
        q[static_cast<std::size_t>(k + 1)] = qn;
        sumP += p[static_cast<std::size_t>(k + 1)];
        sumQ += qn;
        Vec7 c;
        c.head<3>() = p[static_cast<std::size_t>(k + 1)];
        c.segment<3>(3) = qn;
        c(6) = 0.0;
        e.c[static_cast<std::size_t>(k + 1)] = c;
        previous = last;
        last = std::max(maxAbs3(p[static_cast<std::size_t>(k + 1)]), maxAbs3(qn));
        const double norm = std::max({maxAbs3(sumP), maxAbs3(sumQ), std::abs(w0(6))});
        if (k >= deg && last + previous <= m_set.taylorTol * norm) {
            converged = true;
            ++k;
            break;
        }
    }
    if (!converged) throw std::runtime_error("piecewise response: local expansion did not converge");
    e.terms = k + 1;
    if (mode == kPwBack) e.c[0] -= m_shift;
}

void PiecewisePropagator::noteU(double u) {
    accumulator.uMax = std::max(accumulator.uMax, u);
    accumulator.uMin = std::min(accumulator.uMin, u);
}

void PiecewisePropagator::hermiteExtremes(const Vec7& wa, const Vec7& wb, double h) {
    // Interior extremes of u from the cubic Hermite interpolant of u, u' at the sub-step ends
    // (error <= (omega h)^4 / 384 of the vibration amplitude).
    const double u0 = wa(0), u1 = wb(0), m0 = m_s * wa(3) * h, m1 = m_s * wb(3) * h;
    if ((m0 > 0) == (m1 > 0)) return;
    const double a = 6 * u0 + 3 * m0 - 6 * u1 + 3 * m1, b = -6 * u0 - 4 * m0 + 6 * u1 - 2 * m1, c = m0;
    auto value = [&](double t) {
        const double t2 = t * t, t3 = t2 * t;
        return (2 * t3 - 3 * t2 + 1) * u0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * u1 + (t3 - t2) * m1;
    };
    auto consider = [&](double t) {
        if (t > 0 && t < 1) noteU(value(t));
    };
    if (std::abs(a) < 1e-300) {
        if (b != 0) consider(-c / b);
        return;
    }
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    consider(q / a);
    if (q != 0) consider(c / q);
}

void PiecewisePropagator::accumulateRows(const Map& m, const Vec7& w, int mode, double h) {
    const Vec7 ws = mode == kPwBack ? Vec7(w + m_shift) : w;
    const double off = mode == kPwBack ? m_B : 0.0;
    const Eigen::Vector4d uq = m.uRows * ws;
    noteU(w(0));
    accumulateGauss({uq(0) - off, uq(1) - off, uq(2) - off, uq(3) - off}, h, mode);
}

void PiecewisePropagator::accumulateExpansion(const Expansion& e, double t1, int mode) {
    noteU(e.c[0](0));
    std::array<double, 4> uq{};
    for (int q = 0; q < 4; ++q) {
        const double t = t1 * kGaussNode[q];
        double u = e.c[static_cast<std::size_t>(e.terms - 1)](0);
        for (int k = e.terms - 2; k >= 0; --k) u = u * t + e.c[static_cast<std::size_t>(k)](0);
        uq[static_cast<std::size_t>(q)] = u;
    }
    accumulateGauss(uq, t1 * e.H, mode);
}

void PiecewisePropagator::accumulateGauss(const std::array<double, 4>& uq, double len, int mode) {
    double iu = 0, iu2 = 0;
    for (int q = 0; q < 4; ++q) {
        const double u = uq[static_cast<std::size_t>(q)];
        const double du = u - m_set.uReference;
        iu += kGaussWeight[q] * du;
        iu2 += kGaussWeight[q] * du * du;
        noteU(u);
    }
    accumulator.intU += len * iu;
    accumulator.intU2 += len * iu2;
    accumulator.time += len;
    if (mode != kPwDrive) accumulator.lossTime += len;
}

bool PiecewisePropagator::registerEvent(double t, int from, int to) {
    if (from != to) {
        m_events.push_back({t, from, to});
        ++m_eventCount;
        ++accumulator.events;
        ++m_eventsThisPeriod;
    }
    const double tTol = 1e-12 * m_T;
    m_stalled = (m_lastEvent >= 0 && t - m_lastEvent <= tTol) ? m_stalled + 1 : 0;
    m_lastEvent = t;
    if (m_stalled >= m_set.maxStalledEvents) {
        m_status = ResponseStatus::Zeno;
        m_message = "contact events accumulate at t = " + std::to_string(t);
        return false;
    }
    if (m_eventsThisPeriod > m_set.maxEventsPerPeriod) {
        m_status = ResponseStatus::EventLimit;
        m_message = "more than " + std::to_string(m_set.maxEventsPerPeriod) + " contact events in mesh period " +
                    std::to_string(m_periodIndex);
        return false;
    }
    return true;
}

namespace {

/// delta(t) coefficients of an expansion.
struct DeltaPoly {
    int n = 0;
    std::array<double, kMaxTerms> d{};
    [[nodiscard]] double value(double t) const {
        double r = d[static_cast<std::size_t>(n - 1)];
        for (int k = n - 2; k >= 0; --k) r = r * t + d[static_cast<std::size_t>(k)];
        return r;
    }
    [[nodiscard]] double slope(double t) const {
        double r = 0.0;
        for (int k = n - 1; k >= 1; --k) r = r * t + k * d[static_cast<std::size_t>(k)];
        return r;
    }
};

/// Root of g on [a, b] with g(a) >= 0 > g(b): safeguarded Newton (bisection fallback).
template <class G, class D>
double bracketRoot(const G& g, const D& dg, double a, double b) {
    double t = 0.5 * (a + b);
    for (int it = 0; it < 100 && b - a > 1e-16; ++it) {
        const double gt = g(t);
        if (gt >= 0) a = t;
        else b = t;
        const double d = dg(t);
        double tn = d != 0.0 ? t - gt / d : 0.5 * (a + b);
        if (!(tn > a && tn < b)) tn = 0.5 * (a + b);
        if (std::abs(tn - t) <= 1e-16) {
            t = tn;
            break;
        }
        t = tn;
    }
    return t;
}

}  // namespace

bool PiecewisePropagator::eventStep(const Sub& sub, double tau0) {
    double sigma = 0.0;
    Vec7 w = m_w;
    const double tStart = m_t;
    for (int guard = 0;; ++guard) {
        const double H = sub.h - sigma;
        if (H <= 1e-15 * sub.h) break;
        expand(w, sub.seg, tau0 + sigma, H, m_mode, m_exp);
        DeltaPoly dp;
        dp.n = m_exp.terms;
        for (int k = 0; k < dp.n; ++k) {
            const Vec7& c = m_exp.c[static_cast<std::size_t>(k)];
            dp.d[static_cast<std::size_t>(k)] = c(0) + c(1) - c(2);
        }
        // First exit over (0, 1] of every exit function of the held state.
        double tx = -1.0;
        int exitFn = -1;
        int fns[2] = {0, -1};
        if (m_mode == kPwGap) fns[0] = 1, fns[1] = 2;
        if (m_mode == kPwBack) fns[0] = 3;
        for (int fn : fns) {
            if (fn < 0) continue;
            const double sgn = (fn == 1 || fn == 3) ? -1.0 : 1.0;
            const double off = (fn == 2 || fn == 3) ? m_B : 0.0;
            auto g = [&](double t) { return sgn * (dp.value(t) + off); };
            auto dg = [&](double t) { return sgn * dp.slope(t); };
            double found = -1.0;
            const double g0 = g(0.0);
            if (g0 < -m_band) {
                found = 0.0;  // already outside (after a grazing event): switch at once
            } else {
                double ta = 0.0;
                double dta = dg(0.0);
                for (int j = 1; j <= kScanPoints && found < 0; ++j) {
                    const double tb = static_cast<double>(j) / kScanPoints;
                    const double gb = g(tb);
                    const double dtb = dg(tb);
                    if (gb < 0) {
                        found = bracketRoot(g, dg, ta, tb);
                    } else if (dta < 0 && dtb > 0) {
                        // Interior minimum: locate it (root of g'), test its value.
                        double a = ta, b = tb;
                        for (int it = 0; it < 80 && b - a > 1e-16; ++it) {
                            const double m = 0.5 * (a + b);
                            if (dg(m) < 0) a = m;
                            else b = m;
                        }
                        const double tm = 0.5 * (a + b);
                        if (g(tm) < 0) found = bracketRoot(g, dg, ta, tm);
                    }
                    ta = tb;
                    dta = dtb;
                }
            }
            if (found >= 0 && (tx < 0 || found < tx)) tx = found, exitFn = fn;
        }
        const double tEnd = tx < 0 ? 1.0 : tx;
        if (m_set.quadrature && tEnd > 0) accumulateExpansion(m_exp, tEnd, m_mode);
        w = m_exp.at(tEnd);
        m_cost.errorEstimate += m_set.taylorTol;
        if (tx < 0) break;
        sigma += tx * H;
        const double te = tStart + sigma;
        int next = classifyState(w, m_mode);
        if (next == m_mode) {
            // The root was located but the state sits inside the band: switch across the
            // boundary that was crossed (as ARKODE's one-sided root directions do).
            if (exitFn == 0) next = m_B <= 2.0 * m_band ? kPwBack : kPwGap;
            else if (exitFn == 1) next = kPwDrive;
            else if (exitFn == 2) next = kPwBack;
            else next = m_B <= 2.0 * m_band ? kPwDrive : kPwGap;
        }
        const int from = m_mode;
        m_mode = next;
        if (!registerEvent(te, from, next)) {
            m_w = w;
            m_t = te;
            return false;
        }
        if (guard > 100000000) break;
    }
    m_w = w;
    return true;
}

bool PiecewisePropagator::advancePeriod(const SampleSink& sink) {
    if (m_status != ResponseStatus::Ok) return false;
    const double periodStart = static_cast<double>(m_periodIndex) * m_T;
    m_eventsThisPeriod = 0;
    for (const Sub& sub : m_subs) {
        const Map& md = m_maps[static_cast<std::size_t>(sub.map)];
        const double segT0 = m_segStart[static_cast<std::size_t>(sub.seg)];
        for (long long r = 0; r < sub.repeat; ++r) {
            const double tau0 = sub.tau0 + static_cast<double>(r) * sub.h;
            m_t = periodStart + segT0 + tau0;
            ++m_cost.steps;
            if (!m_set.nonlinear) {
                const Vec7 wb = md.phi * m_w;
                if (m_set.quadrature) {
                    accumulateRows(md, m_w, kPwDrive, sub.h);
                    hermiteExtremes(m_w, wb, sub.h);
                }
                m_w = wb;
                m_cost.errorEstimate += md.err;
                continue;
            }
            const Map& m = m_mode == kPwGap ? m_gapMaps[static_cast<std::size_t>(sub.gapMap)] : md;
            const Vec7 wb = applyMap(m, m_w, m_mode);
            // Safe exit test on the sub-step: sign at the end and at the four Gauss nodes, and
            // the cubic Hermite interpolant of delta minus its error bound (docs/response-sweep.md).
            bool suspect = false;
            const Vec7 wa = m_mode == kPwBack ? Vec7(m_w + m_shift) : m_w;
            const Vec7 wbs = m_mode == kPwBack ? Vec7(wb + m_shift) : wb;
            const Eigen::Vector4d dq = m.dRows * wa;  // delta (shifted for back) at the nodes
            const double off = m_mode == kPwBack ? -m_B : 0.0;
            const double d0 = wa(0) + wa(1) - wa(2) + off, d1 = wbs(0) + wbs(1) - wbs(2) + off;
            const double v0 = m_s * (wa(3) + wa(4) - wa(5)), v1 = m_s * (wbs(3) + wbs(4) - wbs(5));
            const double a0 = m.ddStart.dot(wa), a1 = m.ddEnd.dot(wbs);
            const double om = m_omegaMax;
            const double V = std::max(std::abs(v0), std::abs(v1)) / om + std::max(std::abs(a0), std::abs(a1)) / (om * om);
            const double hh = sub.h;
            const double bound = 4.0 * std::pow(om * hh, 4) * V / 24.0;  // |g''''| h^4 / 4! with safety 4
            int fns[2] = {0, -1};
            if (m_mode == kPwGap) fns[0] = 1, fns[1] = 2;
            if (m_mode == kPwBack) fns[0] = 3;
            for (int fn : fns) {
                if (fn < 0 || suspect) continue;
                const double sgn = (fn == 1 || fn == 3) ? -1.0 : 1.0;
                const double o2 = (fn == 2 || fn == 3) ? m_B : 0.0;
                const double g0 = sgn * (d0 + o2), g1 = sgn * (d1 + o2);
                const double s0 = sgn * v0 * hh, s1 = sgn * v1 * hh;
                if (g1 < 0) {
                    suspect = true;
                    break;
                }
                for (int q = 0; q < 4; ++q)
                    if (sgn * (dq(q) + off + o2) < 0) suspect = true;
                if (suspect) break;
                // Hermite cubic minus t^2 (1 - t)^2 * bound on a fine grid.
                for (int j = 1; j < kScanPoints; ++j) {
                    const double t = static_cast<double>(j) / kScanPoints;
                    const double t2 = t * t, t3 = t2 * t;
                    const double Hc = (2 * t3 - 3 * t2 + 1) * g0 + (t3 - 2 * t2 + t) * s0 + (-2 * t3 + 3 * t2) * g1 +
                                      (t3 - t2) * s1;
                    const double wgt = t2 * (1 - t) * (1 - t);
                    if (Hc - wgt * bound < 0) {
                        suspect = true;
                        break;
                    }
                }
            }
            if (!suspect) {
                if (m_set.quadrature) {
                    accumulateRows(m, m_w, m_mode, sub.h);
                    hermiteExtremes(m_w, wb, sub.h);
                }
                m_w = wb;
                m_cost.errorEstimate += m.err;
                continue;
            }
            if (!eventStep(sub, tau0)) return false;
        }
        m_t = periodStart + segT0 + sub.tau0 + static_cast<double>(sub.repeat) * sub.h;
        if (sub.sample >= 0 && sink) {
            if (m_set.quadrature) noteU(m_w(0));
            sink(sub.sample, m_t);
        }
    }
    ++m_periodIndex;
    m_t = static_cast<double>(m_periodIndex) * m_T;
    return true;
}

}  // namespace strutt::detail
