#include "hzdhlip/hzd/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <sstream>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::hzd {
namespace {

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void requirePositive(const std::string& where, const char* key, double v) {
  if (!std::isfinite(v) || v <= 0) {
    throw InputError(where + ": key '" + key + "': expected a positive number, got " + num(v));
  }
}
void requireNonNegative(const std::string& where, const char* key, double v) {
  if (!std::isfinite(v) || v < 0) {
    throw InputError(where + ": key '" + key + "': expected a number >= 0, got " + num(v));
  }
}

}  // namespace

void HzdConfig::validate(const std::string& where) const {
  if (intervals < 2 || intervals > 200) {
    throw InputError(where + ": key 'intervals': expected an integer in [2, 200], got " +
                     std::to_string(intervals));
  }
  if (bezier_degree < 3 || bezier_degree > 20) {
    throw InputError(where + ": key 'bezier_degree': expected an integer in [3, 20], got " +
                     std::to_string(bezier_degree));
  }
  requireNonNegative(where, "output_gain", output_gain);
  requirePositive(where, "period", period);
  requirePositive(where, "step_width", step_width);
  requirePositive(where, "z0", z0);
  if (!std::isfinite(vy)) throw InputError(where + ": key 'vy': expected a finite number");
  requireNonNegative(where, "swing_clearance", swing_clearance);
  requireNonNegative(where, "touchdown_velocity", touchdown_velocity);
  requireNonNegative(where, "min_foot_separation", min_foot_separation);
  requirePositive(where, "max_step_length", max_step_length);
  requirePositive(where, "com_height_tolerance", com_height_tolerance);
  requirePositive(where, "com_flow_tolerance", com_flow_tolerance);
  requirePositive(where, "friction", friction);
  requirePositive(where, "torque_limit", torque_limit);
  requirePositive(where, "base_tilt_limit", base_tilt_limit);
  requirePositive(where, "velocity_limit", velocity_limit);
  requirePositive(where, "acceleration_limit", acceleration_limit);
  requireNonNegative(where, "weight_torque", weight_torque);
  requireNonNegative(where, "weight_cot", weight_cot);
  requirePositive(where, "cot_min_distance", cot_min_distance);
  requirePositive(where, "cot_smoothing", cot_smoothing);
  if (max_iterations < 1) {
    throw InputError(where + ": key 'max_iterations': expected an integer >= 1, got " +
                     std::to_string(max_iterations));
  }
  requirePositive(where, "tolerance", tolerance);
  requirePositive(where, "acceptable_tolerance", acceptable_tolerance);
  requirePositive(where, "constraint_tolerance", constraint_tolerance);
  requirePositive(where, "max_violation", max_violation);
  requirePositive(where, "warm_mu_init", warm_mu_init);
  if (lbfgs_memory < 1) {
    throw InputError(where + ": key 'lbfgs_memory': expected an integer >= 1, got " +
                     std::to_string(lbfgs_memory));
  }
  if (print_level < 0 || print_level > 12) {
    throw InputError(where + ": key 'print_level': expected an integer in [0, 12], got " +
                     std::to_string(print_level));
  }
  requirePositive(where, "max_seconds", max_seconds);
  if (linear_solver.empty()) throw InputError(where + ": key 'linear_solver': empty");
  if (mu_strategy != "adaptive" && mu_strategy != "monotone") {
    throw InputError(where + ": key 'mu_strategy': expected 'adaptive' or 'monotone', got '" + mu_strategy + "'");
  }
  if (mumps_pivot_order < 0 || mumps_pivot_order > 7) {
    throw InputError(where + ": key 'mumps_pivot_order': expected an integer in [0, 7], got " +
                     std::to_string(mumps_pivot_order));
  }
  if (hessian != "exact" && hessian != "limited-memory") {
    throw InputError(where + ": key 'hessian': expected 'exact' or 'limited-memory', got '" + hessian + "'");
  }
  if (warm_mu_strategy != "adaptive" && warm_mu_strategy != "monotone") {
    throw InputError(where + ": key 'warm_mu_strategy': expected 'adaptive' or 'monotone', got '" + warm_mu_strategy +
                     "'");
  }
}

