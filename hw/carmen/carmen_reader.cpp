// CARMEN log reader (line format as in CARMEN's logger documentation and the Radish logs; beam
// geometry rule in carmen_log.hpp).
#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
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

std::optional<double> NumParam(const CarmenLog& log, std::string_view name) {
  auto v = log.Param(name);
  if (!v) return std::nullopt;
  return ParseDouble(*v);
}

Geometry FlaserGeometry(const Line& l, std::size_t n, const CarmenLog& log, const CarmenReadOptions& opt) {
  if (opt.fov_rad) {
    auto [a, inc] = FlaserBeamGeometry(n, opt.fov_rad);
    return {a, inc};
  }
  const auto beams = NumParam(log, "mwf_laser_beams");
  const auto amin = NumParam(log, "mwf_laser_angle_min_rad");
  const auto ainc = NumParam(log, "mwf_laser_angle_increment_rad");
  if (beams && amin && ainc && *beams == static_cast<double>(n)) return {*amin, *ainc};
  std::optional<double> fov;
  if (auto f = NumParam(log, "laser_front_laser_fov")) {
    if (!(*f > 0.0 && *f <= 360.0))
      l.Fail("FLASER: PARAM laser_front_laser_fov: expected degrees in (0, 360], found " + std::to_string(*f));
    fov = *f * kDeg;
  }
  auto [a, inc] = FlaserBeamGeometry(n, fov);
  if (auto r = NumParam(log, "laser_front_laser_resolution"); r && *r > 0) {
    if (!(*r <= 360.0))
      l.Fail("FLASER: PARAM laser_front_laser_resolution: expected degrees in (0, 360], found " + std::to_string(*r));
    inc = *r * kDeg;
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
               double default_max) {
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
    const Geometry g = FlaserGeometry(l, n, log, opt);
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
  } else if (kw == "NEFF") {
    ++log.neff_lines;
  } else {
    ++log.unknown_lines;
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
  }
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
      ParseLine(l, log, raw, options, default_max);
    } catch (const CarmenError& e) {
      if (!options.skip_bad_lines) throw;
      ++log.bad_lines;
      if (log.first_bad_line.empty()) log.first_bad_line = e.what();
    }
  }
  UseRawLasers(log, std::move(raw));
  if (!limit_given) DetectSaturation(log, default_max);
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
