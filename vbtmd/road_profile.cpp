#include "vbtmd/road_profile.hpp"

#include "base/json_text.hpp"
#include "base/number_text.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <stdexcept>

#include "vbtmd/config_reader.hpp"
#include "vbtmd/fft.hpp"

namespace tmdopt::vbtmd {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMaxTableDxM = 0.05;     // largest table spacing allowed (m)
constexpr double kMaxTableNodes = 2.0e7;  // guard against absurd lengths (≈ 320 MB per track)
constexpr double kMaxWaviness = 10.0;     // (n/n0)^-w stays finite for any sane band
constexpr int kMaxHarmonics = 10'000'000;

std::string num(double v) { return base::exact_number_text(v); }

[[noreturn]] void bad(const std::string& path, const std::string& field, const std::string& what) {
  throw ConfigError(path + "." + field + " " + what);
}

/// Uniform in [0, 1) from the top 53 bits (portable, unlike std::uniform_real_distribution).
double unit_uniform(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

/// Gd(n) inside the band without the band test.
double psd_in_band(const RoadProfileConfig& c, double gd_n0_m3, double n) {
  return gd_n0_m3 * std::pow(n / c.n0_cycles_m, -c.waviness);
}

std::size_t node_count(const RoadProfileConfig& c) {
  return static_cast<std::size_t>(std::ceil(c.length_m / c.table_dx_m)) + 1;
}

/// Harmonic superposition: midpoint frequencies, amplitudes sqrt(2 Gd Δn), one phase per harmonic.
std::vector<RoadHarmonic> harmonic_lines(const RoadProfileConfig& c, std::mt19937_64& engine) {
  const double gd0 = road_gd_n0_m3(c);
  const double dn = (c.n_max_cycles_m - c.n_min_cycles_m) / c.num_harmonics;
  std::vector<RoadHarmonic> lines(static_cast<std::size_t>(c.num_harmonics));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double n = c.n_min_cycles_m + (static_cast<double>(i) + 0.5) * dn;
    lines[i] = {n, std::sqrt(2.0 * psd_in_band(c, gd0, n) * dn), kTwoPi * unit_uniform(engine)};
  }
  return lines;
}

/// FFT length for the fft method: a power of two N with N dx ≥ length (the last node may be node N, which is
/// node 0 again: the profile has period N dx) giving at least num_harmonics lines in the band.
std::size_t fft_length(const RoadProfileConfig& c) {
  const double need_lines =
      static_cast<double>(c.num_harmonics) / ((c.n_max_cycles_m - c.n_min_cycles_m) * c.table_dx_m);
  std::size_t n = 8;
  while (static_cast<double>(n) < need_lines || n + 1 < node_count(c)) n <<= 1;
  return n;
}

/// Inverse-FFT method: lines n_k = k Δn, Δn = 1/(N dx), inside the band; phases relative to start_m.
std::vector<RoadHarmonic> fft_lines(const RoadProfileConfig& c, std::mt19937_64& engine) {
  const double gd0 = road_gd_n0_m3(c);
  const std::size_t n_fft = fft_length(c);
  const double dn = 1.0 / (static_cast<double>(n_fft) * c.table_dx_m);
  const auto k_lo = static_cast<std::size_t>(std::ceil(c.n_min_cycles_m / dn));
  const auto k_hi = static_cast<std::size_t>(std::floor(c.n_max_cycles_m / dn));
  std::vector<RoadHarmonic> lines;
  for (std::size_t k = std::max<std::size_t>(k_lo, 1); k <= k_hi && k < n_fft / 2; ++k) {
    const double n = static_cast<double>(k) * dn;
    lines.push_back({n, std::sqrt(2.0 * psd_in_band(c, gd0, n) * dn), kTwoPi * unit_uniform(engine)});
  }
  if (lines.empty())
    throw ConfigError("road: the band [" + num(c.n_min_cycles_m) + ", " + num(c.n_max_cycles_m) +
                      "] cycle/m holds no FFT line of spacing " + num(dn));
  return lines;
}

/// Harmonic superposition on the nodes x_j = x0 + j dx, j < z.size(), by Bluestein's chirp-z transform
/// (Bluestein, IEEE Trans. Audio Electroacoust. 18 (1970) 451; Rabiner, Schafer & Rader, Bell Syst. Tech.
/// J. 48 (1969) 1249), exact up to round-off at O((N + M) log(N + M)) cost instead of N M:
///   with equispaced n_i = n_1 + i Δn (i < N) and c_i = A_i e^{i(2π n_i x0 + φ_i)},
///   z_j = Re[e^{2πi n_1 j dx} y_j],  y_j = Σ_i c_i w^{ij},  w = e^{iα},  α = 2π Δn dx,
///   and ij = (i² + j² − (j − i)²)/2 makes y a convolution:
///   y_j = e^{iα j²/2} Σ_i (c_i e^{iα i²/2}) e^{−iα (j−i)²/2}.
/// The slope is the same with c_i replaced by (2πi n_i) c_i. Phase round-off grows like ε α (N + M)²/2,
/// about 3e-10 rad for 82 000 nodes: negligible.
void tabulate_chirp_z(const std::vector<RoadHarmonic>& lines, double x0, double dx, std::vector<double>& z,
                      std::vector<double>& s) {
  const std::size_t n = lines.size(), m = z.size();
  const double n1 = lines.front().frequency_cycles_m;
  const double dn = n > 1 ? lines[1].frequency_cycles_m - n1 : 0.0;
  const double alpha = kTwoPi * dn * dx;
  std::size_t len = 1;
  while (len < n + m - 1) len <<= 1;
  const auto chirp = [alpha](std::size_t k) {  // e^{iα k²/2}
    const double kd = static_cast<double>(k);
    return std::polar(1.0, 0.5 * alpha * kd * kd);
  };
  std::vector<std::complex<double>> kernel(len), za(len), sa(len);
  for (std::size_t k = 0; k < m; ++k) kernel[k] = std::conj(chirp(k));
  for (std::size_t k = 1; k < n; ++k) kernel[len - k] = std::conj(chirp(k));
  for (std::size_t i = 0; i < n; ++i) {
    const RoadHarmonic& h = lines[i];
    const double omega = kTwoPi * h.frequency_cycles_m;
    const std::complex<double> c = std::polar(h.amplitude_m, omega * x0 + h.phase_rad) * chirp(i);
    za[i] = c;
    sa[i] = std::complex<double>(0, omega) * c;
  }
  fft_in_place(kernel, false);
  fft_in_place(za, false);
  fft_in_place(sa, false);
  for (std::size_t k = 0; k < len; ++k) {
    za[k] *= kernel[k];
    sa[k] *= kernel[k];
  }
  fft_in_place(za, true);
  fft_in_place(sa, true);
  const double scale = 1.0 / static_cast<double>(len);
  for (std::size_t j = 0; j < m; ++j) {
    const std::complex<double> shift =
        std::polar(scale, kTwoPi * n1 * static_cast<double>(j) * dx) * chirp(j);
    z[j] = (shift * za[j]).real();
    s[j] = (shift * sa[j]).real();
  }
}

}  // namespace

