#include "server/service/study_verification.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <nlohmann/json.hpp>

#include "engine/analysis/verification.h"
#include "engine/openfoam/openfoam_case_plan.h"

namespace seaprop::server {
namespace {

// Fields whose value is a spacing (smaller is finer) and counts (larger is finer).
const std::vector<std::string> kSpacingFields = {"numerics.time_step_s", "numerics.angle_increment_deg", "backend.mesh"};
const std::vector<std::string> kCountFields = {"model.actuator_disk.radial_cells",
                                               "model.actuator_disk.circumferential_cells",
                                               "model.blade_resolved.strips_per_blade",
                                               "environment.irregular.component_count"};
constexpr double kRatioTolerance = 0.01;  // r21 and r32 equal within 1 %
// The openfoam mesh presets (engine/openfoam/openfoam_case_plan.h): each
// preset's cells are kMeshRefinementRatio times smaller per direction.
constexpr const char* kMeshField = "backend.mesh";

// A swept value as a number: the value, or a mesh preset's relative cell size
// (coarse 1, medium 1/r, fine 1/r²); nullopt when it is neither.
std::optional<double> swept_number(const std::string& field, const std::string& value) {
  if (field == kMeshField) {
    auto preset = parse_mesh_preset(value);
    if (!preset.is_ok()) return std::nullopt;
    return std::pow(kMeshRefinementRatio, -static_cast<int>(*preset));
  }
  double v = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || end != value.data() + value.size() || !(v > 0)) return std::nullopt;
  return v;
}

bool contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

struct Point {
  const StudyRunOutcome* run;
  double parameter;   // the swept value
  double spacing;     // spacing, or 1/count: smaller is finer
  nlohmann::json summary;
};

double metric_value(const nlohmann::json& summary, const std::string& path) {
  const nlohmann::json* node = &summary;
  for (std::size_t start = 0; start <= path.size();) {
    const std::size_t dot = std::min(path.find('.', start), path.size());
    const std::string key = path.substr(start, dot - start);
    if (!node->is_object() || !node->contains(key)) return std::nan("");
    node = &(*node)[key];
    start = dot + 1;
  }
  return node->is_number() ? node->get<double>() : std::nan("");
}

std::vector<Point> finest_first(const std::string& field, const std::vector<StudyRunOutcome>& runs) {
  std::vector<Point> points;
  for (const auto& r : runs) {
    if (!r.succeeded || r.summary_json.empty()) continue;
    const std::optional<double> number = swept_number(field, r.value);
    if (!number) continue;
    const double v = *number;
    auto summary = nlohmann::json::parse(r.summary_json, nullptr, false);
    if (summary.is_discarded()) continue;
    points.push_back({&r, v, contains(kCountFields, field) ? 1.0 / v : v, std::move(summary)});
  }
  std::stable_sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.spacing < b.spacing; });
  return points;
}

v1::StudyVerification verify_metric(const std::string& metric, const std::vector<Point>& points) {
  v1::StudyVerification out;
  out.set_metric(metric);
  std::vector<double> all;
  for (const auto& p : points)
    if (double v = metric_value(p.summary, metric); std::isfinite(v)) all.push_back(v);
  out.set_range_uncertainty(range_uncertainty(all));
  for (int i = 0; i < 3; ++i) {
    out.add_run_ids(points[i].run->run_id);
    out.add_values(points[i].run->value);
  }
  const double s1 = metric_value(points[0].summary, metric), s2 = metric_value(points[1].summary, metric),
               s3 = metric_value(points[2].summary, metric);
  out.set_fine(s1);
  out.set_medium(s2);
  out.set_coarse(s3);
  const double r21 = points[1].spacing / points[0].spacing, r32 = points[2].spacing / points[1].spacing;
  out.set_refinement_ratio(r21);
  if (!(r21 > 1) || std::abs(r32 / r21 - 1) > kRatioTolerance) {
    out.set_note("refinement ratio not constant or not > 1 (r21 = " + std::to_string(r21) + ", r32 = " +
                 std::to_string(r32) + "): no GCI; the range uncertainty is given");
    return out;
  }
  auto g = grid_convergence({s1, s2, s3, r21});
  if (!g.is_ok()) {
    out.set_note(g.status().message());
    return out;
  }
  out.set_convergence_ratio(g->convergence_ratio);
  out.set_convergence_type(convergence_type_name(g->type));
  if (g->richardson) {
    out.set_observed_order(g->richardson->observed_order);
    out.set_extrapolated(g->richardson->extrapolated);
    out.set_gci_fine(g->richardson->gci21);
    out.set_asymptotic_ratio(g->richardson->asymptotic_ratio);
  } else {
    out.set_note("no observed order for " + std::string(convergence_type_name(g->type)) + "; use the range uncertainty");
  }
  return out;
}

}  // namespace

const std::vector<std::string>& study_verification_metrics() {
  static const std::vector<std::string> metrics = {"channels.thrust.mean", "channels.torque.mean", "channels.KT.mean",
                                                   "channels.KQ.mean"};
  return metrics;
}

bool is_discretisation_field(const std::string& field_path) {
  return contains(kSpacingFields, field_path) || contains(kCountFields, field_path);
}

std::vector<v1::StudyVerification> study_verification(const std::string& field_path,
                                                       const std::vector<StudyRunOutcome>& runs) {
  std::vector<v1::StudyVerification> out;
  if (!is_discretisation_field(field_path)) return out;
  const auto points = finest_first(field_path, runs);
  if (points.size() < 3) return out;
  for (const auto& metric : study_verification_metrics()) out.push_back(verify_metric(metric, points));
  return out;
}

}  // namespace seaprop::server
