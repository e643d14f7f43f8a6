#include "engine/propeller/hull_boundary_layer_wake.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

const char kField[] = "propeller.wake.hull_boundary_layer";

double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Distance from p to triangle abc: to its plane where p's foot falls inside
// (same side of all three edges about the normal), else to the nearest edge.
// Hull triangles along the axis become slivers once the axis is compressed
// (below), so a triangle without area is taken by its edges alone.
double triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c) {
  const Eigen::Vector3d normal = (b - a).cross(c - a);
  const double area2 = normal.squaredNorm();
  if (area2 > 1e-30 * std::pow((b - a).squaredNorm() + (c - a).squaredNorm(), 2)) {
    const bool inside = normal.dot((b - a).cross(p - a)) >= 0 && normal.dot((c - b).cross(p - b)) >= 0 &&
                        normal.dot((a - c).cross(p - c)) >= 0;
    if (inside) return std::abs((p - a).dot(normal)) / std::sqrt(area2);
  }
  return std::min({segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
}

struct WettedTriangle {
  Eigen::Vector3d a, b, c;          // (up, starboard, spreading rate × distance ahead) from the disk centre
  Eigen::Vector3d lo, hi;           // its bounding box
  double box_distance_to_centre_m;  // a point at radius r is at least this minus r from it
};

double box_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
}

// The part of polygon `corners` whose distance along `axis` from `centre`
// lies in [lo, hi] (Sutherland–Hodgman against the two planes).
std::vector<Eigen::Vector3d> clip_to_slab(std::vector<Eigen::Vector3d> corners, const Eigen::Vector3d& axis,
                                          const Eigen::Vector3d& centre, double lo, double hi) {
  for (int side = 0; side < 2 && !corners.empty(); ++side) {
    // Inside: axial >= lo for side 0, axial <= hi for side 1.
    auto inside = [&](const Eigen::Vector3d& q) {
      const double s = (q - centre).dot(axis);
      return side == 0 ? s - lo : hi - s;
    };
    std::vector<Eigen::Vector3d> kept;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Eigen::Vector3d& from = corners[i];
      const Eigen::Vector3d& to = corners[(i + 1) % corners.size()];
      const double f = inside(from), t = inside(to);
      if (f >= 0) kept.push_back(from);
      if ((f >= 0) != (t >= 0)) kept.push_back(from + (f / (f - t)) * (to - from));
    }
    corners = std::move(kept);
  }
  return corners;
}

// The wetted hull (triangles with a corner below the calm waterline z = 0)
// within `upstream_m` ahead of the disk, in coordinates (up, starboard,
// spreading_rate × s) with s the distance ahead of the disk plane, fanned
// into triangles; nearest the disk centre first, so that a point's search
// can stop at the first whose box is farther than the best distance plus the
// disk radius.
std::vector<WettedTriangle> upstream_hull_stretched(const TriangleMesh& hull, const PropellerGeometry& g,
                                                    double upstream_m, double spreading_rate) {
  std::vector<WettedTriangle> triangles;
  const Eigen::Vector3d& axis = g.axis_body;
  const Eigen::Vector3d& centre = g.centre_body_m;
  const Eigen::Vector3d starboard = g.starboard_body();
  for (std::size_t t = 0; t < hull.triangle_count(); ++t) {
    const Eigen::Vector3d& a = hull.vertices[3 * t];
    const Eigen::Vector3d& b = hull.vertices[3 * t + 1];
    const Eigen::Vector3d& c = hull.vertices[3 * t + 2];
    if (std::min({a.z(), b.z(), c.z()}) >= 0) continue;
    const double sa = (a - centre).dot(axis), sb = (b - centre).dot(axis), sc = (c - centre).dot(axis);
    if (std::max({sa, sb, sc}) < 0 || std::min({sa, sb, sc}) > upstream_m) continue;
    std::vector<Eigen::Vector3d> polygon = clip_to_slab({a, b, c}, axis, centre, 0.0, upstream_m);
    if (polygon.size() < 3) continue;
    std::vector<Eigen::Vector3d> stretched;
    for (const Eigen::Vector3d& q : polygon) {
      const Eigen::Vector3d r = q - centre;
      stretched.emplace_back(r.dot(g.up_body), r.dot(starboard), spreading_rate * r.dot(axis));
    }
    for (std::size_t k = 1; k + 1 < stretched.size(); ++k) {
      const Eigen::Vector3d& p0 = stretched[0];
      const Eigen::Vector3d& p1 = stretched[k];
      const Eigen::Vector3d& p2 = stretched[k + 1];
      const Eigen::Vector3d lo = p0.cwiseMin(p1).cwiseMin(p2), hi = p0.cwiseMax(p1).cwiseMax(p2);
      triangles.push_back({p0, p1, p2, lo, hi, box_distance(Eigen::Vector3d::Zero(), lo, hi)});
    }
  }
  std::sort(triangles.begin(), triangles.end(), [](const WettedTriangle& x, const WettedTriangle& y) {
    return x.box_distance_to_centre_m < y.box_distance_to_centre_m;
  });
  return triangles;
}

// |p − box| >= |c − box| − |p − c|: the search stops at the first triangle
// whose box is farther from the centre than the best distance plus |p|, and
// skips one whose own box is farther from p than the best.
double distance_to_hull(const Eigen::Vector3d& p, const std::vector<WettedTriangle>& triangles) {
  const double radius = p.norm();
  double best = std::numeric_limits<double>::infinity();
  for (const WettedTriangle& t : triangles) {
    if (t.box_distance_to_centre_m - radius >= best) break;
    if (box_distance(p, t.lo, t.hi) >= best) continue;
    best = std::min(best, triangle_distance(p, t.a, t.b, t.c));
  }
  return best;
}

