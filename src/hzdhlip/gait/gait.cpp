// Gaits and gait libraries in memory (gait.hpp): the accessors, and the checks of a gait and
// a library (consistent sizes and names, finite values, blendable gaits) that the file
// reader and writer (gait_io.cpp) and the blend (gait_blend.cpp) rely on.
#include "hzdhlip/gait/gait.hpp"

#include <cmath>
#include <set>
#include <string>

#include "hzdhlip/gait/gait_detail.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip {

const BezierOutput* Gait::findOutput(const std::string& name) const {
  for (const auto& o : outputs) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

const BezierOutput& Gait::output(const std::string& name) const {
  if (const BezierOutput* o = findOutput(name)) return *o;
  std::string have;
  for (const auto& o : outputs) have += (have.empty() ? "" : ", ") + o.name;
  throw InputError("gait" + (model.empty() ? std::string() : " for '" + model + "'") +
                   ": no output '" + name + "' (outputs: " + (have.empty() ? "none" : have) + ")");
}

namespace gait_detail {
namespace {

void checkFinite(const Reader& r, const std::string& key, const Eigen::MatrixXd& m) {
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (!std::isfinite(m(i, j))) {
        r.fail(key, "expected a finite number, got " + numberText(m(i, j)) + " (row " +
                        std::to_string(i) + ", column " + std::to_string(j) + ")");
      }
    }
  }
}

void checkFiniteVector(const Reader& r, const std::string& key, const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      r.fail(key, "expected a finite number, got " + numberText(v(i)) + " (entry " +
                      std::to_string(i) + ")");
    }
  }
}

void checkNames(const Reader& r, const std::string& key, const std::vector<std::string>& names) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) r.fail(key, "expected a non-empty name (entry " + std::to_string(i) + ")");
    if (!seen.insert(names[i]).second) r.fail(key, "duplicate name '" + names[i] + "'");
  }
}

// Node matrix `key`: absent (0 rows) or N rows x `cols` columns.
void checkNodes(const Reader& r, const std::string& key, const Eigen::MatrixXd& m, Eigen::Index N,
                Eigen::Index cols, const std::string& cols_what) {
  if (m.rows() == 0) return;
  if (m.rows() != N) {
    r.fail(key, "expected " + std::to_string(N) + " rows (the length of 'time'), got " +
                    std::to_string(m.rows()));
  }
  if (m.cols() != cols) {
    r.fail(key, "expected " + std::to_string(cols) + " columns" + cols_what + ", got " +
                    std::to_string(m.cols()));
  }
  checkFinite(r, key, m);
}


}  // namespace

void validateGait(const Gait& g, const Reader& r, const std::string& prefix) {
  auto key = [&](const char* k) { return joinKey(prefix, k); };
  auto positive = [&](const char* k, double x) {
    if (!std::isfinite(x) || x <= 0) r.fail(key(k), "expected a positive number, got " + numberText(x));
  };
  auto finite = [&](const char* k, double x) {
    if (!std::isfinite(x)) r.fail(key(k), "expected a finite number, got " + numberText(x));
  };

  // Scalars.
  if (g.version != kFormatVersion) {
    r.fail(key("version"), "unsupported version " + std::to_string(g.version) +
                               " (this build reads version " + std::to_string(kFormatVersion) + ")");
  }
  if (g.model.empty()) r.fail(key("model"), "expected a non-empty model name");
  finite("vx", g.vx);
  finite("vy", g.vy);
  positive("period", g.period);
  positive("z0", g.z0);
  if (!std::isfinite(g.step_width) || g.step_width < 0) {
    r.fail(key("step_width"), "expected a non-negative number, got " + numberText(g.step_width));
  }
  if (g.stance != "left" && g.stance != "right") {
    r.fail(key("stance"), "expected 'left' or 'right', got '" + g.stance + "'");
  }

  // Names.
  checkNames(r, key("coordinates"), g.coordinates);
  checkNames(r, key("actuators"), g.actuators);

  // Outputs: unique non-empty names, at least one finite coefficient each.
  std::set<std::string> names;
  for (std::size_t i = 0; i < g.outputs.size(); ++i) {
    const BezierOutput& o = g.outputs[i];
    const std::string k = key("outputs") + "[" + std::to_string(i) + "]";
    if (o.name.empty()) r.fail(k + ".name", "expected a non-empty output name");
    if (!names.insert(o.name).second) r.fail(k + ".name", "duplicate output '" + o.name + "'");
    if (o.coeffs.empty()) r.fail(k + ".coeffs", "expected at least 1 coefficient, got 0");
    for (std::size_t c = 0; c < o.coeffs.size(); ++c) {
      if (!std::isfinite(o.coeffs[c])) {
        r.fail(k + ".coeffs", "expected a finite number, got " + numberText(o.coeffs[c]) +
                                  " (entry " + std::to_string(c) + ")");
      }
    }
  }

  // Node trajectories: time strictly increasing; each matrix absent or N x cols.
  checkFiniteVector(r, key("time"), g.time);
  for (Eigen::Index i = 1; i < g.time.size(); ++i) {
    if (!(g.time(i) > g.time(i - 1))) {
      r.fail(key("time"), "expected strictly increasing times, got " + numberText(g.time(i)) +
                              " after " + numberText(g.time(i - 1)) + " (entry " +
                              std::to_string(i) + ")");
    }
  }
  const Eigen::Index N = g.time.size();
  const auto nq = static_cast<Eigen::Index>(g.coordinates.size());
  const auto nu = static_cast<Eigen::Index>(g.actuators.size());
  checkNodes(r, key("q"), g.q, N, nq, " (one per coordinate)");
  checkNodes(r, key("qd"), g.qd, N, nq, " (one per coordinate)");
  checkNodes(r, key("torque"), g.torque, N, nu, " (one per actuator)");
  checkNodes(r, key("com"), g.com, N, 3, " (x, y, z)");
  checkNodes(r, key("com_vel"), g.com_vel, N, 3, " (x, y, z)");

  // Pre-impact state: absent or nq entries.
  for (const auto& [k, v] :
       std::initializer_list<NamedVector>{{"q_minus", &g.q_minus}, {"qd_minus", &g.qd_minus}}) {
    if (v->size() != 0 && v->size() != nq) {
      r.fail(key(k), "expected " + std::to_string(nq) + " entries (one per coordinate), got " +
                         std::to_string(v->size()));
    }
    checkFiniteVector(r, key(k), *v);
  }

  // Solver summary.
  if (g.solver.iterations < 0) {
    r.fail(key("solver.iterations"),
           "expected a non-negative integer, got " + std::to_string(g.solver.iterations));
  }
  finite("solver.seconds", g.solver.seconds);
  finite("solver.constraint_violation", g.solver.constraint_violation);
  finite("solver.cost", g.solver.cost);
}


