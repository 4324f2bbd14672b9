// Gait and library files (gait.hpp): reading a gait from its node tree (YAML or JSON,
// util/yaml_tree.hpp) and writing YAML through yaml-cpp's emitter or JSON as text, numbers
// in both as the shortest round-trip decimal.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>

#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/gait/gait_detail.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip {
namespace {

using namespace gait_detail;
using yaml::describe;
using yaml::Format;
using yaml::formatOf;

Gait readGait(const YAML::Node& node, const Reader& r, const std::string& prefix) {
  auto key = [&](const char* k) { return joinKey(prefix, k); };
  // The version first: a file of another version may have other keys.
  if (node.IsMap() && node["version"]) {
    const int version = r.integer(node["version"], key("version"));
    if (version != kFormatVersion) {
      r.fail(key("version"), "unsupported version " + std::to_string(version) +
                                 " (this build reads version " + std::to_string(kFormatVersion) + ")");
    }
  }
  r.checkKeys(node, prefix,
              {"version", "model", "coordinates", "actuators", "vx", "period", "z0", "outputs"},
              {"vy", "step_width", "stance", "time", "q", "qd", "torque", "com", "com_vel",
               "q_minus", "qd_minus", "solver"});
  Gait g;

  // Header and scalars.
  g.version = r.integer(node["version"], key("version"));
  g.model = r.string(node["model"], key("model"));
  g.coordinates = r.strings(node["coordinates"], key("coordinates"));
  g.actuators = r.strings(node["actuators"], key("actuators"));
  g.vx = r.number(node["vx"], key("vx"));
  g.period = r.number(node["period"], key("period"));
  g.z0 = r.number(node["z0"], key("z0"));
  if (node["vy"]) g.vy = r.number(node["vy"], key("vy"));
  if (node["step_width"]) g.step_width = r.number(node["step_width"], key("step_width"));
  if (node["stance"]) g.stance = r.string(node["stance"], key("stance"));

  // Outputs: a sequence of {name, coeffs}.
  const YAML::Node outs = node["outputs"];
  if (!outs.IsSequence()) r.fail(key("outputs"), "expected a sequence of outputs, got " + describe(outs));
  for (std::size_t i = 0; i < outs.size(); ++i) {
    const std::string k = key("outputs") + "[" + std::to_string(i) + "]";
    r.checkKeys(outs[i], k, {"name", "coeffs"}, {});
    BezierOutput o;
    o.name = r.string(outs[i]["name"], k + ".name");
    o.coeffs = r.numbers(outs[i]["coeffs"], k + ".coeffs");
    g.outputs.push_back(std::move(o));
  }

  // Node trajectories.
  const auto nq = static_cast<Eigen::Index>(g.coordinates.size());
  const auto nu = static_cast<Eigen::Index>(g.actuators.size());
  if (node["time"]) g.time = r.vector(node["time"], key("time"));
  if (node["q"]) g.q = r.matrix(node["q"], key("q"), nq, " (one per coordinate)");
  if (node["qd"]) g.qd = r.matrix(node["qd"], key("qd"), nq, " (one per coordinate)");
  if (node["torque"]) g.torque = r.matrix(node["torque"], key("torque"), nu, " (one per actuator)");
  if (node["com"]) g.com = r.matrix(node["com"], key("com"), 3, " (x, y, z)");
  if (node["com_vel"]) g.com_vel = r.matrix(node["com_vel"], key("com_vel"), 3, " (x, y, z)");
  for (Eigen::MatrixXd* m : {&g.q, &g.qd, &g.torque, &g.com, &g.com_vel}) {
    if (m->rows() == 0) m->resize(0, 0);
  }
  if (node["q_minus"]) g.q_minus = r.vector(node["q_minus"], key("q_minus"));
  if (node["qd_minus"]) g.qd_minus = r.vector(node["qd_minus"], key("qd_minus"));

  // Solver summary.
  if (const YAML::Node s = node["solver"]) {
    const std::string k = key("solver");
    r.checkKeys(s, k, {}, {"status", "iterations", "seconds", "constraint_violation", "cost"});
    if (s["status"]) g.solver.status = r.string(s["status"], k + ".status");
    if (s["iterations"]) g.solver.iterations = r.integer(s["iterations"], k + ".iterations");
    if (s["seconds"]) g.solver.seconds = r.number(s["seconds"], k + ".seconds");
    if (s["constraint_violation"]) {
      g.solver.constraint_violation = r.number(s["constraint_violation"], k + ".constraint_violation");
    }
    if (s["cost"]) g.solver.cost = r.number(s["cost"], k + ".cost");
  }

  validateGait(g, r, prefix);
  return g;
}


// ---------------------------------------------------------------------------------------
// Writing. YAML through yaml-cpp's emitter (it quotes names when needed), JSON as text with
// nlohmann's string escaping; numbers in both as the shortest round-trip decimal.
// ---------------------------------------------------------------------------------------

void emitNumbers(YAML::Emitter& e, const double* x, Eigen::Index n) {
  e << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < n; ++i) e << numberText(x[i]);
  e << YAML::EndSeq;
}

