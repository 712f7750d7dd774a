// A contact-loss reference outside ContactLevels (issue #17 item 2): the preloaded backlash
// oscillator that the rotational block (u, y1, y2) of Eq. (13) becomes with constant mesh
// stiffness (eps = mu = beta = 0, g_i = 0, undamped). In each contact state the system is linear
// and time-invariant, so its solution is known in closed form:
//   drive (delta > 0):       M x'' + (K_b + k e e^T) x = F                  (P = k delta)
//   gap   (-B <= delta <= 0): M x'' + K_b x = F                              (P = 0)
//   back  (delta < -B):       M x'' + (K_b + k e e^T) x = F - k B e          (P = k (delta + B))
// with e = [1, 1, -1], K_b = diag(0, k_y1, k_y2), F = [T1 / r1, 0, 0] (Eq. 13, MODEL-NOTES's
// physical back-contact force). Drive and back contact: modal superposition about the
// region's equilibrium (3 x 3 symmetric eigenproblem); gap: u is a parabola under the preload,
// y1, y2 free harmonic oscillators. A switch is the first root of delta(t) - threshold of the
// closed-form solution (scan + bisection to round-off), where the exact solutions are matched
// (state continuous). Unlike the analytic impact of response_test_support.h this needs no
// huge-mass approximation, carries a preload (the free flight is a parabola, so drive and back
// contact differ) and couples the three DOFs.
//
// Why a trajectory and not a periodic orbit: the three-DOF piecewise-linear system has no
// periodic orbit in closed form (the gap's y1, y2 frequencies are incommensurate with the
// contact modes); the matched exact solution is as exact a reference (to ~1e-15) for every
// event time and state, which is what the integrators are tested on.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "response_test_support.h"
#include "strutt/model/model.h"
#include "strutt/response/response.h"
#include "strutt/scene/scene_io.h"

namespace strutt {
namespace {

enum class Region { Back = -1, Gap = 0, Drive = 1 };

struct State {
    Eigen::Vector3d x, v;
};

class ExactBacklashOscillator {
  public:
    ExactBacklashOscillator(const Eigen::Vector3d& m, double k, double ky1, double ky2, double F,
                            double B)
        : m_m(m), m_B(B) {
        m_e << 1.0, 1.0, -1.0;
        m_Kb = Eigen::Vector3d(0.0, ky1, ky2).asDiagonal();
        m_F << F, 0.0, 0.0;
        const Eigen::Matrix3d K = m_Kb + k * m_e * m_e.transpose();
        const Eigen::Vector3d r = m.cwiseSqrt().cwiseInverse();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(r.asDiagonal() * K * r.asDiagonal());
        m_omega = es.eigenvalues().cwiseSqrt();
        m_phi = r.asDiagonal() * es.eigenvectors();  // mass-normalised: phi^T M phi = I
        m_xDrive = K.ldlt().solve(m_F);
        m_xBack = K.ldlt().solve(m_F - k * B * m_e);
    }

    [[nodiscard]] double delta(const Eigen::Vector3d& x) const { return m_e.dot(x); }
    [[nodiscard]] Region regionOf(double d) const {
        return d > 0 ? Region::Drive : (d < -m_B ? Region::Back : Region::Gap);
    }

    /// Exact state at time t after s0 without leaving region r.
    [[nodiscard]] State advance(const State& s0, Region r, double t) const {
        State s;
        if (r == Region::Gap) {
            const double a = m_F(0) / m_m(0);  // u'' = T1 / (r1 Je)
            s.x(0) = s0.x(0) + s0.v(0) * t + 0.5 * a * t * t;
            s.v(0) = s0.v(0) + a * t;
            for (int i = 1; i < 3; ++i) {
                const double w = std::sqrt(m_Kb(i, i) / m_m(i));
                s.x(i) = s0.x(i) * std::cos(w * t) + s0.v(i) / w * std::sin(w * t);
                s.v(i) = -s0.x(i) * w * std::sin(w * t) + s0.v(i) * std::cos(w * t);
            }
            return s;
        }
        const Eigen::Vector3d& xeq = r == Region::Drive ? m_xDrive : m_xBack;
        const Eigen::Vector3d q0 = m_phi.transpose() * m_m.asDiagonal() * (s0.x - xeq);
        const Eigen::Vector3d p0 = m_phi.transpose() * m_m.asDiagonal() * s0.v;
        Eigen::Vector3d q, p;
        for (int n = 0; n < 3; ++n) {
            const double w = m_omega(n);
            q(n) = q0(n) * std::cos(w * t) + p0(n) / w * std::sin(w * t);
            p(n) = -q0(n) * w * std::sin(w * t) + p0(n) * std::cos(w * t);
        }
        s.x = xeq + m_phi * q;
        s.v = m_phi * p;
        return s;
    }

