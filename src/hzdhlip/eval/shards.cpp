// Shards of a sweep: which runs a shard has, and which shards a merge is missing.
#include "hzdhlip/eval/shards.hpp"

#include <set>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::eval {

Shard parseShard(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return InputError("--shard '" + text + "': " + why);
  };
  const size_t slash = text.find('/');
  if (slash == std::string::npos) throw bad("expected K/N (e.g. 0/4: the first of 4 shards)");
  const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 6 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!digits(k) || !digits(n)) throw bad("expected K/N with whole numbers K and N");
  Shard s{std::stoi(k), std::stoi(n)};
  if (s.count < 1 || s.count > 100000) throw bad("expected N from 1 to 100000");
  if (s.index >= s.count) throw bad("expected K from 0 to N-1 = " + std::to_string(s.count - 1));
  return s;
}

std::vector<size_t> shardRuns(size_t runs, const Shard& shard) {
  std::vector<size_t> out;
  for (size_t i = static_cast<size_t>(shard.index); i < runs; i += static_cast<size_t>(shard.count)) out.push_back(i);
  return out;
}

MissingRuns missingRuns(const std::vector<RunSpec>& specs, const std::vector<SourcedRecord>& records,
                        const std::vector<int>& match) {
  MissingRuns m;
  for (size_t i = 0; i < specs.size(); ++i) {
    if (match[i] < 0) m.runs.push_back(i);
  }
  std::set<int> counts;
  for (const auto& r : records) counts.insert(r.record->shards);
  if (counts.size() == 1 && *counts.begin() > 0) {
    m.shards = *counts.begin();
    m.shard_missing.assign(static_cast<size_t>(m.shards), 0);
    m.shard_total.assign(static_cast<size_t>(m.shards), 0);
    for (size_t i = 0; i < specs.size(); ++i) ++m.shard_total[i % static_cast<size_t>(m.shards)];
    for (const size_t i : m.runs) ++m.shard_missing[i % static_cast<size_t>(m.shards)];
  }
  return m;
}

std::string MissingRuns::describe(const std::vector<RunSpec>& specs) const {
  const auto name = [&](size_t i) {
    return "run (cell " + std::to_string(specs[i].cell) + ", repeat " + std::to_string(specs[i].repeat) + ")";
  };
  const auto list = [&](const std::vector<size_t>& runs) {
    std::string s;
    for (size_t k = 0; k < runs.size() && k < 3; ++k) s += (k ? ", " : "") + name(runs[k]);
    if (runs.size() > 3) s += ", ...";
    return s;
  };
  std::string out;
  if (shards > 0) {
    for (int k = 0; k < shards; ++k) {
      if (shard_missing[static_cast<size_t>(k)] == 0) continue;
      std::vector<size_t> of_shard;
      for (const size_t i : runs) {
        if (static_cast<int>(i % static_cast<size_t>(shards)) == k) of_shard.push_back(i);
      }
      if (!out.empty()) out += "; ";
      out += "shard " + std::to_string(k) + "/" + std::to_string(shards) + ": " +
             std::to_string(shard_missing[static_cast<size_t>(k)]) + " of " +
             std::to_string(shard_total[static_cast<size_t>(k)]) + " runs missing (" + list(of_shard) + ")";
    }
    return out;
  }
  return std::to_string(runs.size()) + " of " + std::to_string(specs.size()) + " runs missing (" + list(runs) + ")";
}

}  // namespace hzdhlip::eval
