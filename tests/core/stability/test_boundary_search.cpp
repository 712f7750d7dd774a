// locateBoundary: a verdict change along one parameter, against Mathieu's characteristic
// values (A&S 20.2, from the independent Hill-matrix reference of tests/core/reference).
#include <gtest/gtest.h>

#include <cmath>

#include "reference/hill_references.h"
#include "strutt/model/model.h"
#include "strutt/stability/boundary_search.h"

namespace strutt {
namespace {

ChartCell mathieuCell(double a, double q) {
    Scene s;
    s.model = ModelKind::Hill;
    s.hill.kind = HillKind::Mathieu;
    s.hill.a = a;
    s.hill.q = q;
    s.effects.damping = false;
    return evaluateCell([s] { return hillSystem(s); }, FloquetSettings{});
}

TEST(BoundarySearch, FindsMathieuTransitionCurvesToTheirCharacteristicValues) {
    // The first tongue at q = 0.5 lies between b1(q) ~ 0.455 and a1(q) ~ 1.458 (unstable inside).
    const double q = 0.5;
    const double a1 = testref::mathieuCharacteristicValue('a', 1, q);
    const double b1 = testref::mathieuCharacteristicValue('b', 1, q);
    const auto eval = [q](double a) { return mathieuCell(a, q); };
    const auto upper = locateBoundary(eval, 1.2, 1.7);
    ASSERT_TRUE(upper.has_value());
    EXPECT_NEAR(upper->value, a1, 1e-7);
    EXPECT_LE(upper->halfWidth, 1e-9);
    EXPECT_LT(upper->evaluations, 40);
    const auto lower = locateBoundary(eval, 0.2, 0.7);
    ASSERT_TRUE(lower.has_value());
    EXPECT_NEAR(lower->value, b1, 1e-7);
    // The order of the ends does not matter.
    const auto reversed = locateBoundary(eval, 1.7, 1.2);
    ASSERT_TRUE(reversed.has_value());
    EXPECT_NEAR(reversed->value, a1, 1e-7);
}

TEST(BoundarySearch, RefusesEndsOfTheSameVerdict) {
    const auto eval = [](double a) { return mathieuCell(a, 0.5); };
    EXPECT_FALSE(locateBoundary(eval, 2.0, 3.0).has_value());  // both stable
    EXPECT_FALSE(locateBoundary(eval, 0.8, 1.0).has_value());  // both inside the tongue
    EXPECT_FALSE(locateBoundary(eval, 1.0, 1.0).has_value());
}

}  // namespace
}  // namespace strutt
