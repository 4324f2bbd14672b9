// Offscreen rendering of a MuJoCo model, videos and snapshot strips.
//
// MuJoCo's own renderer (mjv_updateScene, mjr_render into the offscreen framebuffer,
// mjr_readPixels) in the OpenGL context of a hidden GLFW window. It needs an X display:
// on a headless machine run under `xvfb-run -a -s "-screen 0 1280x1024x24"` (or start Xvfb
// and set DISPLAY). Videos and PNG strips are encoded by ffmpeg (HZDHLIP_FFMPEG overrides
// the program), written under a temporary name and renamed into place on success only.
//
// Typical use in a simulation loop:
//
//   VideoRecorder video;
//   video.open("walk.mp4", 1280, 720, 30);
//   for (...) { mj_step(m, d); if (video.frameDue(d->time)) video.addFrame(m, d); }
//   video.close();
#pragma once

#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hzdhlip::viz {

// An RGB image, 3 bytes per pixel, rows from top to bottom (width x height x 3 bytes).
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

// The camera of a render. With a model camera named `camera` (ADAM's scene has "track", a
// trackcom camera at the robot's side) that camera is used; otherwise a free camera at
// `distance`, `azimuth`, `elevation` whose look-at point follows body `body` horizontally,
// at the height of the model's centre (<statistic center>), so that the image does not bob;
// the look-at point stays at the model's centre when the model has no such body.
struct CameraSpec {
  std::string camera = "track";
  std::string body = "torso";
  double distance = 2.5;    // [m]
  double azimuth = 90;      // [deg], 90: looking along +y, the robot's right side
  double elevation = -15;   // [deg]
};

// The camera and the image quality of a render. Software GL (Mesa's llvmpipe under Xvfb)
// spends most of a frame on multisampling and the shadow map: multisamples = 0 and a small
// shadow_size make a frame several times cheaper.
struct RenderOptions {
  RenderOptions() = default;
  RenderOptions(CameraSpec c) : camera(std::move(c)) {}  // NOLINT: a camera is enough
  CameraSpec camera;
  int multisamples = -1;  // MSAA samples; -1: the model's <quality offsamples> (MuJoCo: 4)
  int shadow_size = -1;   // shadow map [px]; 0: no shadows; -1: the model's <quality shadowsize>
};

// Initialises GLFW once per process. Throws InputError "no display: run under xvfb-run
// (GLFW: <reason>)" when it cannot (no X display).
void ensureDisplay();

// Renders a model's state into images. Owns a hidden GLFW window (its GL context), MuJoCo's
// scene and render context, built once for the model; render() allocates nothing after the
// first call with a given Image. The offscreen buffer is made at least width x height, even
// when the model's <visual><global offwidth offheight> is smaller; options override the
// model's multisampling and shadow map size (the model itself is not changed).
class OffscreenRenderer {
 public:
  // Throws InputError for a size outside 2..8192 px, or no display (ensureDisplay).
  OffscreenRenderer(const mjModel* m, int width, int height, const RenderOptions& options = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders d (a state of the model given to the constructor) into `out`, flipped so that
  // rows go top to bottom.
  void render(const mjModel* m, mjData* d, Image& out);
  Image render(const mjModel* m, mjData* d);

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// An H.264 MP4 (libx264, yuv420p) made from rendered frames: raw RGB frames piped into
// ffmpeg, which writes a temporary file beside the destination; close() renames it into
// place. Destroying a recorder that was not closed discards the recording.
class VideoRecorder {
 public:
  VideoRecorder();
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Starts ffmpeg. width and height must be even (yuv420p), fps > 0. The renderer is made
  // at the first addFrame(m, d), for that model. Throws InputError (missing directory,
  // odd size, ffmpeg missing, already open).
  void open(const std::filesystem::path& file, int width, int height, double fps,
            const RenderOptions& options = {});
  bool isOpen() const;

  // True when a frame is due at simulation time t: at the first call, then every 1/fps s
  // (of t). Each true answer schedules the next frame; call addFrame after it.
  bool frameDue(double t);

  // Renders d and encodes the frame. Throws InputError when ffmpeg stopped (with its
  // message) or the recorder is not open.
  void addFrame(const mjModel* m, mjData* d);
  // Encodes a frame rendered elsewhere; it must be width x height.
  void addFrame(const Image& frame);

  int frameCount() const;
  const Image& lastFrame() const;  // the last frame encoded (empty before the first)

  // Finishes the video and renames it into place. Throws InputError when there were no
  // frames or ffmpeg failed; the destination is then left as it was.
  void close();
  // Stops ffmpeg and removes the temporary file; no-op when not open.
  void abort();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes a horizontal strip of snapshots (the paper's gait-tiles figure) as a PNG: the
// frames side by side, left to right, `padding` white pixels between them, composed and
// encoded by ffmpeg (its tile filter). All frames must have the same size. Throws
// InputError for no frames, mixed sizes, or ffmpeg failing; `file` is then left as it was.
void writeTiles(const std::filesystem::path& file, const std::vector<Image>& frames,
                int padding = 8);

}  // namespace hzdhlip::viz
