#include "engine/seakeeping/strip_sections.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

Result<StripSection> strip_for(const HullSection& hs, const StripSectionOptions& options, int* clamped) {
  StripSection strip;
  strip.x_m = hs.x_m;
  strip.width_m = hs.width_m;
  strip.beam_m = hs.beam_m;
  strip.area_m2 = hs.area_m2;
  strip.submerged = is_submerged_section(hs);
  if (options.solver == SectionSolver::kCloseFit) {
    FrankCloseFitOptions fo;
    fo.density_kgpm3 = options.density_kgpm3;
    fo.gravity_mps2 = options.gravity_mps2;
    ASSIGN_OR_RETURN(auto fit, FrankCloseFit::create(resampled_contour(hs, options.panels), fo));
    strip.hydrodynamics = close_fit_hydrodynamics(std::move(fit));
    return strip;
  }
  ASSIGN_OR_RETURN(auto form, LewisForm::create(hs.beam_m, hs.draught_m, hs.area_m2));
  if (form.sigma_clamped()) ++*clamped;
  UrsellTasaiOptions uo;
  uo.density_kgpm3 = options.density_kgpm3;
  uo.gravity_mps2 = options.gravity_mps2;
  SectionContour contour = form.contour(options.panels);
  ASSIGN_OR_RETURN(auto hydrodynamics, lewis_hydrodynamics(form, std::move(contour), uo));
  strip.hydrodynamics = std::move(hydrodynamics);
  return strip;
}

}  // namespace

bool is_submerged_section(const HullSection& section) {
  if (section.pierces_waterline || section.contour.size() < 3 || !(section.draught_m > 0)) return false;
  const double tol = 1e-9 + 1e-6 * section.draught_m;
  const Eigen::Vector2d& top = section.contour.back();
  double highest = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : section.contour) highest = std::max(highest, p.y());
  return std::abs(section.contour.front().x()) <= tol && std::abs(top.x()) <= tol && highest < -tol;
}

SectionContour resampled_contour(const HullSection& section, int panels) {
  const auto& c = section.contour;
  const bool submerged = is_submerged_section(section);
  std::vector<double> s(c.size(), 0.0);
  for (std::size_t i = 1; i < c.size(); ++i) s[i] = s[i - 1] + (c[i] - c[i - 1]).norm();
  SectionContour out;
  const double total = s.back();
  std::size_t seg = 0;
  for (int i = 0; i <= panels; ++i) {
    const double target = 0.5 * total * (1.0 - std::cos(kPi * i / panels));
    while (seg + 2 < c.size() && s[seg + 1] < target) ++seg;
    const double len = s[seg + 1] - s[seg];
    const double t = len > 0 ? std::clamp((target - s[seg]) / len, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d p = c[seg] + t * (c[seg + 1] - c[seg]);
    out.points.push_back({std::max(p.x(), 0.0), std::min(p.y(), 0.0)});
  }
  out.points.front().y_m = 0.0;
  if (submerged) {
    // The cut's own end is the top of the bulb: on the centreplane, below
    // the water (the arc-length targets interpolate, never extrapolate).
    out.points.back().y_m = 0.0;
    out.kind = SectionContourKind::kSubmerged;
  } else {
    out.points.back().z_m = 0.0;
  }
  return out;
}

Result<StripSections> build_strip_sections(const HullSections& sections, const StripSectionOptions& options) {
  StripSections out;
  for (const HullSection& hs : sections.sections) {
    const bool surface_piercing = hs.pierces_waterline && hs.contour.size() >= 2 && hs.draught_m > 0;
    const bool submerged = options.solver == SectionSolver::kCloseFit && is_submerged_section(hs);
    if (!surface_piercing && !submerged) {
      ++out.submerged_sections_left_out;
      continue;
    }
    if (submerged) ++out.submerged_sections_included;
    Result<StripSection> strip = strip_for(hs, options, &out.sigma_clamped);
    if (!strip.is_ok()) {
      return with_context(strip.status(), "section at x = " + std::to_string(hs.x_m) + " m");
    }
    out.sections.push_back(std::move(*strip));
    out.hull_sections.push_back(hs);
  }
  return out;
}

Result<std::optional<HullSection>> transom_section(const TriangleMesh& mesh, const HullSections& sections, double x_min,
                                                   double x_max) {
  if (sections.sections.empty()) return std::optional<HullSection>{};
  double largest = 0;
  for (const HullSection& s : sections.sections) largest = std::max(largest, s.area_m2);
  const double offset = 0.002 * (x_max - x_min);
  SectionOptions cut;
  cut.stations = 2;  // cosine layout of [x_min, x_min + 2·offset·(2/(1 − cos(π/4)))]: first station at x_min + offset
  cut.use_submerged_extent = false;
  cut.x_min_m = x_min;
  cut.x_max_m = x_min + 2.0 * offset / (1.0 - std::cos(kPi / 4));
  ASSIGN_OR_RETURN(auto aft, cut_sections(mesh, cut));
  for (const HullSection& s : aft.sections) {
    if (s.x_m > x_min + 1.5 * offset) continue;
    if (s.pierces_waterline && s.area_m2 > 0.01 * largest) {
      HullSection transom = s;
      transom.width_m = 0;
      return std::optional<HullSection>(transom);
    }
  }
  return std::optional<HullSection>{};
}

double entrance_length_m(const HullSections& sections, double waterline_x_max_m) {
  double largest = 0;
  for (const HullSection& s : sections.sections) largest = std::max(largest, s.beam_m);
  const auto& v = sections.sections;
  for (std::size_t i = v.size(); i-- > 0;) {
    if (v[i].beam_m < 0.99 * largest) continue;
    double x = v[i].x_m;
    if (i + 1 < v.size()) {  // where the beam falls through 99 % between stations i and i + 1
      const double b0 = v[i].beam_m, b1 = v[i + 1].beam_m;
      if (b0 > b1) x += (v[i + 1].x_m - v[i].x_m) * (b0 - 0.99 * largest) / (b0 - b1);
    }
    return std::max(waterline_x_max_m - x, 0.0);
  }
  return 0.0;
}

}  // namespace seaprop
