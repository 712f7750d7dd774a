#pragma once
// The chart cells of tests/core/floquet/test_floquet_cell.cpp: presets, the Sec. 5 preset with
// friction on and off, an integer contact ratio, epsilon -> 0, the 10-state block, Hill scenes,
// and seeded random variants of the Sec. 5 preset.
#include <random>
#include <string>
#include <vector>

#include "strutt/floquet/floquet.h"
#include "strutt/model/model.h"
#include "strutt/scene/scene.h"
#include "strutt/scene/scene_io.h"

namespace strutt::cell_cases {

struct Case {
    std::string name;
    Scene scene;
    double fm = 11.4;
    double tol = 1e-8;
};

/// The Floquet settings a case is computed with (its tolerance, the defaults otherwise).
inline FloquetSettings settingsOf(const Case& c) {
    FloquetSettings st;
    st.tol = c.tol;
    return st;
}

inline std::vector<Case> cases() {
    std::vector<Case> out;
    const Scene sec5 = presetScene("liu-parker-sec5");
    for (double fm : {1.0, 3.1, 6.9, 11.4, 13.0})
        for (double tol : {1e-8, 1e-10})
            out.push_back({"sec5 fm " + std::to_string(fm), sec5, fm, tol});
    Scene frictionless = sec5;
    frictionless.friction.mu = 0.0;
    frictionless.friction.beta = 0.0;
    for (double fm : {2.0, 11.4}) out.push_back({"sec5 frictionless", frictionless, fm, 1e-8});
    Scene conservative = frictionless;
    conservative.effects.damping = false;
    out.push_back({"sec5 conservative", conservative, 11.4, 1e-10});
    Scene integer = sec5;
    integer.mesh.contactRatio = 2.0;
    for (double fm : {4.0, 11.4}) out.push_back({"sec5 c = 2", integer, fm, 1e-8});
    Scene flat = sec5;
    flat.mesh.epsilon = 1e-9;
    for (double fm : {5.0, 11.4}) out.push_back({"sec5 epsilon 1e-9", flat, fm, 1e-8});
    flat.mesh.epsilon = 0.0;
    out.push_back({"sec5 epsilon 0", flat, 11.4, 1e-10});
    Scene full = sec5;
    full.effects.translations = true;
    for (double fm : {7.5, 11.4}) out.push_back({"sec5 translations", full, fm, 1e-8});
    out.push_back({"table1", presetScene("liu-parker-table1"), 3000.0, 1e-8});
    for (const char* hill : {"mathieu", "meissner", "sawtooth"})
        out.push_back({hill, presetScene(hill), 1.0, 1e-10});
    std::mt19937 random(20261217);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 12; ++i) {
        Scene s = sec5;
        s.mesh.epsilon = 0.4 * u(random);
        s.friction.mu = 0.15 * u(random);
        s.friction.beta = 0.5 * s.friction.mu;
        s.mesh.contactRatio = 1.1 + 1.4 * u(random);
        s.mesh.gamma = 0.9 * u(random);
        s.damping.zeta = 0.03 * u(random);
        const double fm = 1.0 + 12.0 * u(random);
        out.push_back({"random " + std::to_string(i), s, fm, i % 2 == 0 ? 1e-8 : 1e-10});
    }
    return out;
}

}  // namespace strutt::cell_cases
