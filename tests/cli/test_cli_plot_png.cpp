// strutt-cli's line-plot PNGs (plot --png; work-precision and sweep --png take the same path,
// app/chart_image_qt.cpp writeLinePlot, but time every method: seconds) after the move to Qt Charts
// (issue #14): the same picture size and resolution as before (1350 x 900 pixels, 144 dpi in the
// PNG's pHYs chunk), written offscreen under the CLI's QApplication, and the JSON summary.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace strutt::clitest {
namespace {

struct PngHeader {
    bool ok = false;
    std::uint32_t width = 0, height = 0;
    std::uint32_t pixelsPerMetreX = 0, pixelsPerMetreY = 0;
};

std::uint32_t be32(const std::vector<unsigned char>& b, std::size_t at) {
    return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) |
           (std::uint32_t{b[at + 2]} << 8) | b[at + 3];
}

/// IHDR's size and pHYs' resolution (PNG specification, sections 11.2.2 and 11.3.5.3).
PngHeader readPng(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
    PngHeader h;
    static const unsigned char signature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (b.size() < 33 || !std::equal(std::begin(signature), std::end(signature), b.begin()))
        return h;
    for (std::size_t at = 8; at + 12 <= b.size();) {
        const std::uint32_t length = be32(b, at);
        const std::string type(b.begin() + static_cast<long>(at) + 4,
                               b.begin() + static_cast<long>(at) + 8);
        if (type == "IHDR") h.width = be32(b, at + 8), h.height = be32(b, at + 12);
        if (type == "pHYs" && b[at + 16] == 1)
            h.pixelsPerMetreX = be32(b, at + 8), h.pixelsPerMetreY = be32(b, at + 12);
        if (type == "IEND") break;
        at += 12 + length;
    }
    h.ok = h.width > 0;
    return h;
}

constexpr std::uint32_t k144Dpi = 5669;  // lround(144 / 0.0254)

TEST(CliPlotPng, ATwoGroupLogLogPlotIs1350x900At144Dpi) {
    TempDir dir;
    std::string csv = "method,error,seconds\n";
    for (int k = 2; k <= 12; ++k) {
        csv += "expm," + std::to_string(std::pow(10.0, -k)) + "," +
               std::to_string(3e-6 * (1 + 0.02 * k)) + "\n";
        csv += "hsu," + std::to_string(std::pow(10.0, -k / 2.0)) + "," +
               std::to_string(1e-4 * std::pow(10.0, k / 4.0)) + "\n";
    }
    writeFile(dir.path() / "wp.csv", csv);
    const auto png = dir.path() / "wp.png";
    const CliResult r = runCli({"plot", "--csv", (dir.path() / "wp.csv").string(), "--x", "error",
                                "--y", "seconds", "--group", "method", "--logx", "--logy",
                                "--title", "a < b & c", "--png", png.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto summary = nlohmann::json::parse(r.out);
    EXPECT_EQ(summary["curves"], 2);
    EXPECT_EQ(summary["png"], png.string());
    const PngHeader h = readPng(png);
    ASSERT_TRUE(h.ok);
    EXPECT_EQ(h.width, 1350u);
    EXPECT_EQ(h.height, 900u);
    EXPECT_EQ(h.pixelsPerMetreX, k144Dpi);
    EXPECT_EQ(h.pixelsPerMetreY, k144Dpi);
}

}  // namespace
}  // namespace strutt::clitest
