#include "hzdhlip/terrain/terrain.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip {
namespace {

void readRange(const YAML::Node& n, double out[2], const std::string& key) {
  if (!n.IsSequence() || n.size() != 2) throw InputError(key + ": expected [min, max]");
  out[0] = n[0].as<double>();
  out[1] = n[1].as<double>();
  if (!(std::isfinite(out[0]) && std::isfinite(out[1]) && out[0] <= out[1])) {
    throw InputError(key + ": expected finite [min, max] with min <= max");
  }
}

double positive(const YAML::Node& n, const std::string& key, bool allow_zero = false) {
  const double v = n.as<double>();
  if (!std::isfinite(v) || v < 0 || (!allow_zero && v == 0)) {
    throw InputError(key + ": expected a positive number, got " + n.as<std::string>());
  }
  return v;
}

// Whether a mat of size sx x sy at (cx, cy, yaw) lies flat on the boxes: 5 x 5 samples of its
// footprint all at one height (returned in `base`), or, when `levels` is not empty, each at one
// of those heights (a mound layer's mats may overlap each other on the layer below; `base` is
// then not set). The mat is
// shrunk (to 0.8 of its size, at most 5 times, not below 0.15 m) until it fits, as smaller
// mats end up on top of a real pile.
bool settle(const std::vector<TerrainBox>& boxes, double cx, double cy, double yaw, double& sx, double& sy,
            const std::vector<double>& levels, double& base) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (int shrink = 0; shrink <= 5 && std::min(sx, sy) >= 0.15; ++shrink) {
    if (shrink > 0) {
      sx *= 0.8;
      sy *= 0.8;
    }
    base = -1;
    bool flat = true;
    for (int a = 0; a < 5 && flat; ++a) {
      for (int b = 0; b < 5 && flat; ++b) {
        const double u = (a / 4.0 - 0.5) * sx, v = (b / 4.0 - 0.5) * sy;
        const double h = terrainHeight(boxes, cx + c * u - s * v, cy + s * u + c * v);
        if (levels.empty()) {
          if (base < 0) base = h;
          flat = std::abs(h - base) < 1e-9;
        } else {
          flat = std::any_of(levels.begin(), levels.end(), [h](double l) { return std::abs(h - l) < 1e-9; });
        }
      }
    }
    if (flat) return true;
  }
  return false;
}

// layout mound (see terrain.hpp): layers of mats, each on the one below, in footprints that
// shrink from the region to peak_size, up to max_height. Each layer gets mats / layers mats
// (at most 10 times as many attempts: most land off the layer below).
void addMound(const TerrainSpec& spec, std::mt19937& rng, std::vector<TerrainBox>& boxes) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const double mean_thickness = 0.5 * (spec.mat_thickness[0] + spec.mat_thickness[1]);
  const int layers = std::max(1, static_cast<int>(std::floor(spec.max_height / mean_thickness + 1e-9)));
  const int per_layer = std::max(1, spec.mats / layers);
  const double cx0 = 0.5 * (spec.region_x[0] + spec.region_x[1]), cy0 = 0.5 * (spec.region_y[0] + spec.region_y[1]);
  const double hx0 = 0.5 * (spec.region_x[1] - spec.region_x[0]), hy0 = 0.5 * (spec.region_y[1] - spec.region_y[0]);
  double level = 0;
  for (int k = 0;; ++k) {
    double thick = uniform(spec.mat_thickness[0], spec.mat_thickness[1]);
    // The last layer fills the gap to max_height when a mat of the thickness range fits in it.
    if (level + thick > spec.max_height + 1e-12) thick = spec.max_height - level;
    if (thick < spec.mat_thickness[0] - 1e-12) break;
    const double f = layers > 1 ? std::min(1.0, k / static_cast<double>(layers - 1)) : 1.0;
    const double hx = std::max(0.0, (1 - f) * hx0 + f * 0.5 * spec.peak_size[0]);
    const double hy = std::max(0.0, (1 - f) * hy0 + f * 0.5 * spec.peak_size[1]);
    const double top = level + thick;
    int placed = 0;
    for (int i = 0; i < 10 * per_layer && placed < per_layer; ++i) {
      const double cx = cx0 + uniform(-hx, hx), cy = cy0 + uniform(-hy, hy);
      double sx = uniform(spec.mat_size[0], spec.mat_size[1]), sy = uniform(spec.mat_size[0], spec.mat_size[1]);
      const double yaw = uniform(0.0, M_PI);
      // The whole mat within the layer's footprint, so that the layers' edges are spread
      // over the hill's flanks instead of crowding around its centre.
      const double ex = 0.5 * (std::abs(std::cos(yaw)) * sx + std::abs(std::sin(yaw)) * sy);
      const double ey = 0.5 * (std::abs(std::sin(yaw)) * sx + std::abs(std::cos(yaw)) * sy);
      if (std::abs(cx - cx0) + ex > hx + 1e-9 || std::abs(cy - cy0) + ey > hy + 1e-9) continue;
      double base = 0;
      if (!settle(boxes, cx, cy, yaw, sx, sy, {level, top}, base)) continue;
      boxes.push_back({Eigen::Vector3d(cx, cy, top / 2), Eigen::Vector3d(sx / 2, sy / 2, top / 2), yaw, 0});
      ++placed;
    }
    if (placed == 0) break;
    level = top;
  }
}

}  // namespace

