#include "parallel/communicator.hpp"

#include <cstdlib>

namespace tmdopt::parallel {

void SerialCommunicator::abort(int code) const {
  std::exit(code);
}

const Communicator& serial() {
  static const SerialCommunicator kSerial;
  return kSerial;
}

}  // namespace tmdopt::parallel
