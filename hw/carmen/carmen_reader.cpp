// CARMEN log reader (line format as in CARMEN's logger documentation and the Radish logs; beam
// geometry rule in carmen_log.hpp).
#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <vector>

#include "hw/carmen/carmen_log.hpp"

#include "core/types/odometry_interpolation.hpp"

namespace mwf::carmen {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> t;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t a = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > a) t.push_back(line.substr(a, i - a));
  }
  return t;
}

std::optional<double> ParseDouble(std::string_view s) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end) return std::nullopt;
  return v;
}

// Parsing context of one line; Fail throws "name:line: what".
struct Line {
  const std::string& name;
  std::size_t number;
  std::vector<std::string_view> tok;

  [[noreturn]] void Fail(const std::string& what) const {
    throw CarmenError(name + ":" + std::to_string(number) + ": " + what);
  }
  double Num(std::size_t i, const char* what) const {
    if (i >= tok.size()) Fail(std::string(tok[0]) + ": missing " + what + " (token " + std::to_string(i + 1) + ")");
    auto v = ParseDouble(tok[i]);
    if (!v) Fail(std::string(tok[0]) + ": expected a number for " + what + ", found '" + std::string(tok[i]) + "'");
    return *v;
  }
  // A time: a number that is finite (a NaN stamp would defeat every later ordering check).
  double Stamp(std::size_t i, const char* what) const {
    const double v = Num(i, what);
    if (!std::isfinite(v)) Fail(std::string(tok[0]) + ": expected a finite " + what + ", found '" + std::string(tok[i]) + "'");
    return v;
  }
  std::size_t Count(std::size_t i, const char* what, std::size_t max) const {
    const double v = Num(i, what);
    if (v < 0 || v != std::floor(v) || v > static_cast<double>(max)) {
      Fail(std::string(tok[0]) + ": expected a count 0.." + std::to_string(max) + " for " + what + ", found '" +
           std::string(tok[i]) + "'");
    }
    return static_cast<std::size_t>(v);
  }
  void Need(std::size_t n, const std::string& what) const {
    if (tok.size() < n) {
      Fail(std::string(tok[0]) + ": expected " + what + " (" + std::to_string(n) + " tokens), found " +
           std::to_string(tok.size()));
    }
  }
  void Tail(std::size_t i, double* logger_ts, std::string* host) const {
    if (i < tok.size()) *host = std::string(tok[i]);
    *logger_ts = i + 1 < tok.size() ? Stamp(i + 1, "logger timestamp") : 0.0;
  }
};

struct Geometry {
  double angle_min = 0.0, angle_increment = 0.0;
};

// A PARAM value and its 1-based line (the last PARAM of that name: the one CarmenLog::Param gives).
struct ParamAt {
  std::string value;
  std::size_t line = 0;
};

