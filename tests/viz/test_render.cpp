// Offscreen rendering of the ADAM scene under Xvfb: an H.264 MP4 with the expected frames
// and duration that is not blank, a tiles PNG, and recorder errors that write no file.
#include <gtest/gtest.h>

#include <array>

#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"
#include "hzdhlip/viz/render.hpp"
#include "hzdhlip/viz/viewer.hpp"
#include "viz_test_util.hpp"

namespace hzdhlip::viz {
namespace {

using test::ScratchDir;

#define REQUIRE_DISPLAY()                                                     \
  do {                                                                        \
    if (!test::ensureXDisplay()) GTEST_SKIP() << "Xvfb is not installed";     \
  } while (0)

struct AdamScene {
  MjModelPtr m = loadMujocoModel(dataDir() / "models/adam/scene.xml");
  MjDataPtr d = makeData(m.get());
  ViewerCallbacks sim = standingCallbacks(m.get());
  AdamScene() {
    sim.reset(m.get(), d.get());
    mj_forward(m.get(), d.get());
  }
  // A lateral push on the torso, so that the robot moves in the video.
  void push(double fy) { d->xfrc_applied[6 * mj_name2id(m.get(), mjOBJ_BODY, "torso") + 1] = fy; }
};

// A red box above a green one, seen by a fixed camera: red in the top half of the image,
// green in the bottom half (OpenGL's bottom-up rows flipped).
constexpr const char* kTwoBoxes = R"(
<mujoco>
  <visual><headlight ambient="1 1 1" diffuse="0 0 0" specular="0 0 0"/></visual>
  <worldbody>
    <geom type="box" size="0.5 0.1 0.3" pos="0 0 0.45" rgba="1 0 0 1"/>
    <geom type="box" size="0.5 0.1 0.3" pos="0 0 -0.45" rgba="0 1 0 1"/>
    <camera name="front" pos="0 -3 0" xyaxes="1 0 0 0 0 1"/>
    <body name="target" mocap="true" pos="0 0 0">
      <geom type="sphere" size="0.2" rgba="0 0 1 1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>)";

// Mean colour (r, g, b) of a rectangle of an image.
std::array<double, 3> meanColour(const Image& img, int x0, int y0, int x1, int y1) {
  std::array<double, 3> c{0, 0, 0};
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x, ++n) {
      for (int k = 0; k < 3; ++k) c[k] += img.rgb[3 * (y * img.width + x) + k];
    }
  }
  for (auto& v : c) v /= n;
  return c;
}

TEST(VizRender, ImageRowsGoTopToBottom) {
  REQUIRE_DISPLAY();
  auto m = loadMujocoModelFromString(kTwoBoxes, "two_boxes");
  auto d = makeData(m.get());
  mj_forward(m.get(), d.get());
  OffscreenRenderer r(m.get(), 160, 120, CameraSpec{"front"});
  const Image img = r.render(m.get(), d.get());
  ASSERT_EQ(img.rgb.size(), 160u * 120u * 3u);
  const auto top = meanColour(img, 60, 20, 100, 35);
  const auto bottom = meanColour(img, 60, 85, 100, 100);
  EXPECT_GT(top[0], 150);
  EXPECT_LT(top[1], 50);
  EXPECT_GT(bottom[1], 150);
  EXPECT_LT(bottom[0], 50);
}

// A free camera (no model camera of that name) keeps the followed body in the centre of
// the image wherever the body goes.
TEST(VizRender, FreeCameraFollowsBody) {
  REQUIRE_DISPLAY();
  auto m = loadMujocoModelFromString(kTwoBoxes, "two_boxes");
  auto d = makeData(m.get());
  OffscreenRenderer r(m.get(), 160, 120, CameraSpec{"no-such-camera", "target", 3.0, 90, 0});
  for (double x : {0.0, 5.0, -20.0}) {
    d->mocap_pos[0] = x;
    d->mocap_pos[2] = m->stat.center[2];
    mj_forward(m.get(), d.get());
    const Image img = r.render(m.get(), d.get());
    const auto centre = meanColour(img, 75, 55, 85, 65);
    EXPECT_GT(centre[2], 150) << "x = " << x;
    EXPECT_LT(centre[0], 80) << "x = " << x;
  }
}

