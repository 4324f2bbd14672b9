// Reading a sweep file and expanding its axes into the runs of its cells (sweep.hpp).
#include "hzdhlip/eval/sweep.hpp"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <chrono>
#include <csignal>
#include <cstring>
#include <iostream>
#include <map>
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <set>

#include "hzdhlip/eval/run_record.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/progress.hpp"
#include "hzdhlip/util/files.hpp"
#include "hzdhlip/util/schema.hpp"

namespace hzdhlip::eval {

namespace {

// A list index written in a key path ("pushes.0.t"): its value, or SIZE_MAX when it is not
// one or is too large for any list.
size_t indexOf(const std::string& p) {
  if (p.empty() || p.size() > 9 || p.find_first_not_of("0123456789") != std::string::npos) return SIZE_MAX;
  return static_cast<size_t>(std::stoul(p));
}

}  // namespace

void setPath(YAML::Node root, const std::string& path, const YAML::Node& value, const std::string& where) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node cur = root;
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    const bool last = i + 1 == parts.size();
    const size_t index = indexOf(p);
    YAML::Node next;
    if (cur.IsSequence()) {
      if (index >= cur.size()) {
        throw InputError(where + ": key '" + path + "': '" + p + "' is not an index of the list (size " +
                         std::to_string(cur.size()) + ")");
      }
      next.reset(cur[index]);
    } else if (cur.IsMap()) {
      if (!cur[p] && !last) throw InputError(where + ": key '" + path + "': the scenario has no '" + p + "'");
      next.reset(cur[p]);
    } else {
      throw InputError(where + ": key '" + path + "': cannot descend into '" + p + "'");
    }
    if (last) {
      if (cur.IsSequence()) {
        cur[index] = YAML::Clone(value);
      } else {
        cur[p] = YAML::Clone(value);
      }
      return;
    }
    cur.reset(next);
  }
}

namespace {

using yaml::Range;
using yaml::Where;

// `scenario:` a file relative to the sweep file (in Sweep::base_name until resolved) or an
// inline mapping.
void readScenarioKey(Sweep& s, const YAML::Node& n, const Where& at) {
  if (n.IsMap()) {
    s.base = YAML::Clone(n);
    s.base_name = at.file + ": scenario";
  } else if (n.IsScalar()) {
    s.base_name = n.Scalar();
  } else {
    at.fail("expected a scenario file name or a mapping, got " + yaml::shown(n));
  }
}

void readAxes(Sweep& s, const YAML::Node& n, const Where& at) {
  if (!n.IsSequence()) at.fail("expected a list of {name, key, values}, got " + yaml::shown(n));
  s.axes.clear();
  for (size_t i = 0; i < n.size(); ++i) {
    const YAML::Node a = n[i];
    const std::string w = at.file + ": axes[" + std::to_string(i) + "]";
    if (!a.IsMap() || !a["key"] || !a["values"] || !a["values"].IsSequence() || a["values"].size() == 0) {
      throw InputError(w + ": expected {name, key, values: [...]} with at least one value");
    }
    for (const auto& kv : a) {
      const std::string k = kv.first.Scalar();
      if (k != "name" && k != "key" && k != "values") throw InputError(w + ": unknown key '" + k + "'");
    }
    Axis ax;
    ax.key = yaml::string(a["key"], at[i] / "key");
    ax.name = a["name"] ? yaml::string(a["name"], at[i] / "name") : ax.key;
    for (const auto& v : a["values"]) ax.values.push_back(YAML::Clone(v));
    s.axes.push_back(std::move(ax));
  }
}

void readRegion(Sweep& s, const YAML::Node& r, const Where& at) {
  const std::string w = at.file + ": key 'success_region'";
  if (!r.IsMap()) throw InputError(w + ": expected {x: [min, max], y: [min, max]}");
  for (const auto& kv : r) {
    const std::string k = kv.first.Scalar();
    if (k != "x" && k != "y") throw InputError(w + ": unknown key '" + k + "'");
  }
  auto range = [&](const char* k, double* out) {
    const YAML::Node v = r[k];
    if (!v || !v.IsSequence() || v.size() != 2) throw InputError(w + ": expected {x: [min, max], y: [min, max]}");
    const auto x = yaml::numbers(v, at / k, 2);
    if (!(x[0] < x[1])) throw InputError(w + "." + k + ": expected [min, max] with min < max");
    out[0] = x[0];
    out[1] = x[1];
  };
  range("x", s.region_x);
  range("y", s.region_y);
  s.has_region = true;
}

const Schema<Sweep>& sweepSchema() {
  static const Schema<Sweep> s = [] {
    Schema<Sweep> c("sweep");
    c.custom("scenario", "path or mapping", "", "", "base scenario file (relative to the sweep file) or inline (required)",
             readScenarioKey);
    c.integer("repeats", &Sweep::repeats, Range::between(1, 1000, "each repeat is a run of every cell"), "",
              "runs per cell; repeat k uses seed = base seed + k");
    c.custom("axes", "list", "{name, key, values}", "", "cells are the Cartesian product of the axes' values", readAxes);
    c.integer("success_steps", &Sweep::success_steps, Range::between(1, 1000), "",
              "a push counts as recovered only within this many steps");
    c.number("success_vx_rmse", &Sweep::success_vx_rmse, Range::above(0), "m/s",
             "a run succeeds only if its vx_rmse (the scenario's metric) is at most this");
    c.custom("success_region", "mapping", "{x: [min, max], y: [min, max]}", "m",
             "a run succeeds only if the torso also ends inside this box (world frame)", readRegion);
    c.custom("group_by", "list", "axis names", "", "a second table per combination of these axes",
             [](Sweep&, const YAML::Node& n, const Where& at) {
               if (!n.IsSequence()) at.fail("expected a list of axis names, got " + yaml::shown(n));
               for (size_t i = 0; i < n.size(); ++i) yaml::string(n[i], at[i]);
             });
    return c;
  }();
  return s;
}

}  // namespace

