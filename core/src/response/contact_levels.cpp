// Contact states of the tooth pairs as intervals of the deflection (see contact_levels.h).
#include "response/contact_levels.h"

#include "model/mesh_pairs.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace strutt::detail {

ContactLevels::ContactLevels(const Scene& scene, int pairCount) : m_B(scene.load.backlash) {
    const auto& dev = scene.mesh.surfaceDeviation;
    const int count = std::max(pairCount, 1);
    m_piece = piecesByPairNumber(firstTrailingIndex(scene), count);
    m_g.assign(static_cast<std::size_t>(count), 0.0);
    for (std::size_t n = 0; n < m_piece.size() && n < dev.size(); ++n)
        m_g[static_cast<std::size_t>(m_piece[n])] = dev[n];
    for (double g : m_g) {
        m_levels.push_back(g);
        m_levels.push_back(g - m_B);
        if (g != m_g.front()) m_shared = false;
    }
    std::sort(m_levels.begin(), m_levels.end(), std::greater<>());
    m_levels.erase(std::unique(m_levels.begin(), m_levels.end()), m_levels.end());
}

double ContactLevels::upper(int iv) const {
    return iv == 0 ? std::numeric_limits<double>::infinity() : m_levels[static_cast<std::size_t>(iv - 1)];
}

double ContactLevels::lower(int iv) const {
    return iv >= static_cast<int>(m_levels.size()) ? -std::numeric_limits<double>::infinity()
                                                   : m_levels[static_cast<std::size_t>(iv)];
}

int ContactLevels::gamma(int iv, int j) const {
    const double g = m_g[static_cast<std::size_t>(j)];
    if (lower(iv) >= g) return 1;
    if (upper(iv) <= g - m_B) return -1;
    return 0;
}

double ContactLevels::offset(int iv, int j) const {
    const int G = gamma(iv, j);
    const double g = m_g[static_cast<std::size_t>(j)];
    return G > 0 ? g : (G < 0 ? g - m_B : 0.0);
}

double ContactLevels::maxAbsDeviation() const {
    double m = 0.0;
    for (double g : m_g) m = std::max(m, std::abs(g));
    return m;
}

int ContactLevels::classify(double d, double dv, double band, int previous) const {
    const int n = static_cast<int>(m_levels.size());
    int hi = -1, lo = -1;  // cluster of levels within band of d (indices, descending levels)
    for (int k = 0; k < n; ++k)
        if (std::abs(d - m_levels[static_cast<std::size_t>(k)]) <= band) {
            if (hi < 0) hi = k;
            lo = k;
        }
    if (hi < 0) {
        int iv = 0;
        while (iv < n && m_levels[static_cast<std::size_t>(iv)] > d) ++iv;
        return iv;
    }
    // Chain neighbours closer than 2 band: intervals that narrow have no room for a state.
    while (hi > 0 && m_levels[static_cast<std::size_t>(hi - 1)] - m_levels[static_cast<std::size_t>(hi)] <= 2.0 * band)
        --hi;
    while (lo + 1 < n && m_levels[static_cast<std::size_t>(lo)] - m_levels[static_cast<std::size_t>(lo + 1)] <= 2.0 * band)
        ++lo;
    if (dv > 0) return hi;      // the interval above the cluster
    if (dv < 0) return lo + 1;  // the interval below it
    return previous;
}

int ContactLevels::across(int iv, bool down, double band) const {
    const int n = static_cast<int>(m_levels.size());
    if (down) {
        int k = iv;  // the level crossed is m_levels[iv]
        while (k + 1 < n && m_levels[static_cast<std::size_t>(k)] - m_levels[static_cast<std::size_t>(k + 1)] <= 2.0 * band)
            ++k;
        return std::min(k + 1, n);
    }
    int k = iv - 1;  // the level crossed is m_levels[iv - 1]
    while (k > 0 && m_levels[static_cast<std::size_t>(k - 1)] - m_levels[static_cast<std::size_t>(k)] <= 2.0 * band) --k;
    return std::max(k, 0);
}

bool ContactLevels::loss(int iv, const MeshSegment& segment) const {
    for (std::size_t j = 0; j < segment.pairs.size(); ++j)
        if (segment.pairs[j].inContact && gamma(iv, static_cast<int>(j)) != 1) return true;
    return false;
}

std::vector<int> ContactLevels::contactVector(int iv, int outputPairs) const {
    std::vector<int> c;
    for (int p = 1; p <= outputPairs; ++p) {
        const auto n = static_cast<std::size_t>(p - 1);
        c.push_back(n < m_piece.size() ? gamma(iv, m_piece[n]) : 1);
    }
    return c;
}

int ContactLevels::appendEvents(double t, int a, int b, std::vector<ContactEvent>& out) const {
    if (a == b) return 0;
    if (m_shared) {
        out.push_back({t, gamma(a, 0), gamma(b, 0), 0});
        return 1;
    }
    int added = 0;
    for (int p = 1; p <= static_cast<int>(m_piece.size()); ++p) {  // pair numbers in order
        const int j = m_piece[static_cast<std::size_t>(p - 1)];
        const int ga = gamma(a, j), gb = gamma(b, j);
        if (ga != gb) {
            out.push_back({t, ga, gb, p});
            ++added;
        }
    }
    return added;
}

}  // namespace strutt::detail