HzdConfig loadHzdConfig(const std::filesystem::path& file) {
  const std::string f = file.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(f);
  } catch (const YAML::BadFile&) {
    throw InputError(f + ": cannot open optimiser config");
  } catch (const YAML::Exception& e) {
    throw InputError(f + ": " + e.what());
  }
  HzdConfig c;
  if (root.IsNull()) return c;  // an empty file: all defaults
  if (!root.IsMap()) throw InputError(f + ": expected a mapping of option: value at the top level");

  // Each key and how to read it.
  std::map<std::string, std::function<void(const YAML::Node&)>> readers;
  auto dbl = [&](const char* k, double& v) { readers[k] = [&v](const YAML::Node& n) { v = n.as<double>(); }; };
  auto integer = [&](const char* k, int& v) { readers[k] = [&v](const YAML::Node& n) { v = n.as<int>(); }; };
  dbl("period", c.period);
  dbl("output_gain", c.output_gain);
  dbl("step_width", c.step_width);
  dbl("z0", c.z0);
  dbl("vy", c.vy);
  integer("intervals", c.intervals);
  integer("bezier_degree", c.bezier_degree);
  dbl("swing_clearance", c.swing_clearance);
  dbl("touchdown_velocity", c.touchdown_velocity);
  dbl("min_foot_separation", c.min_foot_separation);
  dbl("max_step_length", c.max_step_length);
  dbl("com_height_tolerance", c.com_height_tolerance);
  dbl("com_flow_tolerance", c.com_flow_tolerance);
  dbl("friction", c.friction);
  dbl("torque_limit", c.torque_limit);
  dbl("base_tilt_limit", c.base_tilt_limit);
  dbl("velocity_limit", c.velocity_limit);
  dbl("acceleration_limit", c.acceleration_limit);
  dbl("weight_torque", c.weight_torque);
  dbl("weight_cot", c.weight_cot);
  dbl("cot_min_distance", c.cot_min_distance);
  dbl("cot_smoothing", c.cot_smoothing);
  integer("max_iterations", c.max_iterations);
  dbl("tolerance", c.tolerance);
  dbl("acceptable_tolerance", c.acceptable_tolerance);
  dbl("constraint_tolerance", c.constraint_tolerance);
  dbl("max_violation", c.max_violation);
  integer("lbfgs_memory", c.lbfgs_memory);
  readers["hessian"] = [&c](const YAML::Node& n) { c.hessian = n.as<std::string>(); };
  readers["mu_strategy"] = [&c](const YAML::Node& n) { c.mu_strategy = n.as<std::string>(); };
  integer("mumps_pivot_order", c.mumps_pivot_order);
  dbl("warm_mu_init", c.warm_mu_init);
  readers["warm_mu_strategy"] = [&c](const YAML::Node& n) { c.warm_mu_strategy = n.as<std::string>(); };
  integer("print_level", c.print_level);
  readers["print_progress"] = [&c](const YAML::Node& n) { c.print_progress = n.as<bool>(); };
  readers["linear_solver"] = [&c](const YAML::Node& n) { c.linear_solver = n.as<std::string>(); };
  dbl("max_seconds", c.max_seconds);
  readers["ipopt"] = [&c, f](const YAML::Node& n) {
    if (!n.IsMap()) throw InputError(f + ": key 'ipopt': expected a mapping of IPOPT option: value");
    for (const auto& kv : n) c.ipopt[kv.first.as<std::string>()] = kv.second.as<std::string>();
  };

  for (const auto& kv : root) {
    if (!kv.first.IsScalar()) throw InputError(f + ": expected option names as keys, got a complex (non-scalar) key");
    const auto key = kv.first.Scalar();
    const auto it = readers.find(key);
    if (it == readers.end()) throw InputError(f + ": unknown key '" + key + "'");
    try {
      it->second(kv.second);
    } catch (const YAML::Exception& e) {
      throw InputError(f + ": key '" + key + "': " + e.what());
    }
  }
  c.validate(f);
  return c;
}

std::filesystem::path defaultHzdConfigPath() { return dataDir() / "hzd" / "default.yaml"; }

}  // namespace hzdhlip::hzd