// v with `digits` significant digits (for notes and spreads); rounding noise below 1e-9 shows as 0.
std::string Approx(double v, int digits = 6) {
  if (std::abs(v) < 1e-9) v = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// The unit rule for an angle of unstated unit (top of carmen_log.hpp): radians when 0 < v <= 2 pi +
// 0.001, degrees when 7 < v <= 360; nullopt otherwise. *degrees says which.
std::optional<double> AngleOfUnstatedUnit(double v, bool* degrees) {
  if (v > 0.0 && v <= 2.0 * M_PI + 1e-3) {
    *degrees = false;
    return v;
  }
  if (v > 7.0 && v <= 360.0 + 1e-6) {
    *degrees = true;
    return v * kDeg;
  }
  return std::nullopt;
}

// Why `v` fits neither reading, for the error message.
std::string WhyNoUnit(double v) {
  if (!(v > 0.0)) return "not a positive angle";
  if (v <= 7.0) return "above 2 pi as radians and below 7 as degrees (no scanner has that field of view)";
  return "above 360 degrees";
}

std::optional<double> NumParam(const CarmenLog& log, std::string_view name) {
  auto v = log.Param(name);
  if (!v) return std::nullopt;
  return ParseDouble(*v);
}

// The PARAMs the FLASER beam geometry may use (gathered after the PARAM pass).
struct GeometryParams {
  std::optional<ParamAt> fov, resolution;
  std::optional<double> mwf_beams, mwf_angle_min, mwf_increment;
};

// Beam geometry of an n-beam FLASER line by the rule at the top of carmen_log.hpp; *note gets how it
// was obtained. Errors name the PARAM line (and this FLASER line for the resolution).
Geometry FlaserGeometry(const Line& l, std::size_t n, const GeometryParams& gp, const CarmenReadOptions& opt,
                        std::string* note) {
  const auto param_error = [&](const ParamAt& p, const std::string& param, const std::string& what) {
    throw CarmenError(l.name + ":" + std::to_string(p.line) + ": PARAM " + param + " '" + p.value +
                      "' (read for the FLASER line " + std::to_string(l.number) + "): " + what);
  };
  if (opt.fov_rad) {
    auto [a, inc] = FlaserBeamGeometry(n, opt.fov_rad);
    *note = "field of view " + Approx(*opt.fov_rad) + " rad from CarmenReadOptions::fov_rad (the log's PARAMs not read)";
    return {a, inc};
  }
  if (gp.mwf_beams && gp.mwf_angle_min && gp.mwf_increment && *gp.mwf_beams == static_cast<double>(n)) {
    *note = "PARAM mwf_laser_angle_min_rad / mwf_laser_angle_increment_rad (exact, radians)";
    return {*gp.mwf_angle_min, *gp.mwf_increment};
  }
  std::optional<double> fov;
  if (gp.fov) {
    const auto v = ParseDouble(gp.fov->value);
    bool degrees = false;
    if (v) fov = AngleOfUnstatedUnit(*v, &degrees);
    if (!fov) {
      param_error(*gp.fov, "laser_front_laser_fov",
                  "expected a field of view in radians (0 < v <= 2 pi) or degrees (7 < v <= 360), found " +
                      (v ? WhyNoUnit(*v) : std::string("not a number")));
    }
    *note = "laser_front_laser_fov " + gp.fov->value + " read as " + (degrees ? "degrees" : "radians") + " (" +
            Approx(*fov / kDeg) + "°)";
  } else {
    *note = "no laser_front_laser_fov PARAM: " + Approx(-2.0 * FlaserBeamGeometry(n).first / kDeg) +
            "° by the beam count (" + std::to_string(n) + " beams)";
  }
  auto [a, inc] = FlaserBeamGeometry(n, fov);
  if (gp.resolution) {
    const auto r = ParseDouble(gp.resolution->value);
    if (!r) param_error(*gp.resolution, "laser_front_laser_resolution", "expected a number");
    const std::size_t spans = n % 2 == 1 ? n - 1 : n;  // increments between the first and last beam
    if (*r <= 0.0 || spans == 0) {
      *note += "; laser_front_laser_resolution " + gp.resolution->value + " not used (" +
               (spans == 0 ? "single-beam scans" : "not positive") + ")";
    } else {
      const double span = *r * static_cast<double>(spans);
      bool degrees = false;
      if (!AngleOfUnstatedUnit(span, &degrees)) {
        param_error(*gp.resolution, "laser_front_laser_resolution",
                    "its " + std::to_string(n) + " beams would span " + Approx(span) + ", " + WhyNoUnit(span) +
                        "; expected a span in radians (<= 2 pi) or degrees (7 .. 360]");
      }
      inc = degrees ? *r * kDeg : *r;
      *note += "; laser_front_laser_resolution " + gp.resolution->value + " read as " +
               (degrees ? "degrees" : "radians") + " (" + Approx(inc / kDeg) + "°: " + std::to_string(n) +
               " beams span " + Approx(inc * static_cast<double>(spans) / kDeg) + "°)";
    }
  }
  return {a, inc};
}

void FillScan(LaserScan& s, double angle_min, double inc, double range_max, double stamp) {
  s.stamp_s = stamp;
  s.angle_min = angle_min;
  s.angle_increment = inc;
  s.angle_max = angle_min + static_cast<double>(s.ranges.size() > 0 ? s.ranges.size() - 1 : 0) * inc;
  s.range_min = 0.001;
  s.range_max = range_max;
}

// The rule at the top of carmen_log.hpp: the FLASER scans carry range_max == default_max.
void DetectSaturation(CarmenLog& log, double default_max) {
  float top = -1.0f;
  std::size_t top_count = 0, readings = 0;
  for (const LaserRecord& r : log.lasers) {
    if (r.scan.range_max != default_max) continue;  // ROBOTLASER1 lines give their own limit
    for (float v : r.scan.ranges) {
      if (!std::isfinite(v) || v <= 0.0f || v > default_max) continue;
      ++readings;
      if (v > top) {
        top = v;
        top_count = 1;
      } else if (v == top) {
        ++top_count;
      }
    }
  }
  if (top_count < 10 || static_cast<double>(top_count) < 1e-3 * static_cast<double>(readings)) return;
  log.saturation_m = top;
  const double below = std::nextafter(static_cast<double>(top), 0.0);
  for (LaserRecord& r : log.lasers)
    if (r.scan.range_max == default_max) r.scan.range_max = below;
}

// The part ROBOTLASER1 and RAWLASERk lines share: "KEYWORD laser_type start_angle fov resolution
// max_range accuracy remission_mode n r1..rn nr e1..enr". The scan gets its geometry and ranges
// (stamp still 0); *remissions gets nr, for the caller to find what follows.
LaserRecord ParseLaserRanges(const Line& l, const CarmenReadOptions& opt, std::size_t* remissions) {
  const std::string kw(l.tok[0]);
  l.Need(9, kw + " type start_angle fov resolution max_range accuracy remission_mode n ...");
  const double start = l.Num(2, "start_angle"), res = l.Num(4, "angular_resolution");
  const double max_range = opt.max_range_m ? *opt.max_range_m : l.Num(5, "maximum_range");
  const std::size_t n = l.Count(8, "the beam count", 100000);
  l.Need(9 + n + 1, kw + " with " + std::to_string(n) + " ranges and a remission count");
  const std::size_t nr = l.Count(9 + n, "the remission count", 100000);
  l.Need(10 + n + nr, kw + " with " + std::to_string(nr) + " remissions");
  LaserRecord rec;
  rec.line = l.number;
  *remissions = nr;
  rec.scan.ranges.resize(n);
  for (std::size_t i = 0; i < n; ++i) rec.scan.ranges[i] = static_cast<float>(l.Num(9 + i, "a range"));
  rec.scan.intensities.resize(nr == n ? n : 0);
  for (std::size_t i = 0; i < rec.scan.intensities.size(); ++i) {
    rec.scan.intensities[i] = static_cast<float>(l.Num(10 + n + i, "a remission"));
  }
  FillScan(rec.scan, start, res, max_range, 0.0);
  return rec;
}

// The rule for RAWLASERk lines at the top of carmen_log.hpp.
void UseRawLasers(CarmenLog& log, std::vector<LaserRecord> raw) {
  if (!log.lasers.empty() || raw.empty()) {
    log.raw_laser_lines = raw.size();
    return;
  }
  int lowest = raw.front().raw_laser;
  for (const LaserRecord& r : raw) lowest = std::min(lowest, r.raw_laser);
  std::vector<Odometry> odom;
  for (const OdomRecord& o : log.odometry) odom.push_back(o.odometry);
  std::stable_sort(odom.begin(), odom.end(), [](const Odometry& a, const Odometry& b) { return a.stamp_s < b.stamp_s; });
  for (LaserRecord& r : raw) {
    if (r.raw_laser != lowest) {
      ++log.raw_laser_lines;
      continue;
    }
    r.odom_pose = InterpolateOdometry(odom, r.scan.stamp_s).pose;
    log.lasers.push_back(std::move(r));
  }
}

void ParseLine(const Line& l, CarmenLog& log, std::vector<LaserRecord>& raw, const CarmenReadOptions& opt,
               const GeometryParams& gp, double default_max) {
  const std::string_view kw = l.tok[0];
  if (kw == "FLASER") {
    l.Need(2, "FLASER n r1..rn x y theta odom_x odom_y odom_theta timestamp [host logger_timestamp]");
    const std::size_t n = l.Count(1, "the beam count", 100000);
    l.Need(2 + n + 7, "FLASER with " + std::to_string(n) + " ranges, 6 pose values and a timestamp");
    LaserRecord rec;
    rec.line = l.number;
    rec.scan.ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i) rec.scan.ranges[i] = static_cast<float>(l.Num(2 + i, "a range"));
    const std::size_t p = 2 + n;
    rec.laser_pose = {l.Num(p, "x"), l.Num(p + 1, "y"), l.Num(p + 2, "theta")};
    rec.odom_pose = {l.Num(p + 3, "odom_x"), l.Num(p + 4, "odom_y"), l.Num(p + 5, "odom_theta")};
    std::string note;
    const Geometry g = FlaserGeometry(l, n, gp, opt, &note);
    if (log.fov_note.empty()) log.fov_note = note;
    FillScan(rec.scan, g.angle_min, g.angle_increment, default_max, l.Stamp(p + 6, "timestamp"));
    l.Tail(p + 7, &rec.logger_timestamp_s, &rec.host);
    log.lasers.push_back(std::move(rec));
  } else if (kw == "ROBOTLASER1") {
    std::size_t nr = 0;
    LaserRecord rec = ParseLaserRanges(l, opt, &nr);
    const std::size_t p = 10 + rec.scan.ranges.size() + nr;
    l.Need(p + 12, "ROBOTLASER1 laser pose, robot pose, tv, rv, safety distances, turn axis and timestamp");
    rec.laser_pose = {l.Num(p, "laser_x"), l.Num(p + 1, "laser_y"), l.Num(p + 2, "laser_theta")};
    rec.odom_pose = {l.Num(p + 3, "robot_x"), l.Num(p + 4, "robot_y"), l.Num(p + 5, "robot_theta")};
    rec.scan.stamp_s = l.Stamp(p + 11, "timestamp");
    l.Tail(p + 12, &rec.logger_timestamp_s, &rec.host);
    log.lasers.push_back(std::move(rec));
  } else if (kw.size() == 9 && kw.substr(0, 8) == "RAWLASER" && kw[8] >= '1' && kw[8] <= '4') {
    std::size_t nr = 0;
    LaserRecord rec = ParseLaserRanges(l, opt, &nr);
    const std::size_t p = 10 + rec.scan.ranges.size() + nr;
    l.Need(p + 1, std::string(kw) + " with a timestamp after the remissions");
    rec.scan.stamp_s = l.Stamp(p, "timestamp");
    l.Tail(p + 1, &rec.logger_timestamp_s, &rec.host);
    rec.raw_laser = kw[8] - '0';
    const double nan = std::numeric_limits<double>::quiet_NaN();
    rec.laser_pose = rec.odom_pose = Pose2{nan, nan, nan};
    raw.push_back(std::move(rec));
  } else if (kw == "ODOM") {
    l.Need(8, "ODOM x y theta tv rv accel timestamp [host logger_timestamp]");
    OdomRecord rec;
    rec.line = l.number;
    rec.odometry.pose = {l.Num(1, "x"), l.Num(2, "y"), l.Num(3, "theta")};
    rec.odometry.twist.vx = l.Num(4, "tv");
    rec.odometry.twist.wz = l.Num(5, "rv");
    rec.accel = l.Num(6, "accel");
    rec.odometry.stamp_s = l.Stamp(7, "timestamp");
    l.Tail(8, &rec.logger_timestamp_s, &rec.host);
    log.odometry.push_back(std::move(rec));
  } else if (kw == "TRUEPOS") {
    l.Need(8, "TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta timestamp [host logger_timestamp]");
    TruePoseRecord rec;
    rec.line = l.number;
    rec.true_pose = {l.Num(1, "true_x"), l.Num(2, "true_y"), l.Num(3, "true_theta")};
    rec.odom_pose = {l.Num(4, "odom_x"), l.Num(5, "odom_y"), l.Num(6, "odom_theta")};
    rec.stamp_s = l.Stamp(7, "timestamp");
    l.Tail(8, &rec.logger_timestamp_s, &rec.host);
    log.true_poses.push_back(std::move(rec));
  } else if (kw == "NEFF") {
    ++log.neff_lines;
  } else {
    ++log.unknown_lines;
  }
}

