#include "engine/hull/sections.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

using Point = Eigen::Vector2d;  // (y, z)
using Segment = std::pair<Point, Point>;
using Chain = std::vector<Point>;

bool lex_less(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
}

// Point where edge (a, b) meets the plane x = xs, interpolated from the
// lexicographically smaller end so that neighbouring triangles agree bitwise.
Point edge_cut(Eigen::Vector3d a, Eigen::Vector3d b, double xs) {
  if (lex_less(b, a)) std::swap(a, b);
  const double t = (xs - a.x()) / (b.x() - a.x());
  return {a.y() + t * (b.y() - a.y()), a.z() + t * (b.z() - a.z())};
}

// Clips a segment to y ≥ 0 and z ≤ 0 (Liang–Barsky); false when nothing is left.
bool clip_to_quadrant(Point& p, Point& q) {
  double t0 = 0, t1 = 1;
  const Point d = q - p;
  // Constraints written as f(t) = f0 + t·df ≥ 0.
  const double f0[2] = {p[0], -p[1]}, df[2] = {d[0], -d[1]};
  for (int k = 0; k < 2; ++k) {
    if (df[k] == 0) {
      if (f0[k] < 0) return false;
      continue;
    }
    const double t = -f0[k] / df[k];
    if (df[k] > 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  if (t0 >= t1) return false;
  // Unclipped ends keep their exact bits (chains are joined by exact match).
  const Point a = t0 > 0 ? Point(p + t0 * d) : p, b = t1 < 1 ? Point(p + t1 * d) : q;
  p = a, q = b;
  for (Point* r : {&p, &q}) (*r)[0] = std::max((*r)[0], 0.0), (*r)[1] = std::min((*r)[1], 0.0);  // rounding
  return true;
}

void cut_triangle(const Eigen::Vector3d* v, double xs, std::vector<Segment>& out) {
  Point pts[2];
  int n = 0;
  for (int k = 0; k < 3 && n < 2; ++k) {
    const Eigen::Vector3d& a = v[k];
    const Eigen::Vector3d& b = v[(k + 1) % 3];
    // x = xs counts as the positive side: a consistent rule closes the cut.
    if ((a.x() >= xs) != (b.x() >= xs)) pts[n++] = edge_cut(a, b, xs);
  }
  if (n != 2) return;
  if (clip_to_quadrant(pts[0], pts[1]) && pts[0] != pts[1]) out.emplace_back(pts[0], pts[1]);
}

struct PointLess {
  bool operator()(const Point& a, const Point& b) const { return std::tie(a[0], a[1]) < std::tie(b[0], b[1]); }
};

// Joins segments sharing end points (exact match) into chains.
std::vector<Chain> join_segments(const std::vector<Segment>& segs) {
  std::multimap<Point, std::size_t, PointLess> at;
  for (std::size_t i = 0; i < segs.size(); ++i) at.emplace(segs[i].first, i), at.emplace(segs[i].second, i);
  std::vector<bool> used(segs.size(), false);
  auto next_from = [&](const Point& p) -> std::ptrdiff_t {
    auto [lo, hi] = at.equal_range(p);
    for (auto it = lo; it != hi; ++it) {
      if (!used[it->second]) return static_cast<std::ptrdiff_t>(it->second);
    }
    return -1;
  };
  std::vector<Chain> chains;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    Chain c = {segs[i].first, segs[i].second};
    for (int dir = 0; dir < 2; ++dir) {  // grow forward, then backward
      for (std::ptrdiff_t j; (j = next_from(c.back())) >= 0;) {
        used[j] = true;
        c.push_back(segs[j].first == c.back() ? segs[j].second : segs[j].first);
      }
      std::reverse(c.begin(), c.end());
    }
    chains.push_back(std::move(c));
  }
  return chains;
}

// Orders the chains into one polyline starting nearest the keel on the
// centre plane, bridging gaps greedily; returns the largest gap.
double merge_chains(std::vector<Chain> chains, Chain& out) {
  auto start_score = [](const Point& p) { return p[0] + 1e-3 * p[1]; };
  std::size_t first = 0;
  bool rev = false;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < chains.size(); ++i) {
    for (bool r : {false, true}) {
      const Point& p = r ? chains[i].back() : chains[i].front();
      if (start_score(p) < best) best = start_score(p), first = i, rev = r;
    }
  }
  out = chains[first];
  if (rev) std::reverse(out.begin(), out.end());
  chains.erase(chains.begin() + static_cast<std::ptrdiff_t>(first));
  double max_gap = 0;
  while (!chains.empty()) {
    std::size_t pick = 0;
    bool pick_rev = false;
    double gap = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < chains.size(); ++i) {
      const double df = (chains[i].front() - out.back()).norm(), db = (chains[i].back() - out.back()).norm();
      if (df < gap) gap = df, pick = i, pick_rev = false;
      if (db < gap) gap = db, pick = i, pick_rev = true;
    }
    Chain c = chains[pick];
    if (pick_rev) std::reverse(c.begin(), c.end());
    max_gap = std::max(max_gap, gap);
    out.insert(out.end(), gap == 0 ? c.begin() + 1 : c.begin(), c.end());
    chains.erase(chains.begin() + static_cast<std::ptrdiff_t>(pick));
  }
  return max_gap;
}