double road_class_gd_n0_m3(RoadClass road_class) {
  // A = 16e-6 m³, each class four times the previous (ISO 8608 Table 3).
  return 16e-6 * std::pow(4.0, static_cast<int>(road_class));
}

std::string to_string(RoadClass road_class) {
  return std::string(1, static_cast<char>('A' + static_cast<int>(road_class)));
}

RoadClass parse_road_class(const std::string& text, const std::string& field) {
  if (text.size() == 1) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
    if (c >= 'A' && c <= 'H') return static_cast<RoadClass>(c - 'A');
  }
  throw ConfigError(field + " must be an ISO 8608 class \"A\" ... \"H\", got \"" + text + "\"");
}

void RoadProfileConfig::validate(const std::string& path) const {
  if (!(std::isfinite(gd_n0_m3) && gd_n0_m3 >= 0))
    bad(path, "gd_n0_m3", "must be >= 0 (0 = the class mean), got " + num(gd_n0_m3));
  if (!(std::isfinite(n0_cycles_m) && n0_cycles_m > 0))
    bad(path, "n0_cycles_m", "must be > 0, got " + num(n0_cycles_m));
  if (!(waviness >= 0 && waviness <= kMaxWaviness))
    bad(path, "waviness", "must be in [0, " + num(kMaxWaviness) + "], got " + num(waviness));
  if (!(std::isfinite(n_min_cycles_m) && n_min_cycles_m > 0))
    bad(path, "n_min_cycles_m", "must be > 0, got " + num(n_min_cycles_m));
  if (!(std::isfinite(n_max_cycles_m) && n_max_cycles_m > n_min_cycles_m))
    bad(path, "n_max_cycles_m",
        "must be > n_min_cycles_m (" + num(n_min_cycles_m) + "), got " + num(n_max_cycles_m));
  if (num_harmonics < 1 || num_harmonics > kMaxHarmonics)
    bad(path, "num_harmonics",
        "must be in [1, " + std::to_string(kMaxHarmonics) + "], got " + std::to_string(num_harmonics));
  if (method != RoadMethod::Harmonic && method != RoadMethod::Fft)
    bad(path, "method", "must be harmonic or fft, got " + std::to_string(static_cast<int>(method)));
  if (!(table_dx_m > 0 && table_dx_m <= kMaxTableDxM))
    bad(path, "table_dx_m", "must be in (0, " + num(kMaxTableDxM) + "], got " + num(table_dx_m));
  if (!(n_max_cycles_m * 4 * table_dx_m <= 1))
    bad(path, "n_max_cycles_m",
        "must be <= 1/(4 table_dx_m) = " + num(0.25 / table_dx_m) +
            " (at least 4 table nodes per shortest wavelength), got " + num(n_max_cycles_m));
  if (!std::isfinite(start_m)) bad(path, "start_m", "must be finite, got " + num(start_m));
  if (!smooth && !(std::isfinite(length_m) && length_m > 0))
    bad(path, "length_m",
        "must be > 0 (set by the case from the approach, bridge and traffic), got " + num(length_m));
  if (!smooth && !(length_m / table_dx_m <= kMaxTableNodes))
    bad(path, "length_m",
        "gives more than " + num(kMaxTableNodes) + " table nodes at table_dx_m = " + num(table_dx_m) +
            ", got " + num(length_m));
}

