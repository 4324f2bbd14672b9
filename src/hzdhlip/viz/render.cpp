// Offscreen MuJoCo rendering: frames, videos through ffmpeg, snapshot strips (render.hpp).
#include "hzdhlip/viz/render.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/viz/tools.hpp"

namespace hzdhlip::viz {
namespace fs = std::filesystem;
namespace {

std::string& glfwLastError() {
  static std::string message;
  return message;
}

void onGlfwError(int code, const char* description) {
  glfwLastError() = std::string(description ? description : "unknown error") + " (code " +
                    std::to_string(code) + ")";
}

void checkSize(const char* who, int width, int height) {
  if (width < 2 || height < 2 || width > 8192 || height > 8192) {
    throw InputError(std::string(who) + ": expected a size of 2..8192 px, got " +
                     std::to_string(width) + " x " + std::to_string(height));
  }
}

std::string sizeArg(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

std::string fpsArg(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", fps);
  return buf;
}

}  // namespace

void ensureDisplay() {
  static bool initialised = false;
  if (initialised) return;
  glfwSetErrorCallback(onGlfwError);
  if (glfwInit() != GLFW_TRUE) {
    throw InputError("no display: run under xvfb-run (GLFW: " + glfwLastError() + ")");
  }
  initialised = true;
}

// ---------------------------------------------------------------------------------------
// OffscreenRenderer

struct OffscreenRenderer::Impl {
  GLFWwindow* window = nullptr;
  int width = 0, height = 0;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  int follow_body = -1;  // free camera: the body the look-at point follows
  std::vector<unsigned char> raw;  // bottom-up rows from mjr_readPixels
};

OffscreenRenderer::OffscreenRenderer(const mjModel* m, int width, int height,
                                     const RenderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  const CameraSpec& spec = options.camera;
  checkSize("OffscreenRenderer", width, height);
  ensureDisplay();
  Impl& r = *impl_;
  r.width = width;
  r.height = height;

  // A hidden window only to own a GL context; drawing goes to MuJoCo's offscreen buffer.
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_FALSE);
  r.window = glfwCreateWindow(64, 64, "hzdhlip offscreen", nullptr, nullptr);
  if (!r.window) {
    throw InputError("no display: run under xvfb-run (GLFW: cannot create a window: " +
                     glfwLastError() + ")");
  }
  glfwMakeContextCurrent(r.window);

  mjv_defaultScene(&r.scene);
  mjv_defaultOption(&r.option);
  mjv_defaultCamera(&r.camera);
  mjr_defaultContext(&r.context);
  mjv_makeScene(m, &r.scene, 2000);

  // The offscreen buffer, multisampling and shadow map are sized from the model's visual
  // settings: change them in a copy when needed (the context keeps no reference to the model).
  const bool resize = m->vis.global.offwidth < width || m->vis.global.offheight < height;
  const bool samples = options.multisamples >= 0 && options.multisamples != m->vis.quality.offsamples;
  const bool shadow = options.shadow_size >= 0 && options.shadow_size != m->vis.quality.shadowsize;
  if (resize || samples || shadow) {
    mjModel* copy = mj_copyModel(nullptr, m);
    copy->vis.global.offwidth = std::max(copy->vis.global.offwidth, width);
    copy->vis.global.offheight = std::max(copy->vis.global.offheight, height);
    if (samples) copy->vis.quality.offsamples = options.multisamples;
    if (shadow) copy->vis.quality.shadowsize = options.shadow_size;
    mjr_makeContext(copy, &r.context, mjFONTSCALE_150);
    mj_deleteModel(copy);
  } else {
    mjr_makeContext(m, &r.context, mjFONTSCALE_150);
  }
  if (options.shadow_size == 0) r.scene.flags[mjRND_SHADOW] = 0;
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  if (r.context.currentBuffer != mjFB_OFFSCREEN) {
    mjv_freeScene(&r.scene);
    mjr_freeContext(&r.context);
    glfwDestroyWindow(r.window);
    throw InputError("OffscreenRenderer: the GL context has no offscreen framebuffer");
  }

