// The floor's boxes as the viewer reads them (ode-runner --record-floor):
// the exact header, one row per box of robot::floor_boxes in its order, the
// stairs' treads at their heights and the ramp's slopes at their angles.
#include "lib/control/floor_tsv.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace {

const char* const kFloorHeader = "x_m\ty_m\tz_m\tsize_x_m\tsize_y_m\tsize_z_m\tangle_deg";

// Lines of a TSV text, each split into numbers (the header left as text).
struct FloorTable {
  std::string header;
  std::vector<std::vector<double>> rows;
};

FloorTable parse_floor(const std::string& text) {
  FloorTable table;
  std::istringstream in(text);
  std::getline(in, table.header);
  std::string line, cell;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    table.rows.emplace_back();
    while (std::getline(cells, cell, '\t')) table.rows.back().push_back(std::stod(cell));
  }
  return table;
}

TEST(FloorTsv, FlatFloorIsTheHeaderAlone) {
  EXPECT_EQ(control::floor_tsv(robot::floor_boxes(robot::Terrain{})), std::string(kFloorHeader) + "\n");
}

TEST(FloorTsv, StairsOf4CmAreFiveTreadsAtTheirHeights) {
  robot::Terrain terrain;
  terrain.stairs.rise = 0.04;
  const std::string text = control::floor_tsv(robot::floor_boxes(terrain));
  ASSERT_EQ(text.back(), '\n');
  const FloorTable table = parse_floor(text);
  EXPECT_EQ(table.header, kFloorHeader);
  ASSERT_EQ(table.rows.size(), 5u);  // 3 treads up (the third the top), 2 down
  const double heights[5] = {0.04, 0.08, 0.12, 0.08, 0.04};  // m
  for (int i = 0; i < 5; ++i) {
    SCOPED_TRACE(i);
    const std::vector<double>& r = table.rows[i];
    ASSERT_EQ(r.size(), 7u);
    EXPECT_NEAR(r[0], -(0.5 + 0.25 * (i + 0.5)), 1e-5) << "tread centre ahead (-x)";
    EXPECT_NEAR(r[1], heights[i] / 2, 1e-5) << "standing on the floor";
    EXPECT_EQ(r[2], 0);
    EXPECT_NEAR(r[3], 0.25, 1e-5);
    EXPECT_NEAR(r[4], heights[i], 1e-5);
    EXPECT_NEAR(r[5], 3.0, 1e-5);
    EXPECT_EQ(r[6], 0);
  }
}

TEST(FloorTsv, RampSlopesCarryTheirAngleInDegrees) {
  robot::Terrain terrain;
  terrain.ramp.angle_deg = 10;
  const FloorTable table = parse_floor(control::floor_tsv(robot::floor_boxes(terrain)));
  ASSERT_EQ(table.rows.size(), 3u);  // up slope, top, down slope
  EXPECT_NEAR(table.rows[0][6], -10, 1e-4) << "the up slope rises toward -x";
  EXPECT_EQ(table.rows[1][6], 0);
  EXPECT_NEAR(table.rows[2][6], 10, 1e-4);
}

TEST(FloorTsv, RoughFloorGivesOneRowPerBox) {
  robot::Terrain terrain;
  terrain.rough.max_height = 0.03;
  const auto boxes = robot::floor_boxes(terrain);
  const FloorTable table = parse_floor(control::floor_tsv(boxes));
  ASSERT_EQ(table.rows.size(), boxes.size());
  ASSERT_GT(boxes.size(), 100u);
  EXPECT_NEAR(table.rows.back()[0], boxes.back().x, 1e-5);
  EXPECT_NEAR(table.rows.back()[4], boxes.back().size_y, 1e-5);
}

}  // namespace
