#include "hzdhlip/gait/gait.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip {

// ---------------------------------------------------------------------------------------
// Gait accessors
// ---------------------------------------------------------------------------------------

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

namespace {

constexpr int kFormatVersion = 1;

using NamedMatrix = std::pair<const char*, const Eigen::MatrixXd*>;
using NamedVector = std::pair<const char*, const Eigen::VectorXd*>;

// ---------------------------------------------------------------------------------------
// Numbers as text: the shortest decimal that reads back as the same double.
// ---------------------------------------------------------------------------------------

std::string numberText(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, res.ptr);
}

std::string joinKey(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

enum class Format { Yaml, Json };

Format formatOf(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".yaml" || ext == ".yml") return Format::Yaml;
  if (ext == ".json") return Format::Json;
  throw InputError(file.string() + ": unsupported file extension '" + ext +
                   "' (expected .yaml, .yml or .json)");
}

// ---------------------------------------------------------------------------------------
// Parsing: both formats become a YAML::Node tree. JSON strings carry the tag "!" as quoted
// YAML scalars do, so that "0.5" (a string) is not taken for a number in either format.
// ---------------------------------------------------------------------------------------

// Builds the node tree from nlohmann's SAX events, tracking the key path so that JSON
// errors (a number that overflows to infinity, a duplicate key) name the key too.
class JsonToYaml {
 public:
  YAML::Node root;
  std::string error;

  bool null() { return put(YAML::Node(YAML::NodeType::Null)); }
  bool boolean(bool v) { return put(YAML::Node(v ? "true" : "false")); }
  bool number_integer(std::int64_t v) { return put(YAML::Node(std::to_string(v))); }
  bool number_unsigned(std::uint64_t v) { return put(YAML::Node(std::to_string(v))); }
  // The literal's own text, parsed exactly later (from_chars).
  bool number_float(double, const std::string& text) { return put(YAML::Node(text)); }
  bool string(std::string& v) {
    YAML::Node n(v);
    n.SetTag("!");
    return put(n);
  }
  bool binary(nlohmann::json::binary_t&) { return put(YAML::Node(YAML::NodeType::Null)); }
  bool start_object(std::size_t) {
    stack_.push_back({YAML::Node(YAML::NodeType::Map), valuePath(), "", {}});
    return true;
  }
  bool key(std::string& k) {
    Frame& f = stack_.back();
    if (!f.keys.insert(k).second) {
      error = "duplicate key '" + joinKey(f.path, k) + "'";
      return false;
    }
    f.key = k;
    return true;
  }
  bool end_object() { return pop(); }
  bool start_array(std::size_t) {
    stack_.push_back({YAML::Node(YAML::NodeType::Sequence), valuePath(), "", {}});
    return true;
  }
  bool end_array() { return pop(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::json::exception& e) {
    const std::string at = valuePath();
    error = "invalid JSON" + (at.empty() ? std::string() : " at key '" + at + "'") + ": " + e.what();
    return false;
  }

 private:
  struct Frame {
    YAML::Node node;
    std::string path;
    std::string key;  // the key of the value being read (mappings)
    std::set<std::string> keys;
  };

  // Path of the value about to be read: "gaits[2].q".
  std::string valuePath() const {
    if (stack_.empty()) return "";
    const Frame& f = stack_.back();
    if (f.node.IsMap()) return joinKey(f.path, f.key);
    return f.path + "[" + std::to_string(f.node.size()) + "]";
  }
  bool put(const YAML::Node& n) {
    if (stack_.empty()) {
      root = n;
      return true;
    }
    Frame& f = stack_.back();
    if (f.node.IsMap()) {
      f.node[f.key] = n;
    } else {
      f.node.push_back(n);
    }
    return true;
  }
  bool pop() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    return put(f.node);
  }

  std::vector<Frame> stack_;
};

YAML::Node parseFile(const std::filesystem::path& file) {
  const Format format = formatOf(file);
  const std::string text = readTextFile(file);
  if (format == Format::Json) {
    JsonToYaml builder;
    if (!nlohmann::json::sax_parse(text, &builder)) {
      throw InputError(file.string() + ": " + (builder.error.empty() ? "invalid JSON" : builder.error));
    }
    return builder.root;
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ": invalid YAML: " + e.what());
  }
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    default:
      return "nothing";
  }
}

bool isStringTagged(const YAML::Node& n) {
  const std::string& tag = n.Tag();
  return tag == "!" || (tag.size() >= 4 && tag.compare(tag.size() - 4, 4, ":str") == 0);
}