    struct Switch {
        double t;
        Region from, to;
    };

    /// Events and a dense evaluator on [0, tEnd].
    void run(State s0, double tEnd) {
        m_starts = {0.0};
        m_states = {s0};
        m_regions = {regionOf(delta(s0.x))};
        const double scanStep = 2.0 * std::numbers::pi / std::max(m_omega.maxCoeff(), 1.0) / 400.0;
        double t0 = 0.0;
        while (t0 < tEnd) {
            const Region r = m_regions.back();
            const State& s = m_states.back();
            // g(t) > 0 inside the region; the switch is its first root.
            auto g = [&](double t, double& threshold) {
                const double d = delta(advance(s, r, t).x);
                if (r == Region::Drive) return threshold = 0.0, d;
                if (r == Region::Back) return threshold = -m_B, -m_B - d;
                // gap: inside while -B <= d <= 0
                threshold = d > -0.5 * m_B ? 0.0 : -m_B;
                return std::min(-d, d + m_B);
            };
            double thr = 0.0;
            double a = 0.0, b = 0.0;
            bool found = false;
            while (t0 + b < tEnd + scanStep) {
                a = b;
                b += scanStep;
                if (g(b, thr) < 0) {
                    found = true;
                    break;
                }
            }
            if (!found) break;
            for (int it = 0; it < 200 && b - a > 0; ++it) {
                const double mid = 0.5 * (a + b);
                if (mid <= a || mid >= b) break;
                (g(mid, thr) < 0 ? b : a) = mid;
            }
            const double ts = 0.5 * (a + b);
            if (t0 + ts > tEnd) break;
            State next = advance(s, r, ts);
            const double d = delta(next.x);
            Region to = Region::Gap;
            if (r == Region::Gap) to = d > -0.5 * m_B ? Region::Drive : Region::Back;
            m_switches.push_back({t0 + ts, r, to});
            t0 += ts;
            m_starts.push_back(t0);
            m_states.push_back(next);
            m_regions.push_back(to);
        }
    }

    [[nodiscard]] State at(double t) const {
        std::size_t i = 0;
        while (i + 1 < m_starts.size() && t >= m_starts[i + 1]) ++i;
        return advance(m_states[i], m_regions[i], t - m_starts[i]);
    }
    [[nodiscard]] const std::vector<Switch>& switches() const { return m_switches; }
    [[nodiscard]] Eigen::Vector3d driveEquilibrium() const { return m_xDrive; }

