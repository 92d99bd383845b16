#include "optim/options.hpp"

#include <cmath>
#include <cstdint>

#include "base/json_text.hpp"

namespace tmdopt::optim {

namespace detail {
void throw_bad_value(const std::string& owner, const std::string& key, const nlohmann::json& v,
                     const std::string& expected) {
  throw InvalidOption(owner + ": option '" + base::echo_text(key) + "' must be " + expected + ", got " +
                      base::echo(v));
}
void throw_unknown_key(const std::string& owner, const std::string& key,
                       const std::vector<std::string>& known) {
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw InvalidOption(owner + ": unknown option '" + base::echo_text(key) +
                      "' (known: " + (list.empty() ? "none" : list) + ")");
}
std::string format_limit(double max) {
  if (max == std::floor(max) && max >= 0 && max < 9.2e18)
    return std::to_string(static_cast<std::uint64_t>(max));
  return format_number(max);
}

void check_limit(const std::string& owner, const std::string& key, const nlohmann::json& v, double max,
                 bool symmetric) {
  const auto check_one = [&](const nlohmann::json& e) {
    if (!e.is_number()) return;  // the type check that follows names it
    const double x = e.get<double>();
    if (x <= max && (!symmetric || x >= -max)) return;
    const std::string limit = format_limit(max);
    throw InvalidOption(owner + ": option '" + base::echo_text(key) + "' = " + base::echo(v) + " is " +
                        (x > max ? "above its limit " : "below its limit -") + limit +
                        " (a count this large would exhaust memory or time before the first result)");
  };
  if (v.is_array()) {
    for (const auto& e : v) check_one(e);
  } else {
    check_one(v);
  }
}
}  // namespace detail

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

nlohmann::json parse_value(const std::string& raw) {
  std::string text = raw;
  // Arrays may use ';' as the separator so that they survive the ',' between options.
  if (!text.empty() && text.front() == '[')
    for (char& c : text)
      if (c == ';') c = ',';
  try {
    return base::parse_json_text(text, "option value", /*allow_comments=*/false);
  } catch (const base::JsonTextError&) {
    return raw;  // a bare word is a string (and a malformed array is then rejected by its option's type)
  }
}

// Splits on ',' outside brackets and parentheses (an array [a,b] or an expression max(a,b) is one value).
std::vector<std::string> split_top_level(const std::string& s) {
  std::vector<std::string> parts;
  int depth = 0;
  std::string cur;
  for (char c : s) {
    if (c == '[' || c == '(') ++depth;
    if (c == ']' || c == ')') --depth;
    if (c == ',' && depth == 0) {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}
}  // namespace

Spec Spec::parse(const std::string& text) {
  Spec spec;
  const auto colon = text.find(':');
  spec.name = trim(text.substr(0, colon));
  if (spec.name.empty()) throw InvalidOption("spec '" + base::echo_text(text) + "': empty name");
  if (colon == std::string::npos) return spec;
  const std::string rest = text.substr(colon + 1);
  if (trim(rest).empty()) return spec;
  for (const auto& part : split_top_level(rest)) {
    const auto eq = part.find('=');
    if (eq == std::string::npos)
      throw InvalidOption("spec '" + base::echo_text(text) + "': '" + base::echo_text(part) +
                          "' is not of the form key=value");
    const std::string key = trim(part.substr(0, eq));
    if (key.empty())
      throw InvalidOption("spec '" + base::echo_text(text) + "': empty key in '" + base::echo_text(part) +
                          "'");
    if (spec.params.contains(key))
      throw InvalidOption("spec '" + base::echo_text(text) + "': key '" + base::echo_text(key) +
                          "' given twice");
    spec.params[key] = parse_value(trim(part.substr(eq + 1)));
  }
  return spec;
}

Spec Spec::from_json(const nlohmann::json& j) {
  if (j.is_string()) return parse(j.get<std::string>());
  if (!j.is_object() || !j.contains("name") || !j["name"].is_string())
    throw InvalidOption("spec " + base::echo(j) + ": expected a string or an object with a string 'name'");
  Spec spec;
  spec.name = j["name"].get<std::string>();
  if (j.contains("options")) {
    if (j.size() != 2)
      throw InvalidOption("spec " + base::echo(j) + ": give either 'options' or inline keys");
    spec.params = j["options"];
    if (!spec.params.is_object())
      throw InvalidOption("spec " + base::echo(j) + ": 'options' must be an object");
  } else {
    for (const auto& [k, v] : j.items())
      if (k != "name") spec.params[k] = v;
  }
  return spec;
}

std::string Spec::to_string() const {
  std::string s = name;
  bool first = true;
  for (const auto& [k, v] : params.items()) {
    s += first ? ":" : ",";
    first = false;
    std::string value = v.is_string() ? v.get<std::string>() : v.dump();
    if (v.is_array())
      for (char& c : value)
        if (c == ',') c = ';';
    s += k + "=" + value;
  }
  return s;
}

}  // namespace tmdopt::optim
