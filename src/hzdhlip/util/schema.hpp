// A configuration schema: one table per file format of {key, field, range, unit, doc}
// that drives the parsing (every key read by its entry, unknown keys refused), the errors
// (one line naming the file, key and value: yaml_reader.hpp) and the documentation's key
// tables (markdown(), checked against docs/ by a test). The defaults are the struct's own
// member initialisers: a key that is absent keeps the field as it is.
//
//   Schema<Scenario> s("scenario");
//   s.number("duration", &Scenario::duration, Range::above(0, 3600, "why"), "s", "simulated time");
//   s.read(root, scenario, yaml::Where{file, ""});
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/yaml_reader.hpp"

namespace hzdhlip {

template <class S>
class Schema {
 public:
  using Reader = std::function<void(S&, const YAML::Node&, const yaml::Where&)>;
  using Shower = std::function<std::string(const S&)>;
  struct Entry {
    std::string key;    // as written in the file
    std::string type;   // number, integer, string, bool, [n numbers], mapping, list
    std::string range;  // the allowed values ("[0, 3600]", "'flat' or 'rough'")
    std::string unit;   // SI unit, empty for none
    std::string doc;    // one line; a bound that keeps a run finite says why
    Reader read;
    Shower show;        // the default's text from a default struct (empty: no default)
    std::function<void(const S&, const yaml::Where&)> check;  // the field's range (empty: none)
  };

  explicit Schema(std::string name) : name_(std::move(name)) {}

  Schema& number(std::string key, double S::*f, yaml::Range r, std::string unit, std::string doc) {
    const std::string range = r.text() + (r.reason.empty() ? "" : " (" + r.reason + ")");
    return add({std::move(key), "number", range, std::move(unit), std::move(doc),
                [f, r](S& s, const YAML::Node& n, const yaml::Where& at) { s.*f = yaml::number(n, at, r); },
                [f](const S& s) { return yaml::formatNumber(s.*f); },
                [f, r](const S& s, const yaml::Where& at) { yaml::checkNumber(s.*f, at, r); }});
  }
  // A number that may be absent; `absent` says what is used then (the default's text).
  Schema& number(std::string key, std::optional<double> S::*f, yaml::Range r, std::string unit, std::string doc,
                 std::string absent) {
    const std::string range = r.text() + (r.reason.empty() ? "" : " (" + r.reason + ")");
    return add({std::move(key), "number", range, std::move(unit), std::move(doc),
                [f, r](S& s, const YAML::Node& n, const yaml::Where& at) { s.*f = yaml::number(n, at, r); },
                [f, absent](const S& s) { return (s.*f) ? yaml::formatNumber(*(s.*f)) : absent; },
                [f, r](const S& s, const yaml::Where& at) {
                  if (s.*f) yaml::checkNumber(*(s.*f), at, r);
                }});
  }
  template <class T>
  Schema& integer(std::string key, T S::*f, yaml::Range r, std::string unit, std::string doc) {
    const std::string range = r.text() + (r.reason.empty() ? "" : " (" + r.reason + ")");
    return add({std::move(key), "integer", range, std::move(unit), std::move(doc),
                [f, r](S& s, const YAML::Node& n, const yaml::Where& at) {
                  const std::int64_t v = yaml::integer(n, at, r);
                  if (v < std::numeric_limits<T>::min() || v > std::numeric_limits<T>::max()) {
                    at.fail("expected an integer of at most " + std::to_string(std::numeric_limits<T>::max()) +
                            " in size, got " + n.Scalar());
                  }
                  s.*f = static_cast<T>(v);
                },
                [f](const S& s) { return std::to_string(s.*f); },
                [f, r](const S& s, const yaml::Where& at) { yaml::checkNumber(static_cast<double>(s.*f), at, r); }});
  }
  Schema& text(std::string key, std::string S::*f, std::vector<std::string> choices, std::string doc) {
    std::string range;
    for (size_t i = 0; i < choices.size(); ++i) range += (i ? ", " : "") + choices[i];
    return add({std::move(key), "string", range, "", std::move(doc),
                [f, choices](S& s, const YAML::Node& n, const yaml::Where& at) {
                  s.*f = choices.empty() ? yaml::string(n, at) : yaml::choice(n, at, choices);
                },
                [f](const S& s) { return s.*f; },
                [f, choices](const S& s, const yaml::Where& at) {
                  if (!choices.empty()) yaml::choice(YAML::Node(s.*f), at, choices);
                }});
  }
  Schema& flag(std::string key, bool S::*f, std::string doc) {
    return add({std::move(key), "bool", "true, false", "", std::move(doc),
                [f](S& s, const YAML::Node& n, const yaml::Where& at) { s.*f = yaml::boolean(n, at); },
                [f](const S& s) { return std::string(s.*f ? "true" : "false"); },
                {}});
  }
  // Any other value: its reader and (optionally) how to show its default.
  Schema& custom(std::string key, std::string type, std::string range, std::string unit, std::string doc,
                 Reader read, Shower show = {}, std::function<void(const S&, const yaml::Where&)> check = {}) {
    return add({std::move(key), std::move(type), std::move(range), std::move(unit), std::move(doc),
                std::move(read), std::move(show), std::move(check)});
  }
  // A key that is no longer read: its message names the key to use instead.
  Schema& renamed(std::string old_key, std::string new_key) {
    renames_.push_back({std::move(old_key), std::move(new_key)});
    return *this;
  }
  // A key that was deleted (an option that did not help where it was measured).
  Schema& removed(std::string key) { return renamed(std::move(key), ""); }

