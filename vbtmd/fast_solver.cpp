// Fast coupled solver: the bridge in N modes, vehicles and TMDs condensed exactly onto the modal
// coordinates at every step (coupled_solver.hpp gives the block system and the Schur complement).
#include <chrono>
#include <cmath>

#include <Eigen/Cholesky>

#include "vbtmd/coupled_solver.hpp"

namespace tmdopt::vbtmd {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

/// Per-vehicle constants for one pair (c_d, c_v): P = A_v⁻¹ and H_full over all its contacts.
struct VehicleBlocks {
  MatrixXd inverse;  ///< P_v (n_v × n_v)
  MatrixXd h_full;   ///< diag(m + κ) − diag(κ) P[j, j'] diag(κ) over all contacts (n_c × n_c)
  VectorXd kappa;    ///< κ_g = c_d k_g + c_v c_g per contact
};

class FastSystem final : public SecondOrderSystem {
 public:
  FastSystem(const PreparedCase& pc, const std::vector<Tmd>& tmds) : pc_(pc), tmds_(tmds) {
    n_modes_ = pc.num_modes();
    n_vehicle_dofs_ = pc.vehicle_offsets().back();
    n_tmds_ = static_cast<int>(tmds.size());
    psi_.resize(n_modes_, n_tmds_);
    for (int t = 0; t < n_tmds_; ++t) psi_.col(t) = pc.modal_row(tmds[t].s_m, tmds[t].e_m);
    contact_begin_.assign(1, 0);
    for (const auto& v : pc.traffic().vehicles)
      contact_begin_.push_back(contact_begin_.back() + static_cast<int>(v.model.contacts.size()));
    slot_.assign(pc.contacts().size(), -1);
    // Rayleigh damping is diagonal in the mass-normalised modes (Φᵀ(a0 M + a1 K)Φ = a0 I + a1 Ω²), but
    // Φᵀ C Φ computed in floating point keeps off-diagonal round-off (7e-11 against a largest diagonal of
    // 17 on the reference case). Exactly diagonal: the residual uses the diagonal alone. Either way the
    // iterative solve preconditions with the diagonal D of S0 (TMDs aside) and applies the off-diagonal
    // part C_off, so it solves the same system as the dense path.
    const MatrixXd& cm = pc.modal_damping();
    damping_off_ = cm - MatrixXd(cm.diagonal().asDiagonal());
    const double off = damping_off_.cwiseAbs().maxCoeff();
    diagonal_ = off <= 1e-12 * std::max(1e-300, cm.diagonal().cwiseAbs().maxCoeff());
    modal_damping_diagonal_ = cm.diagonal();
  }

  Index size() const override { return n_modes_ + n_vehicle_dofs_ + n_tmds_; }
  int step_of(double t) const { return static_cast<int>(std::lround(t / pc_.time_step_s())); }

