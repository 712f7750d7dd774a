#include "strutt/model/model.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace strutt {
namespace {

// Full-model DOF indices, order [u, x1, y1, x2, y2].
constexpr int kU = 0, kX1 = 1, kY1 = 2, kX2 = 3, kY2 = 4;

/// Mesh deflection direction: delta = u + y1 - y2 = e^T x.
Eigen::VectorXd deflectionVector() {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(5);
    e(kU) = 1.0;
    e(kY1) = 1.0;
    e(kY2) = -1.0;
    return e;
}

Eigen::VectorXd unit(int i) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(5);
    v(i) = 1.0;
    return v;
}

void requireValid(const Scene& scene) {
    if (scene.model != ModelKind::GearPair)
        throw std::invalid_argument("GearPairModel: the scene is not a gear pair");
    const auto errors = validate(scene);
    if (!errors.empty()) throw std::invalid_argument(formatErrors(errors));
}

Eigen::MatrixXd buildMassMatrix(const Scene& s, const MeshGeometry& g) {
    Eigen::VectorXd m(5);
    m << g.Je, s.pinion.mass, s.pinion.mass, s.gear.mass, s.gear.mass;
    return m.asDiagonal();
}

Eigen::MatrixXd buildMeanStiffness(const Scene& s) {
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(5, 5);
    K(kX1, kX1) = s.pinion.kx;
    K(kY1, kY1) = s.pinion.ky;
    K(kX2, kX2) = s.gear.kx;
    K(kY2, kY2) = s.gear.ky;
    const Eigen::VectorXd e = deflectionVector();
    K += s.mesh.kMean * e * e.transpose();  // k_m -> k-bar (Eq. 14)
    return K;
}

}  // namespace

ModalData modalAnalysis(const Scene& scene) {
    requireValid(scene);
    const MeshGeometry g = meshGeometry(scene);
    const Eigen::MatrixXd M = buildMassMatrix(scene, g);
    const Eigen::MatrixXd K = buildMeanStiffness(scene);
    ModalData md;
    md.shapes = Eigen::MatrixXd::Zero(5, 5);

    // K-bar is block diagonal: (u, y1, y2) and x1, x2 separately (Eq. 14). Solving the blocks
    // apart keeps the mode families unmixed even when a translational frequency coincides
    // with a rotational one.
    const std::vector<int> rot = GearPairModel::blockDofs(Block::Rotational);
    Eigen::Matrix3d Kr, Mr;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            Kr(a, b) = K(rot[a], rot[b]);
            Mr(a, b) = M(rot[a], rot[b]);
        }
    const Eigen::Vector3d mInvSqrt = Mr.diagonal().cwiseSqrt().cwiseInverse();
    const Eigen::Matrix3d S = mInvSqrt.asDiagonal() * Kr * mInvSqrt.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
    for (int n = 0; n < 3; ++n) {
        Eigen::Vector3d v = mInvSqrt.asDiagonal() * es.eigenvectors().col(n);  // mass-normalised
        if (v(0) < 0) v = -v;  // convention: u component positive
        for (int a = 0; a < 3; ++a) md.shapes(rot[a], n) = v(a);
        md.omega.push_back(std::sqrt(std::max(es.eigenvalues()(n), 0.0)));
        md.rotational.push_back(true);
    }
    const int xs[2] = {kX1, kX2};
    for (int t = 0; t < 2; ++t) {
        const int i = xs[t];
        md.shapes(i, 3 + t) = 1.0 / std::sqrt(M(i, i));
        md.omega.push_back(std::sqrt(K(i, i) / M(i, i)));
        md.rotational.push_back(false);
    }
    for (double w : md.omega) md.frequency.push_back(w / (2.0 * std::numbers::pi));

    // Eq. (32): delta_n = phi_n1 + phi_n3 - phi_n5 (mesh deflection of mode n).
    const Eigen::VectorXd e = deflectionVector();
    const Eigen::VectorXd delta = md.shapes.transpose() * e;
    md.E = delta * delta.transpose();
    md.D = Eigen::MatrixXd::Zero(5, 5);
    for (int n = 0; n < 5; ++n) {
        // Rotational rows: the DTE component phi_n1. Translational rows (MODEL-NOTES): the
        // x1 / x2 component with the sign of L's x rows, phi_n^T L phi_r = -D_nr L_mu.
        const double factor = md.rotational[n] ? md.shapes(kU, n)
                                               : md.shapes(kX1, n) - md.shapes(kX2, n);
        for (int r = 0; r < 5; ++r) md.D(n, r) = factor * delta(r);
    }
    for (int n = 0; n < 5; ++n) {
        const double w2 = md.omega[n] * md.omega[n];
        md.meshEnergyFraction.push_back(w2 > 0 ? scene.mesh.kMean * delta(n) * delta(n) / w2 : 0);
    }
    return md;
}

