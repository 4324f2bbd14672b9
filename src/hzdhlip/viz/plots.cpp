// The gnuplot figures: data files, scripts and atomic PNG writes (plots.hpp).
#include "hzdhlip/viz/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "hzdhlip/gait/bezier.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/viz/tools.hpp"

namespace hzdhlip::viz {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Colours shared by the figures (the paper: reference red, filtered black, band blue).
constexpr const char* kRed = "#d62728";
constexpr const char* kBlue = "#1f77b4";
constexpr const char* kOrange = "#ff7f0e";
// Legends go to the right of the plot, where they hide no data.
constexpr const char* kKeyOutside = "set key outside right top vertical width 1";

// ---------------------------------------------------------------------------------------
// A small figure description, turned into one gnuplot script.

// One plotted item: columns of data (equal lengths) drawn with a gnuplot style. `breaks`
// lists the row indices before which a blank line goes (gnuplot lifts the pen there).
// A curve without columns is a legend-only entry (gnuplot's keyentry).
struct Curve {
  std::string title;                      // legend entry; empty: notitle
  std::string style;                      // e.g. "with lines lw 2 lc rgb '#d62728'"
  std::string using_spec = "1:2";
  std::vector<std::vector<double>> cols;  // column-major
  std::vector<std::size_t> breaks;
};

struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<std::string> settings;  // extra gnuplot commands before the plot (objects, ranges)
  std::vector<Curve> curves;
};

struct Figure {
  std::string title;
  int width = 1200, height = 700;  // pixels
  int rows = 1, cols = 1;
  int font_size = 12;
  std::vector<Panel> panels;
};

// A gnuplot string literal: single quotes, in which only ' needs escaping (as '').
std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "''";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out + "'";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void writeData(const fs::path& file, const Curve& c) {
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write gnuplot data");
  const std::size_t n = c.cols.empty() ? 0 : c.cols[0].size();
  std::size_t next_break = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (next_break < c.breaks.size() && c.breaks[next_break] <= i) {
      if (c.breaks[next_break] == i && i > 0) out << "\n";
      ++next_break;
    }
    for (std::size_t k = 0; k < c.cols.size(); ++k) out << (k ? " " : "") << number(c.cols[k][i]);
    out << "\n";
  }
  if (!out) throw InputError(file.string() + ": cannot write gnuplot data");
}

// A whole PNG file: the 8-byte signature 89 50 4E 47 0D 0A 1A 0A first and the IEND chunk
// (length 0, "IEND", CRC AE 42 60 82) last, so a file cut short (full disk) is refused.
bool isCompletePng(const fs::path& file) {
  std::ifstream png(file, std::ios::binary | std::ios::ate);
  if (!png) return false;
  const std::streamoff size = png.tellg();
  if (size < 8 + 12) return false;
  char sig[8] = {}, end[12] = {};
  png.seekg(0);
  png.read(sig, 8);
  png.seekg(size - 12);
  png.read(end, 12);
  return png && std::string(sig, 8) == "\x89PNG\r\n\x1a\n" &&
         std::string(end, 12) == std::string("\0\0\0\0IEND\xAE\x42\x60\x82", 12);
}

