// Reference coupled solver: the bridge in its physical DOFs, the coupled M, C, K assembled sparse at every
// step (coupled_solver.hpp gives the block system), M + γΔt C + βΔt² K factorised by SimplicialLDLT.
#include <chrono>
#include <stdexcept>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "vbtmd/coupled_solver.hpp"

namespace tmdopt::vbtmd {

namespace {

using Eigen::Index;
using Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;

void append(std::vector<Triplet>& out, const SparseMatrix& m, Index offset, double scale) {
  for (int k = 0; k < m.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(m, k); it; ++it)
      out.emplace_back(it.row() + offset, it.col() + offset, scale * it.value());
}

class ReferenceSystem final : public SecondOrderSystem {
 public:
  ReferenceSystem(const PreparedCase& pc, const std::vector<Tmd>& tmds) : pc_(pc), tmds_(tmds) {
    const BridgeModel& bridge = pc.bridge();
    nb_ = static_cast<int>(bridge.num_dofs());
    nq_ = pc.vehicle_offsets().back();
    nt_ = static_cast<int>(tmds.size());
    const Index n = size();
    for (const Tmd& t : tmds) tmd_rows_.push_back(bridge.vertical_row(t.s_m, t.e_m));
    // Constant parts: bridge, vehicles (tyres to ground included), TMDs with their coupling.
    std::vector<Triplet> m, c, k;
    append(m, bridge.mass(), 0, 1.0);
    append(c, bridge.rayleigh_damping(), 0, 1.0);
    append(k, bridge.stiffness(), 0, 1.0);
    const auto& vehicles = pc.traffic().vehicles;
    for (std::size_t vi = 0; vi < vehicles.size(); ++vi) {
      const VehicleModel& model = vehicles[vi].model;
      const int off = nb_ + pc.vehicle_offsets()[vi];
      for (int i = 0; i < model.num_dofs(); ++i)
        for (int j = 0; j < model.num_dofs(); ++j) {
          if (model.mass(i, j) != 0) m.emplace_back(off + i, off + j, model.mass(i, j));
          if (model.damping(i, j) != 0) c.emplace_back(off + i, off + j, model.damping(i, j));
          if (model.stiffness(i, j) != 0) k.emplace_back(off + i, off + j, model.stiffness(i, j));
        }
    }
    for (int t = 0; t < nt_; ++t) {
      const int z = nb_ + nq_ + t;
      m.emplace_back(z, z, tmds[t].mass_kg);
      add_spring(k, tmd_rows_[t], z, tmds[t].stiffness_n_m);
      add_spring(c, tmd_rows_[t], z, tmds[t].damping_n_s_m);
    }
    m0_.resize(n, n);
    c0_.resize(n, n);
    k0_.resize(n, n);
    m0_.setFromTriplets(m.begin(), m.end());
    c0_.setFromTriplets(c.begin(), c.end());
    k0_.setFromTriplets(k.begin(), k.end());
  }

  Index size() const override { return nb_ + nq_ + nt_; }
  int nb() const { return nb_; }
  const std::vector<DeckRow>& tmd_rows() const { return tmd_rows_; }

  void solve_acceleration(double t, double c_d, double c_v, const VectorXd& d, const VectorXd& v,
                          VectorXd& a) override {
    const int n = static_cast<int>(std::lround(t / pc_.time_step_s()));
    if (!have_coefficients_ || c_d != c_d_ || c_v != c_v_) {
      have_coefficients_ = true;
      c_d_ = c_d;
      c_v_ = c_v;
      a0_ = m0_ + c_v * c0_ + c_d * k0_;
    }
    const BridgeModel& bridge = pc_.bridge();
    const auto& contacts = pc_.contacts();
    const auto& offsets = pc_.vehicle_offsets();
    // g = f − C0 ṽ − K0 d̃, then the contact terms.
    VectorXd g = VectorXd::Zero(size());
    g.head(nb_) = pc_.physical_load(n);
    g.noalias() -= c0_ * v;
    g.noalias() -= k0_ * d;
    contact_triplets_.clear();
    for (int gi = 0; gi < static_cast<int>(contacts.size()); ++gi) {
      const ContactInfo& c = contacts[gi];
      const double r = pc_.road_m(n, gi), rdot = pc_.road_rate_m_s(n, gi);
      const int j = c.dof >= 0 ? nb_ + offsets[c.vehicle] + c.dof : -1;
      if (j >= 0) g(j) += c.stiffness_n_m * r + c.damping_n_s_m * rdot;
      const DeckPosition pos = pc_.contact_position(n, gi);
      if (!pos.on_deck) continue;
      const DeckRow row = bridge.vertical_row(pos.s_m, pos.e_m);
      const double kappa = c_d * c.stiffness_n_m + c_v * c.damping_n_s_m;
      for (const auto& [p, ap] : row.terms)
        for (const auto& [q, aq] : row.terms)
          contact_triplets_.emplace_back(p, q, (c.rigid_mass_kg + kappa) * ap * aq);
      if (j < 0) continue;
      for (const auto& [p, ap] : row.terms) {
        contact_triplets_.emplace_back(p, j, -kappa * ap);
        contact_triplets_.emplace_back(j, p, -kappa * ap);
      }
      const double nd = row.dot(d.head(nb_)), nv = row.dot(v.head(nb_));
      g(j) += c.stiffness_n_m * nd + c.damping_n_s_m * nv;
      const double rho = c.stiffness_n_m * (nd - d(j) + r) + c.damping_n_s_m * (nv - v(j) + rdot);
      for (const auto& [p, ap] : row.terms) g(p) -= rho * ap;
    }
    SparseMatrix a_c(size(), size());
    a_c.setFromTriplets(contact_triplets_.begin(), contact_triplets_.end());
    const SparseMatrix a_total = a0_ + a_c;
    if (!same_pattern(a_total)) {
      ldlt_.analyzePattern(a_total);
      ++analyses_;
    }
    ldlt_.factorize(a_total);
    if (ldlt_.info() != Eigen::Success)
      throw std::runtime_error("reference solver: factorisation failed at t = " + std::to_string(t) + " s");
    a = ldlt_.solve(g);
  }

