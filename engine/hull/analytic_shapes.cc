#include "engine/hull/analytic_shapes.h"

#include <Eigen/Core>
#include <vector>

namespace seaprop {
namespace {

void add(TriangleMesh& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  m.vertices.push_back(a);
  m.vertices.push_back(b);
  m.vertices.push_back(c);
}

// Quad a-b-c-d counter-clockwise seen from outside.
void add_quad(TriangleMesh& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
              const Eigen::Vector3d& d) {
  add(m, a, b, c);
  add(m, a, c, d);
}

}  // namespace

TriangleMesh box_mesh(double length_m, double beam_m, double depth_m) {
  const double l = length_m, h = 0.5 * beam_m, d = depth_m;
  auto p = [&](int i, int j, int k) { return Eigen::Vector3d(i * l, (2 * j - 1) * h, k * d); };
  TriangleMesh m;
  add_quad(m, p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0));  // bottom, −z
  add_quad(m, p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1));  // deck, +z
  add_quad(m, p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1));  // starboard, −y
  add_quad(m, p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0));  // port, +y
  add_quad(m, p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0));  // stern, −x
  add_quad(m, p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1));  // bow, +x
  return m;
}

TriangleMesh wigley_mesh(double length_m, double beam_m, double draught_m, int nx, int nz) {
  auto point = [&](int i, int k, double side) {
    const double xi = -1.0 + 2.0 * i / nx, zeta = -1.0 + static_cast<double>(k) / nz;
    const double y = side * 0.5 * beam_m * (1 - xi * xi) * (1 - zeta * zeta);
    return Eigen::Vector3d(0.5 * length_m * (xi + 1), y, draught_m * (1 + zeta));
  };
  TriangleMesh m;
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < nz; ++k) {
      // Port side (+y) faces +y with (x, z) counter-clockwise seen from +y
      // being the order (i,k) → (i,k+1) → (i+1,k+1) → (i+1,k).
      add_quad(m, point(i, k, 1), point(i, k + 1, 1), point(i + 1, k + 1, 1), point(i + 1, k, 1));
      add_quad(m, point(i, k, -1), point(i + 1, k, -1), point(i + 1, k + 1, -1), point(i, k + 1, -1));
    }
    // Deck at z = T between the two sides.
    add_quad(m, point(i, nz, -1), point(i + 1, nz, -1), point(i + 1, nz, 1), point(i, nz, 1));
  }
  return m;
}

}  // namespace seaprop
