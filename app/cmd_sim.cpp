// hzdhlip sim: runs a scenario in MuJoCo with the H-LIP-stabilised controller.
//
//   hzdhlip sim SCENARIO.yaml [--library FILE] [--model FILE] [--robot FILE]
//                             [--controller FILE] [--log FILE.csv] [--json] [-q]
//                             [--plots DIR] [--video FILE.mp4] [--video-size WxH]
//                             [--tiles FILE.png]
//
// Scenario keys: docs/scenario-format.md. --json prints one object on stdout: fell,
// fall_reason, safe_stop, sim_time, steps, vx_rmse, vy_rmse, yaw_rate_rmse, distance, final_position,
// max_foothold_height (the highest foot contact point of the run, world z),
// pushes [{t, recovered, recovery_steps, peak_error_p, peak_error_v}], realtime_factor, control_us_mean, control_us_max,
// estimator {position_rms, velocity_rms, orientation_rms, position_max} (with estimator: kalman),
// and outputs {plots: [...], video, tiles, log} (null for an output not asked for).
//
// --plots DIR: the figures of viz::writeSimFigures (docs/guide.md), drawn from the run's
// CSV log (a temporary one when --log is not given). --video: the run rendered offscreen at
// 30 frames/s through the model's "track" camera, H.264. --tiles: a strip of 6 snapshots
// spread evenly over the run (the first at the start, the last at the end). Rendering needs
// an X display: without one --video/--tiles stop before simulating (exit code 2). Every
// output is made under a temporary name and moved into place only when all of them
// succeeded, so a failed command leaves no partial output.
//
// Exit code 0 whether or not the robot fell (the result says so), 2 for bad input.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>

#include "command.hpp"
#include "input_paths.hpp"
#include "setup_options.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/viz/render.hpp"
#include "hzdhlip/viz/sim_figures.hpp"
#include "hzdhlip/viz/tools.hpp"