const char* terrainTypeName(TerrainSpec::Type t) {
  switch (t) {
    case TerrainSpec::Type::Flat: return "flat";
    case TerrainSpec::Type::Rough: return "rough";
    case TerrainSpec::Type::Slope: return "slope";
    case TerrainSpec::Type::Steps: return "steps";
  }
  return "?";
}

TerrainSpec parseTerrain(const YAML::Node& node, const std::string& where) {
  TerrainSpec s;
  if (!node || node.IsNull()) return s;
  const std::string w = where + ": terrain";
  try {
    if (!node.IsMap()) throw InputError(w + ": expected a mapping like {type: flat}");
    if (!node["type"]) throw InputError(w + ": missing key 'type' (flat, rough, slope or steps)");
    const auto type = node["type"].as<std::string>();
    std::set<std::string> allowed{"type", "friction"};
    if (type == "flat") {
      s.type = TerrainSpec::Type::Flat;
    } else if (type == "rough") {
      s.type = TerrainSpec::Type::Rough;
      allowed.insert({"seed", "max_height", "mats", "mat_size", "mat_thickness", "region_x", "region_y", "stacking",
                      "layout", "peak_size"});
    } else if (type == "slope") {
      s.type = TerrainSpec::Type::Slope;
      allowed.insert({"angle", "start"});
    } else if (type == "steps") {
      s.type = TerrainSpec::Type::Steps;
      allowed.insert({"height", "depth", "count", "start"});
    } else {
      throw InputError(w + ".type: expected flat, rough, slope or steps, got '" + type + "'");
    }
    for (const auto& kv : node) {
      const auto key = kv.first.as<std::string>();
      if (!allowed.count(key)) throw InputError(w + ": unknown key '" + key + "' for type " + type);
    }
    if (node["friction"]) s.friction = positive(node["friction"], w + ".friction");
    if (node["seed"]) s.seed = node["seed"].as<unsigned>();
    if (node["max_height"]) s.max_height = positive(node["max_height"], w + ".max_height");
    if (node["mats"]) {
      s.mats = node["mats"].as<int>();
      if (s.mats < 0 || s.mats > 10000) throw InputError(w + ".mats: expected 0 to 10000");
    }
    if (node["mat_size"]) readRange(node["mat_size"], s.mat_size, w + ".mat_size");
    if (node["mat_thickness"]) readRange(node["mat_thickness"], s.mat_thickness, w + ".mat_thickness");
    if (node["region_x"]) readRange(node["region_x"], s.region_x, w + ".region_x");
    if (node["region_y"]) readRange(node["region_y"], s.region_y, w + ".region_y");
    if (s.mat_size[0] <= 0 || s.mat_thickness[0] <= 0) throw InputError(w + ": mat sizes must be positive");
    if (node["stacking"]) {
      s.stacking = node["stacking"].as<double>();
      if (!(s.stacking >= 0 && s.stacking <= 1)) {
        throw InputError(w + ".stacking: expected a probability in [0, 1], got " + node["stacking"].as<std::string>());
      }
    }
    if (node["layout"]) {
      const auto layout = node["layout"].as<std::string>();
      if (layout == "scatter") {
        s.layout = TerrainSpec::Layout::Scatter;
      } else if (layout == "mound") {
        s.layout = TerrainSpec::Layout::Mound;
      } else {
        throw InputError(w + ".layout: expected scatter or mound, got '" + layout + "'");
      }
    }
    if (node["peak_size"]) {
      const auto& n = node["peak_size"];
      if (!n.IsSequence() || n.size() != 2) throw InputError(w + ".peak_size: expected [x, y]");
      for (int i = 0; i < 2; ++i) s.peak_size[i] = positive(n[i], w + ".peak_size");
    }
    if (s.layout == TerrainSpec::Layout::Mound && s.stacking > 0) {
      throw InputError(w + ": stacking applies to layout scatter only");
    }
    if (node["angle"]) {
      s.angle = node["angle"].as<double>();
      if (!std::isfinite(s.angle) || std::abs(s.angle) > 0.5) {
        throw InputError(w + ".angle: expected a slope in [-0.5, 0.5] rad, got " + node["angle"].as<std::string>());
      }
    }
    if (node["start"]) s.start = node["start"].as<double>();
    if (node["height"]) {
      s.height = node["height"].as<double>();
      if (!std::isfinite(s.height) || std::abs(s.height) > 0.3) throw InputError(w + ".height: expected |height| <= 0.3 m");
    }
    if (node["depth"]) s.depth = positive(node["depth"], w + ".depth");
    if (node["count"]) {
      s.count = node["count"].as<int>();
      if (s.count < 1 || s.count > 100) throw InputError(w + ".count: expected 1 to 100");
    }
  } catch (const YAML::Exception& e) {
    throw InputError(w + ": " + e.what());
  }
  return s;
}

