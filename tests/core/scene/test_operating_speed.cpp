// load.operating_fm (issue #13): the design's operating mesh frequency. Stored, validated and
// round-tripped like every field, written only when given (old files stay byte for byte), and
// read by no analysis (the chart's inputs drop it).
#include <gtest/gtest.h>

#include "strutt/scene/scene_io.h"
#include "strutt/scene/scene_paths.h"
#include "strutt/stability/chart.h"

namespace strutt {
namespace {

TEST(OperatingSpeed, RoundTripsAndIsWrittenOnlyWhenGiven) {
    Scene s;
    EXPECT_EQ(sceneToJsonText(s).find("operating_fm"), std::string::npos);
    ASSERT_TRUE(setNumericField(s, "load.operating_fm", 1835.5));
    const std::string text = sceneToJsonText(s);
    EXPECT_NE(text.find("\"operating_fm\": 1835.5"), std::string::npos) << text;
    EXPECT_EQ(sceneFromJsonText(text), s);
    EXPECT_EQ(numericField(s, "load.operating_fm"), 1835.5);
}

TEST(OperatingSpeed, NegativeIsRefusedNamingTheField) {
    Scene s;
    s.load.operatingFm = -1.0;
    const auto errors = validate(s);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors.front().path, "load.operating_fm");
}

TEST(OperatingSpeed, NoAnalysisReadsIt) {
    Scene a, b;
    b.load.operatingFm = 7.0;
    EXPECT_EQ(stabilityInputs(a), stabilityInputs(b));
}

}  // namespace
}  // namespace strutt