// Writes the data and the script into a temporary directory, runs gnuplot, and renames the
// PNG onto `file` when it succeeded.
void render(const fs::path& file, const Figure& fig) {
  const std::string gnuplot = findTool("gnuplot", "gnuplot-nox");
  AtomicOutput output(file);
  TempDir tmp("hzdhlip-plot");

  std::ostringstream s;
  s << "set terminal pngcairo noenhanced size " << fig.width << "," << fig.height
    << " font 'DejaVu Sans," << fig.font_size << "' linewidth 1.2\n"
    << "set output " << quote(output.tempPath().string()) << "\n"
    << "set encoding utf8\n"
    << "set grid lc rgb '#d0d0d0' lw 0.8\n"
    << "set key box opaque samplen 2 spacing 1.1\n"
    << "set style fill transparent solid 0.25 noborder\n"
    << "set datafile missing 'NaN'\n";
  const bool multi = fig.panels.size() > 1 || fig.rows * fig.cols > 1;
  if (multi) {
    s << "set multiplot layout " << fig.rows << "," << fig.cols;
    if (!fig.title.empty()) s << " title " << quote(fig.title) << " font ',"
                              << fig.font_size + 2 << "'";
    s << "\n";
  }
  int data_index = 0;
  for (const Panel& p : fig.panels) {
    s << "unset object\nset autoscale\n";
    const std::string title = multi ? p.title : (fig.title.empty() ? p.title : fig.title);
    s << "set title " << quote(title) << (multi ? "" : " font '," + std::to_string(fig.font_size + 2) + "'")
      << "\n"
      << "set xlabel " << quote(p.xlabel) << "\n"
      << "set ylabel " << quote(p.ylabel) << "\n";
    for (const auto& line : p.settings) s << line << "\n";
    if (p.curves.empty()) throw InputError(file.string() + ": panel '" + p.title + "' has no data");
    s << "plot ";
    for (std::size_t k = 0; k < p.curves.size(); ++k) {
      const Curve& c = p.curves[k];
      if (k) s << ", \\\n     ";
      if (c.cols.empty()) {
        s << "keyentry " << c.style << " title " << quote(c.title);
        continue;
      }
      const fs::path data = tmp.path() / ("d" + std::to_string(data_index++) + ".dat");
      writeData(data, c);
      s << quote(data.string()) << " using " << c.using_spec << " " << c.style;
      s << (c.title.empty() ? " notitle" : " title " + quote(c.title));
    }
    s << "\n";
  }
  if (multi) s << "unset multiplot\n";
  s << "set output\n";

  const fs::path script = tmp.path() / "figure.gp";
  {
    std::ofstream out(script);
    out << s.str();
    if (!out) throw InputError(script.string() + ": cannot write the gnuplot script");
  }
  const ProcessResult r = runProcess({gnuplot, script.string()});
  if (r.exit_code != 0) {
    throw InputError(file.string() + ": gnuplot failed (exit code " + std::to_string(r.exit_code) +
                     "): " + tailLines(r.err));
  }
  if (!isCompletePng(output.tempPath())) {
    throw InputError(file.string() + ": gnuplot wrote no complete PNG (disk full?): " + tailLines(r.err));
  }
  output.commit();
}

// ---------------------------------------------------------------------------------------
// Input checks and curve builders.

void checkSameSize(const std::string& what, std::size_t a, const std::string& what_b,
                   std::size_t b) {
  if (a != b) {
    throw InputError(what + " and " + what_b + ": expected the same length, got " +
                     std::to_string(a) + " and " + std::to_string(b));
  }
}

void checkNonEmpty(const std::string& what, std::size_t n) {
  if (n == 0) throw InputError(what + ": expected at least one sample, got none");
}

void checkSeries(const std::string& where, const Series& s) {
  const std::string name = where + " '" + s.name + "'";
  checkSameSize(name + " x", s.x.size(), "y", s.y.size());
  checkNonEmpty(name, s.x.size());
}

Curve lineCurve(const std::string& title, const std::vector<double>& x,
                const std::vector<double>& y, const std::string& style) {
  Curve c;
  c.title = title;
  c.style = style;
  c.cols = {x, y};
  return c;
}

// Several series as one curve, the pen lifted between them.
Curve segmentsCurve(const std::string& title, const std::vector<Series>& segs,
                    const std::string& style) {
  Curve c;
  c.title = title;
  c.style = style;
  c.cols.assign(2, {});
  for (const Series& s : segs) {
    c.breaks.push_back(c.cols[0].size());
    c.cols[0].insert(c.cols[0].end(), s.x.begin(), s.x.end());
    c.cols[1].insert(c.cols[1].end(), s.y.begin(), s.y.end());
  }
  return c;
}

std::string lineStyle(const char* colour, double width, int dash = 1) {
  std::ostringstream s;
  s << "with lines lw " << width << " dt " << dash << " lc rgb '" << colour << "'";
  return s.str();
}

std::string formatWindow(double window) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g s", window);
  return buf;
}

