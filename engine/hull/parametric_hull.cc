#include "engine/hull/parametric_hull.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/common/bracketed_root.h"
#include "engine/hull/lewis_section.h"

namespace seaprop {
namespace {

// Shape 1 − u^e of an end segment; u from the middle body outwards.
double end_shape(const ParametricHull& h, double x, double e) {
  const double l = h.particulars.lpp_m;
  if (x < h.run_m) return 1 - std::pow((h.run_m - x) / h.run_m, e);
  const double fore_start = h.run_m + h.parallel_middle_body_m;
  if (x <= fore_start) return 1;
  if (x >= l) return 0;
  return 1 - std::pow((x - fore_start) / h.entrance_m, e);
}

// SAC centroid from the AP for a run length lr (closed form of ∫ x A dx / ∫ A dx).
double sac_centroid(double l, double lpmb, double p, double lr) {
  const double le = l - lpmb - lr, f = p / (p + 1);
  const double run = lr * lr * (0.5 - 1 / (p + 1) + 1 / (p + 2));
  const double mid = lpmb * (lr + 0.5 * lpmb);
  const double x0 = lr + lpmb;
  const double entrance = x0 * le * f + le * le * (0.5 - 1 / (p + 2));
  return (run + mid + entrance) / (lpmb + (lr + le) * f);
}

Status validate(const MainParticulars& m) {
  auto positive = [](double v, const char* name) -> Status {
    if (v > 0 && std::isfinite(v)) return Status::ok();
    return Status::invalid_argument(std::string(name) + " = " + std::to_string(v) + ": must be finite and > 0");
  };
  for (auto [v, name] : {std::pair{m.lpp_m, "lpp_m"}, {m.beam_m, "beam_m"}, {m.draught_m, "draught_m"}}) {
    RETURN_IF_ERROR(positive(v, name));
  }
  for (auto [v, name] : {std::pair{m.block_coefficient, "block_coefficient"},
                         {m.midship_coefficient, "midship_coefficient"},
                         {m.waterplane_coefficient, "waterplane_coefficient"}}) {
    if (!(v > 0 && v <= 1))
      return Status::invalid_argument(std::string(name) + " = " + std::to_string(v) + ": must be in (0, 1]");
  }
  if (m.block_coefficient > m.midship_coefficient) {
    return Status::invalid_argument("block_coefficient = " + std::to_string(m.block_coefficient) +
                                    ": must not exceed midship_coefficient = " + std::to_string(m.midship_coefficient));
  }
  if (m.waterplane_coefficient < m.block_coefficient) {
    return Status::invalid_argument("waterplane_coefficient = " + std::to_string(m.waterplane_coefficient) +
                                    ": must not be below block_coefficient = " + std::to_string(m.block_coefficient) +
                                    " (sections would be wider below the waterline than at it)");
  }
  if (!(m.lcb_m > 0 && m.lcb_m < m.lpp_m)) {
    return Status::invalid_argument("lcb_m = " + std::to_string(m.lcb_m) + ": must lie between the AP and the FP");
  }
  return Status::ok();
}

}  // namespace

double ParametricHull::section_area_m2(double x_m) const {
  const MainParticulars& m = particulars;
  if (x_m < 0 || x_m > m.lpp_m) return 0;
  return m.midship_coefficient * m.beam_m * m.draught_m * end_shape(*this, x_m, sac_exponent);
}

double ParametricHull::waterline_beam_m(double x_m) const {
  if (x_m < 0 || x_m > particulars.lpp_m) return 0;
  return particulars.beam_m * end_shape(*this, x_m, waterline_exponent);
}

TriangleMesh ParametricHull::mesh() const {
  const double t = particulars.draught_m;
  std::vector<std::pair<double, std::vector<Eigen::Vector2d>>> rings;
  const std::size_t n = sections.sections.empty() ? 0 : sections.sections.front().contour.size();
  auto stem = [&](double x) {  // zero-width end: the contour collapsed onto y = 0
    std::vector<Eigen::Vector2d> c(n);
    for (std::size_t k = 0; k < n; ++k) c[k] = {0.0, -t * (1.0 - static_cast<double>(k) / (n - 1))};
    rings.emplace_back(x, std::move(c));
  };
  stem(0.0);
  for (const HullSection& s : sections.sections) rings.emplace_back(s.x_m, s.contour);
  stem(particulars.lpp_m);
  TriangleMesh m;
  auto p = [&](std::size_t i, std::size_t k, double side) {
    const Eigen::Vector2d& q = rings[i].second[k];
    return Eigen::Vector3d(rings[i].first, side * q[0], q[1] + t);
  };
  auto tri = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    m.vertices.insert(m.vertices.end(), {a, b, c});
  };
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    for (std::size_t k = 0; k + 1 < n; ++k) {  // port side faces +y, starboard −y
      tri(p(i, k, 1), p(i, k + 1, 1), p(i + 1, k + 1, 1));
      tri(p(i, k, 1), p(i + 1, k + 1, 1), p(i + 1, k, 1));
      tri(p(i, k, -1), p(i + 1, k + 1, -1), p(i, k + 1, -1));
      tri(p(i, k, -1), p(i + 1, k, -1), p(i + 1, k + 1, -1));
    }
    tri(p(i, n - 1, -1), p(i + 1, n - 1, -1), p(i + 1, n - 1, 1));  // deck
    tri(p(i, n - 1, -1), p(i + 1, n - 1, 1), p(i, n - 1, 1));
  }
  return m;
}

