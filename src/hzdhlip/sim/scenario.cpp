// The scenario file format (docs/scenario-format.md): its schema, one entry per key, and
// the reader; the command table's interpolation.
#include "hzdhlip/sim/scenario.hpp"

#include <cmath>

#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/estimation/sensor_config.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::sim {
namespace {

using yaml::Range;
using yaml::Where;

// Upper bounds that keep a run finite, with their reasons.
constexpr double kMaxDuration = 3600.0;  // [s]
const char* const kWhyDuration = "an hour of simulated time takes about an hour to compute; split longer runs";

// `command:` rows [t, vx, vy, yaw_rate], times increasing.
void readCommand(Scenario& s, const YAML::Node& v, const Where& at) {
  if (!v.IsSequence() || v.size() == 0) at.fail("expected a list of [t, vx, vy, yaw_rate] rows, got " + yaml::shown(v));
  s.command.clear();
  for (size_t i = 0; i < v.size(); ++i) {
    const Where w = at[i];
    if (!v[i].IsSequence() || v[i].size() != 4) w.fail("expected [t, vx, vy, yaw_rate], got " + yaml::shown(v[i]));
    CommandRow row{yaml::number(v[i][0], w, Range::atLeast(0)), yaml::number(v[i][1], w), yaml::number(v[i][2], w),
                   yaml::number(v[i][3], w)};
    if (!s.command.empty() && !(row.t > s.command.back().t)) {
      w.fail("expected times in increasing order, got " + v[i][0].Scalar() + " after " +
             yaml::formatNumber(s.command.back().t));
    }
    s.command.push_back(row);
  }
}

void readPushes(Scenario& s, const YAML::Node& v, const Where& at) {
  if (!v.IsSequence()) at.fail("expected a list of {t, force, duration}, got " + yaml::shown(v));
  s.pushes.clear();
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].IsMap()) at[i].fail("expected {t, force: [fx, fy, fz], duration}, got " + yaml::shown(v[i]));
    if (!v[i]["t"] || !v[i]["force"] || !v[i]["duration"]) at[i].fail("expected the keys t, force and duration");
    Push p;
    pushSchema().read(v[i], p, at[i]);
    s.pushes.push_back(p);
  }
}

const Schema<Scenario>& pushRecoverySchema() {
  static const Schema<Scenario> s = [] {
    Schema<Scenario> r("push_recovery");
    r.number("p", &Scenario::push_recovery_p, Range::above(0), "m", "recovered: the pre-impact H-LIP position error below this");
    r.number("v", &Scenario::push_recovery_v, Range::above(0), "m/s", "... and the velocity error below this, both planes");
    return r;
  }();
  return s;
}

}  // namespace

const Schema<Push>& pushSchema() {
  static const Schema<Push> s = [] {
    Schema<Push> p("push");
    p.number("t", &Push::t, Range::atLeast(0), "s", "start time");
    p.number("duration", &Push::duration, Range::above(0), "s", "how long the force acts");
    p.custom("force", "[3 numbers]", "any", "N", "force on the body, world frame",
             [](Push& x, const YAML::Node& n, const Where& at) {
               const auto f = yaml::numbers(n, at, 3);
               x.force = {f[0], f[1], f[2]};
             });
    p.text("body", &Push::body, {}, "MuJoCo body pushed; absent: the robot file's torso");
    return p;
  }();
  return s;
}

