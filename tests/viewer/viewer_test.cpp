// samples/viewer/make-viewer.sh end to end: a short walk recorded by
// ode-runner becomes a page that headless Chromium draws at the times the URL
// fragment asks for; a walk over stairs with kicks, built with --floor, gets
// its boxes drawn and its kicks marked; bad input gives one line on stderr
// and no page.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace {

using test_support::read_file;
using test_support::run;

const std::string script = std::string(SOURCE_DIR) + "/samples/viewer/make-viewer.sh";
// The build folder whose tsv-select the script reads the walk with.
const std::string build_dir = std::string(TOOLS_DIR) + "/..";

std::string shell_quoted(const std::string& text) { return "'" + text + "'"; }

// The first line of the recorded walk split into cells, and every row.
std::vector<std::vector<std::string>> table(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line, cell;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    rows.emplace_back();
    while (std::getline(cells, cell, '\t')) rows.back().push_back(cell);
  }
  return rows;
}

std::string join(const std::vector<std::string>& cells) {
  std::string line;
  for (const auto& c : cells) line += (line.empty() ? "" : "\t") + c;
  return line;
}

// The values of the page's hidden probe line: key=value, label="...".
std::map<std::string, std::string> probe_fields(const std::string& dom) {
  std::map<std::string, std::string> fields;
  const std::string tag = "<pre id=\"probe\">viewer-probe ";
  auto start = dom.find(tag);
  if (start == std::string::npos) return fields;
  start += tag.size();
  const std::string line = dom.substr(start, dom.find('<', start) - start);
  const auto label = line.find("label=\"");
  if (label != std::string::npos) {
    const auto open = label + 7;
    fields["label"] = line.substr(open, line.find('"', open) - open);
  }
  std::istringstream in(line);
  std::string item;
  while (in >> item) {
    const auto eq = item.find('=');
    if (eq != std::string::npos && item.compare(0, eq, "label") != 0) fields[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return fields;
}

class Viewer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = test_support::temp_dir();
    walk = dir + "/walk.tsv";
    page = dir + "/walk.html";
    stairs_walk = dir + "/stairs.tsv";
    stairs_floor = dir + "/stairs-floor.tsv";
    stairs_page = dir + "/stairs.html";
    const auto rec = run(shell_quoted(test_support::tool_path("ode-runner")) +
                         " --controller ellipse --duration 6 --record " + shell_quoted(walk));
    record_exit = rec.exit_code;
    record_err = rec.err;
    if (record_exit != 0) return;
    const auto build = run(shell_quoted(script) + " " + shell_quoted(walk) + " " + shell_quoted(page) + " " + shell_quoted(build_dir));
    build_exit = build.exit_code;
    build_err = build.err;
    // Stairs of 4 cm 0.5 m ahead and kicks at 2 and 4 s.
    const auto stairs = run(shell_quoted(test_support::tool_path("ode-runner")) +
                            " --controller ellipse --duration 6 --stairs 4 --flight-spread 0 --kick 0.5 --kick-every 2 --record " +
                            shell_quoted(stairs_walk) + " --record-floor " + shell_quoted(stairs_floor));
    const auto stairs_build = run(shell_quoted(script) + " --floor " + shell_quoted(stairs_floor) + " " +
                                  shell_quoted(stairs_walk) + " " + shell_quoted(stairs_page) + " " +
                                  shell_quoted(build_dir));
    if (stairs.exit_code != 0) build_err += stairs.err;
    if (stairs_build.exit_code != 0) build_err += stairs_build.err;
    if (build_exit == 0) build_exit = stairs.exit_code != 0 ? stairs.exit_code : stairs_build.exit_code;
    const auto which = run("command -v chromium || command -v chromium-browser");
    chromium = which.exit_code == 0 ? which.out.substr(0, which.out.find('\n')) : "";
  }
  static void TearDownTestSuite() { run("rm -rf " + shell_quoted(dir)); }

  void SetUp() override {
    ASSERT_EQ(record_exit, 0) << record_err;
    ASSERT_EQ(build_exit, 0) << build_err;
  }

  // Runs headless Chromium on the page with `fragment` and `action`
  // (--dump-dom or --screenshot=FILE); returns its stdout.
  static std::string browse(const std::string& fragment, const std::string& action) {
    return browse_page(page, fragment, action);
  }
  static std::string browse_page(const std::string& which, const std::string& fragment, const std::string& action) {
    const std::string profile = test_support::temp_dir();
    const auto r = run("timeout 60 " + shell_quoted(chromium) +
                       " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                       " --disable-background-networking --disable-component-update --disable-sync"
                       " --window-size=1200,900 --user-data-dir=" + shell_quoted(profile) + " " + action + " " +
                       shell_quoted("file://" + which + "#" + fragment));
    run("rm -rf " + shell_quoted(profile));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.out;
  }

  static std::string dir, walk, page, stairs_walk, stairs_floor, stairs_page, chromium, record_err, build_err;
  static int record_exit, build_exit;
};
std::string Viewer::dir, Viewer::walk, Viewer::page, Viewer::stairs_walk, Viewer::stairs_floor, Viewer::stairs_page,
    Viewer::chromium, Viewer::record_err, Viewer::build_err;