double power_law_wake(double distance_m, double thickness_m, double exponent) {
  return 1.0 - std::pow(std::min(distance_m / thickness_m, 1.0), 1.0 / exponent);
}

}  // namespace

double flat_plate_boundary_layer_thickness_m(double length_m, double speed_mps, double kinematic_viscosity_m2ps) {
  const double reynolds = speed_mps * length_m / kinematic_viscosity_m2ps;
  return 0.37 * length_m * std::pow(reynolds, -0.2);
}

double flat_plate_boundary_layer_growth_rate(double length_m, double speed_mps, double kinematic_viscosity_m2ps) {
  // δ ∝ x^(4/5): dδ/dx = (4/5) δ/x.
  return 0.8 * flat_plate_boundary_layer_thickness_m(length_m, speed_mps, kinematic_viscosity_m2ps) / length_m;
}

Result<HullBoundaryLayerWake> hull_boundary_layer_wake(const TriangleMesh& hull_body_frame,
                                                       const PropellerGeometry& geometry,
                                                       const HullBoundaryLayerWakeOptions& options) {
  const double w_mean = options.mean_wake_fraction;
  if (!(w_mean > 0 && w_mean < 1)) {
    return Status::invalid_argument(std::string(kField) + ": needs a wake fraction in (0, 1) to set the layer's " +
                                    "thickness; hull.interaction.wake_fraction is " + std::to_string(w_mean));
  }
  if (options.radial_points < 2 || options.angular_points < 4) {
    return Status::invalid_argument(std::string(kField) + ": the grid needs >= 2 radii and >= 4 angles");
  }
  const double upstream_m = options.upstream_length_diameters * geometry.diameter_m;
  const std::vector<WettedTriangle> triangles =
      upstream_hull_stretched(hull_body_frame, geometry, upstream_m, options.spreading_rate);
  if (triangles.empty()) {
    return Status::failed_precondition(std::string(kField) + ": the hull surface has no triangle below the calm " +
                                       "waterline within " + std::to_string(upstream_m) + " m ahead of the disk " +
                                       "(motions.geometry, floated at the case's draughts; propeller.centre_x_m)");
  }
  const double radius = geometry.radius_m();
  const double hub = geometry.hub_diameter_ratio;
  const int nr = options.radial_points, nt = options.angular_points;

  std::vector<double> radius_ratio(nr), angle_deg(nt), distance(static_cast<std::size_t>(nr) * nt), weight(distance.size());
  for (int i = 0; i < nr; ++i) radius_ratio[i] = hub + (1.0 - hub) * i / (nr - 1);
  for (int j = 0; j < nt; ++j) angle_deg[j] = 360.0 * j / nt;
  for (int i = 0; i < nr; ++i) {
    // Trapezoidal weight in r of the area element r dr dθ.
    const double dr = (1.0 - hub) / (nr - 1) * ((i == 0 || i == nr - 1) ? 0.5 : 1.0);
    for (int j = 0; j < nt; ++j) {
      const double theta = angle_deg[j] * kPi / 180.0;
      // (up, starboard, 0): in the disk plane, in the hull's coordinates.
      const Eigen::Vector3d p = radius_ratio[i] * radius * Eigen::Vector3d(std::cos(theta), std::sin(theta), 0.0);
      const std::size_t k = static_cast<std::size_t>(i) * nt + j;
      distance[k] = distance_to_hull(p, triangles);
      weight[k] = radius_ratio[i] * dr;
    }
  }
  const double total_weight = std::accumulate(weight.begin(), weight.end(), 0.0);
  auto mean_wake = [&](double thickness) {
    double sum = 0;
    for (std::size_t k = 0; k < distance.size(); ++k) sum += weight[k] * power_law_wake(distance[k], thickness, options.profile_exponent);
    return sum / total_weight;
  };
  const auto [nearest, farthest] = std::minmax_element(distance.begin(), distance.end());
  // The mean rises monotonically from 0 (δ below every d) towards 1 (δ far
  // beyond every d): bisection in log δ over a bracket wider than both.
  double lo = std::log(std::max(*nearest, 1e-6 * radius));
  double hi = std::log(*farthest * 1e6);
  for (int iteration = 0; iteration < 100 && hi - lo > 1e-10; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (mean_wake(std::exp(mid)) < w_mean ? lo : hi) = mid;
  }
  HullBoundaryLayerWake out;
  out.thickness_m = std::exp(0.5 * (lo + hi));
  // Only grid points on the surface itself (d = 0, w = 1 for any δ) can
  // hold the mean above w_mean.
  if (std::abs(mean_wake(out.thickness_m) - w_mean) > 1e-6) {
    return Status::failed_precondition(std::string(kField) + ": no layer thickness gives the disk mean wake " +
                                       std::to_string(w_mean) + " (disk points lie on the hull surface)");
  }
  std::vector<double> values(distance.size()), point_r(distance.size()), point_theta(distance.size());
  for (std::size_t k = 0; k < distance.size(); ++k) {
    values[k] = power_law_wake(distance[k], out.thickness_m, options.profile_exponent);
    point_r[k] = radius_ratio[k / nt];
    point_theta[k] = angle_deg[k % nt] * kPi / 180.0;
  }
  ASSIGN_OR_RETURN(out.field, NominalWakeField::table(radius_ratio, angle_deg, std::move(values)));
  // Level 1 on its own grid (the mean is w_mean there already); a propeller
  // model rescales it over its own sample points.
  out.field.scale_to_mean(w_mean, point_r, point_theta, weight);
  out.nearest_hull_distance_m = *nearest;
  out.farthest_hull_distance_m = *farthest;
  out.wetted_triangles = triangles.size();
  return out;
}

}  // namespace seaprop
