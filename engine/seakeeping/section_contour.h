// The wetted contour of a port–starboard symmetric ship section.
//
// Points are ordered from the keel (y = 0) to the waterline (z = 0) along the
// starboard half, y ≥ 0 and z ≤ 0 (z up, origin at the waterline on the
// centreplane). Consecutive points are the panel vertices of the close-fit
// method; the port half is implied by symmetry.
#pragma once

#include <vector>

namespace seaprop {

struct SectionPoint {
  double y_m = 0.0;
  double z_m = 0.0;
};

struct SectionContour {
  std::vector<SectionPoint> points;

  // Full waterline beam B (twice the last point's y).
  double beam_m() const { return points.empty() ? 0.0 : 2.0 * points.back().y_m; }

  // Draught T: the depth of the deepest point.
  double draught_m() const {
    double t = 0.0;
    for (const SectionPoint& p : points) t = p.z_m < -t ? -p.z_m : t;
    return t;
  }

  // Full (both sides) immersed area of the polygon closed along the
  // centreplane and the waterline (shoelace formula).
  double area_m2() const {
    double twice = 0.0;
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      twice += points[k].y_m * points[k + 1].z_m - points[k + 1].y_m * points[k].z_m;
    }
    // The closing edges (waterline → origin → keel) lie on y = 0 or z = 0 and
    // add nothing; the half area is twice/2 and both halves double it.
    return twice;
  }
};

}  // namespace seaprop
