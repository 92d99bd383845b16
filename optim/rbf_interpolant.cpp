#include "optim/rbf_interpolant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tmdopt::optim {

namespace {
double distance(const Point& a, const Point& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}
}  // namespace

RbfInterpolant::RbfInterpolant(std::size_t dimension) : dimension_(dimension) {
  clear();
}

void RbfInterpolant::clear() {
  points_.clear();
  const auto m = static_cast<Eigen::Index>(dimension_ + 1);
  matrix_ = Eigen::MatrixXd::Zero(m, m);
  inverse_.resize(0, 0);
  coefficients_.resize(0);
  fitted_ = false;
}

Eigen::VectorXd RbfInterpolant::column(const Point& x, std::size_t points) const {
  Eigen::VectorXd v(static_cast<Eigen::Index>(dimension_ + 1 + points));
  v(0) = 1.0;
  for (std::size_t j = 0; j < dimension_; ++j) v(static_cast<Eigen::Index>(j + 1)) = x[j];
  for (std::size_t i = 0; i < points; ++i)
    v(static_cast<Eigen::Index>(dimension_ + 1 + i)) = kernel(distance(x, points_[i]));
  return v;
}

bool RbfInterpolant::refactorise() {
  ++refactorisations_;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(matrix_);
  // PartialPivLU does not report singularity; a zero or tiny pivot shows as a huge or non-finite inverse,
  // so the inverse is checked by its own residual ‖M M⁻¹ − I‖ (O(n³), like the factorisation).
  Eigen::MatrixXd inv = lu.inverse();
  const auto m = matrix_.rows();
  const double err = (matrix_ * inv - Eigen::MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff();
  if (!std::isfinite(err) || err > 1e-6) return false;
  inverse_ = std::move(inv);
  return true;
}

void RbfInterpolant::add_points(const std::vector<Point>& xs) {
  if (xs.empty()) return;
  for (const auto& x : xs)
    if (x.size() != dimension_)
      throw InvalidInput("rbf: point of dimension " + std::to_string(x.size()) + ", expected " +
                         std::to_string(dimension_));
  const std::size_t n_old = points_.size();
  const std::size_t k = xs.size();
  const auto m_old = static_cast<Eigen::Index>(dimension_ + 1 + n_old);
  const auto m_new = m_old + static_cast<Eigen::Index>(k);
  if (static_cast<std::size_t>(m_new) < 2 * (dimension_ + 1))
    throw InvalidInput("rbf: " + std::to_string(n_old + k) + " points cannot fix a linear tail in " +
                       std::to_string(dimension_) + " variables (need >= " + std::to_string(dimension_ + 1) +
                       ")");
  const std::vector<Point> old_points = points_;
  const Eigen::MatrixXd old_matrix = matrix_;
  for (const auto& x : xs) points_.push_back(x);
  // Grow M: the new columns against every point (old and new; φ(0) = 0 on the diagonal).
  matrix_.conservativeResize(m_new, m_new);
  for (std::size_t a = 0; a < k; ++a) {
    const Eigen::VectorXd col = column(xs[a], n_old + k);
    const auto c = m_old + static_cast<Eigen::Index>(a);
    matrix_.col(c) = col;
    matrix_.row(c) = col.transpose();
  }
  fitted_ = false;
  const auto restore = [&] {
    points_ = old_points;
    matrix_ = old_matrix;
  };
  if (n_old == 0 || inverse_.rows() != m_old) {
    if (!refactorise()) {
      restore();
      throw InvalidInput("rbf: the " + std::to_string(n_old + k) +
                         " points are not unisolvent for a linear polynomial (on a hyperplane or repeated)");
    }
    return;
  }
  // Bordering: B = M[0:m_old, new], C = M[new, new], S = C − Bᵀ M⁻¹ B.
  const auto kk = static_cast<Eigen::Index>(k);
  const Eigen::MatrixXd b = matrix_.topRightCorner(m_old, kk);
  const Eigen::MatrixXd ib = inverse_ * b;  // M⁻¹ B, O(n² k)
  const Eigen::MatrixXd s = matrix_.bottomRightCorner(kk, kk) - b.transpose() * ib;
  const Eigen::FullPivLU<Eigen::MatrixXd> slu(s);
  // The Schur complement's scale is that of the kernel between the new points and their neighbours;
  // a (near) repeated point makes it (near) singular.
  const double scale = std::max(s.cwiseAbs().maxCoeff(), 1e-300);
  Eigen::FullPivLU<Eigen::MatrixXd> check(s / scale);
  check.setThreshold(1e-12);
  if (!std::isfinite(scale) || check.rank() < kk) {
    restore();
    throw InvalidInput("rbf: a new point repeats (or nearly repeats) the data; the system is singular");
  }
  const Eigen::MatrixXd s_inv = slu.inverse();
  const Eigen::MatrixXd ib_s = ib * s_inv;  // M⁻¹ B S⁻¹
  Eigen::MatrixXd inv(m_new, m_new);
  inv.topLeftCorner(m_old, m_old) = inverse_ + ib_s * ib.transpose();
  inv.topRightCorner(m_old, kk) = -ib_s;
  inv.bottomLeftCorner(kk, m_old) = -ib_s.transpose();
  inv.bottomRightCorner(kk, kk) = s_inv;
  inverse_ = std::move(inv);
}

double RbfInterpolant::relative_residual(const Eigen::VectorXd& rhs) const {
  const double r = (matrix_ * coefficients_ - rhs).norm();
  return r / (rhs.norm() + matrix_.cwiseAbs().maxCoeff() * coefficients_.norm() + 1e-300);
}

void RbfInterpolant::fit(const std::vector<double>& values) {
  if (values.size() != points_.size())
    throw InvalidInput("rbf: " + std::to_string(values.size()) + " values for " +
                       std::to_string(points_.size()) + " points");
  if (points_.empty()) throw InvalidInput("rbf: no points to fit");
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(matrix_.rows());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]))
      throw InvalidInput("rbf: value " + std::to_string(i) + " is not finite, got " +
                         format_number(values[i]));
    rhs(static_cast<Eigen::Index>(dimension_ + 1 + i)) = values[i];
  }
  coefficients_ = inverse_ * rhs;
  if (!(relative_residual(rhs) <= kRefactorTolerance)) {
    if (!refactorise()) throw InvalidInput("rbf: the interpolation system became singular");
    coefficients_ = inverse_ * rhs;
  }
  fitted_ = true;
}

double RbfInterpolant::evaluate(const Point& x, double* min_distance) const {
  if (!fitted_) throw std::logic_error("rbf: evaluate() before fit()");
  double s = coefficients_(0);
  for (std::size_t j = 0; j < dimension_; ++j) s += coefficients_(static_cast<Eigen::Index>(j + 1)) * x[j];
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const double r = distance(x, points_[i]);
    nearest = std::min(nearest, r);
    s += coefficients_(static_cast<Eigen::Index>(dimension_ + 1 + i)) * kernel(r);
  }
  if (min_distance) *min_distance = nearest;
  return s;
}

Point RbfInterpolant::gradient(const Point& x) const {
  if (!fitted_) throw std::logic_error("rbf: gradient() before fit()");
  Point g(dimension_);
  for (std::size_t j = 0; j < dimension_; ++j) g[j] = coefficients_(static_cast<Eigen::Index>(j + 1));
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const double w =
        3.0 * coefficients_(static_cast<Eigen::Index>(dimension_ + 1 + i)) * distance(x, points_[i]);
    for (std::size_t j = 0; j < dimension_; ++j) g[j] += w * (x[j] - points_[i][j]);
  }
  return g;
}

}  // namespace tmdopt::optim
