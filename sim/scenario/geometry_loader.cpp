#include "sim/scenario/geometry_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "sim/scenario/geometry_query.hpp"
#include "sim/scenario/yaml_points.hpp"

namespace mwf::world {
namespace {
using config::ConfigError;
using config::MapReader;

// Where each generated item came from, for consistency messages.
struct Origin {
  YAML::Node node;
  std::string key;
};

std::string Pt(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "[" << p.x() << ", " << p.y() << "]";
  return s.str();
}

YAML::Node List(MapReader& r, const std::string& key) {
  YAML::Node n = r.Node(key, false);
  if (n.IsDefined() && !n.IsNull() && !n.IsSequence()) r.Expect(false, key, "a list");
  return n.IsDefined() && !n.IsNull() ? n : YAML::Node(YAML::NodeType::Sequence);
}

std::string Index(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }

// Rejects repeated consecutive points (zero-length segments) in pts[0..n).
void NoRepeats(const MapReader& r, const std::vector<Eigen::Vector2d>& pts, std::size_t n, const std::string& key) {
  for (std::size_t i = 1; i < n; ++i)
    if ((pts[i] - pts[i - 1]).norm() < 1e-9)
      r.Fail(key, "points " + std::to_string(i - 1) + " and " + std::to_string(i) + " coincide at " + Pt(pts[i]) +
                      " (zero-length segment)");
}

// Reads a closed ring written with its first point repeated at the end; returns it without the
// repeat. `what` names the shape in messages.
std::vector<Eigen::Vector2d> ReadRing(MapReader& r, const std::string& key, const std::string& what) {
  std::vector<Eigen::Vector2d> pts = ReadPoints(r.Node(key), r.file(), r.KeyPath(key));
  const bool repeated = pts.size() >= 2 && (pts.back() - pts.front()).norm() < 1e-9;
  const std::size_t distinct = repeated ? pts.size() - 1 : pts.size();
  if (distinct < 3)
    r.Fail(key, what + " needs at least 3 distinct points (then the first repeated to close it), got " +
                    std::to_string(distinct));
  if (!repeated)
    r.Fail(key, "unclosed " + what + ": the last point " + Pt(pts.back()) + " must repeat the first point " +
                    Pt(pts.front()));
  NoRepeats(r, pts, pts.size() - 1, key);
  pts.pop_back();
  if (std::abs(SignedArea(pts)) < 1e-9) r.Fail(key, what + " has zero area (all points on one line)");
  // Simple polygon: no two non-adjacent edges touch.
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (SegmentSegmentDistance(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n]) < 1e-9)
        r.Fail(key, what + " crosses itself: edge " + std::to_string(i) + " meets edge " + std::to_string(j));
    }
  return pts;
}

double Positive(MapReader& r, const std::string& key, double def, bool required) {
  double v = def;
  if (required) v = r.Required<double>(key);
  else r.Optional(key, v);
  r.Expect(v > 0.0 && v <= kMaxCoordinateM, key, "a positive number up to 1e5 (metres)");
  return v;
}

// [w, d] or a single number for a square.
Eigen::Vector2d ReadSize(MapReader& r, const std::string& key, const Eigen::Vector2d& def, bool required) {
  const YAML::Node n = r.Node(key, required);
  Eigen::Vector2d s = def;
  if (n.IsDefined() && !n.IsNull()) {
    if (n.IsScalar()) {
      s.setConstant(config::ConvertNode<double>(n, r.file(), r.KeyPath(key)));
    } else {
      r.Expect(n.IsSequence() && n.size() == 2, key, "sizes [length, width] in metres or one number for a square");
      s = {config::ConvertNode<double>(n[0], r.file(), r.KeyPath(key) + "[0]"),
           config::ConvertNode<double>(n[1], r.file(), r.KeyPath(key) + "[1]")};  // sizes, not a point
    }
  }
  r.Expect(s.x() > 0.0 && s.y() > 0.0 && s.x() <= kMaxCoordinateM && s.y() <= kMaxCoordinateM, key,
           "positive sizes [length, width] up to 1e5 m");
  return s;
}

