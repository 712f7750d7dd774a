// MeshView on geometry scenes (issue #12 item 6): the gears in mesh drawn from core's
// involute geometry, true to scale, with the path of contact A-E and the single-contact zone
// B-D; lumped scenes keep the four-panel view.
#include <gtest/gtest.h>

#include <QDir>
#include <QImage>
#include <cmath>
#include <numbers>

#include "strutt/geometry/spur.h"
#include "strutt/scene/scene_geometry.h"
#include "strutt/scene/scene_io.h"
#include "strutt/ui/views/mesh_view.h"

namespace strutt::ui::test {
namespace {

QString gearsOutput(const QString& name) {
    return QDir(QStringLiteral(STRUTT_TEST_OUTPUT_DIR)).filePath(name);
}

struct Extent {
    int minX = 1 << 30, maxX = -1, minY = 1 << 30, maxY = -1;
    long long count = 0;
    void add(int x, int y) {
        minX = std::min(minX, x);
        maxX = std::max(maxX, x);
        minY = std::min(minY, y);
        maxY = std::max(maxY, y);
        ++count;
    }
};

TEST(MeshViewGears, GeometryScenesDrawThePairFromCoreGeometry) {
    const Scene fzg = presetScene("fzg-type-c");
    MeshView view;
    view.setScene(fzg);
    ASSERT_TRUE(view.message().isEmpty()) << view.message().toStdString();
    ASSERT_TRUE(view.gearGeometry().has_value());
    const auto expected = geometry::spurGeometry(fzg.geometry->design);
    EXPECT_EQ(view.gearGeometry()->contactRatio, expected.contactRatio);
    EXPECT_EQ(view.gearGeometry()->path.E, expected.path.E);
    EXPECT_EQ(view.gearGeometry()->centreDistance, expected.centreDistance);

    const QString file = gearsOutput(QStringLiteral("mesh-gears-fzg-type-c.png"));
    ASSERT_TRUE(writeExportPng(file, view, QSize(1400, 1000), 96));
    const QImage img(file);
    ASSERT_FALSE(img.isNull());
    // True to scale: one scale for x and y. The pinion's fill (its teeth at 90 and 270 degrees
    // reach the tip circle) gives the scale from its height 2 r_a1; the gear's height is then
    // 2 r_a2 and the pair's width (pinion's left tip to gear's right tip) r_a1 + a + r_a2, each
    // within 0.6 % (the scale comes from a ~300 px height whose ends are antialiased outline:
    // +-1 px each).
    const QColor fill1(0xc6, 0xd8, 0xef), fill2(0xf3, 0xd9, 0xb8);
    Extent pinion, gear;
    for (int y = 0; y < img.height() * 0.6; ++y)
        for (int x = 0; x < img.width() / 2; ++x) {
            const QColor c = img.pixelColor(x, y);
            if (c == fill1) pinion.add(x, y);
            if (c == fill2) gear.add(x, y);
        }
    ASSERT_GT(pinion.count, 1000);
    ASSERT_GT(gear.count, 1000);
    const double ra1 = expected.tipRadius[0], ra2 = expected.tipRadius[1];
    // The extreme points of the tip lands, tooth t of gear i centred on theta_i + 2 pi t / z
    // with pair 1 at the pitch point C (theta_1 = -psi_1(r_w1), theta_2 = pi - psi_2(r_w2)).
    const auto& d = fzg.geometry->design;
    const double aw = expected.workingPressureAngle;
    const double theta[2] = {
        -geometry::halfThicknessAngle(d, expected, 0, expected.baseRadius[0] / std::cos(aw)),
        std::numbers::pi -
            geometry::halfThicknessAngle(d, expected, 1, expected.baseRadius[1] / std::cos(aw))};
    const auto extreme = [&](int i, auto f) {  // max of f(angle) over the tip lands
        const double psiTip = geometry::halfThicknessAngle(
            d, expected, i, expected.tipRadius[static_cast<std::size_t>(i)]);
        double best = -2;
        for (int t = 0; t < d.teeth[static_cast<std::size_t>(i)]; ++t)
            for (int j = 0; j <= 200; ++j)
                best = std::max(
                    best,
                    f(theta[i] + 2 * std::numbers::pi * t / d.teeth[static_cast<std::size_t>(i)] +
                      psiTip * (2.0 * j / 200 - 1)));
        return best;
    };
    const auto sinOf = [](double a) { return std::sin(a); };
    const auto minusSin = [](double a) { return -std::sin(a); };
    const auto cosOf = [](double a) { return std::cos(a); };
    const auto minusCos = [](double a) { return -std::cos(a); };
    const double pinionHeight = ra1 * (extreme(0, sinOf) + extreme(0, minusSin));
    const double px = (pinion.maxY - pinion.minY + 1) / pinionHeight;  // pixels per metre
    EXPECT_NEAR(gear.maxY - gear.minY + 1, ra2 * (extreme(1, sinOf) + extreme(1, minusSin)) * px,
                0.006 * (gear.maxY - gear.minY));
    EXPECT_NEAR(
        gear.maxX - pinion.minX + 1,
        (ra1 * extreme(0, minusCos) + expected.centreDistance + ra2 * extreme(1, cosOf)) * px,
        0.006 * (gear.maxX - pinion.minX));

    // The single-contact zone B-D (red) lies inside the path of contact A-E (green).
    Extent red, green;
    for (int y = 0; y < img.height() * 0.5; ++y)
        for (int x = 0; x < img.width() / 2; ++x) {
            const QColor c = img.pixelColor(x, y);
            if (c == QColor(0xc6, 0x28, 0x28)) red.add(x, y);
            if (c == QColor(0x2e, 0x7d, 0x32)) green.add(x, y);
        }
    ASSERT_GT(red.count, 0);
    ASSERT_GT(green.count, 0);
    EXPECT_GT(red.minY, green.minY);
    EXPECT_LT(red.maxY, green.maxY);
    // The pitch point C sits at r_w1 = r_b1 / cos(alpha_w) right of the pinion centre.
    const double rw1 = expected.baseRadius[0] / std::cos(expected.workingPressureAngle);
    const double cx = pinion.minX + (ra1 + rw1) * px;
    EXPECT_GT(cx, red.minX - 3);
    EXPECT_LT(cx, red.maxX + 3);
    // A zoom on the mesh for the reviewer's eye.
    const QRect zoom(static_cast<int>(cx) - 70, (red.minY + red.maxY) / 2 - 70, 140, 140);
    img.copy(zoom).scaled(560, 560).save(
        gearsOutput(QStringLiteral("mesh-gears-fzg-type-c-zoom.png")));
}

TEST(MeshViewGears, LumpedScenesHaveNoGearDrawing) {
    MeshView view;
    view.setScene(lumpedScene(presetScene("fzg-type-c")));
    ASSERT_TRUE(view.message().isEmpty());
    EXPECT_FALSE(view.gearGeometry().has_value());
    view.setScene(presetScene("liu-parker-sec5"));
    EXPECT_FALSE(view.gearGeometry().has_value());
}

}  // namespace
}  // namespace strutt::ui::test
