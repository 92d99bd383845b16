#pragma once
// An optimiser that owns its loop and runs only through run(): NLopt's and pagmo's algorithms (the library
// calls the objective) and the restart wrapper (each restart is an inner run()). ask() and tell() are not
// available and throw std::logic_error saying why (programmer error: the driver calls run() for these);
// done() and stop_info() report what the last run() recorded.

#include <string>
#include <vector>

#include "optim/optimizer.hpp"

namespace tmdopt::optim {

class LoopOwningOptimizer : public Optimizer {
 public:
  /// Not available: throws std::logic_error(no_ask_tell()); use run().
  std::vector<Point> ask() final;
  /// Not available: throws std::logic_error(no_ask_tell()); use run().
  void tell(const std::vector<Point>& xs, const std::vector<double>& fs) final;
  bool done() const final { return done_; }
  StopInfo stop_info() const final { return stop_; }

 protected:
  /// The logic_error's message: who refuses and why ("nlopt_bobyqa: nlopt_* optimisers run through run();
  /// ask/tell is not available").
  virtual std::string no_ask_tell() const = 0;
  /// For initialize(): not done, no stop recorded.
  void clear_stop() {
    done_ = false;
    stop_ = {};
  }
  /// For run(): the run is over, stopped by `stop`; returns the recorded stop.
  const StopInfo& finish(StopInfo stop) {
    done_ = true;
    stop_ = std::move(stop);
    return stop_;
  }

 private:
  bool done_ = false;
  StopInfo stop_;
};

}  // namespace tmdopt::optim