// The scans' laser pose relative to their odometry (FLASER) or robot (ROBOTLASER1) pose.
struct ScanMount {
  std::size_t scans = 0;    // scans with finite poses
  Pose2 mean;               // of pose^-1 * laser pose
  double max_position_m = 0.0, max_heading_rad = 0.0;  // largest deviation from the first scan's
  bool Constant() const { return max_position_m <= 1e-3 && max_heading_rad <= 1e-3; }
};

ScanMount MeasureScanMount(const std::vector<LaserRecord>& lasers) {
  ScanMount m;
  Pose2 first;
  double sx = 0.0, sy = 0.0, sth = 0.0;
  for (const LaserRecord& r : lasers) {
    if (!IsFinite(r.laser_pose) || !IsFinite(r.odom_pose)) continue;
    const bool same = r.odom_pose.x == r.laser_pose.x && r.odom_pose.y == r.laser_pose.y &&
                      r.odom_pose.theta == r.laser_pose.theta;
    const Pose2 d = same ? Pose2{} : Between(r.odom_pose, r.laser_pose);  // equal triples: exactly no offset
    if (m.scans == 0) first = d;
    const double dth = WrapAngle(d.theta - first.theta);
    m.max_position_m = std::max(m.max_position_m, std::hypot(d.x - first.x, d.y - first.y));
    m.max_heading_rad = std::max(m.max_heading_rad, std::abs(dth));
    sx += d.x;
    sy += d.y;
    sth += dth;
    ++m.scans;
  }
  if (m.scans > 0) {
    const double k = static_cast<double>(m.scans);
    m.mean = {sx / k, sy / k, WrapAngle(first.theta + sth / k)};
  }
  return m;
}

