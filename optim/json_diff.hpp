#pragma once
// What differs between two JSON values, in words for an error message: "/comparison/budget: 40 → 50;
// /seeds: [1] → [1,2]" (RFC 6902 paths from nlohmann::json::diff; values cut to 40 bytes; at most
// `max_items` differences, then "and N more").

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace tmdopt::optim {

std::string describe_json_differences(const nlohmann::json& before, const nlohmann::json& after,
                                      std::size_t max_items = 4);

}  // namespace tmdopt::optim
