// hzdhlip plot: figures of one gait.
//
//   hzdhlip plot GAIT.{yaml|json} --out DIR [--json]
//
// Writes outputs.png (the Bézier outputs over τ), joints.png (joint angles over the step),
// torques.png (joint torques over the step) and com.png (the nominal COM phase portrait)
// into DIR, which is created if needed; the last three only when the gait has those node
// trajectories. Prints the files written, one a line; with --json one object
// {"gait": FILE, "files": [...]}.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "input_paths.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/viz/plots.hpp"

namespace hzdhlip::app {
namespace {

RunFn setupPlot(CLI::App& sub) {
  struct Opts {
    std::string gait, out;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  sub.add_option("gait", o->gait, "Gait file (.yaml, .yml or .json)")->required();
  sub.add_option("--out", o->out, "Output directory (created if needed)")->required();
  sub.add_flag("--json", o->json, "Print one JSON object on stdout");
  return [o]() {
    namespace fs = std::filesystem;
    requireInputFile("", o->gait);
    requireOutputDir("--out", o->out);
    const Gait gait = loadGait(o->gait);
    // A directory this command creates is removed again if plotting fails.
    std::vector<fs::path> created;
    for (fs::path p = fs::absolute(o->out); !p.empty() && !fs::exists(p); p = p.parent_path()) created.push_back(p);
    std::error_code ec;
    fs::create_directories(o->out, ec);
    if (!fs::is_directory(o->out)) {
      throw InputError("--out " + o->out + ": cannot create the directory" + (ec ? ": " + ec.message() : ""));
    }
    std::vector<fs::path> files;
    try {
      files = viz::plotGait(o->out, gait);
    } catch (...) {
      for (const auto& p : created) fs::remove(p, ec);  // innermost first; only if empty
      throw;
    }
    if (o->json) {
      nlohmann::ordered_json j;
      j["gait"] = o->gait;
      j["files"] = nlohmann::json::array();
      for (const auto& f : files) j["files"].push_back(f.string());
      std::cout << j.dump(2) << "\n";
    } else {
      for (const auto& f : files) std::cout << f.string() << "\n";
    }
    return kExitOk;
  };
}

RegisterCommand plotCommand{"plot", "Figures of a gait: outputs, joint angles, torques, COM orbit", setupPlot};

}  // namespace
}  // namespace hzdhlip::app