void emitMatrix(YAML::Emitter& e, const Eigen::MatrixXd& m) {
  e << YAML::BeginSeq;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    const Eigen::RowVectorXd row = m.row(r);
    emitNumbers(e, row.data(), row.size());
  }
  e << YAML::EndSeq;
}

void emitGait(YAML::Emitter& e, const Gait& g) {
  using YAML::Key;
  using YAML::Value;
  e << YAML::BeginMap;
  e << Key << "version" << Value << g.version;
  e << Key << "model" << Value << g.model;
  e << Key << "coordinates" << Value << YAML::Flow << g.coordinates;
  e << Key << "actuators" << Value << YAML::Flow << g.actuators;
  e << Key << "vx" << Value << numberText(g.vx);
  e << Key << "vy" << Value << numberText(g.vy);
  e << Key << "period" << Value << numberText(g.period);
  e << Key << "step_width" << Value << numberText(g.step_width);
  e << Key << "z0" << Value << numberText(g.z0);
  e << Key << "stance" << Value << g.stance;
  e << Key << "outputs" << Value << YAML::BeginSeq;
  for (const BezierOutput& o : g.outputs) {
    e << YAML::BeginMap << Key << "name" << Value << o.name << Key << "coeffs" << Value;
    emitNumbers(e, o.coeffs.data(), static_cast<Eigen::Index>(o.coeffs.size()));
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  if (g.time.size() > 0) {
    e << Key << "time" << Value;
    emitNumbers(e, g.time.data(), g.time.size());
  }
  for (const auto& [k, m] : std::initializer_list<NamedMatrix>{
           {"q", &g.q}, {"qd", &g.qd}, {"torque", &g.torque}, {"com", &g.com}, {"com_vel", &g.com_vel}}) {
    if (m->rows() == 0) continue;
    e << Key << k << Value;
    emitMatrix(e, *m);
  }
  if (g.q_minus.size() > 0) {
    e << Key << "q_minus" << Value;
    emitNumbers(e, g.q_minus.data(), g.q_minus.size());
  }
  if (g.qd_minus.size() > 0) {
    e << Key << "qd_minus" << Value;
    emitNumbers(e, g.qd_minus.data(), g.qd_minus.size());
  }
  e << Key << "solver" << Value << YAML::BeginMap;
  e << Key << "status" << Value << g.solver.status;
  e << Key << "iterations" << Value << g.solver.iterations;
  e << Key << "seconds" << Value << numberText(g.solver.seconds);
  e << Key << "constraint_violation" << Value << numberText(g.solver.constraint_violation);
  e << Key << "cost" << Value << numberText(g.solver.cost);
  e << YAML::EndMap;
  e << YAML::EndMap;
}

std::string jsonString(const std::string& s) { return nlohmann::json(s).dump(); }

// As numberText, but −0 as "-0.0": a JSON reader takes "-0" for the integer 0.
std::string jsonNumber(double x) {
  return (x == 0 && std::signbit(x)) ? std::string("-0.0") : numberText(x);
}

std::string jsonNumbers(const double* x, Eigen::Index n) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < n; ++i) s += (i ? ", " : "") + jsonNumber(x[i]);
  return s + "]";
}

