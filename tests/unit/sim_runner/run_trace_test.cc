// trace.csv: every row has a value for every column of the header, and the values sit under
// their names (a column written in the header but not in the rows shifts all after it).
#include "activedoor/sim/runner/run_trace.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace activedoor::sim {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

TEST(TraceCsv, EveryRowHasAValueUnderEachColumnOfTheHeader) {
  RunTrace trace;
  trace.obstacles = {{.name = "post", .rigid = true}, {.name = "hand", .rigid = false}};
  for (int i = 0; i < 3; ++i) {
    TraceSample s;
    s.t = 0.001 * (i + 1);
    s.angle = 0.5;
    s.gate_blocked = i == 1;
    s.mode = 1;  // AUTO_OPEN
    s.phi_obs = 1.07;
    s.clearance = 0.25;
    trace.samples.push_back(s);
    // Different per sample and obstacle, so a transposed layout shows.
    trace.obstacle_gaps.insert(trace.obstacle_gaps.end(), {0.25 + i, -0.002 * (i + 1)});
    trace.obstacle_forces.insert(trace.obstacle_forces.end(), {10.0 * i, 12.5 + i});
  }
  std::stringstream csv;
  trace.WriteCsv(csv);
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  const std::vector<std::string> header = Split(line);
  const auto column = [&](const std::string& name) {
    std::size_t i = 0;
    while (i < header.size() && header[i] != name) ++i;
    return i;
  };
  for (const char* name : {"gate_blocked", "mode", "phi_obs_rad", "clearance_m", "gap_hand_m",
                           "force_hand_N", "force_post_N", "gap_post_m"}) {
    ASSERT_LT(column(name), header.size()) << "no column " << name;
  }
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) rows.push_back(Split(line));
  ASSERT_EQ(rows.size(), 3U);
  for (const auto& row : rows) ASSERT_EQ(row.size(), header.size());
  EXPECT_EQ(rows[1][column("gate_blocked")], "1");
  EXPECT_EQ(rows[0][column("gate_blocked")], "0");
  EXPECT_EQ(rows[1][column("mode")], "AUTO_OPEN");
  EXPECT_EQ(rows[2][column("phi_obs_rad")], "1.07");
  EXPECT_EQ(rows[2][column("clearance_m")], "0.25");
  EXPECT_EQ(rows[0][column("gap_hand_m")], "-0.002");
  EXPECT_EQ(rows[2][column("gap_hand_m")], "-0.006");
  EXPECT_EQ(rows[1][column("force_hand_N")], "13.5");
  EXPECT_EQ(rows[2][column("force_post_N")], "20");
  EXPECT_EQ(rows[1][column("gap_post_m")], "1.25");
}

}  // namespace
}  // namespace activedoor::sim