double terrainHeight(const std::vector<TerrainBox>& boxes, double x, double y) {
  double h = 0;
  for (const auto& b : boxes) {
    // Point in the box frame (yaw, then pitch).
    const double c = std::cos(b.yaw), s = std::sin(b.yaw);
    const double dx = x - b.pos.x(), dy = y - b.pos.y();
    const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
    if (std::abs(ly) > b.half.y()) continue;
    if (b.pitch == 0) {
      if (std::abs(lx) <= b.half.x()) h = std::max(h, b.pos.z() + b.half.z());
      continue;
    }
    // Pitched box (slope, yaw 0): rotation about y by `pitch` maps the box's x axis to
    // (cos p, 0, -sin p) and its z axis to (sin p, 0, cos p); the top face is the plane through
    // top = pos + half_z (sin p, 0, cos p): z(x) = top_z - u sin p with u = (x - top_x) / cos p.
    const double cp = std::cos(b.pitch), sp = std::sin(b.pitch);
    const Eigen::Vector3d top = b.pos + b.half.z() * Eigen::Vector3d(sp, 0, cp);
    const double u = (x - top.x()) / cp;
    if (std::abs(u) > b.half.x()) continue;
    h = std::max(h, top.z() - u * sp);
  }
  return h;
}

std::vector<TerrainBox> generateTerrain(const TerrainSpec& spec) {
  std::vector<TerrainBox> boxes;
  switch (spec.type) {
    case TerrainSpec::Type::Flat:
      break;
    case TerrainSpec::Type::Rough: {
      std::mt19937 rng(spec.seed);
      if (spec.layout == TerrainSpec::Layout::Mound) {
        addMound(spec, rng, boxes);
        break;
      }
      auto uniform = [&](const double r[2]) { return std::uniform_real_distribution<double>(r[0], r[1])(rng); };
      const double yaw_range[2] = {0.0, M_PI};
      // Attempts: most random placements bridge two levels and are rejected.
      const int attempts = spec.mats;
      for (int i = 0; i < attempts; ++i) {
        double cx = uniform(spec.region_x), cy = uniform(spec.region_y);
        double sx = uniform(spec.mat_size), sy = uniform(spec.mat_size);
        double yaw = uniform(yaw_range);
        const double thick = uniform(spec.mat_thickness);
        // Stacking: with this probability the mat is dropped onto a mat already placed: 0.55 to
        // 0.9 of its size, turned by up to 0.4 rad against it, its centre where it still fits
        // on that mat's top face, as mats thrown onto a pile come to rest on it.
        const double unit[2] = {0.0, 1.0}, sym[2] = {-1.0, 1.0};
        if (spec.stacking > 0 && !boxes.empty() && uniform(unit) < spec.stacking) {
          const TerrainBox& on = boxes[std::uniform_int_distribution<size_t>(0, boxes.size() - 1)(rng)];
          const double shrink[2] = {0.55, 0.9}, turn[2] = {-0.4, 0.4};
          sx = std::max(0.15, 2 * on.half.x() * uniform(shrink));
          sy = std::max(0.15, 2 * on.half.y() * uniform(shrink));
          yaw = on.yaw + uniform(turn);
          const double u = uniform(sym) * std::max(0.0, on.half.x() - sx / 2);
          const double v = uniform(sym) * std::max(0.0, on.half.y() - sy / 2);
          cx = on.pos.x() + std::cos(on.yaw) * u - std::sin(on.yaw) * v;
          cy = on.pos.y() + std::sin(on.yaw) * u + std::cos(on.yaw) * v;
        }
        // A mat lies flat: on bare ground, or fully on mats of one level. A mat that would
        // bridge two levels is not placed, so every edge of the pile is one mat thick, as in a
        // pile of real mats.
        double base = 0;
        if (!settle(boxes, cx, cy, yaw, sx, sy, {}, base)) continue;
        const double top = base + thick;
        if (top > spec.max_height + 1e-12) continue;
        boxes.push_back({Eigen::Vector3d(cx, cy, top / 2), Eigen::Vector3d(sx / 2, sy / 2, top / 2), yaw, 0});
      }
      break;
    }
    case TerrainSpec::Type::Slope: {
      // A 6 m ramp, 0.1 m thick, whose top face starts at (start, 0) at ground level.
      const double L = 6.0, h = 0.1, a = spec.angle;
      const Eigen::Vector3d top_centre(spec.start + 0.5 * L * std::cos(a), 0, 0.5 * L * std::sin(a));
      const Eigen::Vector3d normal(-std::sin(a), 0, std::cos(a));
      // Rotation about y by -a tilts +x up by a.
      boxes.push_back({top_centre - 0.5 * h * normal, Eigen::Vector3d(L / 2, 1.5, h / 2), 0, -a});
      break;
    }
    case TerrainSpec::Type::Steps: {
      for (int k = 0; k < spec.count; ++k) {
        const double top = (k + 1) * spec.height;
        const double x0 = spec.start + k * spec.depth;
        const double len = (k + 1 == spec.count) ? 3.0 : spec.depth;
        if (top <= 0) continue;  // steps down are not modelled as holes
        boxes.push_back({Eigen::Vector3d(x0 + len / 2, 0, top / 2), Eigen::Vector3d(len / 2, 1.5, top / 2), 0, 0});
      }
      break;
    }
  }
  return boxes;
}

