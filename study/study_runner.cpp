#include "study/study_runner.hpp"

#include "optim/child_process.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <ostream>

#include "optim/distributed_jobs.hpp"
#include "optim/json_io.hpp"
#include "optim/progress.hpp"
#include "optim/registry.hpp"
#include "optim/signal_cleanup.hpp"
#include "problems/den_hartog_view.hpp"
#include "problems/vbtmd_simulated_case.hpp"
#include "provenance/provenance.hpp"
#include "study/fixed_variables_problem.hpp"
#include "study/method_run.hpp"
#include "study/method_run_codec.hpp"
#include "study/response_recorder.hpp"
#include "study/spectrum.hpp"
#include "study/study_outputs.hpp"
#include "study/table3.hpp"

namespace tmdopt::study {

namespace {

using problems::CaseHistories;
using problems::CaseOverrides;
using problems::SimulatedCase;
using problems::StaticEnvelope;
using problems::VbtmdOptions;
using problems::VbtmdProblem;

using Json = nlohmann::json;
using ToDesign = std::function<optim::Point(const optim::Point&)>;

const ToDesign kIdentity = [](const optim::Point& x) { return x; };

/// Everything the sections share.
struct Context {
  const StudyConfig& config;
  const StudyOptions& options;
  std::ostream& log;
  optim::Progress& progress;
  std::shared_ptr<const SimulatedCase> design_case;  // the case file as given (speed, class, seed)
  std::shared_ptr<const ResponseRecorder> table;     // n-TMD problem on config.box (Table 3 instance)
  const parallel::Communicator& ranks;               // the MPI job's ranks (one: this process alone)
  Json study = Json::object();
  bool root() const { return ranks.is_root(); }
};

/// Rank 0 writes every figure; the other ranks write nothing.
void write_figure_on_root(const Context& ctx, const std::string& name, const Json& json,
                          const CsvTable& csv) {
  if (ctx.root()) write_figure(ctx.options.out_dir, name, json, csv);
}

VbtmdOptions problem_options(const StudyConfig& c, std::size_t tmds, const Range& mu, const Range& alpha,
                             const Range& zeta, double mu0) {
  VbtmdOptions o;
  o.case_name = c.case_name;
  o.tmds = tmds;
  o.mu_min = mu.lower;
  o.mu_max = mu.upper;
  o.alpha_min = alpha.lower;
  o.alpha_max = alpha.upper;
  o.zeta_min = zeta.lower;
  o.zeta_max = zeta.upper;
  o.mu0 = std::clamp(mu0, mu.lower, mu.upper);
  return o;
}

std::shared_ptr<const ResponseRecorder> make_recorder(const Context& ctx, const VbtmdOptions& o,
                                                      const std::string& name) {
  auto p = std::make_shared<const VbtmdProblem>(
      o, std::vector<std::shared_ptr<const problems::TmdCaseModel>>{ctx.design_case}, name);
  return std::make_shared<const ResponseRecorder>(p);
}

/// D_z, the best D_z so far, the design variables and the recorded A_z along a run (one entry per
/// evaluation, in order: entry k-1 is evaluation k). The study's objective is D_z in mm.
Json path_json(const MethodRun& run, const ResponseRecorder& rec, const ToDesign& to_design) {
  Json f = Json::array(), best = Json::array(), xs = Json::array(), acc = Json::array();
  for (const auto& e : run.result.trace) {
    f.push_back(e.f);
    best.push_back(e.best_f);
    const optim::Point d = to_design(e.x);
    xs.push_back(d);
    const auto r = rec.recorded(d);
    acc.push_back(r ? r->acceleration_m_s2 : std::numeric_limits<double>::quiet_NaN());
  }
  return {{"label", run.label + (run.seed != 0 ? " seed " + std::to_string(run.seed) : "")},
          {"seed", run.seed},
          {"peak_displacement_mm", f},
          {"best_peak_displacement_mm", best},
          {"x", xs},
          {"peak_acceleration_m_s2", acc},
          {"evaluations", run.result.evaluations},
          {"unique_evaluations", run.result.unique_evaluations}};
}

// A variable's CSV column: the distributed problems' "mu" is the TOTAL mass ratio of the n TMDs, so its
// column says so (mu_total); the independent layout's mu_k (TMD k's own), alpha and zeta keep their names.
std::string csv_column(const std::string& variable) {
  return variable == "mu" ? "mu_total" : variable;
}

CsvTable path_csv(const Json& runs, const std::vector<std::string>& variable_names) {
  std::size_t dim = 0;
  for (const Json& p : runs)
    for (const Json& x : p["x"]) dim = std::max(dim, x.size());
  // run: 1-based position in the JSON's runs list; evaluation: 1-based, as everywhere.
  CsvTable t{{"run", "evaluation", "peak_displacement_mm", "best_peak_displacement_mm"}, {}};
  for (std::size_t k = 0; k < dim; ++k)
    t.header.push_back(k < variable_names.size() ? csv_column(variable_names[k])
                                                 : "x" + std::to_string(k + 1));
  t.header.push_back("peak_acceleration_m_s2");
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Json& p = runs[r];
    for (std::size_t i = 0; i < p["peak_displacement_mm"].size(); ++i) {
      std::vector<double> row{static_cast<double>(r + 1), static_cast<double>(i + 1),
                              p["peak_displacement_mm"][i].get<double>(),
                              p["best_peak_displacement_mm"][i].get<double>()};
      for (std::size_t k = 0; k < dim; ++k)
        row.push_back(k < p["x"][i].size() ? p["x"][i][k].get<double>()
                                           : std::numeric_limits<double>::quiet_NaN());
      row.push_back(p["peak_acceleration_m_s2"][i].is_number() ? p["peak_acceleration_m_s2"][i].get<double>()
                                                               : std::numeric_limits<double>::quiet_NaN());
      t.rows.push_back(std::move(row));
    }
  }
  return t;
}

MethodRequest request(const Context& ctx, const std::string& label, const std::string& spec,
                      std::uint64_t seed, std::optional<optim::Point> start, const std::string& figure = "") {
  MethodRequest r;
  r.label = label;
  r.spec = spec;
  r.seed = seed;
  r.budget = ctx.config.comparison.budget;
  r.start = std::move(start);
  r.threads = ctx.options.threads;
  r.ranks = &ctx.ranks;  // one run on every rank, its batches spread; run_methods spreads whole runs instead
  r.figure = figure;
  r.journal = ctx.options.journal;
  return r;
}

// ---- 1. speed sweep (Figs 10–11) and 2. spectrum at the design speed (Fig 12; the case file's 50 km/h) ----

struct SweepPoint {
  std::string road_class;
  double speed_kmh = 0;
  std::uint64_t seed = 0;
  problems::PeakResponse peak;
  double static_peak_m = 0;
};

void section_speed_sweep(Context& ctx) {
  const SpeedSweepConfig& s = ctx.config.speed_sweep;
  std::vector<SweepPoint> points;
  for (const auto& k : s.road_classes)
    for (double v : s.speeds_kmh)
      for (std::uint64_t seed : s.seeds) points.push_back({k, v, seed, {}, 0});
  ctx.progress.begin("speed sweep: " + std::to_string(points.size()) + " simulations without TMD");
  // Each point is its own prepared case (speed and road change the traffic schedule and the profile),
  // one job each, spread over the ranks and their threads; rank 0 gets every point and goes on alone.
  struct Peaks {
    problems::PeakResponse peak;
    double static_peak_m = 0;
  };
  optim::DistributedJobs<Peaks> work;
  work.count = points.size();
  work.run = [&](std::size_t i) {
    if (const int sig = optim::stop_signal(); sig != 0) throw optim::StopRequested(sig);  // graceful stop
    CaseOverrides o;
    o.road_class = points[i].road_class;
    o.speed_kmh = points[i].speed_kmh;
    o.road_seed = points[i].seed;
    const auto c = SimulatedCase::make(ctx.config.case_name, o, ctx.design_case->modal_basis());
    return Peaks{c->untreated(), c->static_peak_displacement_m()};
  };
  work.encode = [](const Peaks& p) {
    parallel::ByteWriter w;
    w.put(p);
    return w.take();
  };
  work.decode = [](const std::string& bytes) { return parallel::ByteReader(bytes).get<Peaks>(); };
  work.deliver = [&](std::size_t i, Peaks&& p) {
    points[i].peak = p.peak;
    points[i].static_peak_m = p.static_peak_m;
    ctx.progress.add(1);
  };
  const optim::JobsTiming timing = optim::run_jobs(ctx.ranks, ctx.options.threads, work);
  if (!ctx.root()) return;
  if (ctx.ranks.size() > 1)
    ctx.log << "tmdopt study: speed sweep: " << timing.describe(points.size(), ctx.options.threads) << "\n";

  // IM = R_dyn / R_sta − 1 (paper Eq 12), R_sta the static peak at the same speed's traffic (quasi-static
  // passage: independent of speed), averaged over seeds.
  Json classes = Json::object();
  CsvTable csv{{"speed_kmh"}, {}};
  for (const auto& k : s.road_classes) csv.header.push_back("impact_factor_" + k);
  for (const auto& k : s.road_classes) csv.header.push_back("peak_displacement_mm_" + k);
  std::vector<std::vector<double>> im(s.road_classes.size()), peak(s.road_classes.size());
  for (std::size_t c = 0; c < s.road_classes.size(); ++c)
    for (std::size_t v = 0; v < s.speeds_kmh.size(); ++v) {
      double sum_im = 0, sum_peak = 0;
      for (const auto& p : points)
        if (p.road_class == s.road_classes[c] && p.speed_kmh == s.speeds_kmh[v]) {
          sum_im += p.peak.displacement_m / p.static_peak_m - 1.0;
          sum_peak += p.peak.displacement_m;
        }
      im[c].push_back(sum_im / s.seeds.size());
      peak[c].push_back(sum_peak / s.seeds.size());
    }
  for (std::size_t c = 0; c < s.road_classes.size(); ++c) {
    std::vector<double> mm(peak[c].size());
    for (std::size_t v = 0; v < mm.size(); ++v) mm[v] = peak[c][v] * 1e3;
    classes[s.road_classes[c]] = {{"impact_factor", im[c]}, {"peak_displacement_mm", mm}};
  }
  for (std::size_t v = 0; v < s.speeds_kmh.size(); ++v) {
    std::vector<double> row{s.speeds_kmh[v]};
    for (std::size_t c = 0; c < s.road_classes.size(); ++c) row.push_back(im[c][v]);
    for (std::size_t c = 0; c < s.road_classes.size(); ++c) row.push_back(peak[c][v] * 1e3);
    csv.rows.push_back(row);
  }
  // Resonant speeds: local maxima of the design class's IM curve (end points count), largest first.
  const std::size_t dc =
      std::find(s.road_classes.begin(), s.road_classes.end(), s.design_class) - s.road_classes.begin();
  std::vector<std::pair<double, double>> maxima;  // (IM, speed)
  const auto& curve = im[dc];
  for (std::size_t v = 0; v < curve.size(); ++v) {
    const bool left = v == 0 || curve[v] >= curve[v - 1];
    const bool right = v + 1 == curve.size() || curve[v] >= curve[v + 1];
    if (left && right) maxima.emplace_back(curve[v], s.speeds_kmh[v]);
  }
  std::sort(maxima.rbegin(), maxima.rend());
  std::vector<double> resonant;
  for (std::size_t i = 0; i < std::min<std::size_t>(2, maxima.size()); ++i)
    resonant.push_back(maxima[i].second);
  const double static_peak = points.front().static_peak_m;
  Json j{{"figure", "fig11"},
         {"speeds_kmh", s.speeds_kmh},
         {"classes", classes},
         {"seeds", s.seeds},
         {"static_peak_displacement_mm", static_peak * 1e3},
         {"design_class", s.design_class},
         {"resonant_speeds_kmh", resonant},
         {"paper_resonant_speeds_kmh", {50, 90}}};
  write_figure_on_root(ctx, "fig11_impact_factor", j, csv);
  ctx.study["speed_sweep"] = {{"resonant_speeds_kmh", resonant}, {"design_class", s.design_class}};

  const StaticEnvelope env = ctx.design_case->static_envelope(s.envelope_points);
  CsvTable ecsv{{"s_m", "min_displacement_mm", "max_displacement_mm"}, {}};
  for (std::size_t i = 0; i < env.s_m.size(); ++i)
    ecsv.rows.push_back({env.s_m[i], env.min_displacement_m[i] * 1e3, env.max_displacement_m[i] * 1e3});
  Json lo = Json::array(), hi = Json::array();
  for (std::size_t i = 0; i < env.s_m.size(); ++i) {
    lo.push_back(env.min_displacement_m[i] * 1e3);
    hi.push_back(env.max_displacement_m[i] * 1e3);
  }
  write_figure_on_root(ctx, "fig10_static_envelope",
                       {{"figure", "fig10"},
                        {"s_m", env.s_m},
                        {"min_displacement_mm", lo},
                        {"max_displacement_mm", hi},
                        {"supports_m", env.supports_m}},
                       ecsv);
}

/// The speeds of the case's vehicles (km/h), for the record.
Json vehicle_speeds_kmh(const SimulatedCase& c) {
  Json v = Json::array();
  for (const auto& tv : c.prepared().traffic().vehicles) v.push_back(tv.speed_m_s * 3.6);
  return v;
}

/// Half-width of the band around a mode's frequency that counts as that mode's spectral content (±5 %).
constexpr double kModeBand = 0.05;

void section_spectrum(Context& ctx) {
  // The spectrum of the design case itself (the paper: "Resonance speed is 50km/h under C-level road
  // condition. Bridge midspan spectrum curve response is calculated"): the case the TMDs are designed for.
  ctx.progress.begin("spectrum of the design case");
  const SimulatedCase& c = *ctx.design_case;
  const CaseHistories h = c.histories({});
  ctx.progress.add(1);
  // The total response is dominated by the quasi-static passage of the motorcade (its spectrum peaks at
  // the crossing and vehicle-spacing frequencies, below the first mode); the dynamic part
  // w_dyn = w − w_sta is what the TMD acts on.
  std::vector<double> dynamic(h.displacement_m.size());
  for (std::size_t i = 0; i < dynamic.size(); ++i)
    dynamic[i] = h.displacement_m[i] - h.static_displacement_m[i];
  const AmplitudeSpectrum sp = amplitude_spectrum(h.displacement_m, h.dt_s, 15.0);
  const AmplitudeSpectrum sd = amplitude_spectrum(dynamic, h.dt_s, 15.0);
  const double fpeak = peak_frequency_hz(sd, 0.5, 15.0);
  const double fpeak_total = peak_frequency_hz(sp, 0.0, 15.0);
  // The controlled mode: the mode with the most dynamic spectral content within ±5 % of its frequency.
  // (The largest peak itself may be a forcing frequency — v / spacing of the motorcade and its
  // harmonics — rather than a mode.)
  const std::vector<problems::ModeInfo> modes = c.modes();
  const problems::ModeInfo* controlled = nullptr;
  double controlled_amplitude = -1.0;
  Json jm = Json::array();
  for (const auto& m : modes) {
    const double a = band_peak_amplitude(sd, m.frequency_hz, kModeBand);
    jm.push_back({{"index", m.index},
                  {"frequency_hz", m.frequency_hz},
                  {"type", m.type},
                  {"dynamic_amplitude_mm", a * 1e3}});
    if (a > controlled_amplitude) controlled = &m, controlled_amplitude = a;
  }
  const Json cm = controlled ? Json{{"index", controlled->index},
                                    {"frequency_hz", controlled->frequency_hz},
                                    {"type", controlled->type},
                                    {"dynamic_amplitude_mm", controlled_amplitude * 1e3}}
                             : Json::object();
  CsvTable csv{{"frequency_hz", "displacement_amplitude_mm", "dynamic_displacement_amplitude_mm"}, {}};
  Json amp = Json::array(), damp = Json::array();
  for (std::size_t i = 0; i < sp.frequencies_hz.size(); ++i) {
    csv.rows.push_back({sp.frequencies_hz[i], sp.amplitudes[i] * 1e3, sd.amplitudes[i] * 1e3});
    amp.push_back(sp.amplitudes[i] * 1e3);
    damp.push_back(sd.amplitudes[i] * 1e3);
  }
  const Json& sweep = ctx.study["speed_sweep"];
  write_figure_on_root(ctx, "fig12_spectrum",
                       {{"figure", "fig12"},
                        {"case", c.label()},
                        {"speed_kmh", vehicle_speeds_kmh(c)},
                        {"sweep_resonant_speeds_kmh", sweep["resonant_speeds_kmh"]},
                        {"frequencies_hz", sp.frequencies_hz},
                        {"displacement_amplitude_mm", amp},
                        {"dynamic_displacement_amplitude_mm", damp},
                        {"peak_frequency_hz", fpeak},
                        {"total_peak_frequency_hz", fpeak_total},
                        {"mode_band_relative", kModeBand},
                        {"modes", jm},
                        {"controlled_mode", cm},
                        {"case_mode_frequency_hz", c.mode().frequency_hz}},
                       csv);
  ctx.study["spectrum"] = {{"peak_frequency_hz", fpeak}, {"controlled_mode", cm}};
}

// ---- 3. the single-variable DH method (Figs 13–15) ----

struct DhOutcome {
  MethodGroup group;  // one combined run: the three sweeps
  Json curves;        // per stage: x, f
};

DhOutcome dh_method(Context& ctx, std::size_t tmds, const std::string& label) {
  const DhMethodConfig& d = ctx.config.dh_method;
  const auto rec =
      make_recorder(ctx, problem_options(ctx.config, tmds, d.mu, d.alpha, d.zeta, ctx.config.mu0),
                    "vbtmd:case=" + ctx.config.case_name + ",tmds=" + std::to_string(tmds) + " (DH ranges)");
  const auto view = std::make_shared<const problems::DenHartogView>(rec, rec->problem().options().mu0,
                                                                    "vbtmd_dh:tmds=" + std::to_string(tmds));
  auto stage = [&](const optim::Problem& search, const ToDesign& to_design, const std::string& what,
                   std::size_t points) {
    MethodRequest r = request(ctx, label + ": " + what + " sweep", "sweep:points=" + std::to_string(points),
                              0, std::nullopt);
    r.budget = 0;  // the sweep stops itself after `points` evaluations
    return run_method(search, *rec, to_design, r, ctx.progress);
  };
  const MethodRun mu_run = stage(
      *view, [&](const optim::Point& x) { return view->inner_point(x); }, "mu (DH alpha, zeta)", d.mu_points);
  const double mu = mu_run.design[0];
  const problems::DenHartogPoint dh = problems::den_hartog_point(mu);
  const FixedVariablesProblem alpha_view(rec, {mu, std::nullopt, dh.zeta});
  const MethodRun alpha_run = stage(
      alpha_view, [&](const optim::Point& x) { return alpha_view.full_point(x); }, "alpha", d.alpha_points);
  const double alpha = alpha_run.design[1];
  const FixedVariablesProblem zeta_view(rec, {mu, alpha, std::nullopt});
  const MethodRun zeta_run = stage(
      zeta_view, [&](const optim::Point& x) { return zeta_view.full_point(x); }, "zeta", d.zeta_points);

  auto curve = [](const MethodRun& r, std::size_t var) {
    Json x = Json::array(), f = Json::array();
    for (const auto& e : r.result.trace) {
      x.push_back(e.x[0]);
      f.push_back(e.f);
    }
    return Json{{"x", x},
                {"peak_displacement_mm", f},
                {"best_x", r.design[var]},
                {"best_peak_displacement_mm", r.result.best_f},
                {"fixed", r.design}};
  };
  DhOutcome out;
  out.curves = {{"mu", curve(mu_run, 0)}, {"alpha", curve(alpha_run, 1)}, {"zeta", curve(zeta_run, 2)}};
  out.curves["mu"]["den_hartog_at_best"] = {{"alpha", dh.alpha}, {"zeta", dh.zeta}};
  // One Table 3 row for the whole method: its counts are the three sweeps' sums.
  MethodRun all = zeta_run;
  all.label = label;
  all.spec = "sweep(mu, DH) -> sweep(alpha) -> sweep(zeta)";
  for (const MethodRun* r : {&mu_run, &alpha_run}) {
    all.result.evaluations += r->result.evaluations;
    all.result.unique_evaluations += r->result.unique_evaluations;
    all.result.wall_time_s += r->result.wall_time_s;
  }
  all.result.trace.clear();
  out.group.label = label;
  out.group.runs.push_back(all);
  return out;
}

MethodGroup section_dh(Context& ctx) {
  const std::size_t n = ctx.config.tmds;
  const DhOutcome one = dh_method(ctx, 1, "DH single-variable (1 TMD)");
  DhOutcome many = one;
  if (n != 1) many = dh_method(ctx, n, "DH single-variable (" + std::to_string(n) + " TMDs)");
  // The paper's 3-TMD design from its 1-TMD result: each TMD μ/n and ζ/n (BRIEF §1: not the same damper).
  const MethodRun& best1 = one.group.runs.front();
  const optim::Point paper_split{best1.design[0], best1.design[1], best1.design[2] / n};
  const problems::PeakResponse paper_resp = ctx.table->response(paper_split);
  const problems::PeakResponse same_resp = ctx.table->response(best1.design);
  const auto& c = *ctx.design_case;
  const DampingRates paper_rates = damping_rates(paper_resp, c.untreated(), c.static_peak_displacement_m());
  const DampingRates same_rates = damping_rates(same_resp, c.untreated(), c.static_peak_displacement_m());
  const Json transfer{{"from_1_tmd_design", best1.design},
                      {"same_zeta",
                       {{"design", best1.design},
                        {"peak_displacement_mm", same_resp.displacement_m * 1e3},
                        {"peak_acceleration_m_s2", same_resp.acceleration_m_s2},
                        {"displacement_beta", same_rates.displacement_beta},
                        {"displacement_reduction", same_rates.displacement_reduction},
                        {"acceleration_reduction", same_rates.acceleration_reduction}}},
                      {"paper_zeta_over_n",
                       {{"design", paper_split},
                        {"peak_displacement_mm", paper_resp.displacement_m * 1e3},
                        {"peak_acceleration_m_s2", paper_resp.acceleration_m_s2},
                        {"displacement_beta", paper_rates.displacement_beta},
                        {"displacement_reduction", paper_rates.displacement_reduction},
                        {"acceleration_reduction", paper_rates.acceleration_reduction}}}};
  ctx.study["dh_transfer_to_n_tmds"] = transfer;
  const char* names[] = {"fig13_dh_mu", "fig14_dh_alpha", "fig15_dh_zeta"};
  const char* vars[] = {"mu", "alpha", "zeta"};
  for (int k = 0; k < 3; ++k) {
    Json designs{{"1 TMD", one.curves[vars[k]]}};
    if (n != 1) designs[std::to_string(n) + " TMDs"] = many.curves[vars[k]];
    CsvTable csv{{"design_tmds", csv_column(vars[k]), "peak_displacement_mm"}, {}};
    for (const auto& [tmds, curves] : std::vector<std::pair<double, const Json*>>{
             {1.0, &one.curves[vars[k]]}, {double(n), &many.curves[vars[k]]}}) {
      if (tmds != 1.0 && n == 1) break;
      for (std::size_t i = 0; i < (*curves)["x"].size(); ++i)
        csv.rows.push_back(
            {tmds, (*curves)["x"][i].get<double>(), (*curves)["peak_displacement_mm"][i].get<double>()});
    }
    Json j{{"figure", std::string("fig1") + char('3' + k)}, {"variable", vars[k]}, {"designs", designs}};
    if (k == 2) j["transfer_to_n_tmds"] = transfer;
    write_figure_on_root(ctx, names[k], j, csv);
  }
  return many.group;
}

// ---- 4. surfaces (Fig 16) ----

void section_surfaces(Context& ctx) {
  const SurfaceConfig& s = ctx.config.surfaces;
  const std::size_t pa = static_cast<std::size_t>(s.points.front());
  const std::size_t pz = static_cast<std::size_t>(s.points.back());
  Json surfaces = Json::array();
  CsvTable csv{{"mu_total", "mu_each", "alpha", "zeta", "peak_displacement_mm"}, {}};
  for (double mu : s.mu_values) {
    const FixedVariablesProblem view(ctx.table, {mu, std::nullopt, std::nullopt});
    const ToDesign to_design = [&](const optim::Point& x) { return view.full_point(x); };
    MethodRequest g =
        request(ctx, "surface mu total " + optim::format_number(mu),
                "grid:points=[" + std::to_string(pa) + ";" + std::to_string(pz) + "]", 0, std::nullopt);
    g.budget = 0;
    const MethodRun grid = run_method(view, *ctx.table, to_design, g, ctx.progress);
    // The lattice order is α fastest: entry i ↔ (α_(i mod pa), ζ_(i div pa)).
    std::vector<std::vector<double>> f(pa, std::vector<double>(pz));
    std::vector<double> alphas(pa), zetas(pz);
    for (std::size_t i = 0; i < grid.result.trace.size(); ++i) {
      const auto& e = grid.result.trace[i];
      f[i % pa][i / pa] = e.f;
      alphas[i % pa] = e.x[0];
      zetas[i / pa] = e.x[1];
      csv.rows.push_back({mu, mu / static_cast<double>(ctx.config.tmds), e.x[0], e.x[1], e.f});
    }
    const problems::DenHartogPoint dh = problems::den_hartog_point(mu);
    const MethodRun ps =
        run_method(view, *ctx.table, to_design,
                   request(ctx, "PS on (alpha, zeta) at mu total " + optim::format_number(mu), s.ps_spec, 0,
                           optim::Point{dh.alpha, dh.zeta}),
                   ctx.progress);
    Json path{{"alpha", Json::array()}, {"zeta", Json::array()}, {"peak_displacement_mm", Json::array()}};
    for (const auto& e : ps.result.trace) {
      path["alpha"].push_back(e.x[0]);
      path["zeta"].push_back(e.x[1]);
      path["peak_displacement_mm"].push_back(e.f);
    }
    surfaces.push_back(
        {{"mu_total", mu},
         {"mu_each", mu / ctx.config.tmds},
         {"alpha", alphas},
         {"zeta", zetas},
         {"peak_displacement_mm", f},
         {"grid_best", {{"x", grid.result.best_x}, {"peak_displacement_mm", grid.result.best_f}}},
         {"ps_path", path},
         {"ps_best",
          {{"x", ps.result.best_x},
           {"peak_displacement_mm", ps.result.best_f},
           {"evaluations", ps.result.evaluations}}},
         {"dh_point", {{"alpha", dh.alpha}, {"zeta", dh.zeta}}}});
  }
  write_figure_on_root(ctx, "fig16_surfaces", {{"figure", "fig16"}, {"surfaces", surfaces}}, csv);
}

// ---- 5. Table 3 and the peer table ----

/// Runs every (method, seed) of `methods`. With T > 1 threads the runs go T at a time, each on one thread
/// (NLopt and pattern searches ask one point at a time, so run-level parallelism is what keeps both cores
/// busy); every run has its own harness, budget, seed and RNG, so the results are those of a one-thread
/// study whatever T is. Each run's wall time is then its own one-thread time.
std::vector<MethodGroup> run_methods(Context& ctx, const std::vector<MethodConfig>& methods,
                                     const ResponseRecorder& problem, std::uint64_t budget) {
  std::vector<MethodGroup> groups;
  struct Job {
    std::size_t group;
    MethodRequest request;
  };
  std::vector<Job> jobs;
  const VbtmdProblem& vp = problem.problem();
  for (const MethodConfig& m : methods) {
    MethodGroup g;
    g.label = m.label;
    const std::string name = optim::Spec::parse(m.spec).name;
    if (optim::optimizer_registry().find(name) == nullptr) {
      g.note = "'" + name + "' is not registered in this build (tmdopt list optimizers)";
      ctx.log << "tmdopt study: skipping " << m.label << ": " << g.note << "\n";
      groups.push_back(std::move(g));
      continue;
    }
    std::optional<optim::Point> start;
    if (m.start_mu > 0) {
      const problems::DenHartogPoint dh = problems::den_hartog_point(m.start_mu);
      start = vp.point_of_design(m.start_mu, dh.alpha, dh.zeta);
    }
    for (std::uint64_t seed : m.seeds) {
      jobs.push_back({groups.size(), request(ctx, m.label, m.spec, seed, start, m.figure)});
      jobs.back().request.budget = budget;
    }
    groups.push_back(std::move(g));
  }
  // Whole runs spread over the ranks (longest expected first) and each rank's threads; rank 0 gets every
  // run, the others' with the responses their recorders kept along the path.
  const std::size_t ranks = ctx.ranks.size();
  const std::size_t per_rank = (jobs.size() + ranks - 1) / std::max<std::size_t>(ranks, 1);
  const unsigned workers = std::max(
      1u, std::min<unsigned>(ctx.options.threads, static_cast<unsigned>(std::max<std::size_t>(per_rank, 1))));
  for (Job& j : jobs) {
    j.request.ranks = nullptr;  // the run is one rank's
    if (workers > 1) j.request.threads = 1;
  }
  std::vector<std::optional<MethodRun>> done(jobs.size());
  optim::DistributedJobs<MethodRun> work;
  work.count = jobs.size();
  for (const Job& j : jobs) {
    const std::string name = optim::Spec::parse(j.request.spec).name;
    const bool local = name == "ps" || name == "vaps";  // stop long before the budget (planned_evaluations)
    work.cost.push_back(static_cast<double>(local ? std::min<std::uint64_t>(budget, 150) : budget));
  }
  work.run = [&](std::size_t i) {
    return run_method(problem, problem, kIdentity, jobs[i].request, ctx.progress);
  };
  work.encode = [&](const MethodRun& run) { return encode_method_run(run, problem); };
  work.decode = [&](const std::string& bytes) {
    MethodRun run = decode_method_run(bytes, problem);
    ctx.progress.add(run.result.evaluations, std::numeric_limits<double>::quiet_NaN(),
                     run.result.failed_evaluations);  // counted where it ran, on the other rank
    return run;
  };
  work.deliver = [&](std::size_t i, MethodRun&& run) { done[i] = std::move(run); };
  const optim::JobsTiming timing = optim::run_jobs(ctx.ranks, workers, work);
  if (!ctx.root()) return groups;
  if (ctx.ranks.size() > 1)
    ctx.log << "tmdopt study: table runs: " << timing.describe(jobs.size(), workers) << "\n";
  for (std::size_t i = 0; i < jobs.size(); ++i) groups[jobs[i].group].runs.push_back(std::move(*done[i]));
  return groups;
}

/// The fixed designs of Table 3, each evaluated once on the Table 3 problem: `ps` with budget 1 started at
/// the design (the path of `tmdopt optimize --budget 1 --start`), so the harness counts the one evaluation.
std::vector<MethodGroup> run_designs(Context& ctx) {
  std::vector<MethodGroup> groups;
  const VbtmdProblem& vp = ctx.table->problem();
  for (const FixedDesignConfig& d : ctx.config.comparison.designs) {
    MethodRequest r = request(ctx, d.label, "ps", 0, vp.point_of_design(d.mu_total, d.alpha, d.zeta), "");
    r.budget = 1;
    MethodGroup g;
    g.label = d.label;
    g.note = "a fixed design, evaluated once (ps, budget 1, started at it); not an optimiser";
    g.runs.push_back(run_method(*ctx.table, *ctx.table, kIdentity, r, ctx.progress));
    groups.push_back(std::move(g));
  }
  return groups;
}

/// The Table 3 instance (the n-TMD distributed problem on the box) with the comparison budget.
std::vector<MethodGroup> run_methods(Context& ctx, const std::vector<MethodConfig>& methods) {
  return run_methods(ctx, methods, *ctx.table, ctx.config.comparison.budget);
}

void write_process_figure(Context& ctx, const std::string& name, const std::string& title,
                          const std::vector<const MethodRun*>& runs, bool log_x,
                          const ResponseRecorder* recorder = nullptr) {
  const ResponseRecorder& rec = recorder ? *recorder : *ctx.table;
  Json jr = Json::array();
  for (const MethodRun* r : runs) jr.push_back(path_json(*r, rec, kIdentity));
  write_figure_on_root(
      ctx, name, {{"title", title}, {"variable_names", rec.variable_names()}, {"log_x", log_x}, {"runs", jr}},
      path_csv(jr, rec.variable_names()));
}

void process_figures(Context& ctx, const std::vector<MethodGroup>& groups) {
  auto with_figure = [&](const std::string& fig, std::size_t max_per_group) {
    std::vector<const MethodRun*> out;
    for (const auto& g : groups) {
      std::size_t taken = 0;
      for (const auto& r : g.runs)
        if (r.figure == fig && taken < max_per_group) out.push_back(&r), ++taken;
    }
    return out;
  };
  const std::vector<const MethodRun*> ps = with_figure("fig20a", 1);  // PS and VAPS from DH μ0
  const MethodRun* ps_run = nullptr;
  for (const MethodRun* r : ps)
    if (optim::Spec::parse(r->spec).name == "ps") ps_run = r;
  auto plus_ps = [&](std::vector<const MethodRun*> v) {
    if (ps_run) v.push_back(ps_run);
    return v;
  };
  write_process_figure(ctx, "fig17_integer_programming", "integer programming, ergodic search, PS",
                       plus_ps(with_figure("fig17", 1)), false);
  const std::vector<const MethodRun*> ga = with_figure("fig18", 2);
  write_process_figure(ctx, "fig18_ga", "GA (two seeds) and PS", plus_ps(ga), true);
  std::vector<const MethodRun*> ga2;
  if (!ga.empty()) ga2.push_back(ga.back());
  write_process_figure(ctx, "fig19_ga_variables", "second GA and PS: acceleration and variables",
                       plus_ps(ga2), true);
  std::vector<const MethodRun*> pv = ps;
  for (const MethodRun* r : with_figure("fig20b", 1)) pv.push_back(r);
  write_process_figure(ctx, "fig20_ps_vaps", "PS and VAPS from DH points", pv, false);
  write_process_figure(ctx, "fig21_ps_vaps_variables",
                       "PS and VAPS from the DH point: acceleration and variables", ps, false);
}

// ---- beyond the paper: independent TMDs, 3n variables (its conclusion 4) ----

std::vector<MethodGroup> section_independent(Context& ctx) {
  const StudyConfig& c = ctx.config;
  VbtmdOptions o = problem_options(c, c.tmds, c.box.mu, c.box.alpha, c.box.zeta, c.mu0);
  o.layout = "independent";
  const auto rec = make_recorder(
      ctx, o, "vbtmd:case=" + c.case_name + ",tmds=" + std::to_string(c.tmds) + ",layout=independent");
  std::vector<MethodGroup> groups = run_methods(ctx, c.independent.methods, *rec, c.independent.budget);
  if (!ctx.root()) return groups;
  std::vector<const MethodRun*> runs;
  for (const auto& g : groups)
    if (!g.runs.empty()) runs.push_back(&g.runs[median_run(g)]);
  write_process_figure(ctx, "fig24_independent",
                       "beyond the paper: " + std::to_string(c.tmds) + " independent TMDs (" +
                           std::to_string(3 * c.tmds) + " variables), median run of each method",
                       runs, true, rec.get());
  return groups;
}

// ---- 6. time histories and acceleration spectra (Figs 22–23) ----

void section_histories(Context& ctx, const MethodGroup& best) {
  ctx.progress.begin("time histories with and without the optimal TMDs");
  const MethodRun& run = best.runs[median_run(best)];
  const auto tmds = ctx.table->problem().tmds_of(run.design);
  const CaseHistories without = ctx.design_case->histories({});
  const CaseHistories with = ctx.design_case->histories(tmds);
  ctx.progress.add(2);
  CsvTable csv{{"t_s", "without_tmd_displacement_mm", "with_tmd_displacement_mm",
                "without_tmd_acceleration_m_s2", "with_tmd_acceleration_m_s2"},
               {}};
  Json w0 = Json::array(), w1 = Json::array();
  for (std::size_t i = 0; i < without.time_s.size() && i < with.time_s.size(); ++i) {
    csv.rows.push_back({without.time_s[i], without.displacement_m[i] * 1e3, with.displacement_m[i] * 1e3,
                        without.acceleration_m_s2[i], with.acceleration_m_s2[i]});
    w0.push_back(without.displacement_m[i] * 1e3);
    w1.push_back(with.displacement_m[i] * 1e3);
  }
  write_figure_on_root(ctx, "fig22_time_histories",
                       {{"figure", "fig22"},
                        {"design_from", best.label},
                        {"design", run.design},
                        {"t_s", without.time_s},
                        {"without_tmd_displacement_mm", w0},
                        {"with_tmd_displacement_mm", w1},
                        {"without_tmd_acceleration_m_s2", without.acceleration_m_s2},
                        {"with_tmd_acceleration_m_s2", with.acceleration_m_s2}},
                       csv);
  const AmplitudeSpectrum a0 = amplitude_spectrum(without.acceleration_m_s2, without.dt_s, 15.0);
  const AmplitudeSpectrum a1 = amplitude_spectrum(with.acceleration_m_s2, with.dt_s, 15.0);
  CsvTable scsv{
      {"frequency_hz", "without_tmd_acceleration_amplitude_m_s2", "with_tmd_acceleration_amplitude_m_s2"},
      {}};
  for (std::size_t i = 0; i < a0.frequencies_hz.size() && i < a1.frequencies_hz.size(); ++i)
    scsv.rows.push_back({a0.frequencies_hz[i], a0.amplitudes[i], a1.amplitudes[i]});
  const double f_s = ctx.design_case->mode().frequency_hz;
  write_figure_on_root(
      ctx, "fig23_acceleration_spectra",
      {{"figure", "fig23"},
       {"frequencies_hz", a0.frequencies_hz},
       {"without_tmd_acceleration_amplitude_m_s2", a0.amplitudes},
       {"with_tmd_acceleration_amplitude_m_s2", a1.amplitudes},
       {"controlled_mode", {{"frequency_hz", f_s}}},
       {"peak_near_controlled_mode",
        {{"without_tmd_acceleration_amplitude_m_s2", band_peak_amplitude(a0, f_s, kModeBand)},
         {"with_tmd_acceleration_amplitude_m_s2", band_peak_amplitude(a1, f_s, kModeBand)}}}},
      scsv);
}

std::uint64_t planned_evaluations(const StudyConfig& c) {
  std::uint64_t n =
      c.speed_sweep.speeds_kmh.size() * c.speed_sweep.road_classes.size() * c.speed_sweep.seeds.size();
  n += 1 + 2;  // spectrum, histories
  n += (c.tmds == 1 ? 1 : 2) * (c.dh_method.mu_points + c.dh_method.alpha_points + c.dh_method.zeta_points);
  const std::uint64_t pa = static_cast<std::uint64_t>(c.surfaces.points.front());
  const std::uint64_t pz = static_cast<std::uint64_t>(c.surfaces.points.back());
  n += c.surfaces.mu_values.size() * (pa * pz + 40);  // grid + a PS run (about 40)
  auto add = [&](const std::vector<MethodConfig>& list, std::uint64_t budget) {
    for (const auto& m : list) {
      const std::string name = optim::Spec::parse(m.spec).name;
      if (optim::optimizer_registry().find(name) == nullptr) continue;
      const bool local = name == "ps" || name == "vaps";
      n += m.seeds.size() * (local ? std::min<std::uint64_t>(budget, 150) : budget);
    }
  };
  n += c.comparison.designs.size();
  add(c.comparison.methods, c.comparison.budget);
  add(c.comparison.peers, c.comparison.budget);
  if (c.independent.enabled) add(c.independent.methods, c.independent.budget);
  return n;
}

void run_plots(const StudyOptions& o, std::ostream& log) {
  const std::string script =
      o.plot_script.empty() ? std::string(TMDOPT_SOURCE_DIR) + "/scripts/plot_study.py" : o.plot_script;
  log << "tmdopt study: plotting: /usr/bin/python3 " << script << " " << o.out_dir << "\n";
  // A child that dies with us; Ctrl-C here ends the study with an error (optim/child_process.hpp).
  const optim::ChildOutcome rc = optim::run_child({"/usr/bin/python3", script, o.out_dir});
  if (!rc.ok())
    log << "tmdopt study: plots NOT made (" << script << " " << rc.describe()
        << (rc.exit_code == 3 ? ": matplotlib is missing, apt-get install python3-matplotlib" : "")
        << "); the JSON and CSV files are complete\n";
}

}  // namespace

