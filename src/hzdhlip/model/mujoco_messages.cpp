// MuJoCo's warnings and errors in our log (see mujoco_messages.hpp).
#include "hzdhlip/model/mujoco_messages.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <mutex>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip {
namespace {

std::mutex g_mutex;
std::string g_last_warning;

void onWarning(const char* msg) {
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_last_warning = msg ? msg : "";
  }
  spdlog::warn("MuJoCo: {}", msg ? msg : "");
}

// MuJoCo calls exit() if the error handler returns, and unwinding an exception through its C
// frames is undefined: one line on stderr, then the process ends.
[[noreturn]] void onError(const char* msg) {
  std::fflush(stdout);
  std::fprintf(stderr, "hzdhlip: failed: MuJoCo: %s\n", msg ? msg : "");
  std::fflush(stderr);
  ::_exit(1);
}

}  // namespace

void installMujocoMessageHandlers() {
  mju_user_warning = onWarning;
  mju_user_error = onError;
}

std::string lastMujocoWarning() {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_last_warning;
}

std::string simulationResetReason(const mjData* d) {
  // mj_checkPos/Vel/Acc reset the data and then count the warning, so a count > 0 after a
  // step means a reset.
  const struct {
    int index;
    const char* what;
  } checks[] = {{mjWARN_BADQPOS, "position"}, {mjWARN_BADQVEL, "velocity"}, {mjWARN_BADQACC, "acceleration"}};
  for (const auto& c : checks) {
    const mjWarningStat& w = d->warning[c.index];
    if (w.number > 0) {
      // MuJoCo's own text names the time of the reset; it is lost from mjData.
      const std::string text = lastMujocoWarning();
      if (!text.empty()) return text;
      return std::string("NaN, Inf or huge ") + c.what + " at DOF " + std::to_string(w.lastinfo);
    }
  }
  return "";
}

void throwIfSimulationReset(const mjData* d) {
  const std::string why = simulationResetReason(d);
  if (!why.empty()) throw SolveError("MuJoCo reset the simulation: " + why);
}

}  // namespace hzdhlip