int Viewer::record_exit = -1, Viewer::build_exit = -1;

#define REQUIRE_CHROMIUM()                                                                    \
  ASSERT_FALSE(chromium.empty()) << "chromium is not installed: the viewer test needs the "  \
                                    "Debian package chromium (bash .ci/deps.sh installs it)"

TEST_F(Viewer, PageIsSelfContainedAndEmbedsEveryRow) {
  const std::string html = read_file(page);
  EXPECT_EQ(html.find("@TRAJECTORY@"), std::string::npos);
  EXPECT_EQ(html.find("@SOURCE@"), std::string::npos);
  EXPECT_NE(html.find("<title>Walk viewer: walk.tsv</title>"), std::string::npos);
  for (const char* external : {"http://", "https://", "<script src", "<link", "<img", "@import"})
    EXPECT_EQ(html.find(external), std::string::npos) << "page refers to something outside itself: " << external;
  // Every recorded row is in the page, first and last included.
  const auto rows = table(read_file(walk));
  ASSERT_GT(rows.size(), 100u);
  EXPECT_NE(html.find("\n" + rows[1][0] + "\t"), std::string::npos);
  EXPECT_NE(html.find("\n" + rows.back()[0] + "\t"), std::string::npos);
}

TEST_F(Viewer, DrawsTheRobotAtTheTimesTheFragmentAsks) {
  REQUIRE_CHROMIUM();
  const auto rows = table(read_file(walk));
  std::map<std::string, size_t> column;
  for (size_t i = 0; i < rows[0].size(); ++i) column[rows[0][i]] = i;
  // Body box edges 0.45 x 0.15 x 0.25 m at the page's 500 px/m.
  const double side_area = 225.0 * 75.0, top_area = 225.0 * 125.0;

  std::vector<double> body_x;
  for (const std::string t : {"1.500", "4.500"}) {
    SCOPED_TRACE("t = " + t);
    auto probe = probe_fields(browse("t=" + t + "&paused", "--dump-dom"));
    ASSERT_FALSE(probe.empty()) << "no probe line in the page's DOM";
    EXPECT_EQ(probe["label"], "t = " + t.substr(0, t.size() - 1) + " s");
    EXPECT_EQ(probe["t"], t);
    EXPECT_EQ(probe["playing"], "0");
    EXPECT_EQ(std::stoul(probe["rows"]), rows.size() - 1);
    // The camera follows the body: the page's body centre is the recorded one.
    const std::vector<std::string>* row = nullptr;
    for (const auto& r : rows)
      if (r[0] == t) row = &r;
    ASSERT_NE(row, nullptr) << "no recorded row at t = " << t;
    for (const char* axis : {"x", "y", "z"})
      EXPECT_NEAR(std::stod(probe[std::string("body_") + axis]), std::stod((*row)[column[std::string("body_") + axis]]),
                  1e-5);
    body_x.push_back(std::stod(probe["body_x"]));
    // The body's box region is the size the box projects to, and the robot
    // covers most of it (an almost level box fills its bounding rectangle).
    const double side = std::stod(probe["side_body_area"]), top = std::stod(probe["top_body_area"]);
    EXPECT_GT(side, 0.95 * side_area);
    EXPECT_LT(side, 1.10 * side_area);
    EXPECT_GT(top, 0.95 * top_area);
    EXPECT_LT(top, 1.10 * top_area);
    EXPECT_GT(std::stod(probe["side_body_px"]), 0.9 * side);
    EXPECT_GT(std::stod(probe["top_body_px"]), 0.9 * top);
  }
  // It walked toward -x between the two times.
  ASSERT_EQ(body_x.size(), 2u);
  EXPECT_LT(body_x[1], body_x[0] - 0.05);
}