void ReadWalls(MapReader& root, Geometry& g) {
  const YAML::Node list = List(root, "walls");
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader r(list[i], root.file(), Index("walls", i));
    Wall w;
    w.name = Index("walls", i);
    r.Optional("name", w.name);
    r.Optional("closed", w.closed);
    if (w.closed) {
      w.points = ReadRing(r, "points", "closed wall");
    } else {
      w.points = ReadPoints(r.Node("points"), r.file(), r.KeyPath("points"));
      if (w.points.size() < 2) r.Fail("points", "an open wall needs at least 2 points, got 1");
      NoRepeats(r, w.points, w.points.size(), "points");
      if ((w.points.back() - w.points.front()).norm() < 1e-9)
        r.Fail("points", "an open wall ends where it starts; write 'closed: true' for a ring");
    }
    r.Finish();
    g.walls.push_back(std::move(w));
  }
}

void ReadSolids(MapReader& root, Geometry& g, std::vector<Origin>& origins) {
  const YAML::Node list = List(root, "solids");
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader r(list[i], root.file(), Index("solids", i));
    Solid s;
    s.name = Index("solids", i);
    r.Optional("name", s.name);
    const bool poly = r.Has("polygon"), box = r.Has("box");
    if (poly == box) r.Fail(poly ? "box" : "polygon", "a solid needs exactly one of 'polygon' or 'box'");
    if (poly) {
      s.points = ReadRing(r, "polygon", "polygon");
      if (SignedArea(s.points) < 0.0) std::reverse(s.points.begin(), s.points.end());
    } else {
      MapReader b = r.Child("box");
      const Eigen::Vector2d c = ReadPoint(b.Node("center"), b.file(), b.KeyPath("center"));
      const Eigen::Vector2d size = ReadSize(b, "size_m", {0, 0}, true);
      double heading = 0.0;
      b.Optional("heading_rad", heading);
      b.Finish();
      s.points = FootprintCorners({c.x(), c.y(), heading}, size.x(), size.y());
    }
    r.Finish();
    origins.push_back({list[i], Index("solids", i)});
    g.solids.push_back(std::move(s));
  }
}

void AddPost(Geometry& g, std::vector<Origin>& origins, const YAML::Node& node, const std::string& key,
             std::string name, const Eigen::Vector2d& c, double r) {
  g.posts.push_back({std::move(name), c, r});
  origins.push_back({node, key});
}

void ReadPosts(MapReader& root, Geometry& g, std::vector<Origin>& origins) {
  const YAML::Node list = List(root, "posts");
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader r(list[i], root.file(), Index("posts", i));
    std::string name = Index("posts", i);
    r.Optional("name", name);
    const Eigen::Vector2d c = ReadPoint(r.Node("center"), r.file(), r.KeyPath("center"));
    const double radius = Positive(r, "radius_m", 0.015, false);
    r.Finish();
    AddPost(g, origins, list[i], Index("posts", i), name, c, radius);
  }
}

