// The checked YAML readers every configuration file goes through (yaml_reader.hpp): the
// document check (duplicate and complex keys), and the scalar and list readers with their
// one-line errors.
#include "hzdhlip/util/yaml_reader.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::yaml {
namespace {

// " in [0, 3600]", " > 0" or "" for a range in a message.
std::string bound(const Range& r) {
  const std::string t = r.text();
  if (t == "any") return "";
  return (t[0] == '[' || t[0] == '(' ? " in " : " ") + t;
}

// A document of aliases can name the same node many times; the walk stops at this many.
constexpr long kMaxNodes = 1000000;
constexpr int kMaxDepth = 64;

void checkNode(const YAML::Node& n, const Where& at, int depth, long& count) {
  if (++count > kMaxNodes) at.fail("the document has more than " + std::to_string(kMaxNodes) + " nodes");
  if (depth > kMaxDepth) at.fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
  if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) checkNode(n[i], at[i], depth + 1, count);
  } else if (n.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) at.fail("a key that is not a plain name: " + shown(kv.first));
      const std::string k = kv.first.Scalar();
      if (!seen.insert(k).second) (at / k).fail("given twice (each key may appear once)");
      checkNode(kv.second, at / k, depth + 1, count);
    }
  }
}

}  // namespace

void Where::fail(const std::string& what) const {
  throw InputError(file + ": " + (key.empty() ? "" : "key '" + key + "': ") + what);
}

bool Range::contains(double x) const {
  return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
}

std::string Range::text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (!has_lo && !has_hi) return "any";
  if (!has_hi) return (lo_open ? "> " : ">= ") + formatNumber(lo);
  if (!has_lo) return (hi_open ? "< " : "<= ") + formatNumber(hi);
  return (lo_open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) + (hi_open ? ")" : "]");
}

std::string formatNumber(double x) {
  std::ostringstream s;
  s.precision(15);
  s << x;
  return s.str();
}

std::string shown(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  YAML::Emitter e;
  e << YAML::Flow << n;
  std::string s = e.c_str();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

YAML::Node parse(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's message is "yaml-cpp: error at line L, column C: WHAT".
    throw InputError(file + ": not valid YAML: " + e.what());
  }
  long count = 0;
  checkNode(root, Where{file, ""}, 0, count);
  return root;
}

YAML::Node loadFile(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(file.string() + ": is a directory, expected a YAML file");
  }
  return parse(readTextFile(file), file.string());
}

void requireMap(const YAML::Node& n, const Where& at, const std::string& what) {
  if (n.IsDefined() && !n.IsNull() && !n.IsMap()) at.fail("expected a mapping (" + what + "), got " + shown(n));
}

double number(const YAML::Node& n, const Where& at, const Range& r) {
  const std::string b = bound(r);
  if (!n.IsDefined() || !n.IsScalar()) at.fail("expected a number" + b + ", got " + shown(n));
  double x = 0;
  try {
    x = n.as<double>();
  } catch (const YAML::Exception&) {
    at.fail("expected a number" + b + ", got " + shown(n));
  }
  if (!std::isfinite(x)) at.fail("expected a finite number" + b + ", got " + shown(n));
  if (!r.contains(x)) {
    at.fail("expected a number" + b + (r.reason.empty() ? "" : " (" + r.reason + ")") + ", got " + n.Scalar());
  }
  return x;
}

void checkNumber(double x, const Where& at, const Range& r) {
  if (!std::isfinite(x) || !r.contains(x)) {
    at.fail("expected a number" + bound(r) + (r.reason.empty() ? "" : " (" + r.reason + ")") + ", got " + formatNumber(x));
  }
}

std::int64_t integer(const YAML::Node& n, const Where& at, const Range& r) {
  const std::string what = "expected an integer" + bound(r);
  if (!n.IsDefined() || !n.IsScalar()) at.fail(what + ", got " + shown(n));
  double x = 0;
  try {
    x = n.as<double>();
  } catch (const YAML::Exception&) {
    at.fail(what + ", got " + shown(n));
  }
  // Beyond 2^53 a double no longer holds every integer (and beyond 2^63 the cast is undefined).
  constexpr double kExact = 9007199254740992.0;
  if (!std::isfinite(x) || x != std::floor(x) || !r.contains(x) || std::abs(x) > kExact) {
    at.fail(what + (r.reason.empty() ? "" : " (" + r.reason + ")") + ", got " + n.Scalar());
  }
  return static_cast<std::int64_t>(x);
}

bool boolean(const YAML::Node& n, const Where& at) {
  if (!n.IsDefined() || !n.IsScalar()) at.fail("expected true or false, got " + shown(n));
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    at.fail("expected true or false, got " + shown(n));
  }
}

std::string string(const YAML::Node& n, const Where& at) {
  if (!n.IsDefined() || !n.IsScalar()) at.fail("expected a string, got " + shown(n));
  return n.Scalar();
}

std::string choice(const YAML::Node& n, const Where& at, const std::vector<std::string>& choices) {
  std::string list;
  for (size_t i = 0; i < choices.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + ("'" + choices[i] + "'");
  }
  if (!n.IsDefined() || !n.IsScalar()) at.fail("expected " + list + ", got " + shown(n));
  for (const auto& c : choices) if (n.Scalar() == c) return c;
  at.fail("expected " + list + ", got " + shown(n));
}

std::vector<double> numbers(const YAML::Node& n, const Where& at, size_t size, const Range& r) {
  if (!n.IsSequence() || n.size() != size) {
    at.fail("expected a list of " + std::to_string(size) + " numbers, got " + shown(n));
  }
  std::vector<double> v(size);
  for (size_t i = 0; i < size; ++i) v[i] = number(n[i], at[i], r);
  return v;
}

}  // namespace hzdhlip::yaml
