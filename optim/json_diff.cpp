#include "optim/json_diff.hpp"

namespace tmdopt::optim {

namespace {
constexpr std::size_t kValueBytes = 40;

std::string shown(const nlohmann::json& v) {
  std::string s = v.dump();
  if (s.size() > kValueBytes) s = s.substr(0, kValueBytes) + "…";
  return s;
}
}  // namespace

std::string describe_json_differences(const nlohmann::json& before, const nlohmann::json& after,
                                      std::size_t max_items) {
  const nlohmann::json patch = nlohmann::json::diff(before, after);
  std::string out;
  std::size_t n = 0;
  for (const auto& op : patch) {
    if (n == max_items) {
      out += "; and " + std::to_string(patch.size() - max_items) + " more";
      break;
    }
    const std::string path = op.value("path", "");
    const nlohmann::json::json_pointer ptr(path);
    const std::string was = before.contains(ptr) ? shown(before.at(ptr)) : "(absent)";
    const std::string now = after.contains(ptr) ? shown(after.at(ptr)) : "(absent)";
    out += (n == 0 ? "" : "; ") + (path.empty() ? std::string("/") : path) + ": " + was + " → " + now;
    ++n;
  }
  return out.empty() ? "no difference" : out;
}

}  // namespace tmdopt::optim
