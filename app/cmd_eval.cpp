// hzdhlip eval: batch evaluation of a sweep (push magnitude x direction x phase, terrain
// seeds, mass scaling, ...) over several processes.
//
//   hzdhlip eval SWEEP.yaml [--jobs N] [--out TABLE.csv] [--json] [--library FILE] ...
//
// Prints a table of success rate and recovery steps per cell; --out writes it as CSV.
#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "command.hpp"
#include "input_paths.hpp"
#include "setup_options.hpp"
#include "hzdhlip/eval/sweep.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/scene_setup.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::app {
namespace {

RunFn setupEval(CLI::App& sub) {
  struct Opts {
    std::string sweep, out;
    SetupOptions setup;
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  sub.add_option("sweep", o->sweep, "Sweep file (YAML; docs/scenario-format.md)")->required();
  sub.add_option("--jobs,-j", o->jobs, "Worker processes")->capture_default_str()->check(CLI::Range(1, 256));
  sub.add_option("--out", o->out, "Write the table as CSV");
  addSetupOptions(sub, o->setup);
  sub.add_flag("--json", o->json, "Print one JSON object on stdout");
  return [o]() {
    requireInputFile("", o->sweep);
    requireOutputFile("--out", o->out);
    const eval::Sweep sweep = eval::loadSweep(o->sweep);
    const auto specs = eval::expand(sweep);
    const sim::SimSetup setup = loadSetup(o->setup);
    // Every scenario is parsed up front and its pushes found in the model, so a bad value
    // fails before any run.
    for (const auto& s : specs) sim::ScenarioPushes(setup.mj.get(), sim::parseScenario(s.scenario_yaml, s.scenario_name), 1);
    auto run = [&](const eval::RunSpec& spec) {
      const sim::Scenario sc = sim::parseScenario(spec.scenario_yaml, spec.scenario_name);
      const sim::SimResult r = sim::simulate(setup, sc);
      eval::RunOutcome out;
      out.fell = r.fell;
      out.fall_reason = r.fall_reason;
      out.pushes = static_cast<int>(r.pushes.size());
      for (const auto& p : r.pushes) {
        if (p.recovered) {
          ++out.recovered;
          out.max_recovery_steps = std::max(out.max_recovery_steps, p.recovery_steps);
        }
      }
      out.vx_rmse = r.vx_rmse;
      out.final_x = r.final_position.x();
      out.final_y = r.final_position.y();
      out.max_foothold_height = r.max_foothold_height;
      return out;
    };
    const auto outcomes = eval::runAll(specs, o->jobs, run, true);
    const auto cells = eval::summarise(sweep, specs, outcomes);

    const auto groups = eval::summariseGroups(sweep, specs, outcomes);

    std::vector<std::string> names, group_names;
    for (const auto& a : sweep.axes) names.push_back(a.name);
    for (const int g : sweep.group_by) group_names.push_back(sweep.axes[static_cast<size_t>(g)].name);
    auto toJson = [](const std::vector<eval::CellSummary>& rows) {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& c : rows) {
        a.push_back({{"values", c.labels}, {"runs", c.runs}, {"successes", c.successes},
                     {"success_rate", c.success_rate}, {"falls", c.falls}, {"errors", c.errors},
                     {"mean_recovery_steps", c.mean_recovery_steps}, {"max_recovery_steps", c.max_recovery_steps},
                     {"max_foothold_height", c.max_foothold_height}, {"fall_reasons", c.fall_reasons}});
      }
      return a;
    };
    nlohmann::json j;
    j["sweep"] = o->sweep;
    j["runs"] = specs.size();
    j["axes"] = names;
    j["success_steps"] = sweep.success_steps > 0 ? nlohmann::json(sweep.success_steps) : nlohmann::json();
    j["cells"] = toJson(cells);
    if (!groups.empty()) {
      j["group_by"] = group_names;
      j["groups"] = toJson(groups);
    }
    std::ostringstream csv;
    for (const auto& n : names) csv << n << ",";
    csv << "runs,successes,success_rate,falls,errors,mean_recovery_steps,max_recovery_steps,max_foothold_height\n";
    for (const auto& c : cells) {
      for (const auto& l : c.labels) csv << '"' << l << "\",";
      csv << c.runs << "," << c.successes << "," << c.success_rate << "," << c.falls << "," << c.errors << ","
          << c.mean_recovery_steps << "," << c.max_recovery_steps << "," << c.max_foothold_height << "\n";
    }
    if (!o->out.empty()) writeFileAtomic(o->out, [&](std::ostream& f) { f << csv.str(); });
    for (size_t i = 0; i < specs.size(); ++i) {
      if (!outcomes[i].ok) std::cerr << "hzdhlip eval: " << specs[i].scenario_name << ": " << outcomes[i].error << "\n";
    }
    if (o->json) {
      std::cout << j.dump(2) << "\n";
    } else {
      auto table = [](const std::vector<std::string>& cols, const std::vector<eval::CellSummary>& rows) {
        std::cout << std::left;
        for (const auto& n : cols) std::cout << std::setw(16) << n;
        std::cout << std::setw(8) << "runs" << std::setw(10) << "success" << std::setw(8) << "falls"
                  << std::setw(16) << "recovery" << "foothold [m]" << "\n";
        for (const auto& c : rows) {
          for (const auto& l : c.labels) std::cout << std::setw(16) << l;
          std::ostringstream rate, rec;
          rate << std::fixed << std::setprecision(0) << 100 * c.success_rate << "%";
          rec << std::fixed << std::setprecision(1) << c.mean_recovery_steps << " (max " << c.max_recovery_steps << ")";
          std::cout << std::setw(8) << c.runs << std::setw(10) << rate.str() << std::setw(8) << c.falls
                    << std::setw(16) << rec.str() << std::fixed << std::setprecision(3) << c.max_foothold_height
                    << std::defaultfloat << "\n";
        }
      };
      table(names, cells);
      bool any_fall = false;
      for (const auto& c : cells) {
        for (const auto& r : c.fall_reasons) {
          if (!any_fall) std::cout << "\nfalls:\n";
          any_fall = true;
          std::cout << "  ";
          for (size_t k = 0; k < c.labels.size(); ++k) std::cout << names[k] << "=" << c.labels[k] << " ";
          std::cout << r << "\n";
        }
      }
      if (!groups.empty()) {
        std::cout << "\nby " << group_names.front();
        for (size_t i = 1; i < group_names.size(); ++i) std::cout << ", " << group_names[i];
        std::cout << " (other axes pooled):\n";
        table(group_names, groups);
      }
    }
    return kExitOk;
  };
}

RegisterCommand reg{"eval", "Batch evaluation of a sweep of scenarios over several processes", setupEval};

}  // namespace
}  // namespace hzdhlip::app