RoadProfileConfig parse_road_config(const nlohmann::json& json, const std::string& path) {
  const ConfigReader r(json, path);
  RoadProfileConfig c;
  c.smooth = r.boolean_or("smooth", c.smooth);
  if (r.has("class") && r.has("gd_n0_m3"))
    r.fail("gd_n0_m3", "cannot be given together with " + r.field("class") + " (give one of them)");
  if (r.has("class")) c.road_class = parse_road_class(r.string("class"), r.field("class"));
  if (r.has("gd_n0_m3")) c.gd_n0_m3 = r.positive("gd_n0_m3");
  c.n0_cycles_m = r.positive_or("n0_cycles_m", c.n0_cycles_m);
  c.waviness = r.number_or("waviness", c.waviness);
  c.n_min_cycles_m = r.number_or("n_min_cycles_m", c.n_min_cycles_m);
  c.n_max_cycles_m = r.number_or("n_max_cycles_m", c.n_max_cycles_m);
  c.num_harmonics = r.has("num_harmonics") ? r.integer("num_harmonics") : c.num_harmonics;
  if (r.has("method")) {
    const std::string m = r.string("method");
    if (m == "harmonic") {
      c.method = RoadMethod::Harmonic;
    } else if (m == "fft") {
      c.method = RoadMethod::Fft;
    } else {
      r.fail("method", "must be \"harmonic\" or \"fft\", got \"" + m + "\"");
    }
  }
  if (r.has("seed")) {
    const auto& v = r.raw("seed");
    if (!v.is_number_unsigned()) r.fail("seed", "must be a non-negative integer, got " + base::echo(v));
    c.seed = v.get<std::uint64_t>();
  }
  c.independent_tracks = r.boolean_or("independent_tracks", c.independent_tracks);
  c.table_dx_m = r.number_or("table_dx_m", c.table_dx_m);
  r.finish();
  // start_m and length_m come from the case; check the rest now with a placeholder length.
  RoadProfileConfig check = c;
  check.length_m = 1;
  check.validate(path);
  return c;
}