std::string sceneWithTerrain(const std::filesystem::path& scene_file, const std::vector<TerrainBox>& boxes,
                             const std::filesystem::path& out_dir, double friction) {
  namespace fs = std::filesystem;
  std::string xml = readTextFile(scene_file);
  const fs::path scene_dir = fs::absolute(scene_file).parent_path();
  // Includes are resolved by MuJoCo relative to the main file: rewrite them for out_dir.
  const std::regex include_re(R"re(<include\s+file\s*=\s*"([^"]+)")re");
  std::string rewritten;
  auto begin = std::sregex_iterator(xml.begin(), xml.end(), include_re);
  size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    const fs::path target = fs::weakly_canonical(scene_dir / m[1].str());
    rewritten += xml.substr(last, m.position(0) - last);
    rewritten += "<include file=\"" + fs::relative(target, fs::absolute(out_dir)).string() + "\"";
    last = m.position(0) + m.length(0);
  }
  rewritten += xml.substr(last);
  // Terrain boxes before the last </worldbody>; collision bits as documented in adam.xml.
  std::ostringstream geoms;
  geoms.precision(9);
  geoms << "\n    <!-- terrain generated by hzdhlip -->\n";
  for (size_t i = 0; i < boxes.size(); ++i) {
    const auto& b = boxes[i];
    const Eigen::Quaterniond q = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(b.pitch, Eigen::Vector3d::UnitY());
    geoms << "    <geom name=\"terrain" << i << "\" type=\"box\" pos=\"" << b.pos.x() << " " << b.pos.y() << " "
          << b.pos.z() << "\" size=\"" << b.half.x() << " " << b.half.y() << " " << b.half.z() << "\" quat=\""
          << q.w() << " " << q.x() << " " << q.y() << " " << q.z()
          << "\" contype=\"1\" conaffinity=\"1\" condim=\"3\" friction=\"" << friction
          << " 0.005 0.0001\" rgba=\"0.25 0.22 0.2 1\"/>\n";
  }
  const size_t pos = rewritten.rfind("</worldbody>");
  if (pos == std::string::npos) throw InputError(scene_file.string() + ": no </worldbody> to add terrain to");
  rewritten.insert(pos, geoms.str());
  return rewritten;
}

MjModelPtr loadSceneWithTerrain(const std::filesystem::path& scene_file, const TerrainSpec& spec) {
  namespace fs = std::filesystem;
  if (spec.type == TerrainSpec::Type::Flat) return loadMujocoModel(scene_file);
  const auto boxes = generateTerrain(spec);
  std::string tmpl = (fs::temp_directory_path() / "hzdhlip-terrain-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw InputError("terrain: cannot create a temporary directory");
  const fs::path dir = tmpl;
  const fs::path file = dir / "scene.xml";
  try {
    const std::string xml = sceneWithTerrain(scene_file, boxes, dir, spec.friction);
    writeFileAtomic(file, [&](std::ostream& out) { out << xml; });
    auto m = loadMujocoModel(file);
    fs::remove_all(dir);
    return m;
  } catch (...) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    throw;
  }
}

}  // namespace hzdhlip
