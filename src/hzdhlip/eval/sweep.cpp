#include "hzdhlip/eval/sweep.hpp"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <set>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::eval {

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
    const bool index = !p.empty() && p.find_first_not_of("0123456789") == std::string::npos;
    YAML::Node next;
    if (cur.IsSequence()) {
      if (!index || std::stoul(p) >= cur.size()) {
        throw InputError(where + ": key '" + path + "': '" + p + "' is not an index of the list (size " +
                         std::to_string(cur.size()) + ")");
      }
      next.reset(cur[std::stoul(p)]);
    } else if (cur.IsMap()) {
      if (!cur[p] && !last) throw InputError(where + ": key '" + path + "': the scenario has no '" + p + "'");
      next.reset(cur[p]);
    } else {
      throw InputError(where + ": key '" + path + "': cannot descend into '" + p + "'");
    }
    if (last) {
      if (cur.IsSequence()) {
        cur[std::stoul(p)] = YAML::Clone(value);
      } else {
        cur[p] = YAML::Clone(value);
      }
      return;
    }
    cur.reset(next);
  }
}

Sweep parseSweep(const std::string& yaml, const std::string& name, const std::filesystem::path& dir) {
  Sweep s;
  s.name = name;
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(name + ": " + e.what());
  }
  try {
    if (!root.IsMap()) throw InputError(name + ": expected a mapping");
    const std::set<std::string> keys{"scenario", "repeats", "axes", "success_steps", "success_region", "group_by"};
    for (const auto& kv : root) {
      if (!keys.count(kv.first.as<std::string>())) {
        throw InputError(name + ": unknown key '" + kv.first.as<std::string>() + "'");
      }
    }
    if (!root["scenario"]) throw InputError(name + ": missing key 'scenario'");
    if (root["scenario"].IsMap()) {
      s.base = YAML::Clone(root["scenario"]);
      s.base_name = name + ": scenario";
    } else {
      const auto file = dir / root["scenario"].as<std::string>();
      s.base_name = file.string();
      try {
        s.base = YAML::Load(readTextFile(file));
      } catch (const YAML::Exception& e) {
        throw InputError(file.string() + ": " + e.what());
      }
    }
    if (root["repeats"]) {
      s.repeats = root["repeats"].as<int>();
      if (s.repeats < 1 || s.repeats > 1000) throw InputError(name + ": key 'repeats': expected 1 to 1000");
    }
    if (root["axes"]) {
      if (!root["axes"].IsSequence()) throw InputError(name + ": key 'axes': expected a list");
      for (size_t i = 0; i < root["axes"].size(); ++i) {
        const auto a = root["axes"][i];
        const std::string w = name + ": axes[" + std::to_string(i) + "]";
        if (!a.IsMap() || !a["key"] || !a["values"] || !a["values"].IsSequence() || a["values"].size() == 0) {
          throw InputError(w + ": expected {name, key, values: [...]} with at least one value");
        }
        for (const auto& kv : a) {
          const auto k = kv.first.as<std::string>();
          if (k != "name" && k != "key" && k != "values") throw InputError(w + ": unknown key '" + k + "'");
        }
        Axis ax;
        ax.key = a["key"].as<std::string>();
        ax.name = a["name"] ? a["name"].as<std::string>() : ax.key;
        for (const auto& v : a["values"]) ax.values.push_back(YAML::Clone(v));
        // Fail now, not in a worker, when the path does not exist.
        setPath(YAML::Clone(s.base), ax.key, ax.values[0], w);
        s.axes.push_back(std::move(ax));
      }
    }
    if (root["success_steps"]) {
      const double n = root["success_steps"].as<double>();
      if (!(n >= 1 && n <= 1000) || n != std::floor(n)) {
        throw InputError(name + ": key 'success_steps': expected an integer from 1 to 1000");
      }
      s.success_steps = static_cast<int>(n);
    }
    if (root["success_region"]) {
      const YAML::Node r = root["success_region"];
      const std::string w = name + ": key 'success_region'";
      auto range = [&](const char* k, double* out) {
        const YAML::Node v = r[k];
        if (!v || !v.IsSequence() || v.size() != 2) throw InputError(w + ": expected {x: [min, max], y: [min, max]}");
        for (int i = 0; i < 2; ++i) {
          try {
            out[i] = v[i].as<double>();
          } catch (const YAML::Exception&) {
            throw InputError(w + "." + k + ": expected two numbers");
          }
        }
        if (!(std::isfinite(out[0]) && std::isfinite(out[1]) && out[0] < out[1])) {
          throw InputError(w + "." + k + ": expected [min, max] with min < max");
        }
      };
      if (!r.IsMap()) throw InputError(w + ": expected {x: [min, max], y: [min, max]}");
      for (const auto& kv : r) {
        const auto k = kv.first.as<std::string>();
        if (k != "x" && k != "y") throw InputError(w + ": unknown key '" + k + "'");
      }
      range("x", s.region_x);
      range("y", s.region_y);
      s.has_region = true;
    }
    if (root["group_by"]) {
      if (!root["group_by"].IsSequence()) throw InputError(name + ": key 'group_by': expected a list of axis names");
      for (const auto& g : root["group_by"]) {
        const std::string gn = g.as<std::string>();
        int idx = -1;
        for (size_t i = 0; i < s.axes.size(); ++i) if (s.axes[i].name == gn) idx = static_cast<int>(i);
        if (idx < 0) throw InputError(name + ": key 'group_by': no axis named '" + gn + "'");
        s.group_by.push_back(idx);
      }
    }
  } catch (const YAML::Exception& e) {
    throw InputError(name + ": " + e.what());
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
  return o.success(success_steps) &&
         (!has_region ||
          (o.final_x >= region_x[0] && o.final_x <= region_x[1] && o.final_y >= region_y[0] && o.final_y <= region_y[1]));
}

