#include "study/response_log.hpp"

namespace tmdopt::study {

namespace {
constexpr std::size_t kAuxValues = 3;  // D_z, A_z, lost contact

void restore(const ResponseRecorder& recorder, const optim::Point& design, const std::vector<double>& aux) {
  if (aux.size() != kAuxValues) return;  // a failed evaluation has no responses
  problems::PeakResponse r;
  r.displacement_m = aux[0];
  r.acceleration_m_s2 = aux[1];
  r.lost_contact = aux[2] != 0.0;
  recorder.remember(design, r);
}
}  // namespace

std::optional<optim::LoggedEvaluation> ResponseLog::replay(const optim::Point& x) {
  std::optional<optim::LoggedEvaluation> r = inner_.replay(x);
  if (r) restore(recorder_, to_design_(x), r->aux);
  return r;
}

void ResponseLog::record(const optim::LoggedEvaluation& e) {
  optim::LoggedEvaluation with = e;
  if (const auto p = recorder_.recorded(to_design_(e.x)))
    with.aux = {p->displacement_m, p->acceleration_m_s2, p->lost_contact ? 1.0 : 0.0};
  inner_.record(with);
}

void restore_responses(const std::vector<optim::LoggedEvaluation>& evaluations,
                       const ResponseRecorder& recorder, const ToDesign& to_design) {
  for (const auto& e : evaluations) restore(recorder, to_design(e.x), e.aux);
}

}  // namespace tmdopt::study