std::string PoseText(const Pose2& p) {
  std::string s = "(";
  s += Approx(p.x);
  s += ", ";
  s += Approx(p.y);
  s += ", ";
  s += Approx(p.theta);
  return s + ")";
}

// The mount rule at the top of carmen_log.hpp. `which` names the scan lines ("FLASER laser pose vs
// odometry pose"); `find` gives a PARAM with its line.
void DeriveLaserInBase(CarmenLog& log, const std::string& name, const std::string& which,
                       const std::function<std::optional<ParamAt>(std::string_view)>& find) {
  const ScanMount m = MeasureScanMount(log.lasers);
  const std::string scans = std::to_string(m.scans) + (m.scans == 1 ? " scan" : " scans");
  const std::string spread = "varies by up to " + Approx(m.max_position_m, 3) + " m and " +
                             Approx(m.max_heading_rad, 3) + " rad over " + scans;
  static constexpr const char* kNames[3] = {"robot_frontlaser_offset", "robot_frontlaser_side_offset",
                                            "robot_frontlaser_angular_offset"};
  double v[3] = {0.0, 0.0, 0.0};
  std::string stated;
  for (int i = 0; i < 3; ++i) {
    const auto p = find(kNames[i]);
    if (!p) continue;
    const auto x = ParseDouble(p->value);
    if (!x || !std::isfinite(*x)) {
      throw CarmenError(name + ":" + std::to_string(p->line) + ": PARAM " + kNames[i] + " '" + p->value +
                        "': expected a number (" + (i < 2 ? "metres" : "radians") + ")");
    }
    v[i] = *x;
    stated += (stated.empty() ? "PARAM " : ", ") + std::string(kNames[i]) + " " + p->value;
  }
  if (!stated.empty()) {
    const Pose2 param{v[0], v[1], v[2]};
    log.laser_in_base = param;
    log.laser_in_base_source = stated;
    if (m.scans == 0) return;
    if (!m.Constant()) {
      log.laser_in_base_source += "; the " + which + " " + spread;
    } else if (std::hypot(m.mean.x - param.x, m.mean.y - param.y) <= 1e-3 &&
               std::abs(WrapAngle(m.mean.theta - param.theta)) <= 1e-3) {
      log.laser_in_base_source += "; the " + which + " agrees (" + scans + ")";
    } else {
      log.laser_in_base = m.mean;  // the poses the scans were placed with win (carmen_log.hpp)
      log.laser_in_base_source = which + " " + PoseText(m.mean) + " (constant over " + scans + "), used over " +
                                 stated + ", which differs";
    }
    return;
  }
  if (m.scans == 0) {
    log.laser_in_base_source = "not stated: no PARAM robot_frontlaser_offset and no scan with a laser pose";
  } else if (m.Constant()) {
    log.laser_in_base = m.mean;
    log.laser_in_base_source = which + " (constant over " + scans + ")";
  } else {
    log.laser_in_base_source = "not stated: no PARAM robot_frontlaser_offset, and the " + which + " " + spread;
  }
}

}  // namespace

