// hzdhlip hlip: the H-LIP step-to-step calculator.
//
//   hzdhlip hlip --z0 Z --tssp TS [--tdsp TD] [--vx VX] [--vy VY] [--width W] [--g G] [--json]
//
// Prints A, B, the deadbeat gain, |eig(A + B K_db)|, the period-1 orbit for VX (sagittal)
// and the period-2 orbit for VY and W (frontal). With --json, stdout holds exactly one
// JSON object: {lambda, T, A, B, K_deadbeat, eig, p1 {p, v, u}, p2 {left, right}}.
#include <spdlog/fmt/fmt.h>

#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command.hpp"
#include "hzdhlip/hlip/hlip.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::app {
namespace {

struct HlipOptions {
  double z0 = 0, tssp = 0, tdsp = 0, vx = 0, vy = 0, width = 0, g = 9.81;
  bool json = false;
};

std::string numberText(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, res.ptr);
}

// Flag checks, named by the flag: "--z0: expected a positive number, got -1".
void requirePositive(const char* flag, double x) {
  if (!std::isfinite(x) || x <= 0) {
    throw InputError(std::string(flag) + ": expected a positive number, got " + numberText(x));
  }
}
void requireNonNegative(const char* flag, double x) {
  if (!std::isfinite(x) || x < 0) {
    throw InputError(std::string(flag) + ": expected a non-negative number, got " + numberText(x));
  }
}
void requireFinite(const char* flag, double x) {
  if (!std::isfinite(x)) {
    throw InputError(std::string(flag) + ": expected a finite number, got " + numberText(x));
  }
}

nlohmann::ordered_json stateJson(const HlipOrbitState& s) {
  return {{"p", s.p}, {"v", s.v}, {"u", s.u}};
}

int runHlip(const HlipOptions& o) {
  // Validate the flags, then build the model.
  requirePositive("--z0", o.z0);
  requirePositive("--tssp", o.tssp);
  requireNonNegative("--tdsp", o.tdsp);
  requirePositive("--g", o.g);
  requireFinite("--vx", o.vx);
  requireFinite("--vy", o.vy);
  requireNonNegative("--width", o.width);
  const Hlip h(HlipParams{o.z0, o.tssp, o.tdsp, o.g});

  // Everything the report shows.
  const Eigen::Matrix2d& A = h.A();
  const Eigen::Vector2d& B = h.B();
  const Eigen::RowVector2d K = h.deadbeatGain();
  const Eigen::Vector2d eig = h.closedLoopEigenvalues(K);
  const HlipOrbitState p1 = h.orbitP1(o.vx);
  const HlipP2Orbit p2 = h.orbitP2(o.vy, o.width);
  // Extreme but accepted values (z0 = 1e300) can still underflow a term: no inf/NaN reported.
  const double shown[] = {h.lambda(), A(0, 0), A(0, 1), A(1, 0), A(1, 1), B(0), B(1), K(0), K(1),
                          eig(0), eig(1), p1.p, p1.v, p1.u, p2.left.p, p2.left.v, p2.left.u,
                          p2.right.p, p2.right.v, p2.right.u};
  for (const double x : shown) {
    if (!std::isfinite(x)) {
      throw InputError(fmt::format("--z0 {} --tssp {} --tdsp {} --g {}: the H-LIP has no finite step-to-step map "
                                   "at these values (expected physical magnitudes)", o.z0, o.tssp, o.tdsp, o.g));
    }
  }

  if (o.json) {
    nlohmann::ordered_json j;
    j["lambda"] = h.lambda();
    j["T"] = h.period();
    j["A"] = {{A(0, 0), A(0, 1)}, {A(1, 0), A(1, 1)}};
    j["B"] = {B(0), B(1)};
    j["K_deadbeat"] = {K(0), K(1)};
    j["eig"] = {eig(0), eig(1)};
    j["p1"] = stateJson(p1);
    j["p2"] = {{"left", stateJson(p2.left)}, {"right", stateJson(p2.right)}};
    std::cout << j.dump() << "\n";
    return kExitOk;
  }

  fmt::print("H-LIP  z0 = {} m, T_S = {} s, T_D = {} s, g = {} m/s^2\n", o.z0, o.tssp, o.tdsp, o.g);
  fmt::print("  lambda = sqrt(g/z0) = {:.6g} 1/s,  T = T_S + T_D = {:.6g} s\n\n", h.lambda(),
             h.period());
  fmt::print("Step-to-step map  x[k+1] = A x[k] + B u[k],  x = [p; v] pre-impact\n");
  fmt::print("  A = [ {:12.6g} {:12.6g} ]      B = [ {:12.6g} ]\n", A(0, 0), A(0, 1), B(0));
  fmt::print("      [ {:12.6g} {:12.6g} ]          [ {:12.6g} ]\n\n", A(1, 0), A(1, 1), B(1));
  fmt::print("Deadbeat gain  K = [ {:.6g}, {:.6g} ]   (u = u* + K (x - x*))\n", K(0), K(1));
  fmt::print("  |eig(A + B K)| = {:.3g}, {:.3g}\n\n", eig(0), eig(1));
  fmt::print("Period-1 orbit (sagittal, vx = {} m/s)\n", o.vx);
  fmt::print("  p = {:.6g} m   v = {:.6g} m/s   u = {:.6g} m\n\n", p1.p, p1.v, p1.u);
  fmt::print("Period-2 orbit (frontal, vy = {} m/s, width = {} m; +y = left)\n", o.vy, o.width);
  fmt::print("  left stance:   p = {:.6g} m   v = {:.6g} m/s   u = {:.6g} m (right foot lands)\n",
             p2.left.p, p2.left.v, p2.left.u);
  fmt::print("  right stance:  p = {:.6g} m   v = {:.6g} m/s   u = {:.6g} m (left foot lands)\n",
             p2.right.p, p2.right.v, p2.right.u);
  return kExitOk;
}

RunFn setupHlip(CLI::App& sub) {
  auto o = std::make_shared<HlipOptions>();
  sub.add_option("--z0", o->z0, "Nominal COM height above the stance foot [m]")->required();
  sub.add_option("--tssp", o->tssp, "Single-support duration T_S [s]")->required();
  sub.add_option("--tdsp", o->tdsp, "Double-support duration T_D [s]")->capture_default_str();
  sub.add_option("--vx", o->vx, "Sagittal mean velocity for the period-1 orbit [m/s]")
      ->capture_default_str();
  sub.add_option("--vy", o->vy, "Lateral mean velocity for the period-2 orbit [m/s]")
      ->capture_default_str();
  sub.add_option("--width", o->width, "Step width W at zero lateral speed [m]")
      ->capture_default_str();
  sub.add_option("--g", o->g, "Gravity [m/s^2]")->capture_default_str();
  sub.add_flag("--json", o->json, "Print one JSON object on stdout");
  return [o] { return runHlip(*o); };
}

const RegisterCommand kRegister{"hlip", "H-LIP step-to-step calculator: A, B, gains, orbits",
                                setupHlip};

}  // namespace
}  // namespace hzdhlip::app