Sweep parseSweep(const std::string& yaml, const std::string& name, const std::filesystem::path& dir) {
  Sweep s;
  s.name = name;
  const YAML::Node root = yaml::parse(yaml, name);
  if (!root.IsMap()) throw InputError(name + ": expected a mapping, got " + yaml::shown(root));
  sweepSchema().read(root, s, Where{name, ""});
  if (!root["scenario"]) throw InputError(name + ": missing key 'scenario'");
  if (!root["scenario"].IsMap()) {
    const auto file = dir / s.base_name;
    s.base_name = file.string();
    s.base = yaml::loadFile(file);
  }
  // Fail now, not in a worker, when a path does not exist.
  double runs = s.repeats;
  for (size_t i = 0; i < s.axes.size(); ++i) {
    setPath(YAML::Clone(s.base), s.axes[i].key, s.axes[i].values[0], name + ": axes[" + std::to_string(i) + "]");
    runs *= static_cast<double>(s.axes[i].values.size());
  }
  if (runs > static_cast<double>(kMaxRuns)) {
    throw InputError(name + ": key 'axes': " + yaml::formatNumber(runs) + " runs (cells times repeats); expected at most " +
                     yaml::formatNumber(static_cast<double>(kMaxRuns)) + " (each run simulates seconds: more would take days)");
  }
  if (const YAML::Node g = root["group_by"]) {
    for (const auto& gn : g) {
      int idx = -1;
      for (size_t i = 0; i < s.axes.size(); ++i) if (s.axes[i].name == gn.Scalar()) idx = static_cast<int>(i);
      if (idx < 0) throw InputError(name + ": key 'group_by': no axis named '" + gn.Scalar() + "'");
      s.group_by.push_back(idx);
    }
  }
  return s;
}

Sweep loadSweep(const std::filesystem::path& file) {
  return parseSweep(readTextFile(file), file.string(), file.parent_path());
}

namespace {
std::string label(const YAML::Node& v) {
  YAML::Emitter e;
  e << YAML::Flow << v;
  return e.c_str();
}
}  // namespace

std::size_t runCount(const Sweep& sweep) {
  // The product in double, which cannot wrap (64 axes of 2 values are 2^64, not 0).
  double runs = std::max(1, sweep.repeats);
  for (const auto& a : sweep.axes) runs *= static_cast<double>(a.values.size());
  if (!(runs <= static_cast<double>(kMaxRuns))) {
    throw InputError(fmt::format("{}: {:.4g} runs ({} axes x {} repeats): expected at most {} (each run is a "
                                 "closed-loop simulation of seconds; split the sweep)",
                                 sweep.name, runs, sweep.axes.size(), sweep.repeats, kMaxRuns));
  }
  return static_cast<std::size_t>(runs);
}

std::vector<RunSpec> expand(const Sweep& sweep) {
  std::vector<RunSpec> specs;
  specs.reserve(runCount(sweep));
  size_t cells = 1;
  for (const auto& a : sweep.axes) cells *= a.values.size();
  for (size_t c = 0; c < cells; ++c) {
    YAML::Node sc = YAML::Clone(sweep.base);
    std::vector<std::string> labels;
    size_t rest = c;
    for (size_t i = sweep.axes.size(); i-- > 0;) {
      const auto& a = sweep.axes[i];
      const auto& v = a.values[rest % a.values.size()];
      rest /= a.values.size();
      setPath(sc, a.key, v, sweep.name);
      labels.insert(labels.begin(), label(v));
    }
    // The cell's seed (the base scenario's, or a `seed` axis's value), + r for repeat r.
    std::uint64_t base_seed = 0;
    try {
      if (sc["seed"]) base_seed = sc["seed"].as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      throw InputError(sweep.name + ": seed: expected an integer >= 0, got '" + label(sc["seed"]) + "'");
    }
    for (int r = 0; r < sweep.repeats; ++r) {
      sc["seed"] = base_seed + static_cast<std::uint64_t>(r);
      YAML::Emitter e;
      e << sc;
      specs.push_back(RunSpec{static_cast<int>(c), r, labels, e.c_str(),
                              sweep.name + "[cell " + std::to_string(c) + ", repeat " + std::to_string(r) + "]"});
    }
  }
  return specs;
}

