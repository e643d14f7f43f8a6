// Dense complex LU with partial pivoting and a 1-norm condition estimate for
// the close-fit collocation matrices (frank_close_fit.h; n ≈ 30–80).
//
// Why not Eigen::PartialPivLU: at this size its fixed costs dominate — the
// complex |a_ij| (hypot) of every entry for the stored 1-norm, complex
// division through __divdc3 — and they were a third of one (section,
// frequency) solve. Here the matrix is held as split real/imaginary
// column-major arrays and everything is plain real arithmetic.
// Method: LAPACK zgetf2 (right-looking, pivot by |Re| + |Im| as izamax);
// condition: Hager (1984) / Higham (1988) estimate of ‖A⁻¹‖₁ as LAPACK zlacon,
// rcond = 1/(‖A‖₁ · est‖A⁻¹‖₁), the same quantity Eigen's rcond() returns.
#pragma once

#include <complex>
#include <vector>

namespace seaprop {

class DenseComplexLu {
 public:
  // Factorises the n × n matrix A(i, j) = re[j·n + i] + i·im[j·n + i] in
  // place. A zero pivot leaves the factorisation singular (rcond() = 0).
  void factorize(int n, std::vector<double>& re, std::vector<double>& im);

  // Solves A x = b in place (b has n entries).
  void solve(std::complex<double>* b) const;
  // Solves Aᴴ x = b in place.
  void solve_adjoint(std::complex<double>* b) const;

  // Reciprocal condition number estimate in the 1-norm (0 if singular).
  double rcond() const;

 private:
  int n_ = 0;
  const std::vector<double>* re_ = nullptr;
  const std::vector<double>* im_ = nullptr;
  std::vector<int> pivot_;  // row swapped with row k at step k
  double norm1_ = 0.0;
  bool singular_ = false;
};

}  // namespace seaprop