namespace hzdhlip::app {
namespace {
namespace fs = std::filesystem;

constexpr double kVideoFps = 30.0;
constexpr int kTileCount = 6;

// "1280x720" -> (1280, 720): even sizes of 16..8192 px (H.264 in yuv420p).
std::pair<int, int> parseVideoSize(const std::string& s) {
  static const std::regex re(R"(\s*(\d{1,5})\s*[xX]\s*(\d{1,5})\s*)");
  std::smatch m;
  if (std::regex_match(s, m, re)) {
    const int w = std::stoi(m[1]), h = std::stoi(m[2]);
    if (w >= 16 && h >= 16 && w <= 8192 && h <= 8192 && w % 2 == 0 && h % 2 == 0) return {w, h};
  }
  throw InputError("--video-size: expected WxH with even sizes of 16..8192 px (e.g. 1280x720), got '" + s + "'");
}

// Creates the directory an output file goes into; InputError naming the option otherwise.
void makeParentDir(const std::string& option, const fs::path& file) {
  const fs::path parent = file.parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (!fs::is_directory(parent)) {
    throw InputError(option + " " + file.string() + ": cannot create the directory " + parent.string() +
                     (ec ? ": " + ec.message() : ""));
  }
}

// A temporary path beside `file` (same filesystem, so that the final rename is atomic).
fs::path besidePath(const fs::path& file, const std::string& tag) {
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  return dir / ("." + file.filename().string() + "." + tag + std::to_string(::getpid()));
}

// Removes what a failed run left behind (staging directory, temporary tiles).
struct Cleanup {
  std::vector<fs::path> paths;
  ~Cleanup() {
    for (const auto& p : paths) {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  }
};

RunFn setupSim(CLI::App& sub) {
  struct Opts {
    std::string scenario, log;
    SetupOptions setup;
    std::string plots, video, tiles, video_size = "1280x720";
    bool json = false, quiet = false;
  };
  auto o = std::make_shared<Opts>();
  sub.add_option("scenario", o->scenario, "Scenario file (YAML)")->required();
  addSetupOptions(sub, o->setup);
  sub.add_option("--log", o->log, "Write a CSV log, one row per control tick");
  sub.add_option("--plots", o->plots, "Write the figures (PNG) into this directory (created if needed)");
  sub.add_option("--video", o->video, "Render the run into an H.264 video (needs an X display: xvfb-run)");
  sub.add_option("--video-size", o->video_size, "Video size WxH [px]")->capture_default_str();
  sub.add_option("--tiles", o->tiles, "Write a strip of snapshots over the run (PNG; needs an X display)");
  sub.add_flag("--json", o->json, "Print one JSON object on stdout");
  sub.add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  return [o]() {
    requireInputFile("", o->scenario);
    requireOutputFile("--log", o->log);
    while (o->plots.size() > 1 && o->plots.back() == '/') o->plots.pop_back();
    const bool want_video = !o->video.empty(), want_tiles = !o->tiles.empty(), want_plots = !o->plots.empty();
    const auto [vw, vh] = parseVideoSize(o->video_size);
    // Fail fast, before the simulation: the display, the tools, the output places.
    if (want_video || want_tiles) {
      viz::ensureDisplay();
      viz::findTool("ffmpeg", "ffmpeg");
    }
    if (want_plots) {
      viz::findTool("gnuplot", "gnuplot-nox");
      if (fs::exists(o->plots) && !fs::is_directory(o->plots)) {
        throw InputError("--plots " + o->plots + ": exists and is not a directory");
      }
    }
    for (const auto& [opt, file] : {std::pair{"--video", o->video}, std::pair{"--tiles", o->tiles}}) {
      if (!file.empty() && fs::is_directory(file)) throw InputError(std::string(opt) + " " + file + ": is a directory");
    }
    const sim::Scenario sc = sim::loadScenario(o->scenario);
    const sim::SimSetup setup = loadSetup(o->setup);
    if (want_video) makeParentDir("--video", o->video);
    if (want_tiles) makeParentDir("--tiles", o->tiles);
    if (want_plots) makeParentDir("--plots", o->plots);

    // The log the figures are drawn from: --log, or a temporary one.
    std::optional<viz::TempDir> tmp_log;
    fs::path log = o->log;
    if (log.empty() && want_plots) {
      tmp_log.emplace("hzdhlip-sim");
      log = tmp_log->path() / "log.csv";
    }

    viz::VideoRecorder video;
    if (want_video) {
      viz::RenderOptions ro;
      ro.multisamples = 0;  // several times cheaper under software GL
      video.open(o->video, vw, vh, kVideoFps, ro);
    }
    // Tiles: portrait snapshots (2:3) as tall as the video, with the model's antialiasing,
    // through a free camera at the robot's right side that follows its torso.
    const int th = vh, tw = 2 * ((vh * 2 / 3) / 2);
    std::vector<double> tile_times;
    for (int k = 0; k < kTileCount; ++k) tile_times.push_back(sc.duration * k / (kTileCount - 1));
    std::unique_ptr<viz::OffscreenRenderer> tile_renderer;
    std::vector<viz::Image> tiles;

    sim::SimOptions opt;
    opt.log = log;
    opt.progress = !o->quiet;
    if (want_video || want_tiles) {
      opt.on_tick = [&](const mjModel* m, mjData* d) {
        if (want_video && video.frameDue(d->time)) video.addFrame(m, d);
        if (want_tiles && tiles.size() < tile_times.size() && d->time >= tile_times[tiles.size()] - 1e-6) {
          if (!tile_renderer) {
            // Closer than the video's camera: a free camera 1.8 m to the robot's right.
            const viz::RenderOptions ro(viz::CameraSpec{"", setup.robot.torso_body, 1.8, 90, -8});
            tile_renderer = std::make_unique<viz::OffscreenRenderer>(m, tw, th, ro);
          }
          tiles.push_back(tile_renderer->render(m, d));
        }
      };
    }
    const sim::SimResult r = sim::simulate(setup, sc, opt);
    tile_renderer.reset();

    // Outputs under temporary names first; moved into place once all of them are made.
    Cleanup cleanup;
    std::vector<fs::path> plot_files;
    fs::path staging;
    if (want_plots) {
      staging = besidePath(o->plots, "tmp");
      cleanup.paths.push_back(staging);
      plot_files = viz::writeSimFigures(staging, log, setup.library, o->scenario);
    }
    fs::path tiles_tmp;
    if (want_tiles) {
      tiles_tmp = besidePath(o->tiles, "tmp");
      cleanup.paths.push_back(tiles_tmp);
      viz::writeTiles(tiles_tmp, tiles);
    }
    if (want_video) {
      video.close();
      if (!o->quiet) spdlog::info("sim: {} video frames at {} fps into {}", video.frameCount(), kVideoFps, o->video);
    }
    if (want_tiles) fs::rename(tiles_tmp, o->tiles);
    std::vector<std::string> plots_out;
    if (want_plots) {
      fs::create_directories(o->plots);
      for (const auto& f : plot_files) {
        const fs::path dest = fs::path(o->plots) / f.filename();
        fs::rename(f, dest);
        plots_out.push_back(dest.string());
      }
    }

    nlohmann::json j;
    j["fell"] = r.fell;
    if (r.fell) j["fall_reason"] = r.fall_reason;
    j["safe_stop"] = r.safe_stop;
    j["sim_time"] = r.sim_time;
    j["steps"] = r.steps;
    j["vx_rmse"] = r.vx_rmse;
    j["vy_rmse"] = r.vy_rmse;
    j["yaw_rate_rmse"] = r.yaw_rate_rmse;
    j["distance"] = r.distance;
    j["final_position"] = {r.final_position.x(), r.final_position.y(), r.final_position.z()};
    j["max_foothold_height"] = r.max_foothold_height;
    j["pushes"] = nlohmann::json::array();
    for (const auto& p : r.pushes) {
      j["pushes"].push_back({{"t", p.t},
                             {"recovered", p.recovered},
                             {"recovery_steps", p.recovery_steps},
                             {"peak_error_p", p.peak_error_p},
                             {"peak_error_v", p.peak_error_v}});
    }
    j["realtime_factor"] = r.realtime_factor;
    j["control_us_mean"] = r.control_us_mean;
    j["control_us_max"] = r.control_us_max;
    if (!(r.est_position_rms < 0)) {  // a NaN estimate still shows (null)
      // estimator: kalman — RMS errors of the estimate against the truth, from metrics_start.
      j["estimator"] = {{"position_rms", r.est_position_rms},
                        {"velocity_rms", r.est_velocity_rms},
                        {"orientation_rms", r.est_orientation_rms},
                        {"position_max", r.est_position_max}};
    }
    nlohmann::json out;
    out["plots"] = plots_out;
    out["video"] = want_video ? nlohmann::json(o->video) : nlohmann::json(nullptr);
    out["tiles"] = want_tiles ? nlohmann::json(o->tiles) : nlohmann::json(nullptr);
    out["log"] = o->log.empty() ? nlohmann::json(nullptr) : nlohmann::json(o->log);
    j["outputs"] = out;
    if (o->json) {
      std::cout << j.dump(2) << "\n";
      return kExitOk;
    }
    std::cout << std::fixed << std::setprecision(3) << o->scenario << ": "
              << (r.fell ? "FELL (" + r.fall_reason + ")" : "no fall") << "\n"
              << "  sim time " << r.sim_time << " s, " << r.steps << " steps, distance " << r.distance << " m\n"
              << "  rmse vx " << r.vx_rmse << " m/s, vy " << r.vy_rmse << " m/s, yaw rate " << r.yaw_rate_rmse
              << " rad/s\n";
    for (const auto& p : r.pushes) {
      std::cout << "  push at " << p.t << " s: "
                << (p.recovered ? "recovered in " + std::to_string(p.recovery_steps) + " steps" : "not recovered")
                << "\n";
    }
    std::cout << "  real-time factor " << r.realtime_factor << ", control tick " << r.control_us_mean
              << " us mean, " << r.control_us_max << " us max\n";
    if (!(r.est_position_rms < 0)) {  // a NaN estimate still shows (null)
      std::cout << "  estimate RMS error: position " << r.est_position_rms << " m, velocity " << r.est_velocity_rms
                << " m/s, orientation " << r.est_orientation_rms << " rad\n";
    }
    if (!o->log.empty()) std::cout << "  log: " << o->log << "\n";
    for (const auto& f : plots_out) std::cout << "  plot: " << f << "\n";
    if (want_video) std::cout << "  video: " << o->video << "\n";
    if (want_tiles) std::cout << "  tiles: " << o->tiles << "\n";
    return kExitOk;
  };
}

RegisterCommand simCommand{"sim", "Simulate a walking scenario in MuJoCo", setupSim};

}  // namespace
}  // namespace hzdhlip::app