double road_gd_n0_m3(const RoadProfileConfig& config) {
  return config.gd_n0_m3 > 0 ? config.gd_n0_m3 : road_class_gd_n0_m3(config.road_class);
}

double road_psd_m3(const RoadProfileConfig& config, double n_cycles_m) {
  if (std::isnan(n_cycles_m)) throw std::invalid_argument("road_psd_m3: frequency is NaN");
  if (config.smooth || n_cycles_m < config.n_min_cycles_m || n_cycles_m > config.n_max_cycles_m) return 0;
  return psd_in_band(config, road_gd_n0_m3(config), n_cycles_m);
}

double road_band_variance_m2(const RoadProfileConfig& c) {
  if (c.smooth) return 0;
  // ∫ Gd0 (n/n0)^-w dn = Gd0 n0^w [n^(1-w)/(1-w)], or Gd0 n0 ln(n_max/n_min) for w = 1.
  const double gd0 = road_gd_n0_m3(c);
  if (std::abs(c.waviness - 1) < 1e-12)
    return gd0 * c.n0_cycles_m * std::log(c.n_max_cycles_m / c.n_min_cycles_m);
  const double e = 1 - c.waviness;
  return gd0 * std::pow(c.n0_cycles_m, c.waviness) *
         (std::pow(c.n_max_cycles_m, e) - std::pow(c.n_min_cycles_m, e)) / e;
}

RoadProfile::RoadProfile(const RoadProfileConfig& config) : config_(config) {
  config_.validate("road");
  if (config_.smooth) return;
  std::mt19937_64 engine(config_.seed);  // one engine: track 0's phases, then track 1's if independent
  const int tracks = config_.independent_tracks ? 2 : 1;
  for (int t = 0; t < tracks; ++t)
    harmonics_[t] =
        config_.method == RoadMethod::Harmonic ? harmonic_lines(config_, engine) : fft_lines(config_, engine);
  for (const auto& h : harmonics_[0]) variance_m2_ += 0.5 * h.amplitude_m * h.amplitude_m;

  for (int t = 0; t < tracks; ++t) tabulate(harmonics_[t], elevation_m_[t], slope_[t]);
  if (!config_.independent_tracks) {
    harmonics_[1] = harmonics_[0];
    table_of_track_[1] = 0;
  }
  if (config_.method == RoadMethod::Fft) {
    // Report phases relative to absolute x: cos(2π n (x − start) + φ) = cos(2π n x + φ − 2π n start).
    for (auto& lines : harmonics_)
      for (auto& h : lines) {
        double p = std::fmod(h.phase_rad - kTwoPi * h.frequency_cycles_m * config_.start_m, kTwoPi);
        h.phase_rad = p < 0 ? p + kTwoPi : p;
      }
  }
}

void RoadProfile::tabulate(const std::vector<RoadHarmonic>& lines, std::vector<double>& z,
                           std::vector<double>& s) const {
  const std::size_t nodes = node_count(config_);
  const double dx = config_.table_dx_m;
  z.assign(nodes, 0.0);
  s.assign(nodes, 0.0);
  if (config_.method == RoadMethod::Harmonic) {
    tabulate_chirp_z(lines, config_.start_m, dx, z, s);
    return;
  }
  // fft: z_j = Re Σ_k A_k e^{iφ_k} e^{2πi kj/N}, s_j = Re Σ_k (i 2π n_k) A_k e^{iφ_k} e^{2πi kj/N}, phases
  // relative to start_m (lines not yet shifted to absolute x).
  const std::size_t n_fft = fft_length(config_);
  const double dn = 1.0 / (static_cast<double>(n_fft) * dx);
  std::vector<std::complex<double>> zc(n_fft), sc(n_fft);
  for (const auto& h : lines) {
    const auto k = static_cast<std::size_t>(std::llround(h.frequency_cycles_m / dn));
    const std::complex<double> c = std::polar(h.amplitude_m, h.phase_rad);
    zc[k] = c;
    sc[k] = std::complex<double>(0, kTwoPi * h.frequency_cycles_m) * c;
  }
  fft_in_place(zc, /*inverse=*/true);
  fft_in_place(sc, /*inverse=*/true);
  for (std::size_t j = 0; j < nodes; ++j) {
    z[j] = zc[j % n_fft].real();
    s[j] = sc[j % n_fft].real();
  }
}