void checkBlendable(const Gait& a, const Gait& b, const std::string& context) {
  auto fail = [&](const std::string& what) { throw InputError(context + ": " + what); };
  if (a.coordinates != b.coordinates) fail("different coordinates");
  if (a.actuators != b.actuators) fail("different actuators");
  if (a.stance != b.stance) fail("different stance feet ('" + a.stance + "' and '" + b.stance + "')");
  if (a.outputs.size() != b.outputs.size()) {
    fail("different numbers of outputs (" + std::to_string(a.outputs.size()) + " and " +
         std::to_string(b.outputs.size()) + ")");
  }
  for (const BezierOutput& o : a.outputs) {
    const BezierOutput* p = b.findOutput(o.name);
    if (!p) fail("output '" + o.name + "' is missing in one of them");
    if (p->coeffs.size() != o.coeffs.size()) {
      fail("output '" + o.name + "' has degrees " + std::to_string(o.coeffs.size() - 1) + " and " +
           std::to_string(p->coeffs.size() - 1));
    }
  }
  if (a.time.size() != b.time.size()) {
    fail("different node counts (" + std::to_string(a.time.size()) + " and " +
         std::to_string(b.time.size()) + ")");
  }
  auto same = [&](const char* k, const auto& x, const auto& y) {
    if (x.rows() != y.rows() || x.cols() != y.cols()) fail(std::string("'") + k + "' is present in only one of them");
  };
  same("q", a.q, b.q);
  same("qd", a.qd, b.qd);
  same("torque", a.torque, b.torque);
  same("com", a.com, b.com);
  same("com_vel", a.com_vel, b.com_vel);
  same("q_minus", a.q_minus, b.q_minus);
  same("qd_minus", a.qd_minus, b.qd_minus);
}

// Library checks: gait models, distinct vx, blendability. `index[i]` is gait i's index
// in the file (for messages); gaits must already be sorted by vx.
void validateLibrary(const GaitLibrary& lib, const Reader& r, const std::vector<std::size_t>& index) {
  if (lib.model.empty()) r.fail("model", "expected a non-empty model name");
  for (std::size_t i = 0; i < lib.gaits.size(); ++i) {
    const std::string k = "gaits[" + std::to_string(index[i]) + "]";
    if (lib.gaits[i].model != lib.model) {
      r.fail(k + ".model", "expected '" + lib.model + "' (the library's model), got '" +
                               lib.gaits[i].model + "'");
    }
    if (i > 0) {
      const std::string kp = "gaits[" + std::to_string(index[i - 1]) + "]";
      if (lib.gaits[i].vx == lib.gaits[i - 1].vx) {
        r.fail(k + ".vx", "the same vx = " + numberText(lib.gaits[i].vx) + " as " + kp);
      }
      checkBlendable(lib.gaits[0], lib.gaits[i],
                     r.file() + ": key '" + k + "': cannot be blended with gaits[" +
                         std::to_string(index[0]) + "]");
    }
  }
}


}  // namespace gait_detail
}  // namespace hzdhlip