// Reads typed values from a node tree; every error names the file and the key.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    throw InputError(file_ + ": key '" + key + "': " + msg);
  }

  // `node` must be a mapping whose keys are all in required ∪ optional, without
  // duplicates, and that holds every required key.
  void checkKeys(const YAML::Node& node, const std::string& path,
                 std::initializer_list<const char*> required,
                 std::initializer_list<const char*> optional) const {
    if (!node.IsMap()) {
      if (path.empty()) throw InputError(file_ + ": expected a mapping, got " + describe(node));
      fail(path, "expected a mapping, got " + describe(node));
    }
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : describe(kv.first);
      auto is = [&](const char* k) { return key == k; };
      if (std::none_of(required.begin(), required.end(), is) &&
          std::none_of(optional.begin(), optional.end(), is)) {
        std::string allowed;
        for (const char* k : required) allowed += (allowed.empty() ? "" : ", ") + std::string(k);
        for (const char* k : optional) allowed += (allowed.empty() ? "" : ", ") + std::string(k);
        throw InputError(file_ + ": unknown key '" + joinKey(path, key) +
                         "' (expected one of: " + allowed + ")");
      }
      if (!seen.insert(key).second) {
        throw InputError(file_ + ": duplicate key '" + joinKey(path, key) + "'");
      }
    }
    for (const char* k : required) {
      if (!seen.count(k)) {
        throw InputError(file_ + ": missing required key '" + joinKey(path, k) + "'");
      }
    }
  }

  // A finite number. `where` locates an element inside the key ("row 3, column 5").
  double number(const YAML::Node& n, const std::string& key, const std::string& where = "") const {
    const std::string at = where.empty() ? "" : " (" + where + ")";
    if (!n.IsScalar() || isStringTagged(n)) {
      fail(key, "expected a number, got " + (n.IsScalar() ? "the string " : std::string()) +
                    describe(n) + at);
    }
    const std::string& s = n.Scalar();
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (first != last && *first == '+') ++first;
    double x = 0;
    const auto res = std::from_chars(first, last, x);
    const bool special = s == ".inf" || s == "-.inf" || s == "+.inf" || s == ".Inf" ||
                         s == "-.Inf" || s == ".INF" || s == "-.INF" || s == ".nan" ||
                         s == ".NaN" || s == ".NAN";
    if (special || (res.ec == std::errc() && res.ptr == last && !std::isfinite(x))) {
      fail(key, "expected a finite number, got " + s + at);
    }
    if (res.ec == std::errc::result_out_of_range) fail(key, "number out of range: " + s + at);
    if (res.ec != std::errc() || res.ptr != last || s.empty()) {
      fail(key, "expected a number, got " + describe(n) + at);
    }
    return x;
  }

  int integer(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || isStringTagged(n)) {
      fail(key, "expected an integer, got " + (n.IsScalar() ? "the string " : std::string()) +
                    describe(n));
    }
    const std::string& s = n.Scalar();
    long long x = 0;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), x);
    if (res.ec != std::errc() || res.ptr != s.data() + s.size() || x < INT32_MIN ||
        x > INT32_MAX) {
      fail(key, "expected an integer, got " + describe(n));
    }
    return static_cast<int>(x);
  }

  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, "expected a string, got " + describe(n));
    return n.Scalar();
  }

  std::vector<std::string> strings(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) fail(key, "expected a sequence of names, got " + describe(n));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) {
        fail(key, "expected a name, got " + describe(n[i]) + " (entry " + std::to_string(i) + ")");
      }
      out.push_back(n[i].Scalar());
    }
    return out;
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) fail(key, "expected a sequence of numbers, got " + describe(n));
    std::vector<double> out;
    out.reserve(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
      out.push_back(number(n[i], key, "entry " + std::to_string(i)));
    }
    return out;
  }

  Eigen::VectorXd vector(const YAML::Node& n, const std::string& key) const {
    const std::vector<double> v = numbers(n, key);
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }

  // A matrix as a sequence of rows; every row must have `cols` entries (`cols_what` says
  // what the columns are, for the message).
  Eigen::MatrixXd matrix(const YAML::Node& n, const std::string& key, Eigen::Index cols,
                         const std::string& cols_what) const {
    if (!n.IsSequence()) fail(key, "expected a sequence of rows, got " + describe(n));
    const auto rows = static_cast<Eigen::Index>(n.size());
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r) {
      const YAML::Node row = n[static_cast<std::size_t>(r)];
      if (!row.IsSequence()) {
        fail(key, "expected a row (a sequence of numbers), got " + describe(row) + " (row " +
                      std::to_string(r) + ")");
      }
      if (static_cast<Eigen::Index>(row.size()) != cols) {
        fail(key, "expected " + std::to_string(cols) + " columns" + cols_what + ", got " +
                      std::to_string(row.size()) + " (row " + std::to_string(r) + ")");
      }
      for (Eigen::Index c = 0; c < cols; ++c) {
        m(r, c) = number(row[static_cast<std::size_t>(c)], key,
                         "row " + std::to_string(r) + ", column " + std::to_string(c));
      }
    }
    return m;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// ---------------------------------------------------------------------------------------