// A chair: four legs at the corners of its seat. A table: legs_per_side legs along each long side.
void ReadFurniture(MapReader& root, Geometry& g, std::vector<Origin>& origins, bool chairs) {
  const std::string key = chairs ? "chairs" : "tables";
  const YAML::Node list = List(root, key);
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader r(list[i], root.file(), Index(key, i));
    std::string name = Index(key, i);
    r.Optional("name", name);
    const Eigen::Vector2d c = ReadPoint(r.Node("center"), r.file(), r.KeyPath("center"));
    double heading = 0.0;
    r.Optional("heading_rad", heading);
    const Eigen::Vector2d size = ReadSize(r, "size_m", {0.45, 0.45}, !chairs);
    const double leg_r = Positive(r, "leg_radius_m", chairs ? 0.013 : 0.025, false);
    double inset = leg_r + (chairs ? 0.005 : 0.03);
    r.Optional("leg_inset_m", inset);
    int per_side = 2;
    if (!chairs) r.Optional("legs_per_side", per_side);
    r.Expect(inset >= leg_r, "leg_inset_m", "an inset of at least leg_radius_m (legs inside the footprint)");
    r.Expect(2.0 * inset < std::min(size.x(), size.y()), chairs ? "size_m" : "size_m",
             "a size larger than twice the leg inset (" + std::to_string(inset) + " m)");
    r.Expect(per_side >= 2 && per_side <= 10, "legs_per_side", "a whole number from 2 to 10");
    r.Finish();
    const Pose2 pose{c.x(), c.y(), heading};
    const double hx = size.x() / 2.0 - inset, hy = size.y() / 2.0 - inset;
    int leg = 0;
    for (int side = -1; side <= 1; side += 2)
      for (int k = 0; k < per_side; ++k) {
        const double x = -hx + 2.0 * hx * k / (per_side - 1);
        AddPost(g, origins, list[i], Index(key, i), name + "/leg" + std::to_string(leg++),
                pose.Transform({x, side * hy}), leg_r);
      }
  }
}

[[noreturn]] void Inconsistent(const std::string& file, const Origin& o, const std::string& msg) {
  throw ConfigError(config::Where(file, o.node, o.key) + ": " + msg);
}

void CheckConsistency(const Geometry& g, const std::vector<Origin>& solid_origin,
                      const std::vector<Origin>& post_origin) {
  std::map<std::string, std::string> names;
  const auto unique = [&](const std::string& name, const Origin& o) {
    auto [it, fresh] = names.emplace(name, o.key);
    if (!fresh) Inconsistent(g.file, o, "name '" + name + "' is already used by " + it->second);
  };
  for (std::size_t i = 0; i < g.solids.size(); ++i) unique(g.solids[i].name, solid_origin[i]);
  for (std::size_t i = 0; i < g.posts.size(); ++i) {
    const Post& p = g.posts[i];
    unique(p.name, post_origin[i]);
    if (!InsideWorld(g, p.center)) Inconsistent(g.file, post_origin[i], p.name + " at " + Pt(p.center) + " lies outside the world's outer wall");
    for (std::size_t j = 0; j < i; ++j)
      if ((p.center - g.posts[j].center).norm() < p.radius_m + g.posts[j].radius_m)
        Inconsistent(g.file, post_origin[i], p.name + " overlaps " + g.posts[j].name);
    Geometry statics;
    statics.walls = g.walls;
    statics.solids = g.solids;
    const Obstacle o = NearestObstacle(statics, p.center);
    if (o.distance_m < p.radius_m)
      Inconsistent(g.file, post_origin[i], p.name + " at " + Pt(p.center) + " overlaps " + o.kind + " '" + o.name + "'");
  }
  for (std::size_t i = 0; i < g.solids.size(); ++i) {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto& q : g.solids[i].points) c += q / static_cast<double>(g.solids[i].points.size());
    if (!InsideWorld(g, c)) Inconsistent(g.file, solid_origin[i], g.solids[i].name + " lies outside the world's outer wall");
  }
}

}  // namespace

Geometry ParseGeometry(const config::Document& doc) {
  MapReader r(doc.root, doc.file);
  Geometry g;
  g.file = doc.file;
  g.name = std::filesystem::path(doc.file).stem().string();
  r.Optional("name", g.name);
  std::vector<Origin> solid_origin, post_origin;
  ReadWalls(r, g);
  ReadSolids(r, g, solid_origin);
  ReadPosts(r, g, post_origin);
  ReadFurniture(r, g, post_origin, true);
  ReadFurniture(r, g, post_origin, false);
  r.Finish();
  if (g.walls.empty() && g.solids.empty() && g.posts.empty())
    throw ConfigError(doc.file + ": a world needs at least one of 'walls', 'solids', 'posts', 'chairs', 'tables'");
  CheckConsistency(g, solid_origin, post_origin);
  return g;
}

Geometry LoadGeometry(const std::string& path) { return ParseGeometry(config::LoadFile(path)); }

}  // namespace mwf::world