bool Sweep::success(const RunOutcome& o) const {
  return o.success(success_steps) && (success_vx_rmse <= 0 || o.vx_rmse <= success_vx_rmse) &&
         (!has_region ||
          (o.final_x >= region_x[0] && o.final_x <= region_x[1] && o.final_y >= region_y[0] && o.final_y <= region_y[1]));
}

std::vector<RunOutcome> runAll(const std::vector<RunSpec>& specs, int jobs,
                               const std::function<RunOutcome(const RunSpec&)>& run, bool progress) {
  RunAllOptions options;
  options.jobs = jobs;
  options.progress = progress;
  return runAll(specs, run, options);
}

std::vector<RunOutcome> runAll(const std::vector<RunSpec>& specs,
                               const std::function<RunOutcome(const RunSpec&)>& run, const RunAllOptions& options) {
  using Clock = std::chrono::steady_clock;
  std::vector<RunOutcome> out(specs.size());
  const int jobs = std::max(1, options.jobs);
  struct Worker {
    pid_t pid;
    int fd;
    size_t index;
    std::string data;
    Clock::time_point start;
    bool killed = false;
  };
  std::vector<Worker> active;
  size_t next = 0, done = 0;
  const ProgressBar bar;
  if (options.progress) bar.draw(0, specs.size(), "runs");
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t parent = getpid();
  while (done < specs.size()) {
    while (next < specs.size() && static_cast<int>(active.size()) < jobs) {
      int fds[2];
      if (pipe(fds) != 0) throw SolveError(std::string("eval: pipe: ") + std::strerror(errno));
      const pid_t pid = fork();
      if (pid < 0) throw SolveError(std::string("eval: fork: ") + std::strerror(errno));
      if (pid == 0) {
        // A worker dies with the parent (a killed eval leaves no runs behind); the check
        // after prctl catches a parent that died before it took effect.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(1);
        close(fds[0]);
        RunOutcome o;
        try {
          o = run(specs[next]);
        } catch (const std::exception& e) {
          o.ok = false;
          o.error = e.what();
        }
        const std::string text = outcomeToJson(o);
        size_t off = 0;
        while (off < text.size()) {
          const ssize_t w = write(fds[1], text.data() + off, text.size() - off);
          if (w <= 0) break;
          off += static_cast<size_t>(w);
        }
        close(fds[1]);
        _exit(0);
      }
      close(fds[1]);
      active.push_back(Worker{pid, fds[0], next, {}, Clock::now()});
      ++next;
    }
    // Wait for output, at most until the nearest run time limit.
    int wait_ms = -1;
    if (options.timeout > 0) {
      const auto now = Clock::now();
      double nearest = 1e9;
      for (const auto& w : active) {
        if (w.killed) continue;
        nearest = std::min(nearest, options.timeout - std::chrono::duration<double>(now - w.start).count());
      }
      if (nearest < 1e9) wait_ms = std::max(0, static_cast<int>(std::ceil(nearest * 1000)));
    }
    std::vector<pollfd> pfds;
    for (const auto& w : active) pfds.push_back(pollfd{w.fd, POLLIN, 0});
    if (poll(pfds.data(), pfds.size(), wait_ms) < 0 && errno != EINTR) {
      throw SolveError(std::string("eval: poll: ") + std::strerror(errno));
    }
    if (options.timeout > 0) {
      const auto now = Clock::now();
      for (auto& w : active) {
        if (!w.killed && std::chrono::duration<double>(now - w.start).count() >= options.timeout) {
          kill(w.pid, SIGKILL);  // its pipe closes, which the loop below sees
          w.killed = true;
        }
      }
    }
    for (size_t i = 0; i < active.size();) {
      char buf[4096];
      if (!(pfds[i].revents & (POLLIN | POLLHUP | POLLERR)) && !active[i].killed) {
        ++i;
        continue;
      }
      const ssize_t n = read(active[i].fd, buf, sizeof buf);
      if (n > 0) {
        active[i].data.append(buf, static_cast<size_t>(n));
        ++i;
        continue;
      }
      if (n < 0 && errno == EINTR) {
        ++i;
        continue;
      }
      close(active[i].fd);
      int status = 0;
      waitpid(active[i].pid, &status, 0);
      RunOutcome& o = out[active[i].index];
      o = outcomeFromJson(active[i].data);
      if (active[i].killed) {
        o = RunOutcome{};
        o.ok = false;
        o.timed_out = true;
        o.error = fmt::format("exceeded the run time limit of {:g} s", options.timeout);
      } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        o.ok = false;
        o.error = "worker terminated abnormally";
      }
      o.wall_seconds = std::chrono::duration<double>(Clock::now() - active[i].start).count();
      if (options.on_done) options.on_done(active[i].index, o);
      active.erase(active.begin() + static_cast<long>(i));
      pfds.erase(pfds.begin() + static_cast<long>(i));
      ++done;
      if (options.progress && done == specs.size()) {
        bar.line(done, specs.size(), "runs");
      } else if (options.progress) {
        bar.draw(done, specs.size(), "runs");
      }
    }
  }
  return out;
}

