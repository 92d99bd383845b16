#include "optim/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <ostream>

#include <unistd.h>

namespace tmdopt::optim {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

bool is_terminal(const std::ostream& out) {
  if (&out == &std::cout) return isatty(STDOUT_FILENO) != 0;
  if (&out == &std::cerr || &out == &std::clog) return isatty(STDERR_FILENO) != 0;
  return false;
}

Progress::Progress(std::ostream& out, std::uint64_t planned, ProgressOptions options)
    : out_(out),
      planned_(planned),
      options_(std::move(options)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {
  if (!(options_.interval_s > 0))
    throw InvalidOption("progress: interval_s must be > 0, got " + format_number(options_.interval_s));
}

Progress::~Progress() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (bar_open_) out_ << std::endl;
}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::begin(const std::string& stage) {
  std::lock_guard<std::mutex> lock(mutex_);
  stage_ = stage;
  best_ = std::numeric_limits<double>::quiet_NaN();
  print(true);
}

void Progress::add(std::uint64_t units, double best, std::uint64_t failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += units;
  failed_ += failed;
  if (std::isfinite(best) && !(best >= best_)) best_ = best;
  print(false);
}

std::size_t Progress::start_run(const std::string& label) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t slot = next_slot_++;
  running_[slot] = 0;
  stage_ = label;
  best_ = std::numeric_limits<double>::quiet_NaN();
  print(true);
  return slot;
}

void Progress::on_harness(std::size_t slot, const Harness& h) {
  std::lock_guard<std::mutex> lock(mutex_);
  running_[slot] = h.evaluations();
  running_failed_[slot] = h.failed_evaluations();
  best_ = h.best_f();
  print(false);
}

void Progress::end_run(std::size_t slot, std::uint64_t evaluations, std::uint64_t failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  running_.erase(slot);
  running_failed_.erase(slot);
  done_ += evaluations;
  failed_ += failed;
}

std::uint64_t Progress::failed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failed_locked();
}

std::uint64_t Progress::failed_locked() const {
  std::uint64_t f = failed_;
  for (const auto& [slot, n] : running_failed_) f += n;
  return f;
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  print(true);
  if (bar_open_) out_ << std::endl;
  bar_open_ = false;
}

std::uint64_t Progress::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_locked();
}

std::uint64_t Progress::done_locked() const {
  std::uint64_t d = done_;
  for (const auto& [slot, n] : running_) d += n;
  return d;
}

void Progress::print(bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (!force && since < (options_.bar ? 0.2 : options_.interval_s)) return;
  if (options_.bar && force && since < 0.05 && bar_open_) return;  // a burst of stage changes: skip
  last_ = now;
  const double elapsed = elapsed_s();
  const std::uint64_t d = done_locked();
  const double left = d > 0 && planned_ > d
                          ? elapsed / static_cast<double>(d) * static_cast<double>(planned_ - d)
                          : (planned_ <= d ? 0.0 : NAN);
  std::string tail = " (" + std::to_string(failed_locked()) + " failed evaluations), " +
                     format_duration(elapsed) + " elapsed, ~" + format_duration(left) + " left";
  if (!options_.bar) {
    out_ << options_.label << ": " << (stage_.empty() ? std::string() : "[" + stage_ + "] ") << d << "/"
         << planned_ << " " << options_.unit;
    if (std::isfinite(best_)) out_ << ", best " << best_;
    out_ << tail << std::endl;
    return;
  }
  constexpr int kWidth = 30;
  const double fraction = planned_ > 0 ? std::min(1.0, static_cast<double>(d) / planned_) : 1.0;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kWidth - filled), '.');
  char pct[16];
  std::snprintf(pct, sizeof pct, "%3.0f%%", 100.0 * fraction);
  std::string line = options_.label + " [" + bar + "] " + pct + " " + std::to_string(d) + "/" +
                     std::to_string(planned_) + " " + options_.unit + tail + "  " + stage_;
  if (line.size() > 150) line.resize(150);
  out_ << "\r" << line << "\033[K" << std::flush;  // \033[K clears what a longer previous line left
  bar_open_ = true;
}

}  // namespace tmdopt::optim