  int analyses() const { return analyses_; }

 private:
  static void add_spring(std::vector<Triplet>& out, const DeckRow& row, int z, double k) {
    // ½ k (z − N u)²: k NᵀN on the bridge block, −k Nᵀ coupling, k on z.
    for (const auto& [p, ap] : row.terms) {
      for (const auto& [q, aq] : row.terms) out.emplace_back(p, q, k * ap * aq);
      out.emplace_back(p, z, -k * ap);
      out.emplace_back(z, p, -k * ap);
    }
    out.emplace_back(z, z, k);
  }

  bool same_pattern(const SparseMatrix& m) {
    const bool same = static_cast<Index>(outer_.size()) == m.outerSize() + 1 &&
                      static_cast<Index>(inner_.size()) == m.nonZeros() &&
                      std::equal(outer_.begin(), outer_.end(), m.outerIndexPtr()) &&
                      std::equal(inner_.begin(), inner_.end(), m.innerIndexPtr());
    if (!same) {
      outer_.assign(m.outerIndexPtr(), m.outerIndexPtr() + m.outerSize() + 1);
      inner_.assign(m.innerIndexPtr(), m.innerIndexPtr() + m.nonZeros());
    }
    return same;
  }

  const PreparedCase& pc_;
  const std::vector<Tmd>& tmds_;
  int nb_ = 0, nq_ = 0, nt_ = 0;
  std::vector<DeckRow> tmd_rows_;
  SparseMatrix m0_, c0_, k0_, a0_;
  bool have_coefficients_ = false;
  double c_d_ = 0, c_v_ = 0;
  std::vector<Triplet> contact_triplets_;
  std::vector<int> outer_, inner_;
  Eigen::SimplicialLDLT<SparseMatrix> ldlt_;
  int analyses_ = 0;
};

}  // namespace

SimulationResult simulate_reference(const PreparedCase& pc, const std::vector<Tmd>& tmds,
                                    const SimulationOptions& options) {
  if (options.record.energy)
    throw std::invalid_argument("simulate: energy bookkeeping is implemented by the fast solver only");
  const auto start = std::chrono::steady_clock::now();
  validate_tmds(tmds, pc.bridge());
  ReferenceSystem system(pc, tmds);
  NewmarkIntegrator integrator(system, options.newmark);
  const BridgeModel& bridge = pc.bridge();
  const int nb = system.nb();
  const int nq = pc.vehicle_offsets().back();
  const int nt = static_cast<int>(tmds.size());
  const auto& contacts = pc.contacts();
  const int nc = static_cast<int>(contacts.size());
  const int np = static_cast<int>(pc.outputs().size());

  VectorXd d0 = VectorXd::Zero(system.size()), v0 = VectorXd::Zero(system.size());
  set_vehicle_equilibrium(pc, nb, d0);
  integrator.initialize(0.0, d0, v0);

  SimulationResult result;
  result.solver = "reference";
  result.num_modes = nb;
  result.time_step_s = pc.time_step_s();
  ResultRecorder recorder(result, options.record, np, nt, nc);
  label_result(pc, result);
  std::vector<DeckRow> out_rows;
  for (const OutputPoint& p : pc.outputs()) out_rows.push_back(bridge.vertical_row(p.s_m, p.e_m));
  std::vector<double> w(np), acc(np), w_sta(np), stroke(nt), force(nc);
  auto record = [&](int n) {
    const VectorXd& d = integrator.displacement();
    const VectorXd& v = integrator.velocity();
    const VectorXd& a = integrator.acceleration();
    const VectorXd u = d.head(nb), u_v = v.head(nb), u_a = a.head(nb);
    for (int o = 0; o < np; ++o) {
      w[o] = out_rows[o].dot(u);
      acc[o] = out_rows[o].dot(u_a);
      w_sta[o] = pc.static_history(o)[static_cast<std::size_t>(n)];
    }
    for (int t = 0; t < nt; ++t) stroke[t] = d(nb + nq + t) - system.tmd_rows()[t].dot(u);
    for (int g = 0; g < nc; ++g) {
      const ContactInfo& c = contacts[g];
      double wc = pc.road_m(n, g), wc_v = pc.road_rate_m_s(n, g), wc_a = 0;
      const DeckPosition pos = pc.contact_position(n, g);
      if (pos.on_deck) {
        const DeckRow row = bridge.vertical_row(pos.s_m, pos.e_m);
        wc += row.dot(u);
        wc_v += row.dot(u_v);
        wc_a = row.dot(u_a);
      }
      double f = c.static_load_n + c.rigid_mass_kg * wc_a;
      if (c.dof >= 0) {
        const int j = nb + pc.vehicle_offsets()[c.vehicle] + c.dof;
        f -= c.stiffness_n_m * (d(j) - wc) + c.damping_n_s_m * (v(j) - wc_v);
      }
      force[g] = f;
    }
    recorder.record(pc.time_s(n), w.data(), acc.data(), w_sta.data(), stroke.data(), force.data());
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