namespace {
// Summaries of the runs with equal `key(spec)`, in the order of first appearance, labelled
// `label(spec)`.
template <class Key, class Label>
std::vector<CellSummary> summariseBy(const Sweep& sweep, const std::vector<RunSpec>& specs,
                                     const std::vector<RunOutcome>& outcomes, const Key& key, const Label& label) {
  std::map<decltype(key(specs.front())), size_t> index;
  std::vector<CellSummary> out;
  std::vector<int> recovered_count;
  std::vector<double> recovered_sum;
  for (size_t i = 0; i < specs.size(); ++i) {
    const auto k = key(specs[i]);
    auto it = index.find(k);
    if (it == index.end()) {
      it = index.emplace(k, out.size()).first;
      out.emplace_back();
      out.back().labels = label(specs[i]);
      recovered_count.push_back(0);
      recovered_sum.push_back(0);
    }
    const size_t c_i = it->second;
    CellSummary& c = out[c_i];
    const auto& o = outcomes[i];
    ++c.runs;
    if (!o.ok) ++c.errors;
    if (o.ok) c.max_foothold_height = std::max(c.max_foothold_height, o.max_foothold_height);
    if (o.ok && !o.fell) c.max_vx_rmse = std::max(c.max_vx_rmse, o.vx_rmse);
    if (o.fell) {
      ++c.falls;
      c.fall_reasons.push_back("repeat " + std::to_string(specs[i].repeat) + ": " + o.fall_reason);
    }
    if (sweep.success(o)) {
      ++c.successes;
    } else if (o.success(sweep.success_steps)) {
      const std::string run = "repeat " + std::to_string(specs[i].repeat) + ": did not fall but ";
      if (sweep.success_vx_rmse > 0 && o.vx_rmse > sweep.success_vx_rmse) {
        c.fall_reasons.push_back(run + fmt::format("vx_rmse {:.4f} m/s > success_vx_rmse {:g}", o.vx_rmse, sweep.success_vx_rmse));
      } else {
        c.fall_reasons.push_back(run + "ended outside success_region, at (" +
                                 fmt::format("{:.2f}, {:.2f}", o.final_x, o.final_y) + ") m");
      }
    }
    if (o.ok && o.recovered > 0) {
      recovered_count[c_i] += 1;
      recovered_sum[c_i] += o.max_recovery_steps;
      c.max_recovery_steps = std::max(c.max_recovery_steps, o.max_recovery_steps);
    }
  }
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].success_rate = out[i].runs ? static_cast<double>(out[i].successes) / out[i].runs : 0.0;
    out[i].mean_recovery_steps = recovered_count[i] ? recovered_sum[i] / recovered_count[i] : 0.0;
    out[i].recovered_runs = recovered_count[i];
  }
  return out;
}
}  // namespace

std::vector<CellSummary> summarise(const Sweep& sweep, const std::vector<RunSpec>& specs,
                                   const std::vector<RunOutcome>& outcomes) {
  if (specs.empty()) return {};
  return summariseBy(
      sweep, specs, outcomes, [](const RunSpec& r) { return r.cell; }, [](const RunSpec& r) { return r.labels; });
}

std::vector<CellSummary> summariseGroups(const Sweep& sweep, const std::vector<RunSpec>& specs,
                                         const std::vector<RunOutcome>& outcomes) {
  if (sweep.group_by.empty() || specs.empty()) return {};
  auto group = [&](const RunSpec& r) {
    std::vector<std::string> k;
    for (const int a : sweep.group_by) k.push_back(r.labels.at(static_cast<size_t>(a)));
    return k;
  };
  return summariseBy(sweep, specs, outcomes, group, group);
}

}  // namespace hzdhlip::eval
