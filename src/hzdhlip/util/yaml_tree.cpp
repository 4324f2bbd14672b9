// The reader of gait and library files (yaml_tree.hpp): JSON to a YAML node tree through
// nlohmann's SAX events, and TreeReader's typed values with errors naming file and key.
#include "hzdhlip/util/yaml_tree.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::yaml {
namespace {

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

bool isStringTagged(const YAML::Node& n) {
  const std::string& tag = n.Tag();
  return tag == "!" || (tag.size() >= 4 && tag.compare(tag.size() - 4, 4, ":str") == 0);
}

}  // namespace

std::string numberText(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, res.ptr);
}

std::string joinKey(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

Format formatOf(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".yaml" || ext == ".yml") return Format::Yaml;
  if (ext == ".json") return Format::Json;
  throw InputError(file.string() + ": unsupported file extension '" + ext +
                   "' (expected .yaml, .yml or .json)");
}

YAML::Node parseYamlOrJson(const std::filesystem::path& file) {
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

void TreeReader::fail(const std::string& key, const std::string& msg) const {
  throw InputError(file_ + ": key '" + key + "': " + msg);
}

void TreeReader::checkKeys(const YAML::Node& node, const std::string& path,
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

double TreeReader::number(const YAML::Node& n, const std::string& key, const std::string& where) const {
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

int TreeReader::integer(const YAML::Node& n, const std::string& key) const {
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

std::string TreeReader::string(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(key, "expected a string, got " + describe(n));
  return n.Scalar();
}

std::vector<std::string> TreeReader::strings(const YAML::Node& n, const std::string& key) const {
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

std::vector<double> TreeReader::numbers(const YAML::Node& n, const std::string& key) const {
  if (!n.IsSequence()) fail(key, "expected a sequence of numbers, got " + describe(n));
  std::vector<double> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(number(n[i], key, "entry " + std::to_string(i)));
  }
  return out;
}

Eigen::VectorXd TreeReader::vector(const YAML::Node& n, const std::string& key) const {
  const std::vector<double> v = numbers(n, key);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::MatrixXd TreeReader::matrix(const YAML::Node& n, const std::string& key, Eigen::Index cols,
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
}  // namespace hzdhlip::yaml