const Schema<Scenario>& scenarioSchema() {
  static const Schema<Scenario> s = [] {
    Schema<Scenario> c("scenario");
    c.number("duration", &Scenario::duration, Range::above(0, kMaxDuration, kWhyDuration), "s",
             "simulated time (required)");
    c.custom("command", "list", "rows [t, vx, vy, yaw_rate]", "s, m/s, m/s, rad/s",
             "velocity command, piecewise linear in t, held before the first and after the last row", readCommand);
    c.custom("pushes", "list", "{t, force, duration, body}", "s, N, s", "external forces (the push table)", readPushes);
    c.custom("terrain", "mapping", "docs: Terrain", "", "the ground (terrain.hpp); absent: flat",
             [](Scenario& x, const YAML::Node& n, const Where& at) {
               x.terrain_spec = parseTerrain(n, at.file);
               x.terrain = terrainTypeName(x.terrain_spec.type);
             });
    c.text("estimator", &Scenario::estimator, {"truth", "kalman"},
           "the state the controller gets: the true one, or simulated sensors + ESKF");
    c.custom("sensors", "mapping", "docs: Sensors", "", "the simulated sensors (estimator: kalman)",
             [](Scenario& x, const YAML::Node& n, const Where& at) { x.sensors = est::parseSensorSpec(n, at.file); });
    c.custom("mismatch", "mapping", "docs: Model mismatch", "", "changes to the simulated robot only",
             [](Scenario& x, const YAML::Node& n, const Where& at) { x.mismatch = parseMismatch(n, at.file); });
    c.custom("controller", "mapping", "docs/controller.md", "", "controller settings over the loaded ones",
             [](Scenario& x, const YAML::Node& n, const Where& at) {
               if (!n.IsMap()) at.fail("expected a mapping of controller settings (docs/controller.md), got " + yaml::shown(n));
               // Checked here against the defaults, so a bad key fails before any simulation.
               control::applyControllerConfig(n, control::defaultControllerConfig(), at.file + ": controller");
               x.controller_overrides = n;
             });
    c.integer("seed", &Scenario::seed, Range::between(0, 4294967295.0, "the terrain generator's seed is 32-bit"), "",
              "sensor noise; the rough terrain's seed defaults to it");
    c.number("control_rate", &Scenario::control_rate, Range::above(0, 100000, "a divisor of the physics rate"), "Hz",
             "controller ticks per second (zero-order hold between them)");
    c.text("start", &Scenario::start, {"standing"}, "initial posture: the robot file's standing pose, feet on the floor");
    c.number("foot_contact_force", &Scenario::foot_contact_force, Range::above(0, 1000), "N",
             "the foot switches the controller gets: a foot is in contact while its normal force exceeds this",
             "the robot file's");
    c.number("fall_height", &Scenario::fall_height,
             Range::between(0, 2, "above the standing torso every run is a fall at t = 0"), "m",
             "the robot fell when the torso origin is below this", "the robot file's");
    c.number("metrics_start", &Scenario::metrics_start, Range::between(0, kMaxDuration), "s",
             "the velocity RMSEs from this time on");
    c.custom("push_recovery", "mapping", "{p, v}", "m, m/s", "push recovery thresholds on the pre-impact H-LIP error",
             [](Scenario& x, const YAML::Node& n, const Where& at) {
               if (!n.IsMap()) at.fail("expected {p: M, v: M_PER_S}, got " + yaml::shown(n));
               pushRecoverySchema().read(n, x, at);
             });
    return c;
  }();
  return s;
}

control::Command Scenario::commandAt(double t) const {
  control::Command c;
  if (command.empty()) return c;
  const CommandRow* a = &command.front();
  const CommandRow* b = a;
  if (t <= command.front().t) {
    b = a;
  } else if (t >= command.back().t) {
    a = b = &command.back();
  } else {
    for (size_t i = 1; i < command.size(); ++i) {
      if (t < command[i].t) {
        a = &command[i - 1];
        b = &command[i];
        break;
      }
    }
  }
  const double w = b->t > a->t ? (t - a->t) / (b->t - a->t) : 0.0;
  c.vx = a->vx + w * (b->vx - a->vx);
  c.vy = a->vy + w * (b->vy - a->vy);
  c.yaw_rate = a->yaw_rate + w * (b->yaw_rate - a->yaw_rate);
  return c;
}

Scenario parseScenario(const std::string& text, const std::string& name) {
  return readScenario(yaml::parse(text, name), name);
}

Scenario readScenario(const YAML::Node& root, const std::string& name) {
  Scenario s;
  s.name = name;
  if (!root.IsDefined() || root.IsNull()) throw InputError(name + ": empty scenario (expected at least 'duration')");
  if (!root.IsMap()) throw InputError(name + ": expected a mapping at the top level, got " + yaml::shown(root));
  scenarioSchema().read(root, s, Where{name, ""});
  if (!root["duration"]) throw InputError(name + ": missing key 'duration'");
  const YAML::Node terrain = root["terrain"];
  if (!(terrain && terrain.IsMap() && terrain["seed"])) s.terrain_spec.seed = static_cast<unsigned>(s.seed);
  if (s.command.empty()) s.command.push_back({});
  return s;
}

Scenario loadScenario(const std::filesystem::path& file) { return readScenario(yaml::loadFile(file), file.string()); }

}  // namespace hzdhlip::sim