// The velocity-tracking panel: ±1σ band, moving average, command.
Panel trackingPanel(const std::string& title, const std::string& ylabel,
                    const std::vector<double>& t, const std::vector<double>& command,
                    const std::vector<double>& measured, double window,
                    const std::string& what) {
  checkSameSize(what + " t", t.size(), "command", command.size());
  checkSameSize(what + " t", t.size(), "measured", measured.size());
  checkNonEmpty(what, t.size());
  const MovingStats st = movingStats(t, measured, window);
  std::vector<double> lo(t.size()), hi(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    lo[i] = st.mean[i] - st.stddev[i];
    hi[i] = st.mean[i] + st.stddev[i];
  }
  Panel p;
  p.title = title;
  p.xlabel = "time [s]";
  p.ylabel = ylabel;
  p.settings = {kKeyOutside, "set lmargin 11"};  // stacked panels line up
  Curve band;
  band.title = "±1σ (" + formatWindow(window) + ")";
  band.style = std::string("with filledcurves lc rgb '") + kBlue + "'";
  band.using_spec = "1:2:3";
  band.cols = {t, lo, hi};
  p.curves.push_back(band);
  p.curves.push_back(lineCurve("moving average (" + formatWindow(window) + ")", t, st.mean,
                               lineStyle("black", 2)));
  p.curves.push_back(lineCurve("command", t, command, lineStyle(kRed, 2.5)));
  return p;
}

Panel phasePanel(const std::string& axis, const PhasePlane& plane) {
  const std::string where = "phase portrait " + axis;
  for (const auto& s : plane.steps) checkSeries(where + " step", s);
  for (const auto& s : plane.nominal) checkSeries(where + " nominal", s);
  if (plane.steps.empty() && plane.nominal.empty()) {
    throw InputError(where + ": expected measured steps or a nominal orbit, got neither");
  }
  Panel p;
  p.title = axis == "x" ? "sagittal (x)" : "frontal (y)";
  p.xlabel = "COM " + axis + " relative to the stance foot [m]";
  p.ylabel = "COM velocity " + axis + " [m/s]";
  p.settings = {kKeyOutside};
  if (!plane.steps.empty()) {
    p.curves.push_back(segmentsCurve("simulated (" + std::to_string(plane.steps.size()) + " steps)",
                                     plane.steps, lineStyle(kBlue, 1)));
    Curve impacts;
    impacts.title = "pre-impact state";
    impacts.style = std::string("with points pt 7 ps 0.7 lc rgb '") + kBlue + "'";
    impacts.cols.assign(2, {});
    for (const auto& s : plane.steps) {
      impacts.cols[0].push_back(s.x.back());
      impacts.cols[1].push_back(s.y.back());
    }
    p.curves.push_back(impacts);
  }
  int dash = 1;
  for (const auto& s : plane.nominal) {
    // An orbit that is a single point (the sagittal P1 orbit at zero speed) as a circle: a
    // line of zero length would not show.
    const auto [xlo, xhi] = std::minmax_element(s.x.begin(), s.x.end());
    const auto [ylo, yhi] = std::minmax_element(s.y.begin(), s.y.end());
    if (*xhi - *xlo < 1e-9 && *yhi - *ylo < 1e-9) {
      p.curves.push_back(lineCurve(s.name + " (a fixed point)", {s.x.front()}, {s.y.front()},
                                   std::string("with points pt 6 ps 2.5 lw 3 lc rgb '") + kRed + "'"));
      continue;
    }
    p.curves.push_back(lineCurve(s.name, s.x, s.y, lineStyle(kRed, 3, dash)));
    dash = dash == 1 ? 2 : 1;
  }
  return p;
}

// Unit of a gait output by its name: positions in m, everything else an angle in rad.
std::string outputUnit(const std::string& name) {
  return name.rfind("com_", 0) == 0 || name.rfind("swing_", 0) == 0 ? "m" : "rad";
}

// A grid of small panels, about 4:3 overall.
Figure smallMultiples(const std::string& title, std::vector<Panel> panels) {
  Figure f;
  f.title = title;
  const int n = static_cast<int>(panels.size());
  f.cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(n * 1.3))));
  f.rows = (n + f.cols - 1) / f.cols;
  f.width = 380 * f.cols + 40;
  f.height = 270 * f.rows + 60;
  f.font_size = 10;
  f.panels = std::move(panels);
  return f;
}

std::string gaitTitle(const Gait& g) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s gait, vx = %.2f m/s, vy = %.2f m/s, period %.3g s",
                g.model.empty() ? "unnamed" : g.model.c_str(), g.vx, g.vy, g.period);
  return buf;
}

std::vector<double> column(const Eigen::MatrixXd& m, int c) {
  return std::vector<double>(m.col(c).data(), m.col(c).data() + m.rows());
}

}  // namespace