void RoadProfile::check_track(int track) const {
  if (track != 0 && track != 1)
    throw std::out_of_range("road profile: track must be 0 (left) or 1 (right), got " +
                            std::to_string(track));
}

const std::vector<RoadHarmonic>& RoadProfile::harmonics(int track) const {
  check_track(track);
  return harmonics_[track];
}

RoadPoint RoadProfile::at(double x_m, int track) const {
  check_track(track);
  if (config_.smooth) return {0.0, 0.0};
  const double end_m = config_.start_m + config_.length_m;
  if (!(x_m >= config_.start_m && x_m <= end_m))
    throw std::out_of_range("road profile: x = " + num(x_m) + " m is outside the generated range [" +
                            num(config_.start_m) + ", " + num(end_m) + "] m");
  const std::vector<double>& z = elevation_m_[table_of_track_[track]];
  const std::vector<double>& s = slope_[table_of_track_[track]];
  const double h = config_.table_dx_m;
  const double u = (x_m - config_.start_m) / h;
  std::size_t j = static_cast<std::size_t>(u);
  if (j + 1 >= z.size()) j = z.size() - 2;
  const double t = u - static_cast<double>(j);
  // Cubic Hermite on [x_j, x_j+1], t ∈ [0, 1]: p = h00 z0 + h10 h s0 + h01 z1 + h11 h s1.
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  const double d00 = 6 * t2 - 6 * t, d10 = 3 * t2 - 4 * t + 1, d01 = -d00, d11 = 3 * t2 - 2 * t;
  const double z0 = z[j], z1 = z[j + 1], s0 = s[j] * h, s1 = s[j + 1] * h;
  return {h00 * z0 + h10 * s0 + h01 * z1 + h11 * s1, (d00 * z0 + d10 * s0 + d01 * z1 + d11 * s1) / h};
}

std::vector<std::pair<double, double>> estimate_psd(const std::vector<double>& samples, double dx_m,
                                                    int segment) {
  if (segment < 8 || !is_power_of_two(static_cast<std::size_t>(segment)))
    throw std::invalid_argument("estimate_psd: segment must be a power of two >= 8, got " +
                                std::to_string(segment));
  if (!(dx_m > 0 && std::isfinite(dx_m)))
    throw std::invalid_argument("estimate_psd: dx_m must be > 0, got " + num(dx_m));
  const auto m = static_cast<std::size_t>(segment);
  if (samples.size() < m)
    throw std::invalid_argument("estimate_psd: need at least segment = " + std::to_string(m) +
                                " samples, got " + std::to_string(samples.size()));
  std::vector<double> window(m);
  double window_power = 0;
  for (std::size_t j = 0; j < m; ++j) {
    window[j] = 0.5 * (1 - std::cos(kTwoPi * static_cast<double>(j) / static_cast<double>(m)));  // Hann
    window_power += window[j] * window[j];
  }
  std::vector<double> sum(m / 2, 0.0);
  std::vector<std::complex<double>> buf(m);
  std::size_t count = 0;
  for (std::size_t first = 0; first + m <= samples.size(); first += m / 2, ++count) {
    double mean = 0;
    for (std::size_t j = 0; j < m; ++j) mean += samples[first + j];
    mean /= static_cast<double>(m);
    for (std::size_t j = 0; j < m; ++j) buf[j] = window[j] * (samples[first + j] - mean);
    fft_in_place(buf, /*inverse=*/false);
    for (std::size_t k = 1; k < m / 2; ++k) sum[k] += std::norm(buf[k]);
  }
  std::vector<std::pair<double, double>> out;
  const double dn = 1.0 / (static_cast<double>(m) * dx_m);
  for (std::size_t k = 1; k < m / 2; ++k)
    out.emplace_back(static_cast<double>(k) * dn,
                     2.0 * dx_m * sum[k] / (window_power * static_cast<double>(count)));
  return out;
}

}  // namespace tmdopt::vbtmd
