#include "engine/hull/offsets_table.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "engine/common/pchip.h"

namespace seaprop {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

Status check_axis(const std::vector<double>& axis, const std::string& name) {
  if (axis.size() < 2) {
    return Status::invalid_argument(name + ": " + std::to_string(axis.size()) + " values, must have at least 2");
  }
  for (std::size_t i = 0; i < axis.size(); ++i) {
    const std::string at = name + "[" + std::to_string(i) + "] = " + number(axis[i]);
    if (!std::isfinite(axis[i])) return Status::invalid_argument(at + ": must be a finite number");
    if (i > 0 && !(axis[i] > axis[i - 1])) {
      return Status::invalid_argument(at + ": must be strictly increasing (previous value " + number(axis[i - 1]) +
                                      ")");
    }
  }
  return Status::ok();
}

// The grid axis: every given value, each interval divided into `parts`.
std::vector<double> refined_axis(const std::vector<double>& axis, int min_points) {
  const std::size_t intervals = axis.size() - 1;
  const std::size_t wanted = min_points > 1 ? static_cast<std::size_t>(min_points - 1) : 1;
  const std::size_t parts = std::max<std::size_t>(1, (wanted + intervals - 1) / intervals);
  std::vector<double> out;
  out.reserve(intervals * parts + 1);
  for (std::size_t i = 0; i < intervals; ++i) {
    for (std::size_t k = 0; k < parts; ++k) {
      out.push_back(axis[i] + (axis[i + 1] - axis[i]) * static_cast<double>(k) / static_cast<double>(parts));
    }
  }
  out.push_back(axis.back());
  return out;
}

// Half-breadths on the grid xs × zs ([ii · zs.size() + jj]): PCHIP along
// each given waterline over the stations, then along each grid station over
// the given waterlines. With two points PCHIP is linear.
std::vector<double> faired_half_breadths(const OffsetsTable& t, const std::vector<double>& xs,
                                         const std::vector<double>& zs) {
  const std::size_t nw = t.waterline_count();
  std::vector<std::vector<double>> at_grid_station(xs.size(), std::vector<double>(nw));
  for (std::size_t j = 0; j < nw; ++j) {
    std::vector<double> along_waterline(t.station_count());
    for (std::size_t i = 0; i < t.station_count(); ++i) along_waterline[i] = t.half_breadth(i, j);
    const Pchip waterline(t.station_x_m, std::move(along_waterline));
    for (std::size_t ii = 0; ii < xs.size(); ++ii) at_grid_station[ii][j] = waterline(xs[ii]);
  }
  std::vector<double> y(xs.size() * zs.size());
  for (std::size_t ii = 0; ii < xs.size(); ++ii) {
    const Pchip station(t.waterline_z_m, std::move(at_grid_station[ii]));
    for (std::size_t jj = 0; jj < zs.size(); ++jj) {
      const double v = station(zs[jj]);
      y[ii * zs.size() + jj] = v > 0 ? v : 0.0;  // +0.0 exactly: the centre-plane test compares with 0
    }
  }
  return y;
}

bool on_centre_plane(const Eigen::Vector3d& p) { return p.y() == 0.0; }

// A triangle that is kept in the half hull: not degenerate, and not lying
// wholly on the centre plane (there it would cancel against its mirror).
bool kept(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  if (a == b || b == c || c == a) return false;
  return !(on_centre_plane(a) && on_centre_plane(b) && on_centre_plane(c));
}

// The port half of the hull, built quad by quad.
class HalfHullBuilder {
 public:
  // Quad a-b-c-d counter-clockwise seen from outside. Of the two diagonals
  // the one is taken whose kept triangles touch the centre plane along
  // fewer quad sides (a side there is shared with the neighbouring quad and
  // the mirror image, so fewer touches keep the surface manifold where the
  // offsets run to zero); on a tie, a-c.
  void quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
    const std::array<Eigen::Vector3d, 4> q{a, b, c, d};
    const int diagonal = centre_plane_touches(q, 1) < centre_plane_touches(q, 0) ? 1 : 0;
    for (const auto& t : split(diagonal)) {
      if (kept(q[t[0]], q[t[1]], q[t[2]])) mesh_.vertices.insert(mesh_.vertices.end(), {q[t[0]], q[t[1]], q[t[2]]});
    }
  }
  TriangleMesh& mesh() { return mesh_; }

 private:
  using Split = std::array<std::array<int, 3>, 2>;
  static Split split(int diagonal) {
    return diagonal == 0 ? Split{{{0, 1, 2}, {0, 2, 3}}} : Split{{{0, 1, 3}, {1, 2, 3}}};
  }