// Validation of a Gait in memory (after loading, and before saving).
// ---------------------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------------------
// Reading a Gait from a node.
// ---------------------------------------------------------------------------------------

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
// Blending compatibility.
// ---------------------------------------------------------------------------------------

// Throws InputError `context + ": " + what` when a and b cannot be blended.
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

void checkFiniteVx(double vx) {
  if (!std::isfinite(vx)) throw InputError("gait library: vx: expected a finite number, got " + numberText(vx));
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------------------

Gait loadGait(const std::filesystem::path& file) {
  const YAML::Node root = parseFile(file);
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
  const YAML::Node root = parseFile(file);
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

GaitBlend blendWeights(const GaitLibrary& lib, double vx) {
  checkFiniteVx(vx);
  const auto& g = lib.gaits;
  if (g.empty()) throw InputError("gait library" + (lib.model.empty() ? "" : " '" + lib.model + "'") + ": no gaits");
  for (std::size_t i = 1; i < g.size(); ++i) {
    if (!(g[i].vx > g[i - 1].vx)) {
      throw InputError("gait library: gaits must be sorted by increasing vx, got gaits[" +
                       std::to_string(i) + "].vx = " + numberText(g[i].vx) + " after " +
                       numberText(g[i - 1].vx));
    }
  }
  if (g.size() == 1) return {&g[0], &g[0], 0.0, vx != g[0].vx};
  // Clamp to the range: w_hi = 0 below, 1 above.
  if (vx <= g.front().vx) return {&g[0], &g[1], 0.0, vx < g.front().vx};
  if (vx >= g.back().vx) return {&g[g.size() - 2], &g.back(), 1.0, vx > g.back().vx};
  // The segment [lo, hi) holding vx: w_hi = (vx − vx_lo) / (vx_hi − vx_lo).
  const auto it = std::upper_bound(g.begin(), g.end(), vx,
                                   [](double x, const Gait& gait) { return x < gait.vx; });
  const Gait* hi = &*it;
  const Gait* lo = hi - 1;
  return {lo, hi, (vx - lo->vx) / (hi->vx - lo->vx), false};
}

Gait interpolate(const GaitLibrary& lib, double vx, bool* clamped) {
  const GaitBlend b = blendWeights(lib, vx);
  if (clamped) *clamped = b.clamped;
  const Gait& lo = *b.lo;
  const Gait& hi = *b.hi;
  checkBlendable(lo, hi, "gait library: gaits at vx = " + numberText(lo.vx) + " and " +
                             numberText(hi.vx) + " cannot be blended");
  // x = (1 − w) x_lo + w x_hi; at w = 0 and w = 1 the end value itself (bit-exact, −0 too).
  const double w = b.w_hi;
  auto mix = [w](const auto& a, const auto& c) -> std::decay_t<decltype(a)> {
    if (w == 0) return a;
    if (w == 1) return c;
    return (1 - w) * a + w * c;
  };
  Gait g = lo;
  if (!lib.model.empty()) g.model = lib.model;
  g.vx = mix(lo.vx, hi.vx);
  g.vy = mix(lo.vy, hi.vy);
  g.period = mix(lo.period, hi.period);
  g.step_width = mix(lo.step_width, hi.step_width);
  g.z0 = mix(lo.z0, hi.z0);
  for (BezierOutput& o : g.outputs) {
    const BezierOutput& h = *hi.findOutput(o.name);
    for (std::size_t i = 0; i < o.coeffs.size(); ++i) o.coeffs[i] = mix(o.coeffs[i], h.coeffs[i]);
  }
  g.time = mix(lo.time, hi.time);
  g.q = mix(lo.q, hi.q);
  g.qd = mix(lo.qd, hi.qd);
  g.torque = mix(lo.torque, hi.torque);
  g.com = mix(lo.com, hi.com);
  g.com_vel = mix(lo.com_vel, hi.com_vel);
  g.q_minus = mix(lo.q_minus, hi.q_minus);
  g.qd_minus = mix(lo.qd_minus, hi.qd_minus);
  g.solver = GaitSolverSummary{};
  g.solver.status = "interpolated";
  return g;
}

}  // namespace hzdhlip