std::string jsonNames(const std::vector<std::string>& names) {
  std::string s = "[";
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + jsonString(names[i]);
  return s + "]";
}

// One gait as a JSON object; `ind` is the indentation of its opening line.
void writeGaitJson(std::ostream& os, const Gait& g, const std::string& ind) {
  const std::string in = ind + "  ";
  std::vector<std::string> items;
  items.push_back("\"version\": " + std::to_string(g.version));
  items.push_back("\"model\": " + jsonString(g.model));
  items.push_back("\"coordinates\": " + jsonNames(g.coordinates));
  items.push_back("\"actuators\": " + jsonNames(g.actuators));
  items.push_back("\"vx\": " + jsonNumber(g.vx));
  items.push_back("\"vy\": " + jsonNumber(g.vy));
  items.push_back("\"period\": " + jsonNumber(g.period));
  items.push_back("\"step_width\": " + jsonNumber(g.step_width));
  items.push_back("\"z0\": " + jsonNumber(g.z0));
  items.push_back("\"stance\": " + jsonString(g.stance));
  std::string outs = "\"outputs\": [";
  for (std::size_t i = 0; i < g.outputs.size(); ++i) {
    const BezierOutput& o = g.outputs[i];
    outs += (i ? ",\n" : "\n") + in + "  {\"name\": " + jsonString(o.name) + ", \"coeffs\": " +
            jsonNumbers(o.coeffs.data(), static_cast<Eigen::Index>(o.coeffs.size())) + "}";
  }
  outs += (g.outputs.empty() ? "]" : "\n" + in + "]");
  items.push_back(outs);
  if (g.time.size() > 0) items.push_back("\"time\": " + jsonNumbers(g.time.data(), g.time.size()));
  for (const auto& [k, m] : std::initializer_list<NamedMatrix>{
           {"q", &g.q}, {"qd", &g.qd}, {"torque", &g.torque}, {"com", &g.com}, {"com_vel", &g.com_vel}}) {
    if (m->rows() == 0) continue;
    std::string s = std::string("\"") + k + "\": [";
    for (Eigen::Index r = 0; r < m->rows(); ++r) {
      const Eigen::RowVectorXd row = m->row(r);
      s += (r ? ",\n" : "\n") + in + "  " + jsonNumbers(row.data(), row.size());
    }
    items.push_back(s + "\n" + in + "]");
  }
  if (g.q_minus.size() > 0) items.push_back("\"q_minus\": " + jsonNumbers(g.q_minus.data(), g.q_minus.size()));
  if (g.qd_minus.size() > 0) {
    items.push_back("\"qd_minus\": " + jsonNumbers(g.qd_minus.data(), g.qd_minus.size()));
  }
  items.push_back("\"solver\": {\"status\": " + jsonString(g.solver.status) +
                  ", \"iterations\": " + std::to_string(g.solver.iterations) +
                  ", \"seconds\": " + jsonNumber(g.solver.seconds) +
                  ", \"constraint_violation\": " + jsonNumber(g.solver.constraint_violation) +
                  ", \"cost\": " + jsonNumber(g.solver.cost) + "}");
  os << "{";
  for (std::size_t i = 0; i < items.size(); ++i) os << (i ? ",\n" : "\n") << in << items[i];
  os << "\n" << ind << "}";
}

void writeYaml(const std::filesystem::path& file, const std::function<void(YAML::Emitter&)>& fill) {
  YAML::Emitter e;
  e.SetIndent(2);
  fill(e);
  if (!e.good()) throw InputError(file.string() + ": YAML emitter: " + e.GetLastError());
  const std::string text = std::string(e.c_str()) + "\n";
  writeFileAtomic(file, [&](std::ostream& os) { os << text; });
}

std::vector<std::size_t> identityIndex(std::size_t n) {
  std::vector<std::size_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  return idx;
}

}  // namespace