  static int centre_plane_touches(const std::array<Eigen::Vector3d, 4>& q, int diagonal) {
    int touches = 0, kept_triangles = 0;
    for (const auto& t : split(diagonal)) {
      if (!kept(q[t[0]], q[t[1]], q[t[2]])) continue;
      ++kept_triangles;
      for (int k = 0; k < 3; ++k) {
        const int u = t[k], v = t[(k + 1) % 3];
        const bool side = (u - v + 4) % 4 == 1 || (v - u + 4) % 4 == 1;
        if (side && on_centre_plane(q[u]) && on_centre_plane(q[v])) ++touches;
      }
    }
    const int d0 = diagonal == 0 ? 0 : 1, d1 = d0 + 2;
    if (kept_triangles == 2 && on_centre_plane(q[d0]) && on_centre_plane(q[d1])) touches += 2;  // two lobes
    return touches;
  }

  TriangleMesh mesh_;
};

// Sides, bottom, deck, stern and bow of the port half on the grid.
TriangleMesh port_half(const std::vector<double>& xs, const std::vector<double>& zs, const std::vector<double>& y) {
  const std::size_t ns = xs.size(), nw = zs.size(), last_s = ns - 1, last_w = nw - 1;
  auto hull = [&](std::size_t i, std::size_t j) { return Eigen::Vector3d(xs[i], y[i * nw + j], zs[j]); };
  auto centre = [&](std::size_t i, std::size_t j) { return Eigen::Vector3d(xs[i], 0.0, zs[j]); };
  HalfHullBuilder b;
  for (std::size_t i = 0; i < last_s; ++i) {
    for (std::size_t j = 0; j < last_w; ++j) b.quad(hull(i, j), hull(i, j + 1), hull(i + 1, j + 1), hull(i + 1, j));
    b.quad(centre(i, 0), hull(i, 0), hull(i + 1, 0), centre(i + 1, 0));                      // bottom, −z
    b.quad(centre(i, last_w), centre(i + 1, last_w), hull(i + 1, last_w), hull(i, last_w));  // deck, +z
  }
  for (std::size_t j = 0; j < last_w; ++j) {
    b.quad(centre(0, j), centre(0, j + 1), hull(0, j + 1), hull(0, j));                      // stern, −x
    b.quad(centre(last_s, j), hull(last_s, j), hull(last_s, j + 1), centre(last_s, j + 1));  // bow, +x
  }
  return std::move(b.mesh());
}

}  // namespace

Status validate_offsets_table(const OffsetsTable& t) {
  RETURN_IF_ERROR(check_axis(t.station_x_m, "station_x_m"));
  RETURN_IF_ERROR(check_axis(t.waterline_z_m, "waterline_z_m"));
  const std::size_t cells = t.station_count() * t.waterline_count();
  if (t.half_breadth_m.size() != cells) {
    return Status::invalid_argument("half_breadth_m: " + std::to_string(t.half_breadth_m.size()) +
                                    " values, must have stations × waterlines = " + std::to_string(cells));
  }
  bool any_positive = false;
  for (std::size_t k = 0; k < cells; ++k) {
    const double v = t.half_breadth_m[k];
    if (!std::isfinite(v) || v < 0) {
      return Status::invalid_argument("half_breadth_m[" + std::to_string(k) + "] (station " +
                                      std::to_string(k / t.waterline_count()) + ", waterline " +
                                      std::to_string(k % t.waterline_count()) + ") = " + number(v) +
                                      (std::isfinite(v) ? ": must be >= 0" : ": must be a finite number"));
    }
    any_positive = any_positive || v > 0;
  }
  if (!any_positive) return Status::invalid_argument("half_breadth_m: all zero, at least one must be > 0");
  return Status::ok();
}

Result<OffsetsHullMesh> mesh_offsets_table(const OffsetsTable& table, const OffsetsMeshOptions& options) {
  RETURN_IF_ERROR(validate_offsets_table(table));
  const std::vector<double> xs = refined_axis(table.station_x_m, options.min_mesh_stations);
  const std::vector<double> zs = refined_axis(table.waterline_z_m, options.min_mesh_waterlines);
  OffsetsHullMesh out;
  out.mesh = with_mirrored_half(port_half(xs, zs, faired_half_breadths(table, xs, zs)));
  for (Eigen::Vector3d& p : out.mesh.vertices) {
    if (p.y() == 0.0) p.y() = 0.0;  // the mirror made −0.0; one centre plane for exact comparisons
  }
  out.mesh_stations = xs.size();
  out.mesh_waterlines = zs.size();
  out.topology = analyse_topology(out.mesh, 1e-9 * out.mesh.bounds().size().maxCoeff());
  const bool faired = xs.size() > table.station_count() || zs.size() > table.waterline_count();
  out.description = "offsets table " + std::to_string(table.station_count()) + " stations × " +
                    std::to_string(table.waterline_count()) + " waterlines, " +
                    (faired ? "faired (PCHIP) to " + std::to_string(xs.size()) + " × " + std::to_string(zs.size())
                            : std::string("linear between the offsets")) +
                    ", " + std::to_string(out.mesh.triangle_count()) + " triangles, " + out.topology.summary();
  return out;
}

}  // namespace seaprop
