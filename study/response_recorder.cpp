#include "study/response_recorder.hpp"

namespace tmdopt::study {

ResponseRecorder::ResponseRecorder(std::shared_ptr<const problems::VbtmdProblem> problem)
    : problem_(std::move(problem)) {
  if (!problem_) throw optim::InvalidOption("response_recorder: no problem");
}

double ResponseRecorder::evaluate(const optim::Point& x) const {
  const std::vector<std::vector<problems::PeakResponse>> rs = problem_->responses(x);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    memory_[x] = rs.front().at(problem_->reported_point());
  }
  return problem_->objective_of(rs);
}

std::optional<problems::PeakResponse> ResponseRecorder::recorded(const optim::Point& x) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = memory_.find(x);
  if (it == memory_.end()) return std::nullopt;
  return it->second;
}

void ResponseRecorder::remember(const optim::Point& x, const problems::PeakResponse& r) const {
  std::lock_guard<std::mutex> lock(mutex_);
  memory_[x] = r;
}

problems::PeakResponse ResponseRecorder::response(const optim::Point& x) const {
  if (auto r = recorded(x)) return *r;
  const problems::PeakResponse r = problem_->responses(x).front().at(problem_->reported_point());
  std::lock_guard<std::mutex> lock(mutex_);
  memory_[x] = r;
  return r;
}

}  // namespace tmdopt::study
