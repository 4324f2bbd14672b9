// The one way a configuration file is read: YAML text parsed and checked as a document
// (no duplicate keys, every key a plain scalar), and the values of its keys read with a
// check each, every error one line "FILE: key 'a.b[2]': expected ..., got ..." thrown as
// InputError (exit code 2 in the command-line tool).
//
//   const YAML::Node root = yaml::loadFile(path);           // syntax, duplicates, directories
//   const yaml::Where at{path.string(), ""};
//   double x = yaml::number(root["duration"], at / "duration", yaml::Range::between(0, 3600, "..."));
//
// Schemas of whole mappings (schema.hpp) are built on these readers.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace hzdhlip::yaml {

// Where a value is in a file: the file's name and the key path from the top ("" = the
// document itself), for the messages.
struct Where {
  std::string file;
  std::string key;
  Where operator/(const std::string& k) const { return {file, key.empty() ? k : key + "." + k}; }
  Where operator[](size_t i) const { return {file, key + "[" + std::to_string(i) + "]"}; }
  // "FILE: key 'KEY': what" (or "FILE: what" at the top); throws InputError.
  [[noreturn]] void fail(const std::string& what) const;
};

// The allowed interval of a number, and why it is bounded (shown in the docs' tables).
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;  // (lo, ...] and [..., hi)
  std::string reason;                     // why the upper bound is there; empty: none

  static Range any() { return {}; }
  static Range atLeast(double lo, double hi = std::numeric_limits<double>::infinity(), std::string why = "") {
    return {lo, hi, false, false, std::move(why)};
  }
  static Range above(double lo, double hi = std::numeric_limits<double>::infinity(), std::string why = "") {
    return {lo, hi, true, false, std::move(why)};
  }
  static Range between(double lo, double hi, std::string why = "") { return {lo, hi, false, false, std::move(why)}; }
  bool contains(double x) const;
  std::string text() const;  // "[0, 3600]", "> 0", "any"
};

// The text of a number as the messages and docs print it (shortest round trip).
std::string formatNumber(double x);

// Parses YAML text; `file` names it in the messages. Rejects duplicate keys and keys that
// are not plain scalars anywhere in the document.
YAML::Node parse(const std::string& text, const std::string& file);
// Reads and parses a file; a missing file or a directory is an InputError naming it.
YAML::Node loadFile(const std::filesystem::path& file);

// Scalar readers: a value of the wrong kind or outside the range names the key and value.
double number(const YAML::Node& n, const Where& at, const Range& r = Range::any());
std::int64_t integer(const YAML::Node& n, const Where& at, const Range& r);
bool boolean(const YAML::Node& n, const Where& at);
std::string string(const YAML::Node& n, const Where& at);
// One of `choices`.
std::string choice(const YAML::Node& n, const Where& at, const std::vector<std::string>& choices);
// A list of exactly `size` numbers, each in r.
std::vector<double> numbers(const YAML::Node& n, const Where& at, size_t size, const Range& r = Range::any());

// x (a field set in code) in r, else the same message as number().
void checkNumber(double x, const Where& at, const Range& r);

// The value's text for a message: a scalar as written, a list or mapping as flow YAML.
std::string shown(const YAML::Node& n);
// A mapping (or null: empty); anything else fails "expected a mapping (what)".
void requireMap(const YAML::Node& n, const Where& at, const std::string& what);

}  // namespace hzdhlip::yaml