namespace {

nlohmann::json toJson(const RunOutcome& o) {
  return {{"ok", o.ok}, {"error", o.error}, {"fell", o.fell}, {"fall_reason", o.fall_reason}, {"pushes", o.pushes},
          {"recovered", o.recovered}, {"max_recovery_steps", o.max_recovery_steps}, {"vx_rmse", o.vx_rmse},
          {"final_x", o.final_x}, {"final_y", o.final_y}, {"max_foothold_height", o.max_foothold_height}};
}

RunOutcome fromJson(const std::string& text) {
  RunOutcome o;
  try {
    const auto j = nlohmann::json::parse(text);
    o.ok = j.at("ok");
    o.error = j.at("error");
    o.fell = j.at("fell");
    o.fall_reason = j.at("fall_reason");
    o.pushes = j.at("pushes");
    o.recovered = j.at("recovered");
    o.max_recovery_steps = j.at("max_recovery_steps");
    o.vx_rmse = j.at("vx_rmse");
    o.final_x = j.at("final_x");
    o.final_y = j.at("final_y");
    o.max_foothold_height = j.at("max_foothold_height");
  } catch (const std::exception&) {
    o.ok = false;
    o.error = "worker returned no result (crashed?)";
  }
  return o;
}

void progressBar(size_t done, size_t total) {
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu runs", std::string(filled, '=').c_str(),
               std::string(width - filled, ' ').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace

std::vector<RunOutcome> runAll(const std::vector<RunSpec>& specs, int jobs,
                               const std::function<RunOutcome(const RunSpec&)>& run, bool progress) {
  std::vector<RunOutcome> out(specs.size());
  jobs = std::max(1, jobs);
  struct Worker {
    pid_t pid;
    int fd;
    size_t index;
    std::string data;
  };
  std::vector<Worker> active;
  size_t next = 0, done = 0;
  if (progress) progressBar(0, specs.size());
  std::fflush(stdout);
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
        const std::string text = toJson(o).dump();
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
      active.push_back(Worker{pid, fds[0], next, {}});
      ++next;
    }
    // Read whatever the workers have written; a closed pipe means the worker is done.
    std::vector<pollfd> pfds;
    for (const auto& w : active) pfds.push_back(pollfd{w.fd, POLLIN, 0});
    if (poll(pfds.data(), pfds.size(), -1) < 0 && errno != EINTR) {
      throw SolveError(std::string("eval: poll: ") + std::strerror(errno));
    }
    for (size_t i = 0; i < active.size();) {
      char buf[4096];
      if (!(pfds[i].revents & (POLLIN | POLLHUP | POLLERR))) {
        ++i;
        continue;
      }
      const ssize_t n = read(active[i].fd, buf, sizeof buf);
      if (n > 0) {
        active[i].data.append(buf, static_cast<size_t>(n));
        ++i;
        continue;
      }
      close(active[i].fd);
      int status = 0;
      waitpid(active[i].pid, &status, 0);
      out[active[i].index] = fromJson(active[i].data);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        out[active[i].index].ok = false;
        out[active[i].index].error = "worker terminated abnormally";
      }
      active.erase(active.begin() + static_cast<long>(i));
      pfds.erase(pfds.begin() + static_cast<long>(i));
      ++done;
      if (progress) progressBar(done, specs.size());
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
    if (o.fell) {
      ++c.falls;
      c.fall_reasons.push_back("repeat " + std::to_string(specs[i].repeat) + ": " + o.fall_reason);
    }
    if (sweep.success(o)) {
      ++c.successes;
    } else if (o.success(sweep.success_steps)) {
      c.fall_reasons.push_back("repeat " + std::to_string(specs[i].repeat) + ": did not fall but ended outside success_region, at (" +
                               fmt::format("{:.2f}, {:.2f}", o.final_x, o.final_y) + ") m");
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