  void solve_acceleration(double t, double c_d, double c_v, const VectorXd& d, const VectorXd& v,
                          VectorXd& a) override {
    set_coefficients(c_d, c_v);
    const int n = step_of(t);
    const int nm = n_modes_;
    const auto& contacts = pc_.contacts();
    const auto& offsets = pc_.vehicle_offsets();
    const auto& vehicles = pc_.traffic().vehicles;
    const auto eta_d = d.head(nm), eta_v = v.head(nm);

    // Bridge residual g_b = f − C_m ṽ − Ω² d̃, then the contact and TMD coupling terms.
    g_b_ = pc_.modal_load(n);
    if (diagonal_)
      g_b_ -= modal_damping_diagonal_.cwiseProduct(eta_v);
    else
      g_b_.noalias() -= pc_.modal_damping() * eta_v;
    g_b_ -= pc_.omega_squared().cwiseProduct(eta_d);

    const int count = pc_.active_count(n);
    const int* ids = pc_.active_ids(n);
    const Eigen::Map<const MatrixXd> rows(pc_.active_modal_rows(n), nm, count);
    phi_d_.resize(count);
    phi_v_.resize(count);
    for (int i = 0; i < count; ++i) {
      slot_[ids[i]] = i;
      phi_d_(i) = rows.col(i).dot(eta_d);
      phi_v_(i) = rows.col(i).dot(eta_v);
    }
    // Vehicle right-hand sides g_q = f_q − C_v ṽ − K_v d̃ + Σ_on (k φ·d̃ + c φ·ṽ) e_j.
    g_q_.resize(n_vehicle_dofs_);
    for (std::size_t vi = 0; vi < vehicles.size(); ++vi) {
      const VehicleModel& model = vehicles[vi].model;
      const int off = offsets[vi], nv = model.num_dofs();
      if (nv == 0) continue;
      g_q_.segment(off, nv).noalias() = -model.damping * v.segment(nm + off, nv);
      g_q_.segment(off, nv).noalias() -= model.stiffness * d.segment(nm + off, nv);
    }
    for (int g = 0; g < static_cast<int>(contacts.size()); ++g) {
      const ContactInfo& c = contacts[g];
      if (c.dof < 0) continue;
      const int j = offsets[c.vehicle] + c.dof;
      const double r = pc_.road_m(n, g), rdot = pc_.road_rate_m_s(n, g);
      g_q_(j) += c.stiffness_n_m * r + c.damping_n_s_m * rdot;
      const int i = slot_[g];
      if (i < 0) continue;
      g_q_(j) += c.stiffness_n_m * phi_d_(i) + c.damping_n_s_m * phi_v_(i);
      // Deck side: −[k (φ·d̃ − d̃_j + r) + c (φ·ṽ − ṽ_j + ṙ)] φ.
      const double rho =
          c.stiffness_n_m * (phi_d_(i) - d(nm + j) + r) + c.damping_n_s_m * (phi_v_(i) - v(nm + j) + rdot);
      g_b_.noalias() -= rho * rows.col(i);
    }
    // Condensation: W = U H per vehicle group, S += W Uᵀ; g_S = g_b + Σ κ φ (P g_q)_j.
    g_s_ = g_b_;
    y_.resize(n_vehicle_dofs_);
    for (std::size_t vi = 0; vi < vehicles.size(); ++vi) {
      const int off = offsets[vi], nv = vehicles[vi].model.num_dofs();
      if (nv > 0) y_.segment(off, nv).noalias() = blocks_[vi].inverse * g_q_.segment(off, nv);
    }
    h_step_.setZero(count, count);
    for (int i0 = 0; i0 < count;) {
      const int vi = contacts[ids[i0]].vehicle;
      int i1 = i0;
      while (i1 < count && contacts[ids[i1]].vehicle == vi) ++i1;
      const VehicleBlocks& b = blocks_[vi];
      const int base = contact_begin_[vi];
      for (int p = i0; p < i1; ++p) {
        for (int q = i0; q < i1; ++q) h_step_(p, q) = b.h_full(ids[p] - base, ids[q] - base);
        const ContactInfo& c = contacts[ids[p]];
        if (c.dof >= 0) g_s_.noalias() += (b.kappa(ids[p] - base) * y_(offsets[vi] + c.dof)) * rows.col(p);
      }
      i0 = i1;
    }
    // TMDs: g_z = −k (d̃_z − ψ·d̃) − c (ṽ_z − ψ·ṽ); deck gets −g_z ψ; g_S += τ ψ g_z / (m + τ).
    g_z_.resize(n_tmds_);
    for (int t = 0; t < n_tmds_; ++t) {
      const Tmd& tmd = tmds_[t];
      const int z = nm + n_vehicle_dofs_ + t;
      const double rel_d = d(z) - psi_.col(t).dot(eta_d), rel_v = v(z) - psi_.col(t).dot(eta_v);
      g_z_(t) = -tmd.stiffness_n_m * rel_d - tmd.damping_n_s_m * rel_v;
      g_s_ += (-g_z_(t) + tau_(t) * g_z_(t) / (tmd.mass_kg + tau_(t))) * psi_.col(t);
    }
    auto a_eta = a.head(nm);
    if (!solve_iteratively(rows, count, a_eta)) solve_directly(rows, count, a_eta, t);
    // Back-substitution: a_q = P (g_q + Σ_on κ (φ·a_η) e_j), a_z = (g_z + τ ψ·a_η) / (m + τ).
    for (int i = 0; i < count; ++i) {
      const ContactInfo& c = contacts[ids[i]];
      if (c.dof >= 0)
        g_q_(offsets[c.vehicle] + c.dof) +=
            blocks_[c.vehicle].kappa(ids[i] - contact_begin_[c.vehicle]) * rows.col(i).dot(a_eta);
    }
    for (std::size_t vi = 0; vi < vehicles.size(); ++vi) {
      const int off = offsets[vi], nv = vehicles[vi].model.num_dofs();
      if (nv > 0) a.segment(nm + off, nv).noalias() = blocks_[vi].inverse * g_q_.segment(off, nv);
    }
    for (int t = 0; t < n_tmds_; ++t)
      a(nm + n_vehicle_dofs_ + t) =
          (g_z_(t) + tau_(t) * psi_.col(t).dot(a_eta)) / (tmds_[t].mass_kg + tau_(t));
    for (int i = 0; i < count; ++i) slot_[ids[i]] = -1;
  }

