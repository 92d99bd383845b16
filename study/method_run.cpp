#include "study/method_run.hpp"

#include "journal/result_codec.hpp"
#include "optim/registry.hpp"
#include "study/response_log.hpp"

namespace tmdopt::study {

DampingRates damping_rates(const problems::PeakResponse& with, const problems::PeakResponse& without,
                           double static_peak_m) {
  vbtmd::PointResponse w0, w1;
  w0.peak_displacement_m = without.displacement_m;
  w0.peak_static_displacement_m = static_peak_m;
  w0.peak_acceleration_m_s2 = without.acceleration_m_s2;
  w1.peak_displacement_m = with.displacement_m;
  w1.peak_acceleration_m_s2 = with.acceleration_m_s2;
  return vbtmd::damping_rates(w0, w1);
}

nlohmann::json to_json(const MethodRun& run, bool with_trace) {
  nlohmann::json j = optim::to_json(run.result, with_trace);
  j["label"] = run.label;
  j["spec"] = run.spec;
  j["figure"] = run.figure;
  j["seed"] = run.seed;
  j["design"] = run.design;
  j["peak_displacement_mm"] = run.response.displacement_m * 1e3;
  j["peak_acceleration_m_s2"] = run.response.acceleration_m_s2;
  j.update(vbtmd::to_json(run.rates));
  return j;
}

MethodRun run_method(const optim::Problem& search, const ResponseRecorder& recorder,
                     const std::function<optim::Point(const optim::Point&)>& to_design,
                     const MethodRequest& request, optim::Progress& progress) {
  std::unique_ptr<optim::Optimizer> optimizer = optim::optimizer_registry().create(request.spec);
  optim::RunOptions options;
  options.harness.budget.max_evaluations = request.budget;
  options.harness.cache = true;  // revisits are counted as requested, computed once (unique)
  options.harness.threads = request.threads;
  const std::size_t slot =
      progress.start_run(request.label + (request.seed != 0 ? " seed " + std::to_string(request.seed) : ""));
  options.harness.on_progress = [&progress, slot](const optim::Harness& h) { progress.on_harness(slot, h); };
  options.seed = request.seed;
  options.start = request.start;
  MethodRun run;
  run.label = request.label;
  run.spec = optimizer->spec();
  run.figure = request.figure;
  run.seed = request.seed;
  journal::Journal* const journal = request.journal;
  const std::string key =
      search.name() + "|" + request.label + "|" + run.spec + "|seed " + std::to_string(request.seed);
  if (const std::optional<std::string> recorded = journal ? journal->finished(key) : std::nullopt) {
    run.result = journal::decode_result(*recorded);  // finished in an earlier process: not recomputed
    restore_responses(journal->evaluations(key), recorder, to_design);
  } else if (journal) {
    const std::unique_ptr<journal::RunLog> log = journal->begin_run(key);
    ResponseLog responses(*log, recorder, to_design);
    options.harness.log = &responses;
    run.result = optim::minimize(search, *optimizer, options);
    journal->finish_run(*log, journal::encode_result(run.result), /*keep_evaluations=*/true);
  } else {
    run.result = optim::minimize(search, *optimizer, options);
  }
  progress.end_run(slot, run.result.evaluations, run.result.failed_evaluations);
  if (run.result.best_x.empty())
    throw std::runtime_error("study: " + request.label + " found no finite design (" + run.result.message +
                             ")");
  run.design = to_design(run.result.best_x);
  const auto& c = *recorder.problem().cases().front();
  const std::size_t p = recorder.problem().reported_point();
  run.response = recorder.response(run.design);
  run.rates = damping_rates(run.response, c.untreated_at_points().at(p), c.static_peaks_m().at(p));
  return run;
}

}  // namespace tmdopt::study