void run_study(const StudyConfig& config, const StudyOptions& options, std::ostream& log) {
  const parallel::Communicator& ranks = options.ranks ? *options.ranks : parallel::serial();
  if (ranks.is_root()) optim::ensure_writable_directory(options.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  optim::Progress progress(
      log, planned_evaluations(config),
      {.label = "tmdopt study", .unit = "evaluations", .interval_s = 5.0, .bar = optim::is_terminal(log)});
  progress.begin("preparing the reference case '" + config.case_name + "'");
  Context ctx{config, options, log, progress, SimulatedCase::make(config.case_name, {}), nullptr, ranks};
  ctx.table = make_recorder(
      ctx, problem_options(config, config.tmds, config.box.mu, config.box.alpha, config.box.zeta, config.mu0),
      "vbtmd:case=" + config.case_name + ",tmds=" + std::to_string(config.tmds));
  const auto& c = *ctx.design_case;
  ctx.study["config"] = config.to_json();
  ctx.study["case"] = {{"label", c.label()},
                       {"mode_frequency_hz", c.mode().frequency_hz},
                       {"modal_mass_kg", c.mode().modal_mass_kg},
                       {"tmd_s_m", c.layout().s_m},
                       {"tmd_offsets_m", c.layout().offsets_m(static_cast<int>(config.tmds))}};
  ctx.study["untreated"] = {{"point", c.point_names().at(c.reference_point())},
                            {"peak_displacement_mm", c.untreated().displacement_m * 1e3},
                            {"peak_acceleration_m_s2", c.untreated().acceleration_m_s2},
                            {"static_peak_displacement_mm", c.static_peak_displacement_m() * 1e3}};
  ctx.study["threads"] = options.threads;
  ctx.study["provenance"] = provenance::make(config.to_json(), options.threads, ranks.size());
  Json timing = Json::object();
  auto timed = [&](const std::string& name, auto&& f) {
    const auto s = std::chrono::steady_clock::now();
    f();
    timing[name] = std::chrono::duration<double>(std::chrono::steady_clock::now() - s).count();
  };

  timed("speed_sweep", [&] { section_speed_sweep(ctx); });
  if (ctx.root()) timed("spectrum", [&] { section_spectrum(ctx); });
  MethodGroup dh;
  timed("dh_method", [&] { dh = section_dh(ctx); });
  timed("surfaces", [&] { section_surfaces(ctx); });
  std::vector<MethodGroup> table3{dh}, peers, designs;
  timed("designs", [&] { designs = run_designs(ctx); });
  timed("methods", [&] {
    for (auto& g : run_methods(ctx, config.comparison.methods)) table3.push_back(std::move(g));
  });
  timed("peers", [&] { peers = run_methods(ctx, config.comparison.peers); });
  std::vector<MethodGroup> independent;
  if (config.independent.enabled) timed("independent", [&] { independent = section_independent(ctx); });
  if (!ctx.root()) return;  // rank 0 has every run now and writes everything
  process_figures(ctx, table3);
  const MethodGroup* best = nullptr;
  for (const auto& g : table3)
    if (!g.runs.empty() &&
        (!best || g.runs[median_run(g)].result.best_f < best->runs[median_run(*best)].result.best_f))
      best = &g;
  timed("histories", [&] { section_histories(ctx, *best); });

  // Tables.
  TableContext tc{"Table 3: the paper's methods on the " + std::to_string(config.tmds) + "-TMD design",
                  c.untreated().displacement_m,
                  c.static_peak_displacement_m(),
                  c.untreated().acceleration_m_s2,
                  config.comparison.budget,
                  static_cast<int>(config.tmds)};
  std::string md = "# tmdopt study: " + config.case_name + " (config " + config.source + ")\n\n";
  // The fixed designs sit under the DH row; they are not methods, so not candidates for the best one.
  std::vector<MethodGroup> table3_rows{table3.front()};
  table3_rows.insert(table3_rows.end(), designs.begin(), designs.end());
  table3_rows.insert(table3_rows.end(), table3.begin() + 1, table3.end());
  md += markdown_table(tc, table3_rows);
  tc.title = "Peers: NLopt, pagmo2, the surrogate method and random search (same problem, same budget)";
  md += "\n" + markdown_table(tc, peers);
  if (config.independent.enabled) {
    tc.title = "Beyond the paper: " + std::to_string(config.tmds) + " independent TMDs (" +
               std::to_string(3 * config.tmds) + " variables, each TMD its own μ_k, α_k, ζ_k)";
    tc.budget = config.independent.budget;
    tc.independent = true;
    md += "\n" + markdown_table(tc, independent);
    std::string offsets;
    for (double e : c.layout().offsets_m(static_cast<int>(config.tmds)))
      offsets += (offsets.empty() ? "" : ", ") + optim::format_number(e);
    md +=
        "\nThe μ-per-TMD, α and ζ columns list the TMDs in order of their lateral offset "
        "e = " +
        offsets + " m. Each run starts from the DH point of its start_mu, all TMDs equal.\n";
  }
  bool any_nlopt = false;
  for (const auto& g : peers) any_nlopt = any_nlopt || (!g.runs.empty() && g.label.rfind("nlopt_", 0) == 0);
  if (!any_nlopt)
    md += "\nNo NLopt optimiser is registered in this build: the peer table holds `random` only.\n";
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  md +=
      "\nThe DH row's best design comes from the DH ranges' problem (same case); the other rows run on the "
      "box "
      "μ total ∈ [" +
      optim::format_number(config.box.mu.lower) + ", " + optim::format_number(config.box.mu.upper) +
      "], α ∈ [" + optim::format_number(config.box.alpha.lower) + ", " +
      optim::format_number(config.box.alpha.upper) + "], ζ ∈ [" +
      optim::format_number(config.box.zeta.lower) + ", " + optim::format_number(config.box.zeta.upper) + "]" +
      (independent.empty()
           ? std::string()
           : " (the independent TMDs: each μ_k ∈ [" +
                 optim::format_number(config.box.mu.lower / static_cast<double>(config.tmds)) + ", " +
                 optim::format_number(config.box.mu.upper / static_cast<double>(config.tmds)) +
                 "], the same α and ζ)") +
      ". Wall time of the whole study: " + optim::format_duration(total_s) + " on " +
      std::to_string(options.threads) + " thread(s).\n";
  optim::write_text_atomic((std::filesystem::path(options.out_dir) / "table3.md").string(), md);

  Json t3 = Json::array(), pj = Json::array(), runs = Json::array();
  for (const auto& g : table3_rows) t3.push_back(summarize(g, static_cast<int>(config.tmds)));
  for (const auto& g : peers) pj.push_back(summarize(g, static_cast<int>(config.tmds)));
  for (const auto* list : {&table3_rows, &peers, &independent})
    for (const auto& g : *list)
      for (const auto& r : g.runs) runs.push_back(to_json(r, true));
  if (config.independent.enabled) {
    Json ij = Json::array();
    for (const auto& g : independent) ij.push_back(summarize(g, static_cast<int>(config.tmds)));
    ctx.study["independent"] = ij;
  }
  ctx.study["table3"] = t3;
  ctx.study["peers"] = pj;
  ctx.study["best_method"] = best->label;
  timing["total"] = total_s;
  ctx.study["timing_s"] = timing;
  ctx.study["evaluations_done"] = progress.done();
  ctx.study["failed_evaluations"] = progress.failed();
  optim::write_json_atomic((std::filesystem::path(options.out_dir) / "study.json").string(), ctx.study);
  optim::write_json_atomic((std::filesystem::path(options.out_dir) / "methods.json").string(),
                           {{"runs", runs}}, 1);
  progress.finish();
  log << "tmdopt study: done in " << optim::format_duration(total_s) << ", " << progress.done()
      << " evaluations (" << progress.failed() << " failed); wrote " << options.out_dir << "/table3.md\n";
  if (options.plot) run_plots(options, log);
}

}  // namespace tmdopt::study
