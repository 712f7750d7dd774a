// strutt-cli sweep against its contract (/work/shared/docs/CLI.md): CSV header and rows, speeds
// in visiting order, the optional details / spectrum files, and bad input (exit code 2, the
// message names the flag and the allowed range).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace strutt::clitest {
namespace {

using json = nlohmann::json;

std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& file, std::string& header) {
    std::ifstream in(file);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    std::getline(in, header);
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) cells.push_back(c);
        rows.push_back(cells);
    }
    return rows;
}

TEST(CliSweep, WritesTheContractCsvInVisitingOrder) {
    TempDir dir;
    const auto csv = dir.path() / "sweep.csv";
    const auto details = dir.path() / "details.csv";
    const auto spectrum = dir.path() / "spectrum.csv";
    const CliResult r = runCli({"sweep", "--preset", "liu-parker-table1", "--fm", "1980:2000:3", "--direction", "down",
                                "--periods", "60", "--window", "20", "--csv", csv.string(), "--details",
                                details.string(), "--spectrum", spectrum.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["speeds"], 3);
    EXPECT_EQ(j["direction"], "down");
    EXPECT_EQ(j["method"], "piecewise");
    std::string header;
    const auto rows = readCsv(csv, header);
    EXPECT_EQ(header, "fm,u_rms,u_max,u_min,contact_loss_fraction");
    ASSERT_EQ(rows.size(), 3u);
    const double fms[3] = {2000, 1990, 1980};
    for (std::size_t i = 0; i < 3; ++i) {
        ASSERT_EQ(rows[i].size(), 5u);
        EXPECT_DOUBLE_EQ(std::stod(rows[i][0]), fms[i]);
        const double rms = std::stod(rows[i][1]), umax = std::stod(rows[i][2]), umin = std::stod(rows[i][3]);
        const double loss = std::stod(rows[i][4]);
        EXPECT_GT(rms, 0.0);
        EXPECT_LT(umin, umax);
        EXPECT_LE(rms, 0.5 * (umax - umin));  // rms of a signal is at most half its range
        EXPECT_GT(loss, 0.1);                  // the contact-loss branch (test_sweep.cpp)
        EXPECT_LT(loss, 1.0);
    }
    std::string dh;
    const auto drows = readCsv(details, dh);
    EXPECT_EQ(dh.rfind("fm,u_mean,u_rms_previous,rms_change,period_residual,steady,status", 0), 0u);
    EXPECT_EQ(drows.size(), 3u);
    std::string sh;
    const auto srows = readCsv(spectrum, sh);
    EXPECT_EQ(sh, "fm,kind,order,frequency,amplitude");
    int harmonics = 0, modes = 0, bins = 0;
    for (const auto& row : srows) {
        ASSERT_EQ(row.size(), 5u);
        harmonics += row[1] == "harmonic";
        modes += row[1] == "mode";
        bins += row[1] == "bin";
    }
    EXPECT_EQ(harmonics, 3 * 6);
    EXPECT_EQ(modes, 3 * 3);
    EXPECT_EQ(bins, 3 * (20 * 32 / 2 + 1));
}

TEST(CliSweep, PiecewiseAndReferenceAgree) {
    TempDir dir;
    const auto a = dir.path() / "a.csv", b = dir.path() / "b.csv";
    for (const auto& [method, file] : {std::pair{"piecewise", a}, std::pair{"reference", b}}) {
        const CliResult r = runCli({"sweep", "--preset", "liu-parker-table1", "--fm", "2000:2000:1", "--periods", "40",
                                    "--window", "10", "--method", method, "--csv", file.string()});
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    std::string ha, hb;
    const auto ra = readCsv(a, ha), rb = readCsv(b, hb);
    ASSERT_EQ(ra.size(), 1u);
    ASSERT_EQ(rb.size(), 1u);
    const double rmsA = std::stod(ra[0][1]), rmsB = std::stod(rb[0][1]);
    EXPECT_NEAR(rmsA, rmsB, 1e-4 * rmsA);
}

TEST(CliSweep, BadInputNamesTheFlagAndRange) {
    TempDir dir;
    const auto csv = (dir.path() / "x.csv").string();
    struct Case {
        std::vector<std::string> extra;
        std::string needle;
    };
    const std::vector<Case> cases = {
        {{"--fm", "2000:1000:5"}, "--fm: B"},
        {{"--fm", "0:1000:5"}, "--fm: A"},
        {{"--fm", "1000:2000"}, "A:B:N"},
        {{"--fm", "1000:2000:0"}, "allowed 1 .. 100000"},
        {{"--fm", "1000:2000:x"}, "--fm: N"},
        {{"--fm", "1000:2000:3", "--direction", "sideways"}, "up | down"},
        {{"--fm", "1000:2000:3", "--method", "rk4"}, "auto | piecewise | reference"},
        {{"--fm", "1000:2000:3", "--periods", "10"}, "--periods"},
        {{"--fm", "1000:2000:3", "--step-norm", "9"}, "--step-norm: must be in [0.05, 4]"},
    };
    for (const auto& c : cases) {
        std::vector<std::string> args = {"sweep", "--preset", "liu-parker-table1", "--csv", csv};
        args.insert(args.end(), c.extra.begin(), c.extra.end());
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << c.needle << "\n" << r.err;
        EXPECT_NE(r.err.find(c.needle), std::string::npos) << "stderr: " << r.err;
    }
    const CliResult hill = runCli({"sweep", "--preset", "mathieu", "--fm", "1:2:3", "--csv", csv});
    EXPECT_EQ(hill.exitCode, 2);
    EXPECT_NE(hill.err.find("gear-pair"), std::string::npos) << hill.err;
}

}  // namespace
}  // namespace strutt::clitest
