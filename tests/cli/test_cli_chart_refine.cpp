// strutt-cli chart --refine (issue #15 item 3): `off` (the default) writes the bytes of the dense
// chart as before the flag existed (golden files from commit 49fb5f6), `auto` adds the columns
// computed, sigma_min, sigma_max with every evaluated row equal to the dense row, and a bad value
// is refused with exit code 2 naming the flag and the allowed values.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace strutt::clitest {
namespace {

using json = nlohmann::json;

std::string readFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> split(const std::string& text, char sep) {
    std::vector<std::string> out(1);
    for (char c : text) {
        if (c == sep) {
            out.emplace_back();
        } else {
            out.back() += c;
        }
    }
    return out;
}

// The golden files were written by the binary of commit 49fb5f6 (before --refine) with
//   strutt-cli chart --preset liu-parker-sec5 --x fm:10:13:31 --y mesh.epsilon:0:0.3:11
//       --csv chart_sec5_dense.csv --boundaries chart_sec5_dense_boundaries.csv  (one line)
// They change only if the cell evaluation itself changes (then regenerate with that command).
const std::vector<std::string> kChart = {"chart", "--preset", "liu-parker-sec5", "--x", "fm:10:13:31", "--y",
                                         "mesh.epsilon:0:0.3:11"};

CliResult chart(const TempDir& dir, const std::string& name, const std::vector<std::string>& extra) {
    std::vector<std::string> args = kChart;
    args.insert(args.end(), {"--csv", (dir.path() / (name + ".csv")).string(), "--boundaries",
                             (dir.path() / (name + "-b.csv")).string()});
    args.insert(args.end(), extra.begin(), extra.end());
    return runCli(args);
}

TEST(CliChartRefine, OffAndTheDefaultWriteTheBytesOfBefore) {
    const TempDir dir;
    const std::filesystem::path data = STRUTT_TEST_DATA_DIR;
    for (const auto& [name, extra] : {std::pair<std::string, std::vector<std::string>>{"default", {}},
                                      {"off", {"--refine", "off"}}}) {
        const CliResult r = chart(dir, name, extra);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_EQ(readFile(dir.path() / (name + ".csv")), readFile(data / "chart_sec5_dense.csv")) << name;
        EXPECT_EQ(readFile(dir.path() / (name + "-b.csv")), readFile(data / "chart_sec5_dense_boundaries.csv")) << name;
        const json j = json::parse(r.out);
        EXPECT_EQ(j["refine"], "off");
        EXPECT_EQ(j["computed_cells"], 31 * 11);
        EXPECT_EQ(j["inferred_cells"], 0);
    }
}

TEST(CliChartRefine, AutoRowsAreTheDenseRowsWhereComputedAndCarryTheVerdictElsewhere) {
    const TempDir dir;
    const CliResult r = chart(dir, "auto", {"--refine", "auto"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["refine"], "auto");
    const int computed = j["computed_cells"], inferred = j["inferred_cells"];
    EXPECT_EQ(computed + inferred, 31 * 11);
    EXPECT_GT(inferred, 0);
    const std::vector<std::string> dense = split(readFile(std::filesystem::path(STRUTT_TEST_DATA_DIR) / "chart_sec5_dense.csv"), '\n');
    const std::vector<std::string> rows = split(readFile(dir.path() / "auto.csv"), '\n');
    ASSERT_EQ(rows.size(), dense.size());
    EXPECT_EQ(rows[0], "x,y,spectral_radius,floquet_exponent,stable,computed,sigma_min,sigma_max");
    int evaluatedRows = 0;
    for (std::size_t k = 1; k + 1 < rows.size(); ++k) {
        const auto f = split(rows[k], ','), d = split(dense[k], ',');
        ASSERT_EQ(f.size(), 8u) << rows[k];
        ASSERT_EQ(d.size(), 5u) << dense[k];
        EXPECT_EQ(f[4], d[4]) << "the verdict of row " << k;
        EXPECT_EQ(f[0], d[0]);
        EXPECT_EQ(f[1], d[1]);
        if (f[5] == "1") {
            ++evaluatedRows;
            EXPECT_EQ(f[2], d[2]) << k;  // the dense row's digits exactly
            EXPECT_EQ(f[3], d[3]) << k;
            EXPECT_EQ(f[6], d[3]) << k;
            EXPECT_EQ(f[7], d[3]) << k;
        } else {
            ASSERT_EQ(f[5], "0") << rows[k];
            EXPECT_EQ(f[2], "nan") << k;  // never a fabricated sigma
            EXPECT_EQ(f[3], "nan") << k;
            EXPECT_LE(std::stod(f[6]), std::stod(f[7])) << k;
        }
    }
    EXPECT_EQ(evaluatedRows, computed);
    // The boundaries are bisected on the refined cells: the dense chart's, byte for byte.
    EXPECT_EQ(readFile(dir.path() / "auto-b.csv"),
              readFile(std::filesystem::path(STRUTT_TEST_DATA_DIR) / "chart_sec5_dense_boundaries.csv"));
}

TEST(CliChartRefine, BadValueIsExit2NamingTheFlagAndTheAllowedValues) {
    const TempDir dir;
    const CliResult r = chart(dir, "bad", {"--refine", "adaptive"});
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("--refine 'adaptive'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("allowed auto, off"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace strutt::clitest
