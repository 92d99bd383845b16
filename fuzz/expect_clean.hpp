#pragma once
// The one rule of every fuzz entry point: a parser of outside input may fail only with the project's own
// input errors (InvalidOption, InvalidInput, ConfigError, JsonTextError: each a clear "tmdopt: error: ..."
// naming the field and the value, exit 2). Anything else that escapes is a defect the fuzzer reports: a
// bare std::invalid_argument or std::out_of_range from std::stoi/stod ("tmdopt: error: stoi"), a nlohmann
// type_error, std::bad_alloc — as are crashes, undefined behaviour, leaks and hangs.

#include "base/json_text.hpp"
#include "optim/types.hpp"
#include "vbtmd/config_reader.hpp"

namespace tmdopt::fuzz {

/// Runs `parse` and swallows only the project's own input errors (their messages are echoed, as the CLI
/// does, so that building them is exercised too).
template <class F>
void expect_clean(F&& parse) {
  try {
    parse();
  } catch (const optim::InvalidOption& e) {
    (void)base::echo_text(e.what());
  } catch (const optim::InvalidInput& e) {
    (void)base::echo_text(e.what());
  } catch (const vbtmd::ConfigError& e) {
    (void)base::echo_text(e.what());
  } catch (const base::JsonTextError& e) {
    (void)base::echo_text(e.what());
  }
}

}  // namespace tmdopt::fuzz
