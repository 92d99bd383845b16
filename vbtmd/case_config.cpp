#include "vbtmd/case_config.hpp"

#include "base/json_text.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/number_text.hpp"
#include "vbtmd/config_reader.hpp"

namespace tmdopt::vbtmd {

namespace {

std::string num(double v) {
  return base::number_text(v);
}

/// The layout a case gets when it names none: at the bridge's reference deck point (where its modal
/// masses are normalised), spread over ±8 m or the deck, whichever is narrower. For the reference bridge
/// that is TmdLayout's own default (s = 74 m); a 30 m bridge no longer gets TMDs off its end.
TmdLayout default_layout(const BridgeConfig& bridge, double half_width_m) {
  TmdLayout l;
  const DeckPoint& p = bridge.deck_point(bridge.reference_point);
  l.s_m = l.reference_s_m = p.s_m;
  l.reference_e_m = p.e_m;
  l.e_max_m = std::min(l.e_max_m, half_width_m);
  l.e_min_m = std::max(l.e_min_m, -half_width_m);
  return l;
}

TmdLayout read_layout(const ConfigReader& r, TmdLayout l) {
  l.s_m = r.number("s_m");
  l.e_min_m = r.number_or("e_min_m", l.e_min_m);
  l.e_max_m = r.number_or("e_max_m", l.e_max_m);
  if (l.e_max_m < l.e_min_m)
    r.fail("e_max_m", "must be >= e_min_m = " + num(l.e_min_m) + ", got " + num(l.e_max_m));
  l.mode = r.positive_integer_or("mode", l.mode);
  l.reference_s_m = r.number_or("reference_s_m", l.s_m);
  l.reference_e_m = r.number_or("reference_e_m", 0.0);
  r.finish();
  return l;
}

// One device's ratios: its own mass ratio is `mu_each`; `mu` is refused because tmdopt's μ is always the
// total of a design (issue 14), and a bare `mu` beside a device would read as either.
TmdRatios read_device_ratios(const ConfigReader& r) {
  for (const char* key : {"mu", "mu_total"})
    if (r.has(key))
      r.fail(key,
             "is not accepted for a device: write its own mass ratio as mu_each (in tmdopt mu and mu_total "
             "mean the total mass ratio of a design of several TMDs)");
  TmdRatios t;
  t.mu = r.positive("mu_each");
  t.alpha = r.positive("alpha");
  t.zeta = r.non_negative("zeta");
  return t;
}

// The design block: n identical TMDs of total mass ratio mu_total (or mu_each per TMD, total n·mu_each).
// The old key `mu` meant each TMD's (so 0.01 for the paper's 3-TMD); it is refused, not reinterpreted.
TmdDesign read_design(const ConfigReader& d) {
  if (d.has("mu"))
    d.fail(
        "mu",
        "is no longer accepted: it meant each TMD's mass ratio, while tmdopt's mu is now the total of the n "
        "TMDs everywhere; write mu_total (all TMDs together) or mu_each (per TMD), got " +
            d.raw("mu").dump());
  if (d.has("mu_total") && d.has("mu_each"))
    d.fail("mu_total",
           "and mu_each are both given: give exactly one (mu_total: all TMDs together; mu_each: "
           "per TMD)");
  if (!d.has("mu_total") && !d.has("mu_each"))
    d.fail("mu_total",
           "is missing: give the design's mass as mu_total (all TMDs together) or mu_each (per "
           "TMD)");
  TmdDesign design;
  design.n = d.positive_integer("n");
  design.mu_total = d.has("mu_total") ? d.positive("mu_total") : d.positive("mu_each") * design.n;
  design.alpha = d.positive("alpha");
  design.zeta = d.non_negative("zeta");
  d.finish();
  return design;
}

void check_on_deck(const std::string& field, double s_m, double e_m, double length_m, double half_width_m) {
  if (!(s_m >= 0 && s_m <= length_m))
    throw ConfigError(field + ".s_m must be on the bridge, in [0, " + num(length_m) + "], got " + num(s_m));
  if (!(std::abs(e_m) <= half_width_m))
    throw ConfigError(field + ".e_m must be within the deck, |e| <= " + num(half_width_m) + ", got " +
                      num(e_m));
}

}  // namespace

CaseConfig parse_case_config(const nlohmann::json& json, const std::string& path) {
  const ConfigReader r(json, path);
  CaseConfig c;
  c.name = r.string_or("name", "case");
  c.description = r.string_or("description", "");
  const nlohmann::json& bridge = r.raw("bridge");
  if (bridge.is_string())
    c.bridge = load_bridge_config(bridge.get<std::string>());
  else if (bridge.is_object())
    c.bridge = parse_bridge_config(bridge);
  else
    r.fail("bridge", "must be a bridge name, a path or an object, got " + base::echo(bridge));
  const double length_m = c.bridge.length_m();
  c.deck_half_width_m = r.positive_or("deck_half_width_m", c.deck_half_width_m);
  c.settings.road_surface_height_m = r.number_or("road_surface_height_m", c.settings.road_surface_height_m);
  c.traffic = parse_traffic_config(r.raw("traffic"), r.field("traffic"));
  for (std::size_t i = 0; i < c.traffic.vehicles.size(); ++i) {
    const TrafficVehicle& v = c.traffic.vehicles[i];
    for (const VehicleContact& k : v.model.contacts) {
      const double e = v.lane_offset_m + k.lateral_offset_m;
      if (std::abs(e) > c.deck_half_width_m)
        throw ConfigError(r.field("traffic") + " vehicle " + std::to_string(i) + ": lane_offset_m " +
                          num(v.lane_offset_m) + " puts a wheel at e = " + num(e) +
                          " m, off the deck (|e| <= deck_half_width_m = " + num(c.deck_half_width_m) + ")");
    }
  }
  c.road = r.has("road") ? parse_road_config(r.raw("road"), r.field("road")) : RoadProfileConfig{};
  if (!r.has("road")) c.road.smooth = true;

  c.tmd_layout = default_layout(c.bridge, c.deck_half_width_m);
  if (r.has("tmds")) {
    const ConfigReader t = r.object("tmds");
    c.tmd_layout = t.has("layout") ? read_layout(t.object("layout"), c.tmd_layout) : c.tmd_layout;
    check_on_deck(t.field("layout"), c.tmd_layout.s_m, c.tmd_layout.e_min_m, length_m, c.deck_half_width_m);
    check_on_deck(t.field("layout"), c.tmd_layout.s_m, c.tmd_layout.e_max_m, length_m, c.deck_half_width_m);
    if (t.has("design") && t.has("devices")) t.fail("design", "and devices are exclusive; give one");
    if (t.has("design")) {
      c.tmd_design = read_design(t.object("design"));
    }
    if (t.has("devices")) {
      int i = 0;
      for (const ConfigReader& d : t.objects("devices")) {
        TmdDevice dev;
        dev.s_m = d.number("s_m");
        dev.e_m = d.number("e_m");
        check_on_deck(d.path(), dev.s_m, dev.e_m, length_m, c.deck_half_width_m);
        if (d.has("mass_kg")) {
          Tmd p{dev.s_m, dev.e_m, d.number("mass_kg"), d.number("stiffness_n_m"), d.number("damping_n_s_m")};
          p.validate(d.path());
          dev.physical = p;
        } else {
          dev.ratios = read_device_ratios(d);
        }
        d.finish();
        c.tmd_devices.push_back(dev);
        ++i;
      }
    }
    t.finish();
  }
  if (r.has("solver")) {
    const ConfigReader s = r.object("solver");
    c.solver = parse_solver_kind(s.string_or("type", "fast"), s.field("type"));
    c.settings.num_modes = s.positive_integer_or("num_modes", c.settings.num_modes);
    c.settings.time_step_s = s.number_or("time_step_s", c.settings.time_step_s);
    c.settings.tail_s = s.number_or("tail_s", c.settings.tail_s);
    c.settings.duration_s = s.number_or("duration_s", c.settings.duration_s);
    c.settings.centrifugal = s.boolean_or("centrifugal", c.settings.centrifugal);
    s.finish();
    c.settings.validate(s.path());
  }
  if (r.has("outputs")) {
    for (const ConfigReader& o : r.objects("outputs")) {
      OutputPoint p{o.string("name"), o.number("s_m"), o.number("e_m")};
      check_on_deck(o.path(), p.s_m, p.e_m, length_m, c.deck_half_width_m);
      o.finish();
      c.outputs.push_back(p);
    }
  }
  if (c.outputs.empty())
    for (const DeckPoint& p : c.bridge.deck_points) c.outputs.push_back({p.name, p.s_m, p.e_m});
  c.reference_point = r.string_or("reference_point", c.outputs.empty() ? "" : c.outputs.front().name);
  reference_point_index(c, r.field("reference_point"));
  r.finish();
  return c;
}

std::size_t reference_point_index(const CaseConfig& c, const std::string& field) {
  std::string known;
  for (std::size_t i = 0; i < c.outputs.size(); ++i) {
    if (c.outputs[i].name == c.reference_point) return i;
    known += (known.empty() ? "" : ", ") + c.outputs[i].name;
  }
  throw ConfigError(field + " must name an output point (" + (known.empty() ? "none" : known) + "), got '" +
                    c.reference_point + "'");
}

CaseConfig load_case_config(const std::string& name_or_path) {
  return parse_case_config(load_config(name_or_path, "cases"), "case");
}

void override_case_speed(nlohmann::json& j, double speed_kmh) {
  if (!std::isfinite(speed_kmh) || speed_kmh <= 0)
    throw ConfigError("--speed-kmh must be > 0, got " + num(speed_kmh));
  if (!j.is_object() || !j.contains("traffic") || !j["traffic"].is_object())
    throw ConfigError("case: --speed-kmh needs a traffic object in the case");
  auto& t = j["traffic"];
  if (t.contains("motorcade") && t["motorcade"].is_object()) t["motorcade"]["speed_kmh"] = speed_kmh;
  if (t.contains("vehicles") && t["vehicles"].is_array())
    for (auto& v : t["vehicles"])
      if (v.is_object()) v["speed_kmh"] = speed_kmh;
}

std::shared_ptr<const PreparedCase> prepare_case(const CaseConfig& config,
                                                 std::shared_ptr<const ModalBasis> basis) {
  auto bridge = std::make_shared<const BridgeModel>(build_bridge(config.bridge));
  LaneGeometry geometry{bridge->length_m(), bridge->radius_m()};
  std::shared_ptr<const RoadProfile> road;
  if (!config.road.smooth)
    road = std::make_shared<const RoadProfile>(
        road_for_traffic(config.road, config.traffic, geometry, config.settings));
  return std::make_shared<const PreparedCase>(bridge, config.traffic, road, config.outputs, config.settings,
                                              std::move(basis));
}

ModeReference case_mode_reference(const CaseConfig& config, const PreparedCase& prepared) {
  return prepared.mode_reference(config.tmd_layout.mode, config.tmd_layout.reference_s_m,
                                 config.tmd_layout.reference_e_m);
}

std::vector<Tmd> case_tmds(const CaseConfig& config, const PreparedCase& prepared,
                           const std::optional<TmdDesign>& design_override) {
  const std::optional<TmdDesign>& design = design_override ? design_override : config.tmd_design;
  if (design) {
    const std::vector<double> offsets = config.tmd_layout.offsets_m(design->n);
    for (double e : offsets)
      check_on_deck("tmds.layout", config.tmd_layout.s_m, e, prepared.bridge().length_m(),
                    config.deck_half_width_m);
    return place_tmds(*design, config.tmd_layout, case_mode_reference(config, prepared));
  }
  std::vector<Tmd> out;
  for (const TmdDevice& d : config.tmd_devices) {
    if (d.physical)
      out.push_back(*d.physical);
    else
      out.push_back(tmd_from_ratios(*d.ratios, case_mode_reference(config, prepared), d.s_m, d.e_m));
  }
  return out;
}

}  // namespace tmdopt::vbtmd