// ---------------------------------------------------------------------------------------

MovingStats movingStats(const std::vector<double>& t, const std::vector<double>& y, double window) {
  checkSameSize("movingStats t", t.size(), "y", y.size());
  if (!(window > 0)) {
    throw InputError("movingStats: expected a window > 0 s, got " + number(window));
  }
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] < t[i - 1]) {
      throw InputError("movingStats: expected a non-decreasing t, got t[" + std::to_string(i) +
                       "] = " + number(t[i]) + " after " + number(t[i - 1]));
    }
  }
  const std::size_t n = t.size();
  MovingStats st;
  st.mean.assign(n, kNaN);
  st.stddev.assign(n, kNaN);
  // Prefix sums of (y − ref) and (y − ref)² over finite samples; ref (the overall mean)
  // keeps the variance E[(y−ref)²] − (E[y−ref])² free of cancellation.
  double ref = 0;
  std::size_t finite = 0;
  for (double v : y) {
    if (std::isfinite(v)) {
      ref += v;
      ++finite;
    }
  }
  ref = finite ? ref / static_cast<double>(finite) : 0.0;
  std::vector<double> s1(n + 1, 0.0), s2(n + 1, 0.0);
  std::vector<std::size_t> cnt(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const bool ok = std::isfinite(y[i]);
    const double d = ok ? y[i] - ref : 0.0;
    s1[i + 1] = s1[i] + d;
    s2[i + 1] = s2[i] + d * d;
    cnt[i + 1] = cnt[i] + (ok ? 1 : 0);
  }
  // Two pointers: [lo, hi) is the window of sample i.
  const double half = 0.5 * window;
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (lo < n && t[lo] < t[i] - half) ++lo;
    while (hi < n && t[hi] <= t[i] + half) ++hi;
    const std::size_t c = cnt[hi] - cnt[lo];
    if (c == 0) continue;
    const double m = (s1[hi] - s1[lo]) / static_cast<double>(c);
    const double var = (s2[hi] - s2[lo]) / static_cast<double>(c) - m * m;
    st.mean[i] = ref + m;
    st.stddev[i] = std::sqrt(std::max(0.0, var));
  }
  return st;
}

void plotPhasePortrait(const fs::path& file, const std::string& title, const PhasePlane& x,
                       const PhasePlane& y) {
  Figure f;
  f.title = title;
  f.width = 1800;
  f.height = 650;
  f.rows = 1;
  f.cols = 2;
  f.panels = {phasePanel("x", x), phasePanel("y", y)};
  render(file, f);
}

std::vector<Series> splitSteps(const std::vector<double>& p, const std::vector<double>& v,
                               const std::vector<int>& step_index, std::size_t last_steps,
                               bool drop_unfinished) {
  checkSameSize("splitSteps p", p.size(), "v", v.size());
  checkSameSize("splitSteps p", p.size(), "step_index", step_index.size());
  std::vector<Series> steps;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i == 0 || step_index[i] != step_index[i - 1]) steps.emplace_back();
    steps.back().x.push_back(p[i]);
    steps.back().y.push_back(v[i]);
  }
  if (drop_unfinished && !steps.empty()) steps.pop_back();
  if (last_steps > 0 && steps.size() > last_steps) {
    steps.erase(steps.begin(), steps.end() - static_cast<std::ptrdiff_t>(last_steps));
  }
  return steps;
}

std::string gaitOrigin(const Gait& gait) {
  const std::string& status = gait.solver.status;
  if (status.empty()) return "";
  if (status == "synthetic") return "synthetic";
  if (status == "interpolated") return "blended";
  return "HZD";
}

std::string libraryOrigin(const GaitLibrary& library) {
  std::string origin;
  for (std::size_t i = 0; i < library.gaits.size(); ++i) {
    const std::string o = gaitOrigin(library.gaits[i]);
    if (i == 0) {
      origin = o;
    } else if (o != origin) {
      return "mixed";
    }
  }
  return origin;
}