  // The camera: the model's named camera if it has one, else a free camera following a body.
  const int cam_id = spec.camera.empty() ? -1 : mj_name2id(m, mjOBJ_CAMERA, spec.camera.c_str());
  if (cam_id >= 0) {
    r.camera.type = mjCAMERA_FIXED;
    r.camera.fixedcamid = cam_id;
  } else {
    mjv_defaultFreeCamera(m, &r.camera);
    r.camera.distance = spec.distance;
    r.camera.azimuth = spec.azimuth;
    r.camera.elevation = spec.elevation;
    r.follow_body = spec.body.empty() ? -1 : mj_name2id(m, mjOBJ_BODY, spec.body.c_str());
  }
  r.raw.resize(static_cast<std::size_t>(width) * height * 3);
}

OffscreenRenderer::~OffscreenRenderer() {
  if (!impl_ || !impl_->window) return;
  glfwMakeContextCurrent(impl_->window);
  mjv_freeScene(&impl_->scene);
  mjr_freeContext(&impl_->context);
  glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(impl_->window);
}

void OffscreenRenderer::render(const mjModel* m, mjData* d, Image& out) {
  Impl& r = *impl_;
  glfwMakeContextCurrent(r.window);
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  // The free camera follows the body horizontally at the height of the model's centre
  // (<statistic center>), so that the whole robot stays in view and the image does not bob.
  if (r.follow_body >= 0) {
    r.camera.lookat[0] = d->xpos[3 * r.follow_body];
    r.camera.lookat[1] = d->xpos[3 * r.follow_body + 1];
    r.camera.lookat[2] = m->stat.center[2];
  }
  const mjrRect viewport{0, 0, r.width, r.height};
  mjv_updateScene(m, d, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
  mjr_render(viewport, &r.scene, &r.context);
  mjr_readPixels(r.raw.data(), nullptr, viewport, &r.context);
  // OpenGL's rows go bottom to top; images top to bottom.
  out.width = r.width;
  out.height = r.height;
  const std::size_t row = static_cast<std::size_t>(r.width) * 3;
  out.rgb.resize(row * r.height);
  for (int y = 0; y < r.height; ++y) {
    std::memcpy(out.rgb.data() + row * y, r.raw.data() + row * (r.height - 1 - y), row);
  }
}

Image OffscreenRenderer::render(const mjModel* m, mjData* d) {
  Image img;
  render(m, d, img);
  return img;
}

int OffscreenRenderer::width() const { return impl_->width; }
int OffscreenRenderer::height() const { return impl_->height; }

// ---------------------------------------------------------------------------------------
// VideoRecorder

struct VideoRecorder::Impl {
  fs::path file;
  int width = 0, height = 0;
  double fps = 30;
  RenderOptions render;
  std::optional<AtomicOutput> output;
  std::unique_ptr<PipeProcess> ffmpeg;
  std::unique_ptr<OffscreenRenderer> renderer;
  const mjModel* renderer_model = nullptr;
  Image frame;
  int frames = 0;
  bool has_next = false;
  double next_time = 0;
};

VideoRecorder::VideoRecorder() : impl_(std::make_unique<Impl>()) {}
VideoRecorder::~VideoRecorder() { abort(); }

void VideoRecorder::open(const fs::path& file, int width, int height, double fps,
                         const RenderOptions& options) {
  Impl& v = *impl_;
  if (v.ffmpeg) throw InputError(file.string() + ": the video recorder is already open");
  checkSize("VideoRecorder", width, height);
  if (width % 2 || height % 2) {
    throw InputError(file.string() + ": expected an even video size (yuv420p), got " +
                     sizeArg(width, height));
  }
  if (!(fps > 0) || !std::isfinite(fps)) {
    throw InputError(file.string() + ": expected fps > 0, got " + fpsArg(fps));
  }
  const std::string ffmpeg = findTool("ffmpeg", "ffmpeg");
  v.output.emplace(file);
  v.file = file;
  v.width = width;
  v.height = height;
  v.fps = fps;
  v.render = options;
  v.frames = 0;
  v.has_next = false;
  v.frame = Image{};
  v.ffmpeg = std::make_unique<PipeProcess>(std::vector<std::string>{
      ffmpeg, "-hide_banner", "-loglevel", "error", "-y",
      "-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size", sizeArg(width, height),
      "-framerate", fpsArg(fps), "-i", "pipe:0",
      "-an", "-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p",
      "-movflags", "+faststart", "-f", "mp4", v.output->tempPath().string()});
}

bool VideoRecorder::isOpen() const { return impl_->ffmpeg != nullptr; }

bool VideoRecorder::frameDue(double t) {
  Impl& v = *impl_;
  const double dt = 1.0 / v.fps;
  if (!v.has_next) {
    v.has_next = true;
    v.next_time = t + dt;
    return true;
  }
  // Half a simulation step of slack is not known here; a tiny tolerance absorbs rounding.
  if (t + 1e-9 < v.next_time) return false;
  v.next_time += dt;
  if (v.next_time <= t) v.next_time = t + dt;  // fell behind (a jump in t): resynchronise
  return true;
}

void VideoRecorder::addFrame(const mjModel* m, mjData* d) {
  Impl& v = *impl_;
  if (!v.ffmpeg) throw InputError("VideoRecorder::addFrame: the recorder is not open");
  if (!v.renderer || v.renderer_model != m) {
    v.renderer = std::make_unique<OffscreenRenderer>(m, v.width, v.height, v.render);
    v.renderer_model = m;
  }
  v.renderer->render(m, d, v.frame);
  addFrame(v.frame);
}

void VideoRecorder::addFrame(const Image& frame) {
  Impl& v = *impl_;
  if (!v.ffmpeg) throw InputError("VideoRecorder::addFrame: the recorder is not open");
  if (frame.width != v.width || frame.height != v.height ||
      frame.rgb.size() != static_cast<std::size_t>(v.width) * v.height * 3) {
    throw InputError(v.file.string() + ": expected a " + sizeArg(v.width, v.height) +
                     " frame, got " + sizeArg(frame.width, frame.height));
  }
  if (!v.ffmpeg->write(frame.rgb.data(), frame.rgb.size())) {
    const ProcessResult r = v.ffmpeg->finish();
    v.ffmpeg.reset();
    v.output.reset();
    throw InputError(v.file.string() + ": ffmpeg stopped (exit code " +
                     std::to_string(r.exit_code) + "): " + tailLines(r.err));
  }
  if (&frame != &v.frame) v.frame = frame;
  ++v.frames;
}

int VideoRecorder::frameCount() const { return impl_->frames; }
const Image& VideoRecorder::lastFrame() const { return impl_->frame; }

void VideoRecorder::close() {
  Impl& v = *impl_;
  if (!v.ffmpeg) throw InputError("VideoRecorder::close: the recorder is not open");
  const ProcessResult r = v.ffmpeg->finish();
  v.ffmpeg.reset();
  v.renderer.reset();
  v.renderer_model = nullptr;
  const int frames = v.frames;
  if (frames == 0) {
    v.output.reset();
    throw InputError(v.file.string() + ": no frames were recorded");
  }
  if (r.exit_code != 0) {
    v.output.reset();
    throw InputError(v.file.string() + ": ffmpeg failed (exit code " +
                     std::to_string(r.exit_code) + "): " + tailLines(r.err));
  }
  v.output->commit();
  v.output.reset();
}

void VideoRecorder::abort() {
  if (!impl_) return;
  if (impl_->ffmpeg) impl_->ffmpeg->kill();
  impl_->ffmpeg.reset();
  impl_->renderer.reset();
  impl_->renderer_model = nullptr;
  impl_->output.reset();  // removes the temporary file
}

// ---------------------------------------------------------------------------------------
// Tiles

void writeTiles(const fs::path& file, const std::vector<Image>& frames, int padding) {
  if (frames.empty()) throw InputError(file.string() + ": expected at least one frame, got none");
  const int w = frames[0].width, h = frames[0].height;
  checkSize("writeTiles", w, h);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Image& f = frames[i];
    if (f.width != w || f.height != h ||
        f.rgb.size() != static_cast<std::size_t>(w) * h * 3) {
      throw InputError(file.string() + ": frame " + std::to_string(i) + ": expected " +
                       sizeArg(w, h) + " like frame 0, got " + sizeArg(f.width, f.height));
    }
  }
  if (padding < 0) throw InputError(file.string() + ": expected padding >= 0");
  const std::string ffmpeg = findTool("ffmpeg", "ffmpeg");
  AtomicOutput output(file);
  PipeProcess proc({ffmpeg, "-hide_banner", "-loglevel", "error", "-y",
                    "-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size", sizeArg(w, h),
                    "-framerate", "1", "-i", "pipe:0",
                    "-vf", "tile=" + std::to_string(frames.size()) + "x1:padding=" +
                               std::to_string(padding) + ":color=white",
                    "-frames:v", "1", "-c:v", "png", "-f", "image2", output.tempPath().string()});
  bool ok = true;
  for (const Image& f : frames) {
    if (!(ok = proc.write(f.rgb.data(), f.rgb.size()))) break;
  }
  const ProcessResult r = proc.finish();
  if (!ok || r.exit_code != 0) {
    throw InputError(file.string() + ": ffmpeg failed (exit code " + std::to_string(r.exit_code) +
                     "): " + tailLines(r.err));
  }
  output.commit();
}

}  // namespace hzdhlip::viz
