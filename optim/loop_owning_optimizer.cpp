#include "optim/loop_owning_optimizer.hpp"

#include <stdexcept>

namespace tmdopt::optim {

std::vector<Point> LoopOwningOptimizer::ask() {
  throw std::logic_error(no_ask_tell());
}

void LoopOwningOptimizer::tell(const std::vector<Point>&, const std::vector<double>&) {
  throw std::logic_error(no_ask_tell());
}

}  // namespace tmdopt::optim