NominalOrbit nominalOrbit(const Gait& gait, const std::string& origin) {
  if (gait.com.rows() == 0 || gait.com_vel.rows() == 0 || gait.com.cols() < 2 ||
      gait.com_vel.cols() < 2) {
    throw InputError("nominalOrbit: the gait has no com / com_vel node trajectories");
  }
  checkSameSize("nominalOrbit com", static_cast<std::size_t>(gait.com.rows()), "com_vel",
                static_cast<std::size_t>(gait.com_vel.rows()));
  NominalOrbit o;
  const std::string other = gait.stance == "left" ? "right" : "left";
  std::string label = origin.empty() ? gaitOrigin(gait) : origin;
  if (label.empty()) label = "nominal";
  o.x.push_back({label + " gait", column(gait.com, 0), column(gait.com_vel, 0)});
  Series y{label + ", " + gait.stance + " stance", column(gait.com, 1), column(gait.com_vel, 1)};
  Series ym{label + ", " + other + " stance", y.x, y.y};
  for (auto& v : ym.x) v = -v;
  for (auto& v : ym.y) v = -v;
  o.y = {y, ym};
  return o;
}

void plotVelocityTracking(const fs::path& file, const std::string& title,
                          const std::vector<double>& t, const std::vector<double>& command,
                          const std::vector<double>& measured, double window) {
  Figure f;
  f.title = title;
  f.width = 1300;
  f.height = 600;
  f.panels = {trackingPanel(title, "COM velocity x [m/s]", t, command, measured, window,
                            "velocity tracking")};
  render(file, f);
}

void plotTrackingPanels(const fs::path& file, const std::string& title, const std::vector<double>& t,
                        const std::vector<TrackingPanel>& panels, double window) {
  checkNonEmpty("tracking panels", panels.size());
  Figure f;
  f.title = title;
  f.width = 1300;
  f.height = 150 + 380 * static_cast<int>(panels.size());
  f.rows = static_cast<int>(panels.size());
  f.cols = 1;
  for (const TrackingPanel& p : panels) {
    f.panels.push_back(trackingPanel(p.title, p.ylabel, t, p.command, p.measured, window, p.title));
  }
  render(file, f);
}

void plotTerrainTracking(const fs::path& file, const std::string& title,
                         const std::vector<double>& t, const std::vector<double>& cmd_vx,
                         const std::vector<double>& vx, const std::vector<double>& cmd_vy,
                         const std::vector<double>& vy, double window,
                         const std::vector<double>& foot_height) {
  Figure f;
  f.title = title;
  f.width = 1300;
  f.panels = {trackingPanel("a) velocity x", "COM velocity x [m/s]", t, cmd_vx, vx, window, "vx"),
              trackingPanel("b) velocity y", "COM velocity y [m/s]", t, cmd_vy, vy, window, "vy")};
  if (!foot_height.empty()) {
    checkSameSize("terrain tracking t", t.size(), "foot_height", foot_height.size());
    Panel h;
    h.title = "c) terrain under the robot";
    h.xlabel = "time [s]";
    h.ylabel = "stance foot height [m]";
    h.settings = {kKeyOutside, "set lmargin 11"};
    h.curves.push_back(lineCurve("stance foot z", t, foot_height, lineStyle("black", 2)));
    f.panels.push_back(h);
  }
  f.rows = static_cast<int>(f.panels.size());
  f.cols = 1;
  f.height = 150 + 380 * f.rows;
  render(file, f);
}

