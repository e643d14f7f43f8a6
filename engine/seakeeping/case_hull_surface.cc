#include "engine/seakeeping/case_hull_surface.h"

#include <cstdio>
#include <filesystem>

#include "engine/common/format_number.h"
#include "engine/hull/hull_mesh.h"
#include "engine/hull/offsets_table.h"
#include "engine/seakeeping/strip_theory.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop {
namespace {

Result<CaseHullSurface> stl_surface(const v1::CaseSpec& spec, const v1::StlHull& stl,
                                    const ShipResponseContext& context) {
  const std::string field = stl.has_path() ? "motions.geometry.stl.path" : "motions.geometry.stl.artifact_sha256";
  Result<TriangleMesh> read = Status::invalid_argument("no file");
  std::string source;
  if (stl.has_path()) {
    std::filesystem::path p(stl.path());
    if (p.is_relative()) p = context.case_directory / p;
    source = p.string();
    read = read_stl_file(source);
  } else {
    if (!context.artifact_resolver) return Status::failed_precondition(field + ": no artifact store in this run");
    Result<std::string> bytes = context.artifact_resolver(stl.artifact_sha256());
    if (!bytes.is_ok()) return with_context(bytes.status(), field);
    source = "artifact " + stl.artifact_sha256().substr(0, 12);
    read = parse_stl(*bytes, source);
  }
  if (!read.is_ok()) return with_context(read.status(), field);
  if (read->triangle_count() == 0) return Status::data_loss(field + ": no triangles");
  const double factor = stl.scale_ratio() / spec.hull().scale_ratio();
  const double keel_z = stl.has_keel_z_m() ? stl.keel_z_m() : read->bounds().min.z();
  const double ap_x = stl.has_ap_x_m() ? stl.ap_x_m() : 0.0;
  const std::size_t triangles = read->triangle_count();
  CaseHullSurface out;
  out.keel_mesh = translated(scaled(std::move(*read), factor), Eigen::Vector3d(-ap_x * factor, 0, -keel_z * factor));
  const BoundingBox box = out.keel_mesh.bounds();
  const double tol = 1e-7 * box.size().maxCoeff();
  // Only a mesh entirely on one side can be a half hull; the edge analysis
  // (a fifth of the whole build for a 100 000-triangle hull) decides then.
  const bool half = box.min.y() >= -tol && is_half_hull(out.keel_mesh, analyse_topology(out.keel_mesh, tol), tol);
  if (half) out.keel_mesh = with_mirrored_half(out.keel_mesh);
  out.note = "geometry: STL " + source + ", " + std::to_string(triangles) + " triangles, scaled ×" +
             format_number("%.6g", factor) + " (1:" + format_number("%.6g", stl.scale_ratio()) + " → 1:" +
             format_number("%.6g", spec.hull().scale_ratio()) + ")" + (half ? ", one side mirrored" : "") +
             ", AP at STL x = " + format_number("%.6g", ap_x) +
             (stl.has_keel_z_m() ? ", keel at the given z" : ", keel at the mesh's lowest z");
  return out;
}

// The table is in the keel frame at its own scale: scaled about the AP on
// the keel, as an STL with ap_x_m = keel_z_m = 0.
Result<CaseHullSurface> offsets_surface(const v1::CaseSpec& spec, const v1::OffsetsHull& offsets) {
  OffsetsTable table;
  table.station_x_m.assign(offsets.station_x_m().begin(), offsets.station_x_m().end());
  table.waterline_z_m.assign(offsets.waterline_z_m().begin(), offsets.waterline_z_m().end());
  table.half_breadth_m.assign(offsets.half_breadth_m().begin(), offsets.half_breadth_m().end());
  Result<OffsetsHullMesh> hull = mesh_offsets_table(table);
  if (!hull.is_ok()) return with_context(hull.status(), "motions.geometry.offsets");
  const double factor = offsets.scale_ratio() / spec.hull().scale_ratio();
  CaseHullSurface out;
  out.keel_mesh = scaled(std::move(hull->mesh), factor);
  out.note = "geometry: " + hull->description + ", scaled ×" + format_number("%.6g", factor) + " (1:" +
             format_number("%.6g", offsets.scale_ratio()) + " → 1:" + format_number("%.6g", spec.hull().scale_ratio()) + ")";
  return out;
}

}  // namespace

Result<CaseHullSurface> load_case_hull_surface(const v1::CaseSpec& spec, const ShipResponseContext& context) {
  const v1::HullGeometry& g = spec.motions().geometry();
  if (g.has_stl()) return stl_surface(spec, g.stl(), context);
  if (g.has_offsets()) return offsets_surface(spec, g.offsets());
  return Status::invalid_argument("motions.geometry: needs stl or offsets for a hull surface");
}

Result<TriangleMesh> hull_surface_at_rest(const v1::CaseSpec& spec, const CaseHullSurface& surface) {
  WaterlinePlacement placement;
  placement.lpp_m = spec.hull().lpp_m();
  placement.draughts = {spec.hull().draught_aft_m(), spec.hull().draught_fore_m()};
  RETURN_IF_ERROR(validate_placement(placement));
  return to_waterline_frame(surface.keel_mesh, placement);
}

}  // namespace seaprop