  const Eigen::MatrixXd& psi() const { return psi_; }
  /// Steps whose condensed system was solved by the dense Cholesky fallback.
  int direct_solves() const { return direct_solves_; }

 private:
  /// q = S p with S = D + c_v C_off + U H Uᵀ + Σ_t s_t ψ_t ψ_tᵀ (D the diagonal of S0 without the TMDs,
  /// C_off the off-diagonal part of the modal damping, left out when it is exactly diagonal).
  void apply(const Eigen::Map<const MatrixXd>& rows, int count, const VectorXd& p, VectorXd& q) {
    q = d_diag_.cwiseProduct(p);
    if (!diagonal_) q.noalias() += damping_off_scaled_ * p;
    if (count > 0) {
      t_.noalias() = rows.transpose() * p;
      u_.noalias() = h_step_ * t_;
      q.noalias() += rows * u_;
    }
    if (n_tmds_ > 0) {
      v_.noalias() = psi_.transpose() * p;
      q.noalias() += psi_ * tmd_scale_.cwiseProduct(v_);
    }
  }

  /// Preconditioned conjugate gradients on S a = g_S, preconditioner D (Saad, "Iterative Methods for
  /// Sparse Linear Systems", 2003, Alg. 9.1). S = D (I + small low-rank + the round-off-sized C_off), so a
  /// few iterations reach ‖r‖ ≤ 1e-14 ‖g‖: the solution is the exact condensed one to machine precision
  /// (on the reference case it differs from the Cholesky solution by ≤ 2e-14 relative in every history).
  /// Returns false (caller falls back to Cholesky) if that does not happen within 50 iterations.
  template <class Out>
  bool solve_iteratively(const Eigen::Map<const MatrixXd>& rows, int count, Out& a_eta) {
    const double tolerance = 1e-14 * g_s_.norm();
    x_ = g_s_.cwiseQuotient(d_diag_);
    apply(rows, count, x_, q_);
    r_ = g_s_ - q_;
    z_ = r_.cwiseQuotient(d_diag_);
    p_ = z_;
    double rz = r_.dot(z_);
    for (int it = 0; it < 50; ++it) {
      if (r_.norm() <= tolerance) {
        a_eta = x_;
        return true;
      }
      apply(rows, count, p_, q_);
      const double alpha = rz / p_.dot(q_);
      x_ += alpha * p_;
      r_ -= alpha * q_;
      z_ = r_.cwiseQuotient(d_diag_);
      const double rz_new = r_.dot(z_);
      p_ = z_ + (rz_new / rz) * p_;
      rz = rz_new;
    }
    if (r_.norm() <= tolerance) {
      a_eta = x_;
      return true;
    }
    return false;
  }

