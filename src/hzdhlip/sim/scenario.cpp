#include "hzdhlip/sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/estimation/sensor_config.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::sim {
namespace {

struct Reader {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(file + ": key '" + key + "': " + what);
  }
  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, "expected a number");
    double x;
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(x)) fail(key, "expected a finite number, got '" + n.Scalar() + "'");
    return x;
  }
  double positive(const YAML::Node& n, const std::string& key) const {
    const double x = number(n, key);
    if (!(x > 0)) fail(key, "expected a positive number, got " + n.Scalar());
    return x;
  }
  double nonNegative(const YAML::Node& n, const std::string& key) const {
    const double x = number(n, key);
    if (x < 0) fail(key, "expected a number >= 0, got " + n.Scalar());
    return x;
  }
  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, "expected a string");
    return n.Scalar();
  }
};

}  // namespace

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
  const Reader r{name};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name + ": " + e.what());
  }
  Scenario s;
  s.name = name;
  if (root.IsNull()) throw InputError(name + ": empty scenario (expected at least 'duration')");
  if (!root.IsMap()) throw InputError(name + ": expected a mapping at the top level");
  bool have_duration = false, terrain_seed_given = false;
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    const YAML::Node v = kv.second;
    if (k == "duration") {
      s.duration = r.positive(v, k);
      have_duration = true;
    } else if (k == "command") {
      if (!v.IsSequence() || v.size() == 0) r.fail(k, "expected a list of [t, vx, vy, yaw_rate] rows");
      for (size_t i = 0; i < v.size(); ++i) {
        const std::string key = k + "[" + std::to_string(i) + "]";
        if (!v[i].IsSequence() || v[i].size() != 4) r.fail(key, "expected [t, vx, vy, yaw_rate]");
        CommandRow row{r.nonNegative(v[i][0], key), r.number(v[i][1], key), r.number(v[i][2], key),
                       r.number(v[i][3], key)};
        if (!s.command.empty() && !(row.t > s.command.back().t)) {
          r.fail(key, "expected times in increasing order, got " + v[i][0].Scalar() + " after " +
                          std::to_string(s.command.back().t));
        }
        s.command.push_back(row);
      }
    } else if (k == "pushes") {
      if (!v.IsSequence()) r.fail(k, "expected a list of {t, force, duration}");
      for (size_t i = 0; i < v.size(); ++i) {
        const std::string key = k + "[" + std::to_string(i) + "]";
        if (!v[i].IsMap()) r.fail(key, "expected {t, force: [fx, fy, fz], duration}");
        Push p;
        bool has_t = false, has_f = false, has_d = false;
        for (const auto& e : v[i]) {
          const std::string pk = e.first.as<std::string>();
          const std::string kk = key + "." + pk;
          if (pk == "t") {
            p.t = r.nonNegative(e.second, kk);
            has_t = true;
          } else if (pk == "duration") {
            p.duration = r.positive(e.second, kk);
            has_d = true;
          } else if (pk == "force") {
            if (!e.second.IsSequence() || e.second.size() != 3) r.fail(kk, "expected [fx, fy, fz] in N");
            for (int j = 0; j < 3; ++j) p.force[j] = r.number(e.second[j], kk);
            has_f = true;
          } else if (pk == "body") {
            p.body = r.string(e.second, kk);
          } else {
            throw InputError(name + ": unknown key '" + kk + "'");
          }
        }
        if (!has_t || !has_f || !has_d) r.fail(key, "expected the keys t, force and duration");
        s.pushes.push_back(p);
      }
    } else if (k == "terrain") {
      s.terrain_spec = parseTerrain(v, name);
      s.terrain = terrainTypeName(s.terrain_spec.type);
      terrain_seed_given = v.IsMap() && v["seed"];
    } else if (k == "estimator") {
      s.estimator = r.string(v, k);
      if (s.estimator != "truth" && s.estimator != "kalman") {
        r.fail(k, "expected 'truth' or 'kalman', got '" + s.estimator + "'");
      }
    } else if (k == "sensors") {
      s.sensors = est::parseSensorSpec(v, name);
    } else if (k == "mismatch") {
      s.mismatch = parseMismatch(v, name);
    } else if (k == "controller") {
      if (!v.IsMap()) r.fail(k, "expected a mapping of controller settings (docs/controller.md)");
      // Checked here against the defaults, so a bad key fails before any simulation.
      control::applyControllerConfig(v, control::defaultControllerConfig(), name + ": controller");
      YAML::Emitter out;
      out << v;
      s.controller_overrides = out.c_str();
    } else if (k == "seed") {
      const double x = r.nonNegative(v, k);
      if (x != std::floor(x)) r.fail(k, "expected a non-negative integer, got " + v.Scalar());
      s.seed = static_cast<std::uint64_t>(x);
    } else if (k == "control_rate") {
      s.control_rate = r.positive(v, k);
    } else if (k == "start") {
      s.start = r.string(v, k);
      if (s.start != "standing") r.fail(k, "expected 'standing', got '" + s.start + "'");
    } else if (k == "fall_height") {
      s.fall_height = r.nonNegative(v, k);
    } else if (k == "metrics_start") {
      s.metrics_start = r.nonNegative(v, k);
    } else if (k == "push_recovery") {
      if (!v.IsMap()) r.fail(k, "expected {p: M, v: M_PER_S}");
      for (const auto& e : v) {
        const std::string pk = e.first.as<std::string>();
        if (pk == "p") s.push_recovery_p = r.positive(e.second, "push_recovery.p");
        else if (pk == "v") s.push_recovery_v = r.positive(e.second, "push_recovery.v");
        else throw InputError(name + ": unknown key 'push_recovery." + pk + "'");
      }
    } else {
      throw InputError(name + ": unknown key '" + k + "'");
    }
  }
  if (!have_duration) throw InputError(name + ": missing key 'duration'");
  if (!terrain_seed_given) s.terrain_spec.seed = static_cast<unsigned>(s.seed);
  if (s.command.empty()) s.command.push_back({});
  return s;
}

Scenario loadScenario(const std::filesystem::path& file) {
  return parseScenario(readTextFile(file), file.string());
}

}  // namespace hzdhlip::sim
