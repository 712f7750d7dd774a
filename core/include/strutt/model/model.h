#pragma once
// Assembly of the equations of motion (Eq. 13) from a Scene, only for the effects it switches
// on. DOF order of the full model is [u, x1, y1, x2, y2] (MODEL-NOTES.md). The off-line-of-
// action translations x1, x2 never feed back into (u, y1, y2): the monodromy is block
// triangular, so stability is decided on the rotational block alone.

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "strutt/model/mesh.h"
#include "strutt/model/periodic_system.h"
#include "strutt/scene/scene.h"

namespace strutt {

/// Which DOFs to assemble.
enum class Block {
    Rotational,  ///< u, y1, y2 (6 states): enough for stability
    Full,        ///< u, x1, y1, x2, y2 (10 states): needs effects.translations
};

/// Modal data of the mesh-averaged system (k_m -> k-bar, Eq. 14), full 5-DOF model.
struct ModalData {
    std::vector<double> omega;      ///< rad / time unit, rotational modes first (ascending),
                                    ///< then x1, x2 translational modes
    std::vector<double> frequency;  ///< omega / 2 pi
    Eigen::MatrixXd shapes;         ///< columns: mass-normalised modes (5 x 5), same order
    std::vector<bool> rotational;   ///< per mode
    Eigen::MatrixXd E;              ///< Eq. (32), E_nr = delta_n delta_r
    Eigen::MatrixXd D;              ///< Eq. (32); rows n >= 4 use the x1/x2 components
    std::vector<double> meshEnergyFraction;  ///< k-bar delta_n^2 / omega_n^2 per mode
};

/// The fm-independent part of a gear pair, built once and shared (const) across threads.
class GearPairModel {
public:
    /// Throws std::invalid_argument listing validate() errors for an invalid scene or for a
    /// scene that is not a gear pair.
    explicit GearPairModel(const Scene& scene);

    [[nodiscard]] const Scene& scene() const { return m_scene; }
    [[nodiscard]] const MeshGeometry& geometry() const { return m_geometry; }
    [[nodiscard]] const MeshWaveform& waveform() const { return m_waveform; }
    [[nodiscard]] const ModalData& modes() const { return m_modes; }
    /// Full 5 x 5 matrices of Eq. (13): M, C (modal damping, zero if off), K-bar.
    [[nodiscard]] const Eigen::MatrixXd& massMatrix() const { return m_M; }
    [[nodiscard]] const Eigen::MatrixXd& dampingMatrix() const { return m_C; }
    [[nodiscard]] const Eigen::MatrixXd& meanStiffnessMatrix() const { return m_Kbar; }
    /// The block a scene needs by default: Full when translations are on.
    [[nodiscard]] Block defaultBlock() const;
    /// Effective friction coefficient in L_m, L_mu (0 if the friction moment is off).
    [[nodiscard]] double effectiveMu() const;

    /// Periodic linear system (Gamma_i = 1) at mesh frequency fm (period 1 / fm).
    /// Precondition: fm > 0; Block::Full requires effects.translations.
    [[nodiscard]] PeriodicSystem periodicSystem(double fm, Block block) const;

    /// Full-model DOF indices of a block.
    [[nodiscard]] static std::vector<int> blockDofs(Block block);

private:
    Scene m_scene;
    MeshGeometry m_geometry;
    MeshWaveform m_waveform;
    ModalData m_modes;
    Eigen::MatrixXd m_M, m_C, m_Kbar;
    // The fm-independent parts of periodicSystem, prepared once per model (a chart line along
    // fm shares one model): the mesh polynomials of each waveform segment and the constant
    // matrices of Eq. (13), K_b, e e^T, e_u e^T, (e_x2 - e_x1) e^T, and diag(M)^-1.
    std::vector<MeshPolynomials> m_polynomials;
    Eigen::Matrix<double, 5, 5> m_Kb, m_Emesh, m_Fmoment, m_Hforce;
    Eigen::Matrix<double, 5, 1> m_mInv;
};

/// Modal analysis of a gear-pair scene (Eq. 14, 32).
[[nodiscard]] ModalData modalAnalysis(const Scene& scene);

/// The periodic system of any scene: a gear pair at fm (default block), or a Hill equation
/// (which has its own period and ignores fm).
[[nodiscard]] PeriodicSystem periodicSystem(const Scene& scene, double fm);

/// Hill equations as piecewise-polynomial systems: Meissner and sawtooth exactly; Mathieu's
/// cos 2t by Taylor polynomials on short pieces, truncated below 1e-17 relative.
[[nodiscard]] PeriodicSystem hillSystem(const Scene& scene);

}  // namespace strutt