  /// Dense path: S = S0 + U H Uᵀ assembled (lower triangle) and Cholesky-factorised.
  template <class Out>
  void solve_directly(const Eigen::Map<const MatrixXd>& rows, int count, Out& a_eta, double t) {
    ++direct_solves_;
    s_ = s0_;
    if (count > 0) {
      work_.noalias() = rows * h_step_;
      s_.triangularView<Eigen::Lower>() += work_ * rows.transpose();
    }
    llt_.compute(s_);
    if (llt_.info() != Eigen::Success)
      throw std::runtime_error(
          "fast solver: the condensed matrix is not positive definite at t = " + std::to_string(t) + " s");
    a_eta = llt_.solve(g_s_);
  }
  void set_coefficients(double c_d, double c_v) {
    if (have_coefficients_ && c_d == c_d_ && c_v == c_v_) return;
    have_coefficients_ = true;
    c_d_ = c_d;
    c_v_ = c_v;
    const auto& vehicles = pc_.traffic().vehicles;
    blocks_.resize(vehicles.size());
    for (std::size_t vi = 0; vi < vehicles.size(); ++vi) {
      const VehicleModel& m = vehicles[vi].model;
      VehicleBlocks& b = blocks_[vi];
      const int nv = m.num_dofs(), nc = static_cast<int>(m.contacts.size());
      if (nv > 0) b.inverse = (m.mass + c_v * m.damping + c_d * m.stiffness).inverse();
      b.kappa.resize(nc);
      b.h_full = MatrixXd::Zero(nc, nc);
      for (int i = 0; i < nc; ++i) {
        const VehicleContact& ci = m.contacts[i];
        b.kappa(i) = c_d * ci.stiffness_n_m + c_v * ci.damping_n_s_m;
        b.h_full(i, i) = ci.rigid_mass_kg + b.kappa(i);
      }
      for (int i = 0; i < nc; ++i)
        for (int j = 0; j < nc; ++j)
          if (m.contacts[i].dof >= 0 && m.contacts[j].dof >= 0)
            b.h_full(i, j) -= b.kappa(i) * b.kappa(j) * b.inverse(m.contacts[i].dof, m.contacts[j].dof);
    }
    // S0 = I + c_v Φᵀ C Φ + c_d Ω² + Σ_t τ m/(m + τ) ψ ψᵀ (lower triangle used).
    const int nm = n_modes_;
    s0_ = MatrixXd::Identity(nm, nm) + c_v * pc_.modal_damping();
    s0_.diagonal() += c_d * pc_.omega_squared();
    d_diag_ = s0_.diagonal();
    if (!diagonal_) damping_off_scaled_ = c_v * damping_off_;
    tau_.resize(n_tmds_);
    tmd_scale_.resize(n_tmds_);
    for (int t = 0; t < n_tmds_; ++t) {
      tau_(t) = c_d * tmds_[t].stiffness_n_m + c_v * tmds_[t].damping_n_s_m;
      tmd_scale_(t) = tau_(t) * tmds_[t].mass_kg / (tmds_[t].mass_kg + tau_(t));
      s0_.noalias() += tmd_scale_(t) * psi_.col(t) * psi_.col(t).transpose();
    }
  }

  const PreparedCase& pc_;
  const std::vector<Tmd>& tmds_;
  int n_modes_ = 0, n_vehicle_dofs_ = 0, n_tmds_ = 0;
  MatrixXd psi_;
  std::vector<int> contact_begin_;
  std::vector<int> slot_;
  bool have_coefficients_ = false;
  double c_d_ = 0, c_v_ = 0;
  std::vector<VehicleBlocks> blocks_;
  bool diagonal_ = false;
  int direct_solves_ = 0;
  VectorXd modal_damping_diagonal_, d_diag_, tmd_scale_;
  MatrixXd damping_off_, damping_off_scaled_;  ///< C_off and c_v C_off (unused when diagonal_)
  MatrixXd s0_, s_, work_, h_step_;
  VectorXd tau_, g_b_, g_s_, g_q_, g_z_, y_, phi_d_, phi_v_;
  VectorXd x_, r_, z_, p_, q_, t_, u_, v_;
  Eigen::LLT<MatrixXd> llt_;
};

}  // namespace