  private:
    Eigen::Vector3d m_m, m_e, m_F, m_omega, m_xDrive, m_xBack;
    Eigen::Matrix3d m_Kb, m_phi;
    double m_B;  // the mesh stiffness k lives in the two equilibria and the modes
    std::vector<double> m_starts;
    std::vector<State> m_states;
    std::vector<Region> m_regions;
    std::vector<Switch> m_switches;
};

struct Case {
    Scene scene;
    ResponseSpec spec;
    ExactBacklashOscillator exact;
};

/// Sec. 5 bodies (dimensionless, J_e = 1), constant mesh stiffness, preload F = 0.05 k-bar B,
/// backlash B = 1e-3, kicked from the static solution so that it flies through the gap into
/// back contact and returns.
Case makeCase(double V) {
    Scene s = presetScene("liu-parker-sec5");
    s.friction.mu = 0;
    s.friction.beta = 0;
    s.mesh.epsilon = 0;
    s.damping.zeta = 0;
    s.effects.damping = false;
    s.effects.contactLoss = true;
    const double B = 1e-3;
    s.load.backlash = B;
    const double F = 0.05 * s.mesh.kMean * B;
    s.load.torque = F * s.pinion.baseRadius;  // F = T1 / r1
    const GearPairModel model(s);
    const Eigen::Vector3d m(model.geometry().Je, s.pinion.mass, s.gear.mass);
    ExactBacklashOscillator exact(m, s.mesh.kMean, s.pinion.ky, s.gear.ky, F, B);
    ResponseSpec sp;
    sp.fm = 1.0;
    sp.periods = 6.0;
    sp.model = ResponseModel::Nonlinear;
    sp.initial = InitialKind::Given;
    const Eigen::Vector3d x0 = exact.driveEquilibrium();
    const int dof[3] = {0, 2, 4};
    for (int i = 0; i < 3; ++i) sp.initialDisplacement[dof[i]] = x0(i);
    sp.initialVelocity[0] = -V;
    sp.samplesPerPeriod = 40;
    State s0{x0, Eigen::Vector3d(-V, 0.0, 0.0)};
    exact.run(s0, sp.periods / sp.fm);
    return {s, sp, exact};
}

// Tolerances from each method's own accuracy knob. Both make a local relative error of about
// their tolerance per step (piecewise: the Taylor truncation taylorTol = 1e-13 of its maps and
// event expansions; reference: ARKODE's rtol = 1e-10); over the run's ~100 impacts and ~1e3
// steps it accumulates and is amplified at each switch by the ratio of the speeds on both
// sides. Event times (relative to T) within 10x the tolerance, states (relative to the
// amplitude) within 100x. Achieved (printed): piecewise 2.1e-14 T / 1.5e-13 / 3.4e-13,
// reference 4.6e-11 T / 3.4e-10 / 8.1e-10 (events / states / velocities): 12x to 65x inside.
constexpr double kTaylorTol = 1e-13;
constexpr double kRtol = 1e-10;
struct Tolerances {
    double event, state;
};
constexpr Tolerances kPiecewiseTol{10 * kTaylorTol, 100 * kTaylorTol};
constexpr Tolerances kReferenceTol{10 * kRtol, 100 * kRtol};

TEST(ContactReference, ExactBacklashOscillatorThroughBothIntegrators) {
    Case c = makeCase(0.05);
    const auto& sw = c.exact.switches();
    // The kick reaches back contact and returns: drive -> gap -> back -> gap -> drive ...
    ASSERT_GE(sw.size(), 8u);
    int backs = 0;
    for (const auto& e : sw) backs += e.to == Region::Back;
    ASSERT_GE(backs, 2);
    for (ResponseMethod method : {ResponseMethod::Piecewise, ResponseMethod::Reference}) {
        ResponseSpec sp = c.spec;
        sp.method = method;
        sp.rtol = kRtol;
        sp.taylorTol = kTaylorTol;
        const Tolerances tol = method == ResponseMethod::Piecewise ? kPiecewiseTol : kReferenceTol;
        const ResponseResult r = simulateResponse(c.scene, sp);
        const char* name = method == ResponseMethod::Piecewise ? "piecewise" : "reference";
        ASSERT_EQ(r.status, ResponseStatus::Ok) << name << ": " << r.message;
        ASSERT_EQ(r.events.size(), sw.size()) << name;
        double worstT = 0, worstX = 0, worstV = 0;
        for (std::size_t i = 0; i < sw.size(); ++i) {
            EXPECT_EQ(r.events[i].from, static_cast<int>(sw[i].from)) << name << " event " << i;
            EXPECT_EQ(r.events[i].to, static_cast<int>(sw[i].to)) << name << " event " << i;
            worstT = std::max(worstT, std::abs(r.events[i].t - sw[i].t) / r.period);
        }
        double xScale = 0, vScale = 0;
        for (const auto& smp : r.samples) {
            const State ex = c.exact.at(smp.t);
            xScale = std::max(xScale, ex.x.cwiseAbs().maxCoeff());
            vScale = std::max(vScale, ex.v.cwiseAbs().maxCoeff());
        }
        for (const auto& smp : r.samples) {
            const State ex = c.exact.at(smp.t);
            const int dof[3] = {0, 2, 4};
            for (int i = 0; i < 3; ++i) {
                worstX = std::max(worstX, std::abs(smp.x[dof[i]] - ex.x(i)) / xScale);
                worstV = std::max(worstV, std::abs(smp.v[dof[i]] - ex.v(i)) / vScale);
            }
            const int expected = static_cast<int>(c.exact.regionOf(c.exact.delta(ex.x)));
            for (int g : smp.contact) EXPECT_EQ(g, expected) << name << " t=" << smp.t;
        }
        std::printf(
            "[contact-reference] %s: %zu events, worst event time %.2e T, state %.2e, velocity "
            "%.2e\n",
            name, sw.size(), worstT, worstX, worstV);
        EXPECT_LT(worstT, tol.event) << name;
        EXPECT_LT(worstX, tol.state) << name;
        EXPECT_LT(worstV, tol.state) << name;
    }
}

}  // namespace
}  // namespace strutt

