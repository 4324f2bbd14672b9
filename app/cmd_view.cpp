// hzdhlip view: the interactive viewer (MuJoCo's rendering in a GLFW window).
//
//   hzdhlip view [SCENARIO] [--model FILE] [--width W] [--height H] [--duration S]
//                [--no-harness] [--paused]
//
// Keys and mouse: see src/hzdhlip/viz/viewer.hpp (arrows vx/vy, Q/E yaw rate, P push,
// space pause, R reset, Esc quit). The overlay shows the command and the measured torso
// velocity. The simulation is stepped through viz::ViewerCallbacks; this command's
// callbacks (makeCallbacks below) hold the model's "stand" keyframe by joint PD, with the
// torso in a soft harness unless --no-harness. A walking controller plugs in by returning
// its own callbacks from makeCallbacks. Without a display it prints "no display: run under
// xvfb-run" and exits with code 2.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>

#include "command.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/viz/render.hpp"
#include "hzdhlip/viz/viewer.hpp"

namespace hzdhlip::app {
namespace {

struct ViewOpts {
  std::string scenario;
  std::string model;
  int width = 1280, height = 800;
  double duration = 0;
  bool no_harness = false;
  bool paused = false;
};

// The simulation behind the viewer: the standing model (no controller), reset to "stand".
viz::ViewerCallbacks makeCallbacks(const mjModel* m, const ViewOpts& o) {
  viz::StandingOptions stand;
  stand.harness = !o.no_harness;
  return viz::standingCallbacks(m, stand);
}

RunFn setupView(CLI::App& sub) {
  auto o = std::make_shared<ViewOpts>();
  o->model = defaultModelPath().string();
  sub.add_option("scenario", o->scenario, "Scenario file (YAML); shown with the standing model")
      ->check(CLI::ExistingFile);
  sub.add_option("--model", o->model, "MuJoCo model (MJCF)")->capture_default_str();
  sub.add_option("--width", o->width, "Window width [px]")->capture_default_str();
  sub.add_option("--height", o->height, "Window height [px]")->capture_default_str();
  sub.add_option("--duration", o->duration, "Quit at this simulation time [s] (0: when closed)")
      ->capture_default_str();
  sub.add_flag("--no-harness", o->no_harness, "Do not hold the torso (the robot falls over)");
  sub.add_flag("--paused", o->paused, "Start paused");
  return [o]() {
    if (o->width < 64 || o->height < 64) {
      throw InputError("--width/--height: expected at least 64 px, got " + std::to_string(o->width) +
                       " x " + std::to_string(o->height));
    }
    if (!(o->duration >= 0)) throw InputError("--duration: expected a time >= 0 s");
    // The display first, so that a headless machine fails fast and clearly.
    viz::ensureDisplay();
    auto mj = loadMujocoModel(o->model);
    auto d = makeData(mj.get());
    const viz::ViewerCallbacks cb = makeCallbacks(mj.get(), *o);
    cb.reset(mj.get(), d.get());
    if (!o->scenario.empty()) {
      spdlog::info("view: {}: the viewer runs the standing model; its command comes from the keys",
                   o->scenario);
    }
    viz::ViewerOptions vo;
    vo.title = "hzdhlip view: " + std::filesystem::path(o->model).filename().string();
    vo.width = o->width;
    vo.height = o->height;
    vo.max_time = o->duration;
    vo.start_paused = o->paused;
    viz::runViewer(mj.get(), d.get(), cb, vo);
    return kExitOk;
  };
}

RegisterCommand reg{"view", "Interactive viewer: keys set the velocity command, P pushes, space pauses",
                    setupView};

}  // namespace
}  // namespace hzdhlip::app