void plotPushRecovery(const fs::path& file, const std::string& title, const std::vector<double>& t,
                      const std::vector<double>& lateral_velocity,
                      const std::vector<double>& step_times, const std::vector<double>& step_widths,
                      const std::vector<PushWindow>& pushes) {
  checkSameSize("push recovery t", t.size(), "lateral_velocity", lateral_velocity.size());
  checkNonEmpty("push recovery t", t.size());
  checkSameSize("push recovery step_times", step_times.size(), "step_widths", step_widths.size());
  checkNonEmpty("push recovery step_times", step_times.size());
  // A common time axis, so the panels line up.
  double t0 = std::min(t.front(), step_times.front()), t1 = std::max(t.back(), step_times.back());
  if (!(t1 > t0)) t1 = t0 + 1;
  std::vector<std::string> common = {"set xrange [" + number(t0) + ":" + number(t1) + "]",
                                     "set lmargin 11", "set rmargin 34", kKeyOutside};
  int id = 1;
  for (const PushWindow& w : pushes) {
    if (!(w.t_end >= w.t_start)) {
      throw InputError("push recovery: push window [" + number(w.t_start) + ", " +
                       number(w.t_end) + "]: expected t_end >= t_start");
    }
    // At least 1/400 of the axis wide, so that a 0.1 s push is visible on a 20 s axis.
    const double mid = 0.5 * (w.t_start + w.t_end);
    const double half = std::max(0.5 * (w.t_end - w.t_start), (t1 - t0) / 800);
    common.push_back("set object " + std::to_string(id++) + " rect from " + number(mid - half) +
                     ", graph 0 to " + number(mid + half) + ", graph 1 behind fc rgb '" + kOrange +
                     "' fs transparent solid 0.35 noborder");
  }
  Curve push_key;
  push_key.title = "push";
  push_key.style = std::string("with filledcurves fc rgb '") + kOrange + "' fs transparent solid 0.35";

  Panel vel;
  vel.title = "a) lateral velocity";
  vel.xlabel = "time [s]";
  vel.ylabel = "COM velocity y [m/s]";
  vel.settings = common;
  vel.curves.push_back(lineCurve("measured", t, lateral_velocity, lineStyle(kBlue, 1.5)));
  if (!pushes.empty()) vel.curves.push_back(push_key);

  Panel width;
  width.title = "b) step width";
  width.xlabel = "time [s]";
  width.ylabel = "step width [m]";
  width.settings = common;
  width.curves.push_back(lineCurve("step width at touchdown", step_times, step_widths,
                                   "with linespoints pt 7 ps 0.8 lw 1.5 lc rgb 'black'"));
  if (!pushes.empty()) width.curves.push_back(push_key);

  Figure f;
  f.title = title;
  f.width = 1300;
  f.height = 900;
  f.rows = 2;
  f.cols = 1;
  f.panels = {vel, width};
  render(file, f);
}

namespace {
std::vector<fs::path> drawGaitFigures(const fs::path& sd, const Gait& gait);
}  // namespace

std::vector<fs::path> plotGait(const fs::path& dir, const Gait& gait) {
  if (!fs::is_directory(dir)) {
    throw InputError(dir.string() + ": expected an existing directory");
  }
  // Every figure is drawn into a staging directory inside `dir` and moved into place only
  // when all of them succeeded: a failed call leaves `dir` as it was.
  const TempDir staging(dir, ".plot-tmp");
  std::vector<fs::path> written;  // in the staging directory
  try {
    written = drawGaitFigures(staging.path(), gait);
  } catch (const InputError& e) {
    // Errors name the figure's place in `dir`, not the staging directory.
    std::string m = e.what();
    const std::string from = staging.path().string(), to = dir.string();
    for (size_t at; (at = m.find(from)) != std::string::npos;) m.replace(at, from.size(), to);
    throw InputError(m);
  }
  std::vector<fs::path> placed;
  for (const fs::path& f : written) {
    const fs::path dest = dir / f.filename();
    std::error_code ec;
    fs::rename(f, dest, ec);
    if (ec) throw InputError(dest.string() + ": cannot move the figure into place: " + ec.message());
    placed.push_back(dest);
  }
  return placed;
}

