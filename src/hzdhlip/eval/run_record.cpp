// The per-run JSON lines of a sweep: writing, reading and matching them to the sweep's runs.
#include "hzdhlip/eval/run_record.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::eval {
namespace {

nlohmann::json outcomeJson(const RunOutcome& o) {
  return {{"ok", o.ok},
          {"error", o.error},
          {"timed_out", o.timed_out},
          {"fell", o.fell},
          {"fall_reason", o.fall_reason},
          {"pushes", o.pushes},
          {"recovered", o.recovered},
          {"max_recovery_steps", o.max_recovery_steps},
          {"vx_rmse", o.vx_rmse},
          {"final_x", o.final_x},
          {"final_y", o.final_y},
          {"max_foothold_height", o.max_foothold_height},
          {"wall_seconds", o.wall_seconds}};
}

// Reads the outcome's keys from `j`; throws nlohmann's exceptions on a missing or mistyped key.
RunOutcome outcomeFrom(const nlohmann::json& j) {
  RunOutcome o;
  o.ok = j.at("ok");
  o.error = j.at("error");
  o.timed_out = j.at("timed_out");
  o.fell = j.at("fell");
  o.fall_reason = j.at("fall_reason");
  o.pushes = j.at("pushes");
  o.recovered = j.at("recovered");
  o.max_recovery_steps = j.at("max_recovery_steps");
  o.vx_rmse = j.at("vx_rmse");
  o.final_x = j.at("final_x");
  o.final_y = j.at("final_y");
  o.max_foothold_height = j.at("max_foothold_height");
  o.wall_seconds = j.at("wall_seconds");
  return o;
}

std::string runName(int cell, int repeat) {
  return "run (cell " + std::to_string(cell) + ", repeat " + std::to_string(repeat) + ")";
}

}  // namespace

std::string scenarioHash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;  // the FNV-1a 64-bit offset basis
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

RunRecord makeRecord(const Sweep& sweep, const RunSpec& spec, const RunOutcome& outcome, int shard, int shards) {
  RunRecord r;
  r.cell = spec.cell;
  r.repeat = spec.repeat;
  const YAML::Node sc = YAML::Load(spec.scenario_yaml);
  r.seed = sc["seed"] ? sc["seed"].as<std::uint64_t>() : 0;
  r.values = spec.labels;
  r.scenario_hash = scenarioHash(spec.scenario_yaml);
  r.shard = shard;
  r.shards = shards;
  r.success = sweep.success(outcome);
  r.outcome = outcome;
  return r;
}

std::string toJsonLine(const RunRecord& r) {
  nlohmann::json j = {{"cell", r.cell},     {"repeat", r.repeat},         {"seed", r.seed},
                      {"values", r.values}, {"scenario_hash", r.scenario_hash},
                      {"shard", r.shards > 0 ? nlohmann::json{r.shard, r.shards} : nlohmann::json()},
                      {"success", r.success}};
  j.update(outcomeJson(r.outcome));
  return j.dump();
}

RunRecord parseRecord(const std::string& line, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": not a JSON line: " + e.what());
  }
  if (!j.is_object()) throw InputError(where + ": expected a JSON object");
  RunRecord r;
  const char* key = "";
  try {
    key = "cell";
    r.cell = j.at(key);
    key = "repeat";
    r.repeat = j.at(key);
    key = "seed";
    r.seed = j.at(key);
    key = "values";
    r.values = j.at(key).get<std::vector<std::string>>();
    key = "scenario_hash";
    r.scenario_hash = j.at(key);
    key = "shard";
    if (!j.at(key).is_null()) {
      r.shard = j.at(key).at(0);
      r.shards = j.at(key).at(1);
    }
    key = "success";
    r.success = j.at(key);
    key = "outcome keys";
    r.outcome = outcomeFrom(j);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": key '" + key + "': " + e.what());
  }
  return r;
}

std::string outcomeToJson(const RunOutcome& outcome) { return outcomeJson(outcome).dump(); }

