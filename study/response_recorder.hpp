#pragma once
// The study's view of the vbtmd problem that remembers the peak responses of every design it evaluated,
// so that the figures can show the acceleration and the variables along each optimiser's path (paper
// Figs 19 and 21) and the table needs no extra simulation for a best point. Same variables, bounds,
// start point and objective as the problem it wraps; the memory is per instance, guarded by a mutex
// (evaluate() stays thread-safe when the problem is).

#include <map>
#include <mutex>
#include <optional>

#include "problems/vbtmd_problem.hpp"

namespace tmdopt::study {

class ResponseRecorder : public optim::Problem {
 public:
  explicit ResponseRecorder(std::shared_ptr<const problems::VbtmdProblem> problem);

  std::string name() const override { return problem_->name(); }
  std::size_t dimension() const override { return problem_->dimension(); }
  optim::Bounds bounds() const override { return problem_->bounds(); }
  double evaluate(const optim::Point& x) const override;
  std::optional<optim::Point> start_point() const override { return problem_->start_point(); }
  std::vector<std::string> variable_names() const override { return problem_->variable_names(); }
  bool thread_safe() const override { return problem_->thread_safe(); }
  /// The wrapped problem's description of x.
  std::optional<optim::PointDescription> describe(const optim::Point& x) const override {
    return problem_->describe(x);
  }

  /// The first case's responses at the problem's reported point (VbtmdProblem::reported_point) at x if
  /// x was evaluated, else nullopt.
  std::optional<problems::PeakResponse> recorded(const optim::Point& x) const;
  /// The same: recorded, or simulated now (and recorded).
  problems::PeakResponse response(const optim::Point& x) const;
  /// Records `r` as the responses at x, as if x had been evaluated here: a journal's record of an earlier
  /// process (study/response_log.hpp), or responses computed by another rank of an MPI job.
  void remember(const optim::Point& x, const problems::PeakResponse& r) const;
  const problems::VbtmdProblem& problem() const { return *problem_; }
  std::shared_ptr<const problems::VbtmdProblem> problem_ptr() const { return problem_; }

 private:
  std::shared_ptr<const problems::VbtmdProblem> problem_;
  mutable std::mutex mutex_;
  mutable std::map<optim::Point, problems::PeakResponse> memory_;
};

}  // namespace tmdopt::study