GearPairModel::GearPairModel(const Scene& scene) : m_scene(scene) {
    requireValid(scene);
    m_geometry = meshGeometry(scene);
    m_waveform = buildMeshWaveform(scene);
    m_modes = modalAnalysis(scene);
    m_M = buildMassMatrix(scene, m_geometry);
    m_Kbar = buildMeanStiffness(scene);
    m_C = Eigen::MatrixXd::Zero(5, 5);
    if (scene.effects.damping && scene.damping.zeta > 0) {
        // C = M Phi diag(2 zeta omega_n) Phi^T M (MODEL-NOTES), mass-normalised Phi.
        Eigen::VectorXd d(5);
        for (int n = 0; n < 5; ++n) d(n) = 2.0 * scene.damping.zeta * m_modes.omega[n];
        m_C = m_M * m_modes.shapes * d.asDiagonal() * m_modes.shapes.transpose() * m_M;
    }
    // K + L of Eq. (13) = K_b + k_m e e^T + L_m e_u e^T + L_mu (e_x2 - e_x1) e^T.
    const Eigen::VectorXd e = deflectionVector();
    m_Emesh = e * e.transpose();
    m_Fmoment = unit(kU) * e.transpose();
    m_Hforce = (unit(kX2) - unit(kX1)) * e.transpose();
    m_Kb.setZero();
    m_Kb.diagonal() << 0.0, m_scene.pinion.kx, m_scene.pinion.ky, m_scene.gear.kx, m_scene.gear.ky;
    m_mInv = m_M.diagonal().cwiseInverse();
    const double mu = effectiveMu();
    for (const MeshSegment& seg : m_waveform.segments) m_polynomials.push_back(meshPolynomials(seg, m_geometry, mu));
}

Block GearPairModel::defaultBlock() const {
    return m_scene.effects.translations ? Block::Full : Block::Rotational;
}

double GearPairModel::effectiveMu() const {
    return m_scene.effects.frictionMoment ? m_scene.friction.mu : 0.0;
}

std::vector<int> GearPairModel::blockDofs(Block block) {
    if (block == Block::Rotational) return {kU, kY1, kY2};
    return {kU, kX1, kY1, kX2, kY2};
}

PeriodicSystem GearPairModel::periodicSystem(double fm, Block block) const {
    if (!(fm > 0) || !std::isfinite(fm))
        throw std::invalid_argument("periodicSystem: fm must be positive and finite");
    if (block == Block::Full && !m_scene.effects.translations)
        throw std::invalid_argument("periodicSystem: Block::Full needs effects.translations");
    static const char* kNames[5] = {"u", "x1", "y1", "x2", "y2"};
    static constexpr int kRotational[3] = {kU, kY1, kY2}, kFull[5] = {kU, kX1, kY1, kX2, kY2};
    const int* idx = block == Block::Rotational ? kRotational : kFull;
    const int n = block == Block::Rotational ? 3 : 5;
    const double T = 1.0 / fm;

    PeriodicSystem sys;
    sys.dofs = n;
    sys.period = T;
    for (int a = 0; a < n; ++a) sys.dofNames.emplace_back(kNames[idx[a]]);
    sys.B.resize(n, n);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) sys.B(a, b) = m_mInv(idx[a]) * m_C(idx[a], idx[b]);

    // A_j = M^-1 (K + L)_j restricted to the block: the mesh polynomials (prepared per model)
    // times T^-j, elementwise in the order (km E + Lm F) + Lmu H (+ K_b for j = 0).
    sys.segments.reserve(m_waveform.segments.size());
    for (std::size_t si = 0; si < m_waveform.segments.size(); ++si) {
        const MeshPolynomials& poly = m_polynomials[si];
        PolySegment ps;
        ps.h = m_waveform.segments[si].length() * T;
        int degree = 0;
        for (int j = 0; j < 3; ++j)
            if (poly.km[j] != 0.0 || poly.Lm[j] != 0.0 || (block == Block::Full && poly.Lmu[j] != 0.0))
                degree = j;
        ps.A.reserve(static_cast<std::size_t>(degree + 1));
        for (int j = 0; j <= degree; ++j) {
            const double scale = std::pow(T, -j);  // d/d(phase) -> d/dt
            const double cm = poly.km[j] * scale, cf = poly.Lm[j] * scale, ch = poly.Lmu[j] * scale;
            Eigen::MatrixXd A(n, n);
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b) {
                    const int ia = idx[a], ib = idx[b];
                    double k = cm * m_Emesh(ia, ib) + cf * m_Fmoment(ia, ib) + ch * m_Hforce(ia, ib);
                    if (j == 0) k += m_Kb(ia, ib);
                    A(a, b) = m_mInv(ia) * k;
                }
            ps.A.push_back(std::move(A));
        }
        sys.segments.push_back(std::move(ps));
    }
    return sys;
}

PeriodicSystem periodicSystem(const Scene& scene, double fm) {
    if (scene.model == ModelKind::Hill) return hillSystem(scene);
    const GearPairModel model(scene);
    return model.periodicSystem(fm, model.defaultBlock());
}

}  // namespace strutt