void submerged_extent(const TriangleMesh& mesh, double& x_min, double& x_max) {
  x_min = std::numeric_limits<double>::infinity();
  x_max = -x_min;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = mesh.vertices[3 * t + k];
      const Eigen::Vector3d& b = mesh.vertices[3 * t + (k + 1) % 3];
      double x = 0;
      if (a.z() < 0)
        x = a.x();
      else if (b.z() < 0)
        x = a.x() + (b.x() - a.x()) * (a.z() / (a.z() - b.z()));
      else
        continue;
      x_min = std::min(x_min, x);
      x_max = std::max(x_max, x);
    }
  }
}

}  // namespace

void compute_section_properties(HullSection& s) {
  s.beam_m = s.draught_m = s.area_m2 = s.sigma = 0;
  s.pierces_waterline = false;
  if (s.contour.empty()) return;
  double twice_area = 0;
  const std::size_t n = s.contour.size();
  for (std::size_t i = 0; i <= n; ++i) {  // closed through (0, 0)
    const Point a = i == 0 ? Point(0, 0) : s.contour[i - 1];
    const Point b = i == n ? Point(0, 0) : s.contour[i];
    twice_area += a[0] * b[1] - b[0] * a[1];
    s.draught_m = std::max(s.draught_m, i < n ? -s.contour[i][1] : 0.0);
  }
  s.area_m2 = std::abs(twice_area);  // two halves: 2 · |twice_area| / 2
  const Point& end = s.contour.back();
  const double tol = 1e-9 + 1e-6 * s.draught_m;
  s.pierces_waterline = std::abs(end[1]) <= tol && end[0] > tol;
  if (s.pierces_waterline) s.beam_m = 2 * end[0];
  if (s.beam_m > 0 && s.draught_m > 0) s.sigma = s.area_m2 / (s.beam_m * s.draught_m);
}

StationLayout cosine_stations(double x_min_m, double x_max_m, int n) {
  StationLayout layout;
  const double half = 0.5 * (x_max_m - x_min_m);
  for (int i = 0; i < n; ++i) {
    const double lo = x_min_m + half * (1 - std::cos(kPi * i / n));
    const double hi = x_min_m + half * (1 - std::cos(kPi * (i + 1) / n));
    layout.x_m.push_back(x_min_m + half * (1 - std::cos(kPi * (i + 0.5) / n)));
    layout.width_m.push_back(hi - lo);
  }
  return layout;
}

Result<HullSections> cut_sections(const TriangleMesh& mesh, const SectionOptions& options) {
  if (options.stations < 2 || options.stations > 10000) {
    return Status::invalid_argument("stations = " + std::to_string(options.stations) + ": must be in [2, 10000]");
  }
  double x_min = options.x_min_m, x_max = options.x_max_m;
  if (options.use_submerged_extent) submerged_extent(mesh, x_min, x_max);
  if (!(x_max > x_min)) {
    return Status::failed_precondition("no submerged length to cut (x from " + std::to_string(x_min) + " to " +
                                       std::to_string(x_max) + " m)");
  }
  const StationLayout layout = cosine_stations(x_min, x_max, options.stations);
  std::vector<std::vector<Segment>> segs(layout.x_m.size());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3d* v = &mesh.vertices[3 * t];
    const double lo = std::min({v[0].x(), v[1].x(), v[2].x()}), hi = std::max({v[0].x(), v[1].x(), v[2].x()});
    auto it = std::lower_bound(layout.x_m.begin(), layout.x_m.end(), lo);
    for (; it != layout.x_m.end() && *it <= hi; ++it) cut_triangle(v, *it, segs[it - layout.x_m.begin()]);
  }
  HullSections out;
  out.description = "sections cut from a triangle mesh at " + std::to_string(options.stations) + " cosine stations";
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (segs[i].empty()) continue;
    HullSection s;
    s.x_m = layout.x_m[i];
    s.width_m = layout.width_m[i];
    s.max_gap_m = merge_chains(join_segments(segs[i]), s.contour);
    compute_section_properties(s);
    out.sections.push_back(std::move(s));
  }
  return out;
}

}  // namespace seaprop
