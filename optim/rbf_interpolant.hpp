#pragma once
// Cubic radial basis function interpolant with a linear polynomial tail (Powell 1992, "The theory of
// radial basis function approximation in 1990"; Gutmann 2001, "A radial basis function method for global
// optimization", J. Global Optim. 19: 201–227, section 2):
//
//   s(x) = Σ_i λ_i φ(‖x − x_i‖) + c_0 + Σ_j c_j x_j,      φ(r) = r³,
//
// with λ, c the solution of the saddle-point (interpolation plus side condition) system
//
//   [ 0   Pᵀ ] [ c ]   [ 0 ]        Φ_ij = φ(‖x_i − x_j‖),  P_i = (1, x_i1, …, x_id),
//   [ P   Φ  ] [ λ ] = [ f ],
//
// which is non-singular whenever the points are unisolvent for linear polynomials (P has full column rank
// d + 1; φ = r³ is conditionally positive definite of order 2, Gutmann 2001 Table 1). The polynomial block
// comes first so that a new point appends one row and one column.
//
// Cost. The inverse M⁻¹ of the (d + 1 + n)-square matrix is kept and grown by the bordering (Schur
// complement) formula when k points are added: with B the k new columns, C their own block and
// S = C − Bᵀ M⁻¹ B (k × k),
//   M_new⁻¹ = [ M⁻¹ + M⁻¹B S⁻¹ BᵀM⁻¹   −M⁻¹B S⁻¹ ]
//             [ −S⁻¹ BᵀM⁻¹               S⁻¹      ],
// O(n² k) per addition instead of the O(n³) of a new factorisation; the coefficients for new values cost
// one O(n²) product. Each fit() checks the residual ‖M [c; λ] − [0; f]‖ and, if the updated inverse has
// drifted (relative residual above kRefactorTolerance), rebuilds it from scratch by partial-pivoting LU
// (O(n³), rare) and solves again. Evaluating s at one point costs O(n d).
// All points are in the caller's coordinates (the optimiser passes the unit cube).

#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "optim/types.hpp"

namespace tmdopt::optim {

class RbfInterpolant {
 public:
  /// Relative residual of the saddle-point solve above which the kept inverse is rebuilt by LU.
  static constexpr double kRefactorTolerance = 1e-9;

  explicit RbfInterpolant(std::size_t dimension = 0);

  std::size_t dimension() const { return dimension_; }
  std::size_t size() const { return points_.size(); }
  const std::vector<Point>& points() const { return points_; }

  /// Forgets every point.
  void clear();

  /// Adds points (their values are set by fit()). The first call must bring at least d + 1 points that are
  /// unisolvent for linear polynomials; throws InvalidInput when the system is singular (fewer than d + 1
  /// points, points on a hyperplane, a repeated point) and leaves the interpolant unchanged then.
  void add_points(const std::vector<Point>& xs);

  /// Solves for the coefficients interpolating `values` (one per point, in the order added; finite).
  void fit(const std::vector<double>& values);

  /// s(x); requires fit() after the last add_points(). When `min_distance` is given it receives
  /// min_i ‖x − x_i‖ (computed in the same pass).
  double evaluate(const Point& x, double* min_distance = nullptr) const;

  /// ∇s(x) = c + Σ_i λ_i φ'(r_i) (x − x_i) / r_i = c + 3 Σ_i λ_i r_i (x − x_i), r_i = ‖x − x_i‖ (φ = r³ is
  /// C², so the gradient is continuous, 0-contribution at a data point); O(n d). Requires fit().
  Point gradient(const Point& x) const;

  /// How many times the inverse was rebuilt from scratch (the first build included).
  std::size_t refactorisations() const { return refactorisations_; }

  /// The cubic kernel φ(r) = r³.
  static double kernel(double r) { return r * r * r; }

 private:
  /// Column of M for point x against the current points: (1, x, φ(‖x − x_i‖) ...).
  Eigen::VectorXd column(const Point& x, std::size_t points) const;
  /// Rebuilds the inverse of matrix_ by LU; false when singular.
  bool refactorise();
  /// ‖M a − b‖ / (‖b‖ + ‖M‖_max ‖a‖) for the current coefficients a.
  double relative_residual(const Eigen::VectorXd& rhs) const;

  std::size_t dimension_ = 0;
  std::vector<Point> points_;
  Eigen::MatrixXd matrix_;        ///< M, (d + 1 + n)-square
  Eigen::MatrixXd inverse_;       ///< M⁻¹
  Eigen::VectorXd coefficients_;  ///< [c; λ]
  bool fitted_ = false;
  std::size_t refactorisations_ = 0;
};

}  // namespace tmdopt::optim
