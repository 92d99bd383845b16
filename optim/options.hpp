#pragma once
// Options: typed structs inside, strings and JSON only at the edges (after Ceres' Solver::Options).
//
// An options struct has in-class defaults and one comment per field. An OptionTable binds each field to
// its public name and documentation, so that one piece of code parses a spec string
// ("vaps:eta=0.1,lambda=2") or a JSON object into the struct, rejects unknown keys and values of the wrong
// type naming the key and the value, and lists every option with its default for `tmdopt list`.
// Range checks live in the struct's validate() and name the field and the bound it broke.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "optim/types.hpp"

namespace tmdopt::optim {

/// A parsed "name:key=value,key=value" spec. Values are JSON: numbers, true/false, [a;b;c] or [a,b,c]
/// arrays; anything that is not valid JSON is kept as a string.
struct Spec {
  std::string name;
  nlohmann::json params = nlohmann::json::object();
  /// Parses "name" or "name:k=v,k=v". Throws InvalidOption on a malformed spec (empty key, missing '=',
  /// duplicate key).
  static Spec parse(const std::string& text);
  /// Reads {"name": ..., other keys...} or {"name": ..., "options": {...}}.
  static Spec from_json(const nlohmann::json& j);
  std::string to_string() const;
};

/// Largest value of an integer option whose field names no other (OptionField::max). Every integer option
/// of an optimiser or a problem is a count — individuals, points, generations, samples, a batch, a
/// dimension — and a count sizes memory or work before the first evaluation: `ga:population=10000000000`
/// ended in std::bad_alloc, `ga:population=100000000` in minutes of drawing points for a budget of 100.
/// A million of anything is far beyond what any of them needs on this problem class.
inline constexpr double kMaxCountOption = 1e6;
/// The limit of integer options that only stop a run (an evaluation, iteration or generation limit, a
/// restart count): they allocate nothing, so they may be as large as a budget (2^53, exact in a double).
inline constexpr double kUnlimitedCount = 9007199254740992.0;

/// One documented option of a struct Opts.
template <class Opts>
struct OptionField {
  using Member =
      std::variant<double Opts::*, int Opts::*, std::int64_t Opts::*, std::size_t Opts::*, bool Opts::*,
                   std::string Opts::*, std::vector<double> Opts::*, std::vector<std::string> Opts::*>;
  std::string key;  ///< public name, e.g. "eta"
  Member member;    ///< the field it sets
  std::string doc;  ///< what it does, with its unit and range
  /// Largest value accepted (for an array: of each entry), checked by OptionTable::apply before the value
  /// is stored; unset: kMaxCountOption for integer options (int: also >= −kMaxCountOption), none for reals.
  std::optional<double> max = std::nullopt;
};

/// Description of one option for listings: key, type, default (as JSON), documentation.
struct OptionInfo {
  std::string key;
  std::string type;
  nlohmann::json default_value;
  std::string doc;
  std::optional<double> max = std::nullopt;  ///< the largest value accepted, if any (OptionField::max)
};

namespace detail {
[[noreturn]] void throw_bad_value(const std::string& owner, const std::string& key, const nlohmann::json& v,
                                  const std::string& expected);
[[noreturn]] void throw_unknown_key(const std::string& owner, const std::string& key,
                                    const std::vector<std::string>& known);
/// A limit as printed in messages and listings: an integer as one ("1000000"), else the shortest real.
std::string format_limit(double max);
/// Throws InvalidOption "<owner>: option '<key>' = <value> is above its limit <max> (...)" when a number
/// of `v` (itself, or an entry of an array) is larger than `max` (or, `symmetric`, below −max).
void check_limit(const std::string& owner, const std::string& key, const nlohmann::json& v, double max,
                 bool symmetric);
}  // namespace detail

/// Binds the fields of Opts to their public names.
template <class Opts>
class OptionTable {
 public:
  OptionTable(std::string owner, std::vector<OptionField<Opts>> fields)
      : owner_(std::move(owner)), fields_(std::move(fields)) {}

  /// Sets the fields named in `params` (a JSON object) on `opts`; unknown keys and wrong types throw
  /// InvalidOption naming the owner, the key and the value.
  void apply(const nlohmann::json& params, Opts& opts) const {
    if (!params.is_object()) detail::throw_bad_value(owner_, "(options)", params, "a JSON object");
    for (const auto& item : params.items()) {
      // Named copies, not a structured binding: clang 14 (the fuzz preset) cannot capture bindings.
      const std::string& key = item.key();
      const nlohmann::json& value = item.value();
      const OptionField<Opts>* field = find(key);
      if (field == nullptr) detail::throw_unknown_key(owner_, key, keys());
      std::visit(
          [&](auto member) {
            check_limit(*field, opts.*member, value);
            assign(opts.*member, key, value);
          },
          field->member);
    }
  }

