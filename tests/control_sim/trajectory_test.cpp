// ode-runner --record's kick columns: a walk with --kick has one kick row at
// each multiple of --kick-every (its Δv the body's recorded change of
// velocity), a walk without has none; --record-floor writes the floor's boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lib/control/floor_tsv.h"
#include "support/test_support.h"

namespace {

using test_support::run;
using test_support::tool_path;

struct Recorded {
  std::vector<std::string> header;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<std::string>> rows;
};

Recorded read_recorded(const std::string& path) {
  Recorded r;
  std::istringstream in(test_support::read_file(path));
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  while (std::getline(header, cell, '\t')) {
    r.index[cell] = r.header.size();
    r.header.push_back(cell);
  }
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    r.rows.emplace_back();
    while (std::getline(cells, cell, '\t')) r.rows.back().push_back(cell);
  }
  return r;
}

TEST(TrajectoryKicks, AWalkWithKicksHasAKickRowAtEachMultipleOfTheInterval) {
  const std::string dir = test_support::temp_dir();
  // 31 s: kicks at 15 and 30 s, mild enough (0.3 m/s) that the walk goes on.
  const auto walk = run(tool_path("ode-runner") + " --controller ellipse --duration 31 --kick 0.3 --stairs 4 --flight-spread 0 --record " +
                        dir + "/walk.tsv --record-floor " + dir + "/floor.tsv");
  ASSERT_EQ(walk.exit_code, 0) << walk.err;
  const Recorded r = read_recorded(dir + "/walk.tsv");
  ASSERT_GE(r.header.size(), 3u);
  EXPECT_EQ(r.header[r.header.size() - 3], "kick");
  EXPECT_EQ(r.header[r.header.size() - 2], "kick_dv_x_mps");
  EXPECT_EQ(r.header.back(), "kick_dv_z_mps");
  ASSERT_EQ(r.rows.size(), 620u);  // 31 s of 50 ms control steps
  std::vector<double> kick_times;
  for (const auto& row : r.rows) {
    ASSERT_EQ(row.size(), r.header.size());
    const double dvx = std::stod(row[r.index.at("kick_dv_x_mps")]), dvz = std::stod(row[r.index.at("kick_dv_z_mps")]);
    if (row[r.index.at("kick")] == "0") {
      EXPECT_EQ(dvx, 0);
      EXPECT_EQ(dvz, 0);
      continue;
    }
    EXPECT_EQ(row[r.index.at("kick")], "1");
    kick_times.push_back(std::stod(row[r.index.at("t_s")]));
    // Each axis set to at most 0.3 m/s from a walking speed below 0.3 m/s.
    EXPECT_GT(std::hypot(dvx, dvz), 1e-3);
    EXPECT_LT(std::abs(dvx), 0.6);
    EXPECT_LT(std::abs(dvz), 0.6);
  }
  ASSERT_EQ(kick_times.size(), 2u);
  EXPECT_NEAR(kick_times[0], 15.0, 1e-9);
  EXPECT_NEAR(kick_times[1], 30.0, 1e-9);

  robot::Terrain stairs;
  stairs.stairs.rise = 0.04;
  EXPECT_EQ(test_support::read_file(dir + "/floor.tsv"), control::floor_tsv(robot::floor_boxes(stairs)));
  std::filesystem::remove_all(dir);
}

TEST(TrajectoryKicks, AWalkWithoutKicksHasNone) {
  const std::string dir = test_support::temp_dir();
  const auto walk = run(tool_path("ode-runner") + " --controller ellipse --duration 3 --record " + dir +
                        "/walk.tsv --record-floor " + dir + "/floor.tsv");
  ASSERT_EQ(walk.exit_code, 0) << walk.err;
  const Recorded r = read_recorded(dir + "/walk.tsv");
  ASSERT_EQ(r.rows.size(), 60u);
  for (const auto& row : r.rows) {
    ASSERT_EQ(row.size(), r.header.size());
    EXPECT_EQ(row[r.index.at("kick")], "0");
    EXPECT_EQ(row[r.index.at("kick_dv_x_mps")], "0.00000");
    EXPECT_EQ(row[r.index.at("kick_dv_z_mps")], "0.00000");
  }
  EXPECT_EQ(test_support::read_file(dir + "/floor.tsv"), control::floor_tsv({}));
  // --record-floor alone is a usage error.
  const auto alone = run(tool_path("ode-runner") + " --controller ellipse --duration 3 --record-floor " + dir + "/f.tsv");
  EXPECT_NE(alone.exit_code, 0);
  EXPECT_NE(alone.err.find("--record-floor goes with --record"), std::string::npos) << alone.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
