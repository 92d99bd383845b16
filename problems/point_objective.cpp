#include "problems/point_objective.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "base/json_text.hpp"
#include "optim/types.hpp"

namespace tmdopt::problems {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

[[noreturn]] void bad(const std::string& text, const std::string& why) {
  throw optim::InvalidOption("vbtmd: option 'point' " + why + ", got '" + base::echo_text(text) + "'");
}

std::size_t index_of(const std::string& name, const std::string& text,
                     const std::vector<std::string>& names) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  bad(text, "names no output point of the case '" + base::echo_text(name) + "' (outputs: " + known + ")");
}
}  // namespace

double PointObjective::combine(const std::vector<double>& v) const {
  if (kind == Kind::kSingle) return v.at(points.front());
  double out = kind == Kind::kMax ? -INFINITY : 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
    out = kind == Kind::kMax ? std::max(out, v.at(points[i])) : out + weights[i] * v.at(points[i]);
  return out;
}

std::string PointObjective::to_string(const std::vector<std::string>& names) const {
  if (kind == Kind::kSingle) return names.at(points.front());
  std::string s = kind == Kind::kMax ? "max(" : "sum(";
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i) s += ",";
    if (kind == Kind::kSum) s += optim::format_number(weights[i]) + "*";
    s += names.at(points[i]);
  }
  return s + ")";
}

PointObjective parse_point_objective(const std::string& raw, const std::vector<std::string>& names,
                                     std::size_t reference_point) {
  PointObjective p;
  const std::string text = trim(raw);
  if (text.empty()) {
    if (reference_point >= names.size()) bad(raw, "needs a case with output points");
    p.points = {reference_point};
    p.weights = {1.0};
    return p;
  }
  const auto open = text.find('(');
  if (open == std::string::npos) {
    p.points = {index_of(text, raw, names)};
    p.weights = {1.0};
    return p;
  }
  const std::string head = trim(text.substr(0, open));
  if (head != "max" && head != "sum") bad(raw, "must be NAME, max(A,B,...) or sum(wA*A,wB*B,...)");
  if (text.back() != ')') bad(raw, "must end with ')'");
  p.kind = head == "max" ? PointObjective::Kind::kMax : PointObjective::Kind::kSum;
  std::string body = text.substr(open + 1, text.size() - open - 2);
  std::replace(body.begin(), body.end(), ';', ',');
  std::size_t start = 0;
  while (start <= body.size()) {
    const auto comma = body.find(',', start);
    const std::string item =
        trim(body.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (item.empty()) bad(raw, "has an empty entry");
    double w = 1.0;
    std::string name = item;
    if (const auto star = item.find('*'); star != std::string::npos) {
      if (p.kind != PointObjective::Kind::kSum) bad(raw, "takes weights only in sum(...)");
      const std::string ws = trim(item.substr(0, star));
      char* end = nullptr;
      w = std::strtod(ws.c_str(), &end);
      if (ws.empty() || end != ws.c_str() + ws.size() || !std::isfinite(w) || !(w > 0))
        bad(raw, "needs weights > 0 (weight '" + base::echo_text(ws) + "')");
      name = trim(item.substr(star + 1));
    }
    const std::size_t idx = index_of(name, raw, names);
    if (std::find(p.points.begin(), p.points.end(), idx) != p.points.end())
      bad(raw, "names the point '" + base::echo_text(name) + "' twice");
    p.points.push_back(idx);
    p.weights.push_back(w);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return p;
}

}  // namespace tmdopt::problems