  /// Options with their defaults (read from a default-constructed Opts).
  std::vector<OptionInfo> describe() const {
    // On the heap: GCC 12 at -O3 otherwise warns, wrongly, that a member read through a member pointer
    // of a local may be uninitialised (-Wmaybe-uninitialized).
    const auto defaults = std::make_unique<const Opts>();
    std::vector<OptionInfo> out;
    for (const auto& f : fields_) {
      OptionInfo info{f.key, "", nullptr, f.doc};
      std::visit(
          [&](auto member) {
            describe_value((*defaults).*member, info);
            info.max = limit_of<std::remove_cvref_t<decltype((*defaults).*member)>>(f);
          },
          f.member);
      out.push_back(std::move(info));
    }
    return out;
  }

  /// The options of `opts` as a JSON object (recorded in results so that a run can be repeated).
  nlohmann::json to_json(const Opts& opts) const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& f : fields_) std::visit([&](auto member) { j[f.key] = opts.*member; }, f.member);
    return j;
  }

  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const auto& f : fields_) k.push_back(f.key);
    return k;
  }

 private:
  const OptionField<Opts>* find(const std::string& key) const {
    for (const auto& f : fields_)
      if (f.key == key) return &f;
    return nullptr;
  }
  /// The largest value a field of type T accepts (OptionField::max), if any.
  template <class T>
  static std::optional<double> limit_of(const OptionField<Opts>& f) {
    if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t> || std::is_same_v<T, std::size_t>)
      return f.max.value_or(kMaxCountOption);
    else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::vector<double>>)
      return f.max;
    else
      return std::nullopt;
  }
  template <class T>
  void check_limit(const OptionField<Opts>& f, const T&, const nlohmann::json& v) const {
    if (const std::optional<double> max = limit_of<T>(f))
      detail::check_limit(owner_, f.key, v, *max, std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>);
  }
  void assign(double& dst, const std::string& key, const nlohmann::json& v) const {
    if (!v.is_number()) detail::throw_bad_value(owner_, key, v, "a number");
    dst = v.get<double>();
  }
  void assign(int& dst, const std::string& key, const nlohmann::json& v) const {
    if (!v.is_number_integer()) detail::throw_bad_value(owner_, key, v, "an integer");
    dst = v.get<int>();
  }
  void assign(std::int64_t& dst, const std::string& key, const nlohmann::json& v) const {
    if (!v.is_number_integer()) detail::throw_bad_value(owner_, key, v, "an integer");
    dst = v.get<std::int64_t>();
  }
  void assign(std::size_t& dst, const std::string& key, const nlohmann::json& v) const {
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0)
      detail::throw_bad_value(owner_, key, v, "a non-negative integer");
    dst = v.get<std::size_t>();
  }
  void assign(bool& dst, const std::string& key, const nlohmann::json& v) const {
    if (!v.is_boolean()) detail::throw_bad_value(owner_, key, v, "true or false");
    dst = v.get<bool>();
  }
  void assign(std::string& dst, const std::string& key, const nlohmann::json& v) const {
    if (!v.is_string()) detail::throw_bad_value(owner_, key, v, "a string");
    dst = v.get<std::string>();
  }
  void assign(std::vector<double>& dst, const std::string& key, const nlohmann::json& v) const {
    if (v.is_number()) {
      dst = {v.get<double>()};
      return;
    }
    if (!v.is_array()) detail::throw_bad_value(owner_, key, v, "an array of numbers");
    dst.clear();
    for (const auto& e : v) {
      if (!e.is_number()) detail::throw_bad_value(owner_, key, v, "an array of numbers");
      dst.push_back(e.get<double>());
    }
  }
  void assign(std::vector<std::string>& dst, const std::string& key, const nlohmann::json& v) const {
    if (v.is_string()) {
      dst = {v.get<std::string>()};
      return;
    }
    if (!v.is_array()) detail::throw_bad_value(owner_, key, v, "an array of strings");
    dst.clear();
    for (const auto& e : v) {
      if (!e.is_string()) detail::throw_bad_value(owner_, key, v, "an array of strings");
      dst.push_back(e.get<std::string>());
    }
  }
  static void describe_value(double v, OptionInfo& i) { i.type = "double", i.default_value = v; }
  static void describe_value(int v, OptionInfo& i) { i.type = "int", i.default_value = v; }
  static void describe_value(std::int64_t v, OptionInfo& i) { i.type = "int", i.default_value = v; }
  static void describe_value(std::size_t v, OptionInfo& i) { i.type = "uint", i.default_value = v; }
  static void describe_value(bool v, OptionInfo& i) { i.type = "bool", i.default_value = v; }
  static void describe_value(const std::string& v, OptionInfo& i) { i.type = "string", i.default_value = v; }
  static void describe_value(const std::vector<double>& v, OptionInfo& i) {
    i.type = "double[]", i.default_value = v;
  }
  static void describe_value(const std::vector<std::string>& v, OptionInfo& i) {
    i.type = "string[]", i.default_value = v;
  }

  std::string owner_;
  std::vector<OptionField<Opts>> fields_;
};

}  // namespace tmdopt::optim