namespace {
// The figures of plotGait, drawn into the directory `sd`; returns the files in order.
std::vector<fs::path> drawGaitFigures(const fs::path& sd, const Gait& gait) {
  const std::string title = gaitTitle(gait);
  std::vector<fs::path> written;

  // Outputs: each Bézier curve over τ, with its control points at τ_i = i / n.
  if (gait.outputs.empty()) throw InputError("plotGait: the gait has no outputs");
  std::vector<Panel> panels;
  constexpr int kSamples = 201;
  for (const BezierOutput& o : gait.outputs) {
    if (o.coeffs.empty()) throw InputError("plotGait: output '" + o.name + "' has no coefficients");
    std::vector<double> tau(kSamples), val(kSamples);
    for (int k = 0; k < kSamples; ++k) {
      tau[k] = k / double(kSamples - 1);
      val[k] = bezier(o.coeffs, tau[k]);
    }
    const int n = static_cast<int>(o.coeffs.size()) - 1;
    std::vector<double> ctau(o.coeffs.size());
    for (int i = 0; i <= n; ++i) ctau[i] = n > 0 ? i / double(n) : 0.0;
    Panel p;
    p.title = o.name;
    p.xlabel = "phase τ = t / T";
    p.ylabel = o.name + " [" + outputUnit(o.name) + "]";
    p.settings = {"set key off", "set xrange [0:1]"};
    p.curves.push_back(lineCurve("", tau, val, lineStyle(kBlue, 2)));
    p.curves.push_back(
        lineCurve("", ctau, o.coeffs, std::string("with points pt 6 ps 0.8 lc rgb '") + kRed + "'"));
    panels.push_back(p);
  }
  const fs::path outputs = sd / "outputs.png";
  render(outputs, smallMultiples(title + ": outputs (Bézier curves; circles: coefficients)", panels));
  written.push_back(outputs);

  const std::size_t nodes = static_cast<std::size_t>(gait.time.size());
  const std::vector<double> t(gait.time.data(), gait.time.data() + gait.time.size());
  auto nodePanels = [&](const Eigen::MatrixXd& m, int first_col,
                        const std::vector<std::string>& names, const std::string& unit) {
    std::vector<Panel> ps;
    for (int c = first_col; c < m.cols(); ++c) {
      const std::size_t k = static_cast<std::size_t>(c - first_col);
      const std::string name = k < names.size() ? names[k] : "column " + std::to_string(c);
      Panel p;
      p.title = name;
      p.xlabel = "time [s]";
      p.ylabel = unit;
      p.settings = {"set key off", "set xrange [*:*]"};
      p.curves.push_back(lineCurve("", t, column(m, c), "with linespoints pt 7 ps 0.4 lw 1.5 lc rgb '" +
                                                            std::string(kBlue) + "'"));
      ps.push_back(p);
    }
    return ps;
  };

  // Joint angles: the coordinates after the floating base (the last nu of them).
  if (gait.q.rows() > 0) {
    checkSameSize("plotGait time", nodes, "q rows", static_cast<std::size_t>(gait.q.rows()));
    const int nu = static_cast<int>(gait.actuators.size());
    const int first = gait.q.cols() > nu && nu > 0 ? static_cast<int>(gait.q.cols()) - nu : 0;
    std::vector<std::string> names;
    for (int c = first; c < gait.q.cols(); ++c) {
      names.push_back(c < static_cast<int>(gait.coordinates.size()) ? gait.coordinates[c]
                                                                      : "q" + std::to_string(c));
    }
    const fs::path joints = sd / "joints.png";
    render(joints, smallMultiples(title + ": joint angles", nodePanels(gait.q, first, names, "angle [rad]")));
    written.push_back(joints);
  }
  if (gait.torque.rows() > 0) {
    checkSameSize("plotGait time", nodes, "torque rows", static_cast<std::size_t>(gait.torque.rows()));
    const fs::path torques = sd / "torques.png";
    render(torques, smallMultiples(title + ": joint torques",
                                   nodePanels(gait.torque, 0, gait.actuators, "torque [N m]")));
    written.push_back(torques);
  }
  if (gait.com.rows() > 0 && gait.com_vel.rows() > 0) {
    const NominalOrbit o = nominalOrbit(gait);
    const fs::path com = sd / "com.png";
    plotPhasePortrait(com, title + ": nominal COM orbit", PhasePlane{{}, o.x}, PhasePlane{{}, o.y});
    written.push_back(com);
  }
  return written;
}
}  // namespace

// ---------------------------------------------------------------------------------------

namespace {
// gnuplot tics naming categories 0, 1, ...: ("a" 0, "b" 1, ...).
std::string categoryTics(const std::vector<std::string>& labels) {
  std::string s = "(";
  for (std::size_t i = 0; i < labels.size(); ++i) s += (i ? ", " : "") + quote(labels[i]) + " " + std::to_string(i);
  return s + ")";
}
}  // namespace