std::optional<std::string> CarmenLog::Param(std::string_view name) const {
  for (auto it = params.rbegin(); it != params.rend(); ++it) {
    if (it->first == name) return it->second;
  }
  return std::nullopt;
}

std::pair<double, double> FlaserBeamGeometry(std::size_t n, std::optional<double> fov_rad) {
  const double fov = fov_rad ? *fov_rad : ((n == 541 || n == 1081) ? 270.0 * kDeg : 180.0 * kDeg);
  if (n == 0) return {-0.5 * fov, 0.0};
  const double inc = (n % 2 == 1) ? (n > 1 ? fov / static_cast<double>(n - 1) : 0.0) : fov / static_cast<double>(n);
  return {-0.5 * fov, inc};
}

CarmenLog ParseCarmenLog(std::string_view text, const std::string& name, const CarmenReadOptions& options) {
  CarmenLog log;
  // Pass 1: PARAM lines (they apply wherever they stand in the file).
  std::vector<std::pair<std::size_t, std::string_view>> lines;
  std::size_t number = 0, pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    lines.emplace_back(++number, text.substr(pos, end - pos));
    pos = end + 1;
  }
  std::vector<std::size_t> param_lines;  // line of each log.params entry
  for (const auto& [num, raw] : lines) {
    const auto tok = Tokens(raw);
    if (tok.empty() || tok[0] != "PARAM") continue;
    if (tok.size() < 3) {
      if (!options.skip_bad_lines) {
        throw CarmenError(name + ":" + std::to_string(num) + ": PARAM: expected 'PARAM name value [host timestamp]'");
      }
      continue;
    }
    log.params.emplace_back(std::string(tok[1]), std::string(tok[2]));
    param_lines.push_back(num);
  }
  const auto find = [&](std::string_view param) -> std::optional<ParamAt> {
    for (std::size_t i = log.params.size(); i-- > 0;) {
      if (log.params[i].first == param) return ParamAt{log.params[i].second, param_lines[i]};
    }
    return std::nullopt;
  };
  GeometryParams gp;
  gp.fov = find("laser_front_laser_fov");
  gp.resolution = find("laser_front_laser_resolution");
  gp.mwf_beams = NumParam(log, "mwf_laser_beams");
  gp.mwf_angle_min = NumParam(log, "mwf_laser_angle_min_rad");
  gp.mwf_increment = NumParam(log, "mwf_laser_angle_increment_rad");
  double default_max = 80.0;
  bool limit_given = true;
  if (options.max_range_m) {
    default_max = *options.max_range_m;
  } else if (auto m = NumParam(log, "robot_front_laser_max"); m && *m > 0) {
    default_max = *m;
  } else {
    limit_given = false;
  }
  // Pass 2: everything else.
  std::vector<LaserRecord> raw;  // RAWLASERk scans
  std::size_t flaser_lines = 0, robotlaser_lines = 0;
  for (const auto& [num, text_line] : lines) {
    Line l{name, num, Tokens(text_line)};
    if (l.tok.empty() || l.tok[0][0] == '#') {
      ++log.comment_lines;
      continue;
    }
    if (l.tok[0] == "PARAM") {
      if (l.tok.size() < 3) {
        ++log.bad_lines;
        if (log.first_bad_line.empty()) log.first_bad_line = name + ":" + std::to_string(num) + ": short PARAM";
      }
      continue;
    }
    try {
      ParseLine(l, log, raw, options, gp, default_max);
      flaser_lines += l.tok[0] == "FLASER";
      robotlaser_lines += l.tok[0] == "ROBOTLASER1";
    } catch (const CarmenError& e) {
      if (!options.skip_bad_lines) throw;
      ++log.bad_lines;
      if (log.first_bad_line.empty()) log.first_bad_line = e.what();
    }
  }
  UseRawLasers(log, std::move(raw));
  if (!limit_given) DetectSaturation(log, default_max);
  const std::string which = robotlaser_lines == 0 ? "FLASER laser pose vs odometry pose"
                            : flaser_lines == 0   ? "ROBOTLASER1 laser pose vs robot pose"
                                                  : "FLASER / ROBOTLASER1 laser pose vs odometry / robot pose";
  DeriveLaserInBase(log, name, which, find);
  if (log.fov_note.empty() && !log.lasers.empty()) {
    log.fov_note = flaser_lines + robotlaser_lines > 0 ? "ROBOTLASER1 lines state their start angle, fov and resolution (radians)"
                                                       : "RAWLASER lines state their start angle, fov and resolution (radians)";
  }
  return log;
}

CarmenLog ReadCarmenLog(const std::string& path, const CarmenReadOptions& options) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) throw CarmenError(path + ": cannot open CARMEN log");
  std::string text;
  char buf[1 << 16];
  while (true) {
    const int n = gzread(f, buf, sizeof(buf));
    if (n < 0) {
      int err = 0;
      const std::string msg = gzerror(f, &err);
      gzclose(f);
      throw CarmenError(path + ": corrupt or unreadable log after " + std::to_string(text.size()) +
                        " bytes of text: " + msg);
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  int err = 0;
  const std::string msg = gzerror(f, &err);
  gzclose(f);
  if (err != Z_OK && err != Z_STREAM_END) {
    throw CarmenError(path + ": corrupt or truncated gzip data after " + std::to_string(text.size()) +
                      " bytes of text: " + msg);
  }
  return ParseCarmenLog(text, path, options);
}

}  // namespace mwf::carmen