  const std::string& name() const { return name_; }
  const std::vector<Entry>& entries() const { return entries_; }
  const Entry* find(const std::string& key) const {
    for (const auto& e : entries_) if (e.key == key) return &e;
    return nullptr;
  }

  // Reads every key of the mapping `n` (null: nothing) into s; an unknown key fails naming
  // it. at: where `n` is (its key path is the prefix of the keys' messages). Keys with a dot
  // ("stepping.filter_time") are written nested: `stepping: {filter_time: 0.01}`.
  void read(const YAML::Node& n, S& s, const yaml::Where& at) const { readUnder(n, s, at, ""); }
  // Checks the fields of s against the ranges (a struct filled in code); `at` names it.
  void check(const S& s, const yaml::Where& at) const {
    for (const auto& e : entries_) if (e.check) e.check(s, at / e.key);
  }
  [[noreturn]] void unknown(const yaml::Where& at) const {
    throw InputError(at.file + ": unknown key '" + at.key + "' (" + name_ + " keys: " + keyList() + ")");
  }
  // The keys for a message (a long list: where they are documented).
  std::string keyList() const {
    if (entries_.size() > 16) return "see the key table in the docs";
    std::string list;
    for (const auto& e : entries_) list += (list.empty() ? "" : ", ") + e.key;
    return list;
  }

  // The documentation table (markdown), with the defaults of `defaults`.
  std::string markdown(const S& defaults = S{}) const {
    std::string t = "| key | type | range | unit | default | meaning |\n|---|---|---|---|---|---|\n";
    for (const auto& e : entries_) {
      const std::string def = e.show ? e.show(defaults) : "";
      t += "| `" + e.key + "` | " + e.type + " | " + e.range + " | " + e.unit + " | " +
           (def.empty() ? "" : "`" + def + "`") + " | " + e.doc + " |\n";
    }
    return t;
  }

 private:
  void readUnder(const YAML::Node& n, S& s, const yaml::Where& at, const std::string& prefix) const {
    if (!n.IsDefined() || n.IsNull()) return;
    yaml::requireMap(n, at, prefix.empty() ? name_ : name_ + " " + prefix);
    for (const auto& kv : n) {
      const std::string k = prefix + kv.first.Scalar();
      const yaml::Where w{at.file, at.key.empty() ? kv.first.Scalar() : at.key + "." + kv.first.Scalar()};
      for (const auto& [o, nk] : renames_) {
        if (o != k) continue;
        if (nk.empty()) {
          throw InputError(at.file + ": key '" + w.key + "' was removed: the option did not help where it was " +
                           "measured (docs/results.md)");
        }
        throw InputError(at.file + ": key '" + w.key + "' is now '" + nk + "' (keys nest by stage: docs/controller.md)");
      }
      if (const Entry* e = find(k)) {
        e->read(s, kv.second, w);
      } else if (hasPrefix(k + ".") && kv.second.IsMap()) {
        readUnder(kv.second, s, w, k + ".");
      } else {
        unknown(w);
      }
    }
  }
  bool hasPrefix(const std::string& p) const {
    for (const auto& e : entries_) if (e.key.rfind(p, 0) == 0) return true;
    return false;
  }
  Schema& add(Entry e) {
    entries_.push_back(std::move(e));
    return *this;
  }
  std::string name_;
  std::vector<Entry> entries_;
  std::vector<std::pair<std::string, std::string>> renames_;
};

}  // namespace hzdhlip