RunOutcome outcomeFromJson(const std::string& text) {
  try {
    return outcomeFrom(nlohmann::json::parse(text));
  } catch (const std::exception&) {
    RunOutcome o;
    o.ok = false;
    o.error = "worker returned no result (crashed?)";
    return o;
  }
}

RunFile readRunFile(const std::filesystem::path& path) {
  RunFile f;
  f.path = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read the runs file");
  std::string line;
  int number = 0;
  std::uintmax_t offset = 0;
  while (std::getline(in, line)) {
    ++number;
    const bool has_newline = !in.eof();
    if (!has_newline) {
      // The writer died mid-line: this run is not finished as far as the file knows.
      if (!line.empty()) f.torn_tail = true;
      break;
    }
    offset += line.size() + 1;
    if (line.empty()) continue;
    f.records.push_back(parseRecord(line, path.string() + ":" + std::to_string(number)));
    f.lines.push_back(number);
  }
  f.complete_bytes = offset;
  return f;
}

RunWriter::RunWriter(const std::filesystem::path& path, std::uintmax_t keep_bytes) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path.string() + ": cannot write the runs file: " + std::strerror(errno));
  if (::ftruncate(fd_, static_cast<off_t>(keep_bytes)) != 0 ||
      ::lseek(fd_, static_cast<off_t>(keep_bytes), SEEK_SET) < 0) {
    const std::string err = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw InputError(path.string() + ": cannot write the runs file: " + err);
  }
}

RunWriter::~RunWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void RunWriter::write(const RunRecord& record) {
  const std::string text = toJsonLine(record) + "\n";
  // One write per line: a kill leaves at most a torn last line, which readRunFile skips.
  size_t off = 0;
  while (off < text.size()) {
    const ssize_t w = ::write(fd_, text.data() + off, text.size() - off);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw InputError(path_.string() + ": cannot write the runs file: " + std::strerror(errno));
    off += static_cast<size_t>(w);
  }
}

std::vector<int> matchRecords(const std::vector<RunSpec>& specs, const std::vector<SourcedRecord>& records) {
  std::map<std::pair<int, int>, size_t> spec_of;
  for (size_t i = 0; i < specs.size(); ++i) spec_of[{specs[i].cell, specs[i].repeat}] = i;
  std::vector<int> match(specs.size(), -1);
  std::vector<std::string> hashes(specs.size());
  for (size_t k = 0; k < records.size(); ++k) {
    const RunRecord& r = *records[k].record;
    const auto it = spec_of.find({r.cell, r.repeat});
    if (it == spec_of.end()) {
      throw InputError(records[k].where + ": " + runName(r.cell, r.repeat) + " is not a run of this sweep (" +
                       std::to_string(specs.size()) + " runs)");
    }
    const size_t i = it->second;
    if (hashes[i].empty()) hashes[i] = scenarioHash(specs[i].scenario_yaml);
    if (r.scenario_hash != hashes[i]) {
      throw InputError(records[k].where + ": " + runName(r.cell, r.repeat) +
                       " was run with another scenario than this sweep gives it (scenario_hash " + r.scenario_hash +
                       ", expected " + hashes[i] + "): the sweep file or its base scenario changed since");
    }
    if (match[i] >= 0) {
      throw InputError(records[k].where + ": " + runName(r.cell, r.repeat) + " appears twice (also at " +
                       records[static_cast<size_t>(match[i])].where + ")");
    }
    match[i] = static_cast<int>(k);
  }
  return match;
}

std::vector<RunOutcome> outcomesFromRecords(const std::vector<RunSpec>& specs,
                                            const std::vector<SourcedRecord>& records,
                                            const std::vector<int>& match) {
  std::vector<RunOutcome> out(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    if (match[i] < 0) throw InputError(specs[i].scenario_name + ": no result");
    out[i] = records[static_cast<size_t>(match[i])].record->outcome;
  }
  return out;
}

}  // namespace hzdhlip::eval
