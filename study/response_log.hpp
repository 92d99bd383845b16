#pragma once
// The study's journal of one run (journal/journal.hpp through optim::EvaluationLog): each evaluation it
// records carries the design's peak responses as aux values {D_z (m), A_z (m/s²), lost contact (0/1)},
// so that a replayed or restored run gives the figures the accelerations along its path (Figs 19, 21)
// without simulating again.

#include <functional>
#include <vector>

#include "optim/evaluation_log.hpp"
#include "study/response_recorder.hpp"

namespace tmdopt::study {

using ToDesign = std::function<optim::Point(const optim::Point&)>;

class ResponseLog : public optim::EvaluationLog {
 public:
  /// `to_design` maps a point of the run's search problem to the recorder's point.
  ResponseLog(optim::EvaluationLog& inner, const ResponseRecorder& recorder, const ToDesign& to_design)
      : inner_(inner), recorder_(recorder), to_design_(to_design) {}
  std::optional<optim::LoggedEvaluation> replay(const optim::Point& x) override;
  void record(const optim::LoggedEvaluation& e) override;
  void commit() override { inner_.commit(); }

 private:
  optim::EvaluationLog& inner_;
  const ResponseRecorder& recorder_;
  const ToDesign& to_design_;
};

/// Gives the recorder the responses a finished run's journaled evaluations carry.
void restore_responses(const std::vector<optim::LoggedEvaluation>& evaluations,
                       const ResponseRecorder& recorder, const ToDesign& to_design);

}  // namespace tmdopt::study