SimulationResult simulate_fast(const PreparedCase& pc, const std::vector<Tmd>& tmds,
                               const SimulationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  validate_tmds(tmds, pc.bridge());
  FastSystem system(pc, tmds);
  NewmarkIntegrator integrator(system, options.newmark);
  const int nm = pc.num_modes();
  const int nq = pc.vehicle_offsets().back();
  const int nt = static_cast<int>(tmds.size());
  const auto& contacts = pc.contacts();
  const auto& vehicles = pc.traffic().vehicles;
  const int nc = static_cast<int>(contacts.size());
  const int np = static_cast<int>(pc.outputs().size());

  // Initial state: bridge at rest, undeformed; each vehicle in static equilibrium on its contacts' road.
  VectorXd d0 = VectorXd::Zero(system.size()), v0 = VectorXd::Zero(system.size());
  set_vehicle_equilibrium(pc, nm, d0);
  integrator.initialize(0.0, d0, v0);

  SimulationResult result;
  result.solver = "fast";
  result.num_modes = nm;
  result.time_step_s = pc.time_step_s();
  ResultRecorder recorder(result, options.record, np, nt, nc);
  label_result(pc, result);
  MatrixXd out_rows(nm, np);
  for (int o = 0; o < np; ++o) out_rows.col(o) = pc.modal_row(pc.outputs()[o].s_m, pc.outputs()[o].e_m);
  std::vector<double> w(np), acc(np), w_sta(np), stroke(nt), force(nc);
  std::vector<int> slot(nc, -1);
  double work_j = 0;
  VectorXd d_prev, f_prev;

  auto record = [&](int n) {
    const VectorXd& d = integrator.displacement();
    const VectorXd& v = integrator.velocity();
    const VectorXd& a = integrator.acceleration();
    const auto eta = d.head(nm), eta_v = v.head(nm), eta_a = a.head(nm);
    for (int o = 0; o < np; ++o) {
      w[o] = out_rows.col(o).dot(eta);
      acc[o] = out_rows.col(o).dot(eta_a);
      w_sta[o] = pc.static_history(o)[static_cast<std::size_t>(n)];
    }
    for (int t = 0; t < nt; ++t) stroke[t] = d(nm + nq + t) - system.psi().col(t).dot(eta);
    const int count = pc.active_count(n);
    const int* ids = pc.active_ids(n);
    const Eigen::Map<const MatrixXd> rows(pc.active_modal_rows(n), nm, count);
    for (int i = 0; i < count; ++i) slot[ids[i]] = i;
    double kinetic = 0, strain = 0;
    for (int g = 0; g < nc; ++g) {
      const ContactInfo& c = contacts[g];
      const int i = slot[g];
      double wc = pc.road_m(n, g), wc_v = pc.road_rate_m_s(n, g), wc_a = 0;
      if (i >= 0) {
        wc += rows.col(i).dot(eta);
        wc_v += rows.col(i).dot(eta_v);
        wc_a = rows.col(i).dot(eta_a);
      }
      double f = c.static_load_n + c.rigid_mass_kg * wc_a;
      if (c.dof >= 0) {
        const int j = nm + pc.vehicle_offsets()[c.vehicle] + c.dof;
        f -= c.stiffness_n_m * (d(j) - wc) + c.damping_n_s_m * (v(j) - wc_v);
        if (options.record.energy)
          strain += 0.5 * c.stiffness_n_m * ((d(j) - wc) * (d(j) - wc) - d(j) * d(j));
      }
      if (options.record.energy && i >= 0) kinetic += 0.5 * c.rigid_mass_kg * wc_v * wc_v;
      force[g] = f;
    }
    for (int i = 0; i < count; ++i) slot[ids[i]] = -1;
    recorder.record(pc.time_s(n), w.data(), acc.data(), w_sta.data(), stroke.data(), force.data());
    if (options.record.energy) {
      // Bridge: ½ η̇ᵀη̇ + ½ ηᵀΩ²η; vehicles: ½ q̇ᵀM q̇ + ½ qᵀK q with the tyre term ½ k q_j² of K replaced
      // by ½ k (q_j − w_c)² above; TMDs: ½ m ż² + ½ k (z − ψ·η)².
      kinetic += 0.5 * eta_v.squaredNorm();
      strain += 0.5 * eta.dot(pc.omega_squared().cwiseProduct(eta));
      for (std::size_t vi = 0; vi < vehicles.size(); ++vi) {
        const VehicleModel& m = vehicles[vi].model;
        const int off = nm + pc.vehicle_offsets()[vi], nv = m.num_dofs();
        if (nv == 0) continue;
        kinetic += 0.5 * v.segment(off, nv).dot(m.mass * v.segment(off, nv));
        strain += 0.5 * d.segment(off, nv).dot(m.stiffness * d.segment(off, nv));
      }
      for (int t = 0; t < nt; ++t) {
        kinetic += 0.5 * tmds[t].mass_kg * v(nm + nq + t) * v(nm + nq + t);
        strain += 0.5 * tmds[t].stiffness_n_m * stroke[t] * stroke[t];
      }
      const VectorXd f_now = pc.modal_load(n);
      if (n > 0) work_j += (eta - d_prev).dot(0.5 * (f_prev + f_now));
      d_prev = eta;
      f_prev = f_now;
      result.energy.kinetic_j.push_back(kinetic);
      result.energy.strain_j.push_back(strain);
      result.energy.external_work_j.push_back(work_j);
    }
  };

  record(0);
  for (int n = 1; n <= pc.num_steps(); ++n) {
    integrator.step(pc.time_step_s());
    record(n);
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tmdopt::vbtmd