TEST(VizRender, VideoOfAdamSceneIsValidH264) {
  REQUIRE_DISPLAY();
  ScratchDir dir;
  AdamScene s;
  const auto file = dir / "adam.mp4";
  VideoRecorder video;
  video.open(file, 320, 240, 30);
  s.push(40);
  // 1 s of simulation at 1 ms: a frame every 1/30 s, 30 frames.
  while (s.d->time < 1.0 - 1e-9) {
    if (video.frameDue(s.d->time)) video.addFrame(s.m.get(), s.d.get());
    s.sim.step(s.m.get(), s.d.get(), {});
  }
  EXPECT_EQ(video.frameCount(), 30);
  EXPECT_FALSE(std::filesystem::exists(file));  // written only at close()
  video.close();
  ASSERT_TRUE(std::filesystem::exists(file));

  const auto probe = test::probeVideo(file);
  ASSERT_TRUE(probe.contains("streams") && !probe["streams"].empty()) << probe.dump();
  const auto& st = probe["streams"][0];
  EXPECT_EQ(st["codec_name"], "h264");
  EXPECT_EQ(st["pix_fmt"], "yuv420p");
  EXPECT_EQ(st["width"], 320);
  EXPECT_EQ(st["height"], 240);
  EXPECT_EQ(std::stoi(st["nb_read_frames"].get<std::string>()), 30);
  EXPECT_NEAR(std::stod(probe["format"]["duration"].get<std::string>()), 1.0, 0.05);
  const auto gray = test::decodeGray(file);
  ASSERT_EQ(gray.size(), 320u * 240u);
  EXPECT_GT(test::variance(gray), 10.0);
  // Only the video in the directory: the temporary file was renamed.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path), {}), 1);
}

TEST(VizRender, TilesStripIsValidPng) {
  REQUIRE_DISPLAY();
  ScratchDir dir;
  AdamScene s;
  RenderOptions opts(CameraSpec{"", "torso", 2.0, 90, -10});
  opts.multisamples = 0;  // cheaper on software GL
  opts.shadow_size = 1024;
  OffscreenRenderer r(s.m.get(), 200, 300, opts);
  std::vector<Image> frames;
  s.push(40);
  for (int k = 0; k < 5; ++k) {
    for (int i = 0; i < 100; ++i) s.sim.step(s.m.get(), s.d.get(), {});
    frames.push_back(r.render(s.m.get(), s.d.get()));
  }
  const auto file = dir / "tiles.png";
  writeTiles(file, frames, 6);
  const auto info = test::pngInfo(file);
  ASSERT_TRUE(info.valid);
  EXPECT_EQ(info.width, 5 * 200 + 4 * 6);
  EXPECT_EQ(info.height, 300);
  EXPECT_GT(info.bytes, 10u * 1024u);
  const auto gray = test::decodeGray(file);
  ASSERT_EQ(gray.size(), static_cast<std::size_t>(info.width) * info.height);
  EXPECT_GT(test::variance(gray), 10.0);
  // The padding between the first two tiles is white.
  for (int y = 0; y < 300; y += 50) EXPECT_EQ(gray[y * info.width + 203], 255) << "row " << y;
}

// Errors write nothing and leave an existing file alone; none needs a display.
TEST(VizRender, RecorderAndTilesErrors) {
  ScratchDir dir;
  const auto file = dir / "old.mp4";
  {
    std::ofstream(file) << "previous video";
  }
  VideoRecorder video;
  EXPECT_THROW(video.open(file, 321, 240, 30), InputError);  // odd width
  EXPECT_THROW(video.open(file, 320, 240, 0), InputError);
  EXPECT_THROW(video.open(dir / "missing/dir.mp4", 320, 240, 30), InputError);
  video.open(file, 320, 240, 30);
  EXPECT_THROW(video.addFrame(Image{100, 100, std::vector<unsigned char>(100 * 100 * 3)}), InputError);
  EXPECT_THROW(video.close(), InputError);  // no frames
  EXPECT_EQ(test::readAll(file), "previous video");

  // Abandoned mid-way: the destructor discards the recording.
  {
    VideoRecorder v2;
    v2.open(file, 64, 64, 10);
    v2.addFrame(Image{64, 64, std::vector<unsigned char>(64 * 64 * 3, 128)});
  }
  EXPECT_EQ(test::readAll(file), "previous video");

  const auto tiles = dir / "tiles.png";
  EXPECT_THROW(writeTiles(tiles, {}), InputError);
  EXPECT_THROW(writeTiles(tiles, {Image{4, 4, std::vector<unsigned char>(48)},
                                  Image{6, 4, std::vector<unsigned char>(72)}}),
               InputError);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path), {}), 1);
}

// A video from frames made elsewhere (no display needed): frameDue schedules 1/fps.
TEST(VizRender, FrameScheduleAndRawFrames) {
  ScratchDir dir;
  VideoRecorder v;
  v.open(dir / "raw.mp4", 64, 48, 25);
  int due = 0;
  for (int i = 0; i < 1000; ++i) due += v.frameDue(i * 0.001) ? 1 : 0;  // 1 s at 1 kHz
  EXPECT_EQ(due, 25);
  for (int k = 0; k < 25; ++k) {
    Image img{64, 48, std::vector<unsigned char>(64 * 48 * 3)};
    for (std::size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<unsigned char>((i / 3 + k * 7) % 256);
    v.addFrame(img);
  }
  v.close();
  const auto probe = test::probeVideo(dir / "raw.mp4");
  EXPECT_EQ(probe["streams"][0]["codec_name"], "h264");
  EXPECT_EQ(std::stoi(probe["streams"][0]["nb_read_frames"].get<std::string>()), 25);
}

}  // namespace
}  // namespace hzdhlip::viz