namespace strutt {
namespace {

// The analytic impact of response_test_support.h (ResponseContact.AnalyticImpactEventCountIsExact,
// PiecewiseResponse.AnalyticImpactTimes) treats the pair as one DOF: y1, y2 on masses of 1e12.
// Both integrators sit 6.5e-10 off its closed-form event times, and those tests allow 1e-9. The
// exact three-DOF solution of the same scene shows where the offset comes from: every impact
// excites y1, y2 a little (|y| ~ 1e-15), the excitation accumulates, and dividing its share of
// delta by the flight speed V = 0.01 shifts the flight times by a growing 1e-13 .. 1e-11. So the
// offset is the closed form's, not the integrators': against the exact solution they are within
// the tolerances of ExactBacklashOscillatorThroughBothIntegrators.
TEST(ContactReference, AnalyticImpactOffsetIsTheOneDofApproximation) {
    const auto ic = responsetest::analyticImpact(1e-3, 0.01);
    const Scene& s = ic.scene;
    const GearPairModel model(s);
    const Eigen::Vector3d m(model.geometry().Je, s.pinion.mass, s.gear.mass);
    ExactBacklashOscillator exact(m, s.mesh.kMean, s.pinion.ky, s.gear.ky, 0.0, s.load.backlash);
    exact.run(State{Eigen::Vector3d(ic.spec.initialDisplacement[0], 0, 0),
                    Eigen::Vector3d(ic.spec.initialVelocity[0], 0, 0)},
              ic.spec.periods / ic.spec.fm);
    const auto& sw = exact.switches();
    ASSERT_EQ(sw.size(), ic.eventTimes.size());
    double closedFormOffset = 0;
    for (std::size_t i = 0; i < sw.size(); ++i)
        closedFormOffset = std::max(closedFormOffset, std::abs(sw[i].t - ic.eventTimes[i]));
    for (ResponseMethod method : {ResponseMethod::Piecewise, ResponseMethod::Reference}) {
        ResponseSpec sp = ic.spec;
        sp.method = method;
        sp.rtol = kRtol;
        sp.taylorTol = kTaylorTol;
        const Tolerances tol = method == ResponseMethod::Piecewise ? kPiecewiseTol : kReferenceTol;
        const ResponseResult r = simulateResponse(s, sp);
        ASSERT_EQ(r.status, ResponseStatus::Ok) << r.message;
        ASSERT_EQ(r.events.size(), sw.size());
        double worst = 0;
        for (std::size_t i = 0; i < sw.size(); ++i)
            worst = std::max(worst, std::abs(r.events[i].t - sw[i].t) / r.period);
        std::printf(
            "[contact-reference] impact scene, %s: worst event time vs exact %.2e T (closed form "
            "off by %.2e)\n",
            method == ResponseMethod::Piecewise ? "piecewise" : "reference", worst,
            closedFormOffset);
        EXPECT_LT(worst, tol.event);
    }
    // The closed form's own error: well above both integrators' and below the 1e-9 those tests
    // allow.
    EXPECT_GT(closedFormOffset, 1e-10);
    EXPECT_LT(closedFormOffset, 1e-9);
}

}  // namespace
}  // namespace strutt