Result<ParametricHull> parametric_hull(const MainParticulars& m, const ParametricHullOptions& options) {
  RETURN_IF_ERROR(validate(m));
  if (options.stations < 2 || options.points_per_section < 4) {
    return Status::invalid_argument("stations = " + std::to_string(options.stations) + ", points_per_section = " +
                                    std::to_string(options.points_per_section) + ": need at least 2 and 4");
  }
  ParametricHull h;
  h.particulars = m;
  const double l = m.lpp_m, cp = m.block_coefficient / m.midship_coefficient;
  h.sac_exponent = cp >= 2.0 / 3.0 ? 2.0 : cp / (1 - cp);
  h.parallel_middle_body_m = cp >= 2.0 / 3.0 ? (3 * cp - 2) * l : 0.0;
  const double ends = l - h.parallel_middle_body_m;
  if (ends <= 0) return Status::invalid_argument("block_coefficient/midship_coefficient = 1: no ends to shape");
  const double w = (m.waterplane_coefficient - h.parallel_middle_body_m / l) / (ends / l);
  if (!(w > 0 && w < 1)) {
    return Status::invalid_argument("waterplane_coefficient = " + std::to_string(m.waterplane_coefficient) +
                                    ": must exceed the parallel middle body fraction " +
                                    std::to_string(h.parallel_middle_body_m / l) + " and be < 1");
  }
  h.waterline_exponent = w / (1 - w);
  auto f = [&](double lr) { return sac_centroid(l, h.parallel_middle_body_m, h.sac_exponent, lr) - m.lcb_m; };
  const std::optional<RootBracket> br = find_sign_change(f, 1e-6 * ends, (1 - 1e-6) * ends, 64);
  if (!br) {
    return Status::invalid_argument(
        "lcb_m = " + std::to_string(m.lcb_m) + ": not reachable with this CP (SAC centroid " +
        std::to_string(f(1e-6 * ends) + m.lcb_m) + " .. " + std::to_string(f((1 - 1e-6) * ends) + m.lcb_m) + " m)");
  }
  h.run_m = brent_root(f, *br, 1e-12 * l);
  h.entrance_m = ends - h.run_m;
  const StationLayout layout = cosine_stations(0, l, options.stations);
  for (std::size_t i = 0; i < layout.x_m.size(); ++i) {
    const double x = layout.x_m[i], b = h.waterline_beam_m(x), a = h.section_area_m2(x);
    ASSIGN_OR_RETURN(auto lewis, lewis_section(b, m.draught_m, std::min(1.0, a / (b * m.draught_m))));
    h.clamped_sections += lewis.clamped ? 1 : 0;
    HullSection s;
    s.x_m = x;
    s.width_m = layout.width_m[i];
    s.contour = lewis.contour(options.points_per_section);
    compute_section_properties(s);
    // Exact Lewis values rather than those of the polygon (which cuts the
    // tight bilge of a full section: −0.5 % area at 64 points, σ = 0.98).
    s.beam_m = b;
    s.area_m2 = lewis.sigma * b * m.draught_m;
    s.sigma = lewis.sigma;
    h.sections.sections.push_back(std::move(s));
  }
  char text[256];
  std::snprintf(text, sizeof text,
                "parametric hull from particulars (SAC with parallel middle body %.3f m, run %.3f m, entrance %.3f m, "
                "exponents p %.3f, q %.3f; Lewis sections, %d of %d with sigma clamped)",
                h.parallel_middle_body_m, h.run_m, h.entrance_m, h.sac_exponent, h.waterline_exponent,
                h.clamped_sections, options.stations);
  h.sections.description = text;
  return h;
}

}  // namespace seaprop