Gait loadGait(const std::filesystem::path& file) {
  const YAML::Node root = yaml::parseYamlOrJson(file);
  const Reader r(file.string());
  return readGait(root, r, "");
}

void saveGait(const Gait& gait, const std::filesystem::path& file) {
  const Format format = formatOf(file);
  validateGait(gait, Reader(file.string()), "");
  if (format == Format::Yaml) {
    writeYaml(file, [&](YAML::Emitter& e) { emitGait(e, gait); });
  } else {
    writeFileAtomic(file, [&](std::ostream& os) {
      writeGaitJson(os, gait, "");
      os << "\n";
    });
  }
}

GaitLibrary loadGaitLibrary(const std::filesystem::path& file) {
  const YAML::Node root = yaml::parseYamlOrJson(file);
  const Reader r(file.string());
  if (root.IsMap() && root["version"]) {
    const int version = r.integer(root["version"], "version");
    if (version != kFormatVersion) {
      r.fail("version", "unsupported version " + std::to_string(version) +
                            " (this build reads version " + std::to_string(kFormatVersion) + ")");
    }
  }
  r.checkKeys(root, "", {"version", "model", "gaits"}, {});
  GaitLibrary lib;
  lib.model = r.string(root["model"], "model");
  const YAML::Node gaits = root["gaits"];
  if (!gaits.IsSequence()) r.fail("gaits", "expected a sequence of gaits, got " + describe(gaits));
  if (gaits.size() == 0) r.fail("gaits", "expected at least one gait, got none");
  for (std::size_t i = 0; i < gaits.size(); ++i) {
    lib.gaits.push_back(readGait(gaits[i], r, "gaits[" + std::to_string(i) + "]"));
  }
  // Sort by vx, remembering each gait's index in the file for the messages.
  std::vector<std::size_t> order = identityIndex(lib.gaits.size());
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return lib.gaits[a].vx < lib.gaits[b].vx; });
  std::vector<Gait> sorted;
  for (std::size_t i : order) sorted.push_back(std::move(lib.gaits[i]));
  lib.gaits = std::move(sorted);
  validateLibrary(lib, r, order);
  return lib;
}

void saveGaitLibrary(const GaitLibrary& lib, const std::filesystem::path& file) {
  const Format format = formatOf(file);
  const Reader r(file.string());
  if (lib.gaits.empty()) r.fail("gaits", "expected at least one gait, got none");
  for (std::size_t i = 0; i < lib.gaits.size(); ++i) {
    validateGait(lib.gaits[i], r, "gaits[" + std::to_string(i) + "]");
    if (i > 0 && !(lib.gaits[i].vx > lib.gaits[i - 1].vx)) {
      r.fail("gaits[" + std::to_string(i) + "].vx",
             "expected gaits sorted by increasing vx, got " + numberText(lib.gaits[i].vx) +
                 " after " + numberText(lib.gaits[i - 1].vx));
    }
  }
  validateLibrary(lib, r, identityIndex(lib.gaits.size()));
  if (format == Format::Yaml) {
    writeYaml(file, [&](YAML::Emitter& e) {
      e << YAML::BeginMap;
      e << YAML::Key << "version" << YAML::Value << kFormatVersion;
      e << YAML::Key << "model" << YAML::Value << lib.model;
      e << YAML::Key << "gaits" << YAML::Value << YAML::BeginSeq;
      for (const Gait& g : lib.gaits) emitGait(e, g);
      e << YAML::EndSeq << YAML::EndMap;
    });
  } else {
    writeFileAtomic(file, [&](std::ostream& os) {
      os << "{\n  \"version\": " << kFormatVersion << ",\n  \"model\": " << jsonString(lib.model)
         << ",\n  \"gaits\": [";
      for (std::size_t i = 0; i < lib.gaits.size(); ++i) {
        os << (i ? ",\n" : "\n") << "    ";
        writeGaitJson(os, lib.gaits[i], "    ");
      }
      os << "\n  ]\n}\n";
    });
  }
}

}  // namespace hzdhlip
