// hzdhlip check: everything the pipeline needs from a robot's files, checked before any solve
// or simulation (robot_checks.hpp), each finding with its fix. Exit 0 when there are no
// errors (warnings allowed), 2 when there are; the report goes to stdout either way, each
// error also to stderr as one line.
#include <nlohmann/json.hpp>

#include <iostream>
#include <map>

#include "command.hpp"
#include "input_paths.hpp"
#include "robot_checks.hpp"

namespace hzdhlip::app {
namespace {

nlohmann::json toJson(const CheckReport& rep, const std::vector<std::pair<std::string, std::string>>& status) {
  nlohmann::json j;
  int errors = 0, warnings = 0;
  nlohmann::json findings = nlohmann::json::array();
  for (const auto& f : rep.findings) {
    (f.error() ? errors : warnings)++;
    findings.push_back({{"severity", f.error() ? "error" : "warning"},
                        {"check", f.check},
                        {"file", f.file},
                        {"message", f.message},
                        {"fix", f.fix}});
  }
  const auto orNull = [](const std::string& s) { return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s); };
  j["ok"] = errors == 0;
  j["errors"] = errors;
  j["warnings"] = warnings;
  j["files"] = {{"robot", orNull(rep.robot)},
                {"model", orNull(rep.model)},
                {"controller", orNull(rep.controller)},
                {"library", orNull(rep.library)},
                {"config", orNull(rep.config)}};
  j["checks"] = nlohmann::json::object();
  for (const auto& [name, s] : status) j["checks"][name] = s;
  j["outputs"] = rep.outputs >= 0 ? nlohmann::json(rep.outputs) : nlohmann::json(nullptr);
  j["findings"] = findings;
  return j;
}

// Each check's result: "ok", "warning", "error", or "skipped" (not reached after an error).
std::vector<std::pair<std::string, std::string>> checkStatus(const CheckReport& rep) {
  std::vector<std::string> names = {"robot"};
  for (const auto& n : robotCheckNames()) names.push_back(n);
  for (const char* n : {"defaults", "config", "outputs"}) names.push_back(n);
  std::map<std::string, std::string> status;
  for (const auto& n : names) status[n] = "skipped";
  for (const auto& f : rep.findings) {
    std::string& s = status[f.check];
    if (f.error()) s = "error";
    else if (s != "error") s = "warning";
  }
  // Checks run unless a file did not load or the optimiser part was not reached.
  const bool robot_ok = status["robot"] == "skipped";
  const bool model_ok = robot_ok && status["model"] != "error" && !rep.model.empty();
  for (auto& [n, s] : status) {
    if (s != "skipped") continue;
    if (n == "robot") s = "ok";
    else if (n == "config") s = rep.config.empty() ? "skipped" : "ok";
    else if (n == "outputs") s = rep.outputs >= 0 ? "ok" : "skipped";
    else if (n == "defaults") s = "ok";
    else s = model_ok ? "ok" : "skipped";
  }
  std::vector<std::pair<std::string, std::string>> ordered;
  for (const auto& n : names) ordered.emplace_back(n, status[n]);
  return ordered;
}

RunFn setupCheck(CLI::App& sub) {
  struct Opts {
    CheckPaths paths;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  sub.add_option("--robot", o->paths.robot, "Robot file (default: data/models/adam/robot.yaml)");
  sub.add_option("--model", o->paths.model, "MuJoCo scene (default: the robot file's)");
  sub.add_option("--controller", o->paths.controller, "Controller settings (default: the robot file's, else ADAM's)");
  sub.add_option("--library", o->paths.library, "Gait library (default: the robot file's, else ADAM's)");
  sub.add_option("--config", o->paths.config, "Optimiser options (default: data/hzd/default.yaml)");
  sub.add_flag("--json", o->json, "Print {ok, errors, warnings, files, checks, outputs, findings} on stdout");
  return [o]() {
    for (const auto& [opt, file] : {std::pair{"--robot", o->paths.robot}, std::pair{"--model", o->paths.model},
                                    std::pair{"--controller", o->paths.controller},
                                    std::pair{"--library", o->paths.library}, std::pair{"--config", o->paths.config}}) {
      requireInputFile(opt, file);
    }
    const CheckReport rep = runChecks(o->paths, CheckScope::All);
    const auto status = checkStatus(rep);
    int errors = 0;
    for (const auto& f : rep.findings) {
      if (!f.error()) continue;
      ++errors;
      std::cerr << "hzdhlip: error: " << f.text() << "\n";
    }
    if (o->json) {
      std::cout << toJson(rep, status).dump(2) << "\n";
    } else {
      std::cout << "robot " << rep.robot << "\n";
      for (const auto& [what, file] : {std::pair{"model", rep.model}, std::pair{"controller", rep.controller},
                                       std::pair{"library", rep.library}, std::pair{"optimiser", rep.config}}) {
        if (!file.empty()) std::cout << "  " << what << " " << file << "\n";
      }
      for (const auto& [name, s] : status) std::cout << "  " << s << (s.size() < 7 ? "\t\t" : "\t") << name << "\n";
      for (const auto& f : rep.findings) {
        std::cout << (f.error() ? "error" : "warning") << " [" << f.check << "] " << f.file << ": " << f.message
                  << "\n  fix: " << f.fix << "\n";
      }
      std::cout << (errors ? "not ready: " : "ready: ") << errors << " errors, " << rep.findings.size() - errors
                << " warnings" << (rep.outputs >= 0 ? ", " + std::to_string(rep.outputs) + " optimiser outputs" : "")
                << "\n";
    }
    return errors ? kExitBadInput : kExitOk;
  };
}

RegisterCommand checkCommand{"check", "Check a robot's files (model, robot file, controller, library) before any solve", setupCheck};

}  // namespace
}  // namespace hzdhlip::app
