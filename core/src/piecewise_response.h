#pragma once
// Exact piecewise propagator of the rotational block of Eq. (13) with contact loss and backlash
// (docs/response-sweep.md). Internal to strutt_core; used by simulateResponse (method Piecewise)
// and runSweep.
//
// State: balanced and augmented, w = [x; v / s; ell] (x = u, y1, y2), with s the balance scale
// of the Floquet engine and ell a length scale, so that the constant forcing is a column of the
// first-order matrix and every one-step map is linear in w: w(t + h) = Phi w(t).
// Drive contact: x'' + Bm x' + A(tau) x = f (A of GearPairModel::periodicSystem, f = F / J_e on
// u). Gap: A -> A_gap = M^-1 K_bearing (constant). Back contact: the drive system in the shifted
// coordinate x + B e_u (K_bearing e_u = 0, e^T e_u = 1), so its map is S^-1 Phi_drive S.
#include <array>
#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "strutt/model.h"
#include "strutt/response.h"

namespace strutt::detail {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;
using Row7 = Eigen::Matrix<double, 1, 7>;

constexpr int kPwDrive = 1, kPwGap = 0, kPwBack = -1;

struct PiecewiseSettings {
    double fm = 1.0;
    bool nonlinear = true;
    bool load = true;
    double taylorTol = 1e-13;
    double maxStepNorm = 1.0;
    int samplesPerPeriod = 50;   ///< grid nodes at k T / n (states there are exact map outputs)
    int maxEventsPerPeriod = 1000;
    int maxStalledEvents = 50;
    bool quadrature = false;     ///< accumulate the Eq. (55) integrals and u extremes
    double uReference = 0.0;     ///< integrals are of u - uReference (avoids cancellation)
};

/// Integrals over time of one stretch (Gauss-Legendre 4 points per sub-step piece).
struct PwAccumulator {
    double time = 0.0;
    double intU = 0.0;    ///< int (u - uReference) dt
    double intU2 = 0.0;   ///< int (u - uReference)^2 dt
    double uMax = -1e300, uMin = 1e300;
    double lossTime = 0.0;  ///< time with Gamma != 1
    long long events = 0;
    void reset() { *this = PwAccumulator{}; }
};

class PiecewisePropagator {
public:
    PiecewisePropagator(const GearPairModel& model, const PiecewiseSettings& settings);

    /// Full-model order [u, x1, y1, x2, y2]; x1, x2 ignored. Sets the contact state by classify.
    void setState(const double x[5], const double v[5]);
    void getState(double x[5], double v[5]) const;
    [[nodiscard]] int mode() const { return m_mode; }
    [[nodiscard]] double time() const { return m_t; }
    [[nodiscard]] double period() const { return m_T; }
    [[nodiscard]] const Vec7& balancedState() const { return m_w; }
    [[nodiscard]] double lengthScale() const { return m_ell; }
    [[nodiscard]] double deflection() const { return m_w(0) + m_w(1) - m_w(2); }
    [[nodiscard]] double deflectionRate() const { return m_s * (m_w(3) + m_w(4) - m_w(5)); }
    [[nodiscard]] double u() const { return m_w(0); }
    /// Mesh force sum P_i at the current state (phase = time within the period).
    [[nodiscard]] double meshForce() const;

    /// Called at every sample node k T / samplesPerPeriod (k = 1..n within the period, the
    /// period end included) with the sample index within the period and the time.
    using SampleSink = std::function<void(int k, double t)>;

    /// Marches one mesh period (phase restarts at 0 at the end). False when the status is not
    /// Ok (then time() is where it stopped).
    bool advancePeriod(const SampleSink& sink = {});

    [[nodiscard]] ResponseStatus status() const { return m_status; }
    [[nodiscard]] const std::string& message() const { return m_message; }
    [[nodiscard]] const std::vector<ContactEvent>& events() const { return m_events; }
    void clearEvents() { m_events.clear(); }
    [[nodiscard]] long long eventCount() const { return m_eventCount; }
    PwAccumulator accumulator;  ///< filled when settings.quadrature
    [[nodiscard]] const ResponseCost& cost() const { return m_cost; }
    [[nodiscard]] double balanceScale() const { return m_s; }
    [[nodiscard]] int subStepsPerPeriod() const { return static_cast<int>(m_subs.size()); }

private:
    struct Sub {
        int seg = 0;
        double tau0 = 0.0;  ///< local time in the segment
        double h = 0.0;
        long long repeat = 1;  ///< identical consecutive sub-steps (constant segments)
        int sample = -1;    ///< sample index at the end of the last repeat, -1 if none
        int map = 0;        ///< index into m_maps (drive); gap maps in m_gapMaps
        int gapMap = 0;
    };
    struct Map {
        Mat7 phi;
        Eigen::Matrix<double, 4, 7> uRows, dRows;  ///< u and delta at the Gauss nodes
        Row7 ddStart, ddEnd;                       ///< delta'' at the sub-step ends
        double err = 0.0;
    };
    struct Expansion {
        int terms = 0;
        double H = 0.0;
        std::array<Vec7, 64> c;  ///< w(sigma) = sum c_k (sigma / H)^k
        [[nodiscard]] Vec7 at(double t) const;
        [[nodiscard]] Vec7 rateAt(double t) const;  ///< d w / d t (normalised t), divide by H
    };

    void buildGrid();
    Map buildMap(int seg, double tau0, double h, bool gap) const;
    void coefficients(int seg, double tau, bool gap, std::array<Eigen::Matrix3d, 3>& A, int& deg) const;
    void expand(const Vec7& w0, int seg, double tau, double H, int mode, Expansion& e);
    [[nodiscard]] double gValue(const Vec7& w, int which) const;
    [[nodiscard]] Vec7 applyMap(const Map& m, const Vec7& w, int mode) const;
    bool eventStep(const Sub& sub, double tau0);
    void accumulateRows(const Map& m, const Vec7& w, int mode, double h);
    void accumulateExpansion(const Expansion& e, double t1, int mode);
    /// Eq. (55) integrals, extremes and loss time from u at the 4 Gauss nodes of a piece of length len.
    void accumulateGauss(const std::array<double, 4>& uq, double len, int mode);
    void noteU(double u);
    void hermiteExtremes(const Vec7& wa, const Vec7& wb, double h);
    int classifyState(const Vec7& w, int previous) const;
    bool registerEvent(double t, int from, int to);

    const GearPairModel& m_model;
    PiecewiseSettings m_set;
    double m_T = 1.0;
    double m_s = 1.0, m_ell = 1.0, m_B = 0.0, m_band = 0.0, m_omegaMax = 1.0;
    Eigen::Matrix3d m_Bm, m_Agap;
    Eigen::Vector3d m_f;  ///< forcing (mass-normalised)
    std::vector<std::vector<Eigen::Matrix3d>> m_segA;  ///< per segment, time coefficients
    std::vector<double> m_segStart;                    ///< in time units
    std::vector<Sub> m_subs;
    std::vector<Map> m_maps, m_gapMaps;
    Vec7 m_w = Vec7::Zero();
    Vec7 m_shift = Vec7::Zero();  ///< B e_u in the balanced state
    int m_mode = kPwDrive;
    double m_t = 0.0;
    long long m_periodIndex = 0;
    ResponseStatus m_status = ResponseStatus::Ok;
    std::string m_message;
    std::vector<ContactEvent> m_events;
    long long m_eventCount = 0, m_eventsThisPeriod = 0;
    int m_stalled = 0;
    double m_lastEvent = -1.0;
    ResponseCost m_cost;
    Expansion m_exp;
};

}  // namespace strutt::detail