void plotHeatMap(const fs::path& file, const std::string& title, const HeatMap& map) {
  const std::size_t nx = map.x.size(), ny = map.y.size();
  if (nx == 0 || ny == 0) throw InputError(file.string() + ": heat map: expected at least one cell");
  checkSameSize(file.string() + ": heat map rows", map.values.size(), "y labels", ny);
  checkSameSize(file.string() + ": heat map text rows", map.text.size(), "y labels", ny);
  for (std::size_t r = 0; r < ny; ++r) {
    checkSameSize(file.string() + ": heat map row " + std::to_string(r), map.values[r].size(), "x labels", nx);
    checkSameSize(file.string() + ": heat map text row " + std::to_string(r), map.text[r].size(), "x labels", nx);
  }
  if (!(map.zmin < map.zmax)) throw InputError(file.string() + ": heat map: expected zmin < zmax");
  Panel p;
  p.title = title;
  p.xlabel = map.xlabel;
  p.ylabel = map.ylabel;
  // Each cell a filled square coloured by its value; cells without a value grey.
  Curve cells, missing;
  cells.style = "with boxxyerror fs solid 1.0 noborder lc palette";
  cells.using_spec = "1:2:(0.5):(0.5):3";
  cells.cols.assign(3, {});
  missing.style = "with boxxyerror fs solid 1.0 noborder lc rgb '#c8c8c8'";
  missing.using_spec = "1:2:(0.5):(0.5)";
  missing.cols.assign(2, {});
  for (std::size_t r = 0; r < ny; ++r) {
    for (std::size_t c = 0; c < nx; ++c) {
      Curve& into = std::isfinite(map.values[r][c]) ? cells : missing;
      into.cols[0].push_back(static_cast<double>(c));
      into.cols[1].push_back(static_cast<double>(r));
      if (&into == &cells) cells.cols[2].push_back(map.values[r][c]);
    }
  }
  if (!cells.cols[0].empty()) p.curves.push_back(cells);
  if (!missing.cols[0].empty()) p.curves.push_back(missing);
  p.settings = {map.low_is_good ? "set palette defined (0 '#2ca02c', 0.5 '#ffdd55', 1 '#d62728')"
                                : "set palette defined (0 '#d62728', 0.5 '#ffdd55', 1 '#2ca02c')",
                "set style fill solid 1.0 noborder",
                "set cbrange [" + number(map.zmin) + ":" + number(map.zmax) + "]",
                "set cblabel " + quote(map.zlabel),
                "set xrange [-0.5:" + number(nx - 0.5) + "]",
                "set yrange [-0.5:" + number(ny - 0.5) + "]",
                "set xtics " + categoryTics(map.x) + (nx > 8 ? " rotate by 45 right" : ""),
                "set ytics " + categoryTics(map.y),
                "unset grid",
                "set key off"};
  // The cell texts as labels in the middle of their squares.
  for (std::size_t r = 0; r < ny; ++r) {
    for (std::size_t c = 0; c < nx; ++c) {
      if (map.text[r][c].empty()) continue;
      p.settings.push_back("set label " + quote(map.text[r][c]) + " at " + std::to_string(c) + "," +
                           std::to_string(r) + " center front font ',10'");
    }
  }
  Figure f;
  f.width = std::max(700, 90 * static_cast<int>(nx) + 300);
  f.height = std::max(450, 60 * static_cast<int>(ny) + 200);
  f.panels = {p};
  render(file, f);
}

void plotBarChart(const fs::path& file, const std::string& title, const std::string& ylabel,
                  const std::vector<std::string>& labels, const std::vector<double>& counts) {
  checkSameSize(file.string() + ": bar chart labels", labels.size(), "counts", counts.size());
  checkNonEmpty(file.string() + ": bar chart", labels.size());
  Panel p;
  p.title = title;
  p.ylabel = ylabel;
  std::vector<double> x(labels.size());
  double top = 1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = static_cast<double>(i);
    top = std::max(top, counts[i]);
  }
  p.settings = {"set style fill solid 0.8 border -1", "set boxwidth 0.6",
                "set xrange [-0.6:" + number(labels.size() - 0.4) + "]", "set yrange [0:" + number(top * 1.15) + "]",
                "set xtics " + categoryTics(labels) + " rotate by 20 right", "set key off", "set bmargin 8"};
  Curve bars = lineCurve("", x, counts, std::string("with boxes lc rgb '") + kBlue + "'");
  Curve numbers;
  numbers.style = "with labels offset 0,0.8";
  numbers.using_spec = "1:2:(sprintf('%d', int($2)))";
  numbers.cols = {x, counts};
  p.curves = {bars, numbers};
  Figure f;
  f.width = std::max(700, 110 * static_cast<int>(labels.size()) + 200);
  f.height = 550;
  f.panels = {p};
  render(file, f);
}

}  // namespace hzdhlip::viz
