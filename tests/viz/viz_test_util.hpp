// Helpers of the viz tests: an X display (Xvfb started on demand), PNG and MP4 checks
// through ffmpeg/ffprobe, a synthetic gait, and scratch directories.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "hzdhlip/gait/gait.hpp"
#include "support/files.hpp"

namespace hzdhlip::viz::test {

namespace fs = std::filesystem;

using hzdhlip::testing::ScratchDir;
using hzdhlip::testing::readAll;

// The X server this test process started (killed at exit), if any.
struct XvfbProcess {
  pid_t pid = -1;
  ~XvfbProcess() {
    if (pid > 0) {
      ::kill(pid, SIGTERM);
      int status = 0;
      ::waitpid(pid, &status, 0);
    }
  }
};

inline bool haveProgram(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

// Makes sure DISPLAY names an X server: keeps a set DISPLAY, else starts Xvfb on a free
// display number (Xvfb -displayfd picks one, so that concurrent test processes do not
// collide on :99) and sets DISPLAY. Returns false only when Xvfb is not installed.
inline bool ensureXDisplay() {
  static XvfbProcess xvfb;
  const char* display = std::getenv("DISPLAY");
  if (display && *display) return true;
  if (!haveProgram("Xvfb")) return false;
  int fds[2];
  if (::pipe(fds) != 0) return false;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    const int devnull = ::open("/dev/null", O_RDWR);
    ::dup2(devnull, STDIN_FILENO);
    ::dup2(devnull, STDOUT_FILENO);
    ::dup2(devnull, STDERR_FILENO);
    const std::string fd = std::to_string(fds[1]);
    ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24",
             "-nolisten", "tcp", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  xvfb.pid = pid;
  // Xvfb writes the display number and a newline once it accepts connections.
  std::string number;
  char c;
  while (::read(fds[0], &c, 1) == 1 && c != '\n') number += c;
  ::close(fds[0]);
  if (number.empty()) return false;
  ::setenv("DISPLAY", (":" + number).c_str(), 1);
  return true;
}

// Runs a shell command and returns its stdout; exit code in *status.
inline std::string capture(const std::string& cmd, int* status = nullptr) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = ::pclose(p);
  if (status) *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

inline std::string quoteShell(const fs::path& p) {
  std::string s = "'";
  for (char c : p.string()) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return s + "'";
}

// PNG signature and IHDR size: bytes 0..7 the signature, 16..23 width and height.
struct PngInfo {
  bool valid = false;
  int width = 0, height = 0;
  std::uintmax_t bytes = 0;
};
inline PngInfo pngInfo(const fs::path& file) {
  PngInfo info;
  std::ifstream in(file, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), 24);
  if (!in) return info;
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  info.valid = std::equal(sig, sig + 8, h) && std::string(reinterpret_cast<char*>(h + 12), 4) == "IHDR";
  auto be32 = [&](int o) { return (h[o] << 24) | (h[o + 1] << 16) | (h[o + 2] << 8) | h[o + 3]; };
  info.width = be32(16);
  info.height = be32(20);
  info.bytes = fs::file_size(file);
  return info;
}

// The grey levels of an image or of a video's first frame, decoded by ffmpeg.
inline std::vector<unsigned char> decodeGray(const fs::path& file) {
  const std::string out = capture("ffmpeg -v error -i " + quoteShell(file) +
                                  " -frames:v 1 -f rawvideo -pix_fmt gray - 2>/dev/null");
  return std::vector<unsigned char>(out.begin(), out.end());
}

inline double variance(const std::vector<unsigned char>& v) {
  if (v.empty()) return 0;
  double s = 0, s2 = 0;
  for (unsigned char x : v) {
    s += x;
    s2 += double(x) * x;
  }
  const double m = s / v.size();
  return s2 / v.size() - m * m;
}

// ffprobe's view of a video's first stream: codec_name, width, height, nb_read_frames,
// duration (strings in ffprobe's JSON).
inline nlohmann::json probeVideo(const fs::path& file) {
  const std::string out =
      capture("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
              "stream=codec_name,width,height,nb_read_frames,pix_fmt:format=duration -of json " +
              quoteShell(file));
  try {
    return nlohmann::json::parse(out);
  } catch (...) {
    return {};
  }
}

// A gait in the file format with ADAM's sizes (6 base + 14 joint coordinates, 14 motors),
// whose COM follows a linear inverted pendulum (z0 = 0.55 m) over T = 0.25 s: a symmetric
// sagittal step at about 0.3 m/s and a frontal step between ±0.05 m.
inline Gait syntheticGait() {
  Gait g;
  g.model = "adam";
  g.vx = 0.3;
  g.period = 0.25;
  g.step_width = 0.1;
  g.z0 = 0.55;
  const std::vector<std::string> joints = {
      "left_hip_yaw", "left_hip_roll", "left_hip_pitch", "left_knee_pitch",
      "right_hip_yaw", "right_hip_roll", "right_hip_pitch", "right_knee_pitch",
      "left_shoulder_yaw", "left_shoulder_pitch", "left_elbow_pitch",
      "right_shoulder_yaw", "right_shoulder_pitch", "right_elbow_pitch"};
  g.coordinates = {"root_x", "root_y", "root_z", "root_roll", "root_pitch", "root_yaw"};
  g.coordinates.insert(g.coordinates.end(), joints.begin(), joints.end());
  g.actuators = joints;
  g.outputs = {{"com_z", {0.55, 0.551, 0.552, 0.552, 0.551, 0.55}},
               {"torso_pitch", {0.02, 0.03, 0.01, -0.01, 0.0, 0.02}},
               {"swing_x", {-0.075, -0.06, -0.02, 0.03, 0.07, 0.075}},
               {"swing_y", {0.1, 0.1, 0.11, 0.11, 0.1, 0.1}},
               {"swing_z", {0.0, 0.04, 0.07, 0.06, 0.02, 0.0}}};
  const int N = 21;
  const double lambda = std::sqrt(9.81 / g.z0), T = g.period;
  g.time.resize(N);
  g.q.setZero(N, 20);
  g.qd.setZero(N, 20);
  g.torque.setZero(N, 14);
  g.com.setZero(N, 3);
  g.com_vel.setZero(N, 3);
  // Symmetric P1 step: p(0) = −p*, p(T) = p*.
  const double px = -0.0375;
  const double vx0 = lambda * px * (-1 - std::cosh(lambda * T)) / std::sinh(lambda * T);
  const double py = 0.05, vy0 = -0.12;
  for (int i = 0; i < N; ++i) {
    const double t = T * i / (N - 1);
    g.time(i) = t;
    const double c = std::cosh(lambda * t), s = std::sinh(lambda * t);
    g.com(i, 0) = px * c + vx0 / lambda * s;
    g.com_vel(i, 0) = px * lambda * s + vx0 * c;
    g.com(i, 1) = py * c + vy0 / lambda * s;
    g.com_vel(i, 1) = py * lambda * s + vy0 * c;
    g.com(i, 2) = g.z0;
    g.q(i, 2) = 0.68;
    for (int j = 0; j < 14; ++j) {
      g.q(i, 6 + j) = 0.3 * std::sin(2 * M_PI * t / T + j);
      g.torque(i, j) = 10 * std::cos(2 * M_PI * t / T + 0.5 * j);
    }
  }
  g.solver.status = "synthetic";
  return g;
}

}  // namespace hzdhlip::viz::test
