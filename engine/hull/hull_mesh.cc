#include "engine/hull/hull_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>

namespace seaprop {
namespace {

struct GridKey {
  std::int64_t x, y, z;
  bool operator==(const GridKey&) const = default;
};
struct GridKeyHash {
  std::size_t operator()(const GridKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

// Welds corners onto a grid of cell size `tol`: index per corner.
std::vector<std::uint32_t> weld(const TriangleMesh& mesh, double tol, std::size_t& unique) {
  std::unordered_map<GridKey, std::uint32_t, GridKeyHash> ids;
  ids.reserve(mesh.vertices.size());
  std::vector<std::uint32_t> index(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    const GridKey key{std::llround(p.x() / tol), std::llround(p.y() / tol), std::llround(p.z() / tol)};
    index[i] = ids.try_emplace(key, static_cast<std::uint32_t>(ids.size())).first->second;
  }
  unique = ids.size();
  return index;
}

struct EdgeUse {
  int count = 0;
  int forward = 0;  // traversals from the lower to the higher vertex id
  std::uint32_t a = 0, b = 0;
  std::size_t corner_a = 0, corner_b = 0;
};

}  // namespace

TriangleMesh scaled(TriangleMesh mesh, double factor) {
  for (Eigen::Vector3d& p : mesh.vertices) p *= factor;
  return mesh;
}

TriangleMesh translated(TriangleMesh mesh, const Eigen::Vector3d& offset_m) {
  for (Eigen::Vector3d& p : mesh.vertices) p += offset_m;
  return mesh;
}

TriangleMesh flipped(const TriangleMesh& mesh) {
  TriangleMesh out = mesh;
  for (std::size_t t = 0; t < out.triangle_count(); ++t) std::swap(out.vertices[3 * t + 1], out.vertices[3 * t + 2]);
  return out;
}

TriangleMesh with_mirrored_half(const TriangleMesh& mesh) {
  TriangleMesh out = mesh;
  out.vertices.reserve(2 * mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    // Reflection reverses orientation; swapping two corners restores it.
    for (int k : {0, 2, 1}) {
      Eigen::Vector3d p = mesh.vertices[3 * t + k];
      p.y() = -p.y();
      out.vertices.push_back(p);
    }
  }
  return out;
}

double WaterlinePlacement::trim_rad() const { return std::atan2(draughts.fore_m - draughts.aft_m, lpp_m); }

Eigen::Vector3d WaterlinePlacement::to_waterline(const Eigen::Vector3d& p) const {
  const double th = trim_rad(), c = std::cos(th), s = std::sin(th);
  const double z = p.z() - draughts.aft_m;
  return {c * p.x() + s * z, p.y(), -s * p.x() + c * z};
}

Eigen::Vector3d WaterlinePlacement::to_keel(const Eigen::Vector3d& p) const {
  const double th = trim_rad(), c = std::cos(th), s = std::sin(th);
  return {c * p.x() - s * p.z(), p.y(), s * p.x() + c * p.z() + draughts.aft_m};
}

Status validate_placement(const WaterlinePlacement& placement) {
  if (!(placement.lpp_m > 0) || !std::isfinite(placement.lpp_m)) {
    return Status::invalid_argument("lpp_m = " + std::to_string(placement.lpp_m) + ": must be finite and > 0");
  }
  if (!std::isfinite(placement.draughts.aft_m) || !std::isfinite(placement.draughts.fore_m)) {
    return Status::invalid_argument("draughts (aft_m = " + std::to_string(placement.draughts.aft_m) +
                                    ", fore_m = " + std::to_string(placement.draughts.fore_m) + "): must be finite");
  }
  return Status::ok();
}

TriangleMesh to_waterline_frame(const TriangleMesh& mesh, const WaterlinePlacement& placement) {
  TriangleMesh out;
  out.vertices.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& p : mesh.vertices) out.vertices.push_back(placement.to_waterline(p));
  return out;
}

MeshTopology analyse_topology(const TriangleMesh& mesh, double weld_tolerance_m) {
  MeshTopology topo;
  const std::vector<std::uint32_t> id = weld(mesh, weld_tolerance_m, topo.unique_vertices);
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(2 * mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t v[3] = {id[3 * t], id[3 * t + 1], id[3 * t + 2]};
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) {
      ++topo.degenerate_triangles;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = v[k], b = v[(k + 1) % 3];
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      EdgeUse& e = edges[key];
      if (e.count++ == 0) {
        e.corner_a = 3 * t + k;
        e.corner_b = 3 * t + (k + 1) % 3;
      }
      e.forward += a < b ? 1 : 0;
    }
  }
  topo.edges = edges.size();
  topo.lowest_open_z_m = std::numeric_limits<double>::infinity();
  for (const auto& [key, e] : edges) {
    if (e.count == 1) {
      ++topo.boundary_edges;
      const Eigen::Vector3d& pa = mesh.vertices[e.corner_a];
      const Eigen::Vector3d& pb = mesh.vertices[e.corner_b];
      topo.lowest_open_z_m = std::min({topo.lowest_open_z_m, pa.z(), pb.z()});
      if (std::abs(pa.y()) <= weld_tolerance_m && std::abs(pb.y()) <= weld_tolerance_m) {
        ++topo.boundary_edges_on_centreplane;
      }
    } else if (e.count > 2) {
      ++topo.non_manifold_edges;
    } else if (e.forward != 1) {
      ++topo.misoriented_edges;
    }
  }
  return topo;
}

std::string MeshTopology::summary() const {
  std::string s = closed() ? "closed"
                           : "open (" + std::to_string(boundary_edges) +
                                 " boundary edges, lowest at z = " + std::to_string(lowest_open_z_m) + " m)";
  if (non_manifold_edges > 0) s += ", " + std::to_string(non_manifold_edges) + " non-manifold edges";
  s += consistently_oriented() ? ", consistently oriented"
                               : ", " + std::to_string(misoriented_edges) + " misoriented edges";
  s += ", " + std::to_string(unique_vertices) + " vertices";
  if (degenerate_triangles > 0) s += ", " + std::to_string(degenerate_triangles) + " degenerate triangles";
  return s;
}

bool is_half_hull(const TriangleMesh& mesh, const MeshTopology& topology, double tolerance_m) {
  return !mesh.vertices.empty() && mesh.bounds().min.y() >= -tolerance_m && topology.boundary_edges_on_centreplane > 0;
}

Result<HullSurface> load_hull_surface(const std::string& path, const HullLoadOptions& options) {
  if (!(options.scale > 0) || !std::isfinite(options.scale)) {
    return Status::invalid_argument("scale = " + std::to_string(options.scale) + ": must be finite and > 0");
  }
  ASSIGN_OR_RETURN(auto read, read_stl_file(path, options.stl));
  if (read.triangle_count() == 0) return Status::data_loss("STL file '" + path + "': no triangles");
  const std::size_t triangles = read.triangle_count();
  HullSurface hull;
  hull.mesh = translated(scaled(std::move(read), options.scale), options.offset_m);
  const double tol = options.relative_weld_tolerance * hull.mesh.bounds().size().maxCoeff();
  hull.topology = analyse_topology(hull.mesh, tol);
  if (is_half_hull(hull.mesh, hull.topology, tol)) {
    hull.mesh = with_mirrored_half(hull.mesh);
    hull.topology = analyse_topology(hull.mesh, tol);
    hull.mirrored = true;
  }
  hull.description = "STL '" + path + "': " + std::to_string(triangles) + " triangles, scale " +
                     std::to_string(options.scale) + (hull.mirrored ? ", one side mirrored" : ", both sides") + ", " +
                     hull.topology.summary();
  return hull;
}

}  // namespace seaprop