TEST_F(Viewer, FragmentOutsideTheWalkIsClamped) {
  REQUIRE_CHROMIUM();
  const auto rows = table(read_file(walk));
  auto probe = probe_fields(browse("t=1000&paused", "--dump-dom"));
  EXPECT_EQ(probe["t"], rows.back()[0]);
}

uint32_t big_endian(const std::string& bytes, size_t at) {
  uint32_t v = 0;
  for (size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

TEST_F(Viewer, ScreenshotIsAPictureOfTheWindow) {
  REQUIRE_CHROMIUM();
  const std::string shot = dir + "/shot.png";
  browse("t=3.0&paused", "--screenshot=" + shell_quoted(shot));
  const std::string png = read_file(shot);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(big_endian(png, 16), 1200u);
  EXPECT_EQ(big_endian(png, 20), 900u);
}

TEST_F(Viewer, PageBuiltWithFloorEmbedsItsBoxesAndWithoutItAFlatFloor) {
  const std::string with = read_file(stairs_page), without = read_file(page);
  EXPECT_EQ(with.find("@FLOOR@"), std::string::npos);
  const auto boxes = table(read_file(stairs_floor));
  ASSERT_EQ(boxes.size(), 6u);  // header and the 5 treads of 3 steps up and down
  for (size_t i = 1; i < boxes.size(); ++i) EXPECT_NE(with.find("\n" + join(boxes[i]) + "\n"), std::string::npos) << i;
  EXPECT_NE(without.find("<script type=\"text/tab-separated-values\" id=\"floor\">\n</script>"), std::string::npos);
  EXPECT_EQ(without.find(join(boxes[1])), std::string::npos);
}

TEST_F(Viewer, DrawsTheStairsAndMarksEachKickForASecond) {
  REQUIRE_CHROMIUM();
  auto probe = probe_fields(browse_page(stairs_page, "t=2.5&paused", "--dump-dom"));
  ASSERT_FALSE(probe.empty()) << "no probe line in the page's DOM";
  EXPECT_EQ(probe["floor_boxes"], "5");
  EXPECT_EQ(probe["kicks"], "2");
  EXPECT_EQ(probe["kick_shown"], "0");
  // Both views show 0.58 m either side of the body at 500 px/m: the treads
  // in that range, each 25 cm long and 4, 8, 12, 8, 4 cm high, cover their
  // side areas (an edge line more, a pixel less where they meet) and, 3 m
  // wide, the top view's whole height of 300 px.
  const double body_x = std::stod(probe["body_x"]), from = body_x - 0.58, to = body_x + 0.58;
  const double heights[5] = {0.04, 0.08, 0.12, 0.08, 0.04};
  double side_area = 0, top_area = 0;
  for (int i = 0; i < 5; ++i) {
    const double front = -(0.5 + 0.25 * i), back = front - 0.25;
    const double seen = std::max(0.0, std::min(front, to) - std::max(back, from));
    side_area += seen * 500 * heights[i] * 500;
    top_area += seen * 500 * 300;
  }
  ASSERT_GT(side_area, 1000) << "the stairs are out of the side view at body_x " << body_x;
  EXPECT_GT(std::stod(probe["side_floor_px"]), 0.9 * side_area);
  EXPECT_LT(std::stod(probe["side_floor_px"]), 1.3 * side_area);
  EXPECT_GT(std::stod(probe["top_floor_px"]), 0.95 * top_area);
  EXPECT_LT(std::stod(probe["top_floor_px"]), 1.05 * top_area);
  EXPECT_EQ(probe_fields(browse_page(stairs_page, "t=3.5&paused", "--dump-dom"))["kick_shown"], "-1");
  EXPECT_EQ(probe_fields(browse_page(stairs_page, "t=4.5&paused", "--dump-dom"))["kick_shown"], "1");
  // The flat page draws no floor and no kicks.
  probe = probe_fields(browse("t=2.5&paused", "--dump-dom"));
  EXPECT_EQ(probe["floor_boxes"], "0");
  EXPECT_EQ(probe["side_floor_px"], "0");
  EXPECT_EQ(probe["top_floor_px"], "0");
  EXPECT_EQ(probe["kicks"], "0");
  EXPECT_EQ(probe["kick_shown"], "-1");
}

// The traces cover 2 x the window around the current time, kept inside the
// walk; with a window wider than the walk, the whole walk.
TEST_F(Viewer, TracesShowAWindowAroundTheCurrentTime) {
  REQUIRE_CHROMIUM();
  const std::string last = table(read_file(walk)).back()[0];  // 5.950
  const struct {
    std::string fragment, from, to;
  } cases[] = {
      {"t=3.0&paused&window=1", "2.000", "4.000"},
      {"t=0.2&paused&window=1", "0.000", "2.000"},
      {"t=5.9&paused&window=2", "1.950", last},
      {"t=3.0&paused", "0.000", last},  // the default ±4 s is wider than the 6 s walk
      {"t=3.0&paused&window=all", "0.000", last},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.fragment);
    auto probe = probe_fields(browse(c.fragment, "--dump-dom"));
    EXPECT_EQ(probe["trace_from"], c.from);
    EXPECT_EQ(probe["trace_to"], c.to);
  }
}

// A walk recorded before the kick columns existed still makes a page.
TEST_F(Viewer, TrajectoryWithoutKickColumnsStillBuilds) {
  const auto rows = table(read_file(walk));
  ASSERT_EQ(rows[0][rows[0].size() - 3], "kick");
  std::string old_text;
  for (const auto& r : rows) old_text += join(std::vector<std::string>(r.begin(), r.end() - 3)) + "\n";
  const std::string folder = test_support::temp_dir();
  test_support::write_file(folder + "/old.tsv", old_text);
  const auto r = run(shell_quoted(script) + " " + shell_quoted(folder + "/old.tsv") + " " +
                     shell_quoted(folder + "/old.html") + " " + shell_quoted(build_dir));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string html = read_file(folder + "/old.html");
  // The embedded header ends at the bumpers, and with kick columns at those.
  EXPECT_NE(html.find("\tbumper_RR\n"), std::string::npos);
  EXPECT_EQ(html.find("\tkick\t"), std::string::npos);
  EXPECT_NE(read_file(page).find("\tbumper_RR\tkick\tkick_dv_x_mps\tkick_dv_z_mps\n"), std::string::npos);
  run("rm -rf " + shell_quoted(folder));
}

TEST_F(Viewer, BadFloorGivesOneLineAndNoPage) {
  const auto boxes = table(read_file(stairs_floor));
  std::vector<std::string> text_cell = boxes[2];
  text_cell[1] = "high";  // y_m
  const struct {
    std::string name;
    bool exists;
    std::string content, expected;
  } cases[] = {
      {"absent.tsv", false, "", "absent.tsv: cannot open (no such file)"},
      {"empty.tsv", true, "", "empty.tsv:1: empty file: no header"},
      {"no-angle.tsv", true, "x_m\ty_m\tz_m\tsize_x_m\tsize_y_m\tsize_z_m\n",
       "no-angle.tsv:1: no column \"angle_deg\""},
      {"text.tsv", true, join(boxes[0]) + "\n" + join(boxes[1]) + "\n" + join(text_cell) + "\n",
       "text.tsv:3: y_m is not a number (near \"high\")"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string folder = test_support::temp_dir();
    const std::string floor = folder + "/" + c.name;
    if (c.exists) test_support::write_file(floor, c.content);
    const auto r = run(shell_quoted(script) + " --floor " + shell_quoted(floor) + " " + shell_quoted(walk) + " " +
                       shell_quoted(folder + "/out.html") + " " + shell_quoted(build_dir));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind(folder + "/" + c.expected, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(run("test -e " + shell_quoted(folder + "/out.html")).exit_code, 1);
    EXPECT_EQ(run("ls -A " + shell_quoted(folder) + " | grep -c '^\\.'").out, "0\n") << "a temporary file is left";
    run("rm -rf " + shell_quoted(folder));
  }
  const auto no_file = run(shell_quoted(script) + " " + shell_quoted(walk) + " " + shell_quoted(dir + "/x.html") +
                           " " + shell_quoted(build_dir) + " --floor");
  EXPECT_EQ(no_file.exit_code, 1);
  EXPECT_EQ(no_file.err.rfind("usage: make-viewer.sh [--floor FLOOR.tsv]", 0), 0u) << no_file.err;
}

// Each bad input: exit 1, one line naming the file (and line), no page and no
// temporary file left in the output folder.
TEST_F(Viewer, BadInputGivesOneLineAndNoPage) {
  const auto rows = table(read_file(walk));
  const std::string header = join(rows[0]);
  std::vector<std::string> no_bumper = rows[0], row_without = rows[1];
  const auto bumper_rr = std::find(no_bumper.begin(), no_bumper.end(), "bumper_RR") - no_bumper.begin();
  ASSERT_LT(bumper_rr, static_cast<long>(no_bumper.size()));
  no_bumper.erase(no_bumper.begin() + bumper_rr);
  row_without.erase(row_without.begin() + bumper_rr);
  std::vector<std::string> text_cell = rows[2];
  text_cell[1 + 3 + 3] = "x";  // body_x
  const struct {
    std::string name, content, expected;
  } cases[] = {
      {"empty.tsv", "", "empty.tsv:1: empty file: no header"},
      {"header-only.tsv", header + "\n", "header-only.tsv:1: no trajectory rows"},
      {"no-header.tsv", join(rows[1]) + "\n", "no-header.tsv:1: no column \"t_s\" in the header"},
      {"missing-column.tsv", join(no_bumper) + "\n" + join(row_without) + "\n",
       "missing-column.tsv:1: no column \"bumper_RR\" in the header"},
      {"short-row.tsv", header + "\n" + join(rows[1]) + "\n" + join(std::vector<std::string>(rows[2].begin(), rows[2].begin() + 10)) + "\n",
       "short-row.tsv:3: 10 fields where the header has"},
      {"text.tsv", header + "\n" + join(rows[1]) + "\n" + join(text_cell) + "\n",
       "text.tsv:3: body_x is not a number (near \"x\")"},
      {"backward.tsv", header + "\n" + join(rows[2]) + "\n" + join(rows[1]) + "\n",
       "backward.tsv:3: t_s does not increase"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string folder = test_support::temp_dir();
    const std::string input = folder + "/" + c.name;
    test_support::write_file(input, c.content);
    const auto r = run(shell_quoted(script) + " " + shell_quoted(input) + " " + shell_quoted(folder + "/out.html") + " " +
                         shell_quoted(build_dir));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind(input.substr(0, input.size() - c.name.size()) + c.expected, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(run("ls -A " + shell_quoted(folder)).out, c.name + "\n");
    run("rm -rf " + shell_quoted(folder));
  }
  const auto missing = run(shell_quoted(script) + " " + shell_quoted(dir + "/absent.tsv") + " " +
                             shell_quoted(dir + "/absent.html") + " " + shell_quoted(build_dir));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err, dir + "/absent.tsv: cannot open (no such file)\n");
  EXPECT_EQ(run("test -e " + shell_quoted(dir + "/absent.html")).exit_code, 1);
}

}  // namespace
