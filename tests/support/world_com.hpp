// The COM's world position along a run, from its CSV log: the stance foot plus the COM's
// offset from it, which the log gives in the heading frame, turned by the heading.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "hzdhlip/sim/log_reader.hpp"

namespace hzdhlip::testing {

struct WorldPoint {
  double x = 0, y = 0;
};

// One point per log row.
inline std::vector<WorldPoint> worldCom(const sim::LogTable& log) {
  const auto& h = log.column("heading");
  const auto &fx = log.column("stance_foot_x"), &fy = log.column("stance_foot_y");
  const auto &cx = log.column("com_x"), &cy = log.column("com_y");
  std::vector<WorldPoint> c(log.rows());
  for (std::size_t i = 0; i < c.size(); ++i) {
    c[i].x = fx[i] + std::cos(h[i]) * cx[i] - std::sin(h[i]) * cy[i];
    c[i].y = fy[i] + std::sin(h[i]) * cx[i] + std::cos(h[i]) * cy[i];
  }
  return c;
}

}  // namespace hzdhlip::testing
