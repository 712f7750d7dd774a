#pragma once
// Contact states of the tooth pairs of Eq. (13) with surface deviations g_i and backlash B.
// Internal to strutt_core; shared by the ARKODE path (response.cpp) and the piecewise
// propagator (piecewise_response.cpp).
//
// MODEL-NOTES: the tooth force of pair i is k_i (delta - g_i) in drive contact (delta > g_i),
// 0 in the gap and k_i (delta - g_i + B) in back contact (delta < g_i - B). Every pair sees the
// same deflection delta = u + y1 - y2, so the states of all pairs are functions of delta alone:
// the thresholds g_i and g_i - B cut the delta axis into intervals, and each interval fixes
// Gamma_i of every pair. The integrators hold an interval index as their contact state and stop
// where delta leaves it. With all g_i = 0 (the paper) the levels are {0, -B} and the intervals
// drive (0), gap (1), back (2); with B = 0 the two levels merge and there is no gap.
#include <vector>

#include "strutt/model/mesh.h"
#include "strutt/response/response.h"
#include "strutt/scene/scene.h"

namespace strutt::detail {

// Pairs are indexed as in MeshSegment::pairs (piece index j, 0 = newest); their 1-based pair
// numbers, which Scene::mesh.surfaceDeviation uses, follow model/mesh_pairs.h: pair 1 is the pair
// at the pitch point at phase 0, pair 2 the one a base pitch behind, then the pairs ahead, then
// (gamma < 0) the one two base pitches behind.

class ContactLevels {
public:
    /// g_j for the piece indices j = 0 .. pairCount - 1 of buildMeshWaveform(scene) from
    /// scene.mesh.surfaceDeviation.
    ContactLevels(const Scene& scene, int pairCount);

    [[nodiscard]] int intervals() const { return static_cast<int>(m_levels.size()) + 1; }
    /// Upper / lower end of interval iv (+-infinity at the ends).
    [[nodiscard]] double upper(int iv) const;
    [[nodiscard]] double lower(int iv) const;
    /// Gamma (+1 drive, 0 gap, -1 back) of piece j while delta is in interval iv.
    [[nodiscard]] int gamma(int iv, int j) const;
    /// Offset o of the force k_j (delta - o) of pair j in interval iv (g_j or g_j - B; 0 in the gap).
    [[nodiscard]] double offset(int iv, int j) const;
    /// Deviation g_j of piece j.
    [[nodiscard]] double deviation(int j) const { return m_g[static_cast<std::size_t>(j)]; }
    [[nodiscard]] double maxAbsDeviation() const;
    /// All g_j equal: one separation state shared by every pair (the paper's case g_j = 0).
    [[nodiscard]] bool shared() const { return m_shared; }
    [[nodiscard]] int pairCount() const { return static_cast<int>(m_g.size()); }
    /// The interval of delta with the band rule: within `band` of a cluster of levels (levels
    /// closer than 2 band to each other chain into one), the direction of motion decides (above
    /// the cluster when dv > 0, below when dv < 0, `previous` when dv = 0).
    [[nodiscard]] int classify(double d, double dv, double band, int previous) const;
    /// The interval entered when delta leaves iv downwards (down = true) or upwards, skipping
    /// intervals narrower than 2 band (as classify does).
    [[nodiscard]] int across(int iv, bool down, double band) const;
    /// Some pair in the mesh on this segment is not in drive contact in interval iv.
    [[nodiscard]] bool loss(int iv, const MeshSegment& segment) const;
    /// Gamma of the 1-based pair numbers 1 .. min(pairCount, 3) in interval iv (ResponseSample order).
    [[nodiscard]] std::vector<int> contactVector(int iv, int outputPairs) const;
    /// The ContactEvents of a change from interval a to b at time t: one event with pair = 0
    /// when the state is shared, else one per pair whose Gamma changes. Returns the number added.
    int appendEvents(double t, int a, int b, std::vector<ContactEvent>& out) const;

private:
    std::vector<double> m_g;       // per piece index
    std::vector<int> m_piece;      // piece index of pair number n + 1
    std::vector<double> m_levels;  // distinct thresholds, descending
    double m_B = 0.0;
    bool m_shared = true;
};

}  // namespace strutt::detail
