#include "optim/output_dir.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "base/json_text.hpp"
#include "optim/json_diff.hpp"
#include "optim/json_io.hpp"

namespace tmdopt::optim {

namespace fs = std::filesystem;

namespace {
constexpr const char* kLockName = ".tmdopt.lock";
constexpr const char* kManifestName = "manifest.json";

std::string read_small_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string config_hash(const nlohmann::json& config) {
  // FNV-1a, 64 bit (Fowler, Noll, Vo): h = (h XOR byte) * 1099511628211, from 14695981039346656037.
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : config.dump()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {
/// A write_*_atomic temp file (json_io.cpp: ".NAME.tmp-" and mkstemp's 6 characters).
bool is_atomic_temp_name(const std::string& name) {
  const std::size_t at = name.rfind(".tmp-");
  return name.size() > 1 && name[0] == '.' && at != std::string::npos && at > 1 && name.size() == at + 11;
}
}  // namespace

void remove_stale_temp_files(const std::string& dir) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && is_atomic_temp_name(it->path().filename().string()))
      fs::remove(it->path(), ec);
}

OutputDir OutputDir::claim(const std::string& dir, const std::string& command, const nlohmann::json& config,
                           bool overwrite) {
  ensure_writable_directory(dir);
  const std::string shown = base::echo_text(dir);
  const fs::path lock_path = fs::path(dir) / kLockName;
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw OutputError("cannot lock output folder '" + shown + "': " + lock_path.string() + ": " +
                      std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string holder = read_small_file(lock_path);
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    ::close(fd);
    if (err == EWOULDBLOCK)
      throw OutputError("output folder '" + shown + "' is in use by another tmdopt run (" +
                        (holder.empty() ? std::string("pid unknown") : "pid " + base::echo_text(holder)) +
                        "); wait for it or choose another folder");
    throw OutputError("cannot lock output folder '" + shown + "': " + std::strerror(err));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) (void)!::write(fd, pid.data(), pid.size());
  remove_stale_temp_files(dir);

  const std::string hash = config_hash(config);
  const fs::path manifest_path = fs::path(dir) / kManifestName;
  Previous previous = Previous::kNone;
  std::string previous_state;
  std::error_code ec;
  if (fs::exists(manifest_path, ec)) {
    nlohmann::json old;
    try {
      old = base::parse_json_text(read_small_file(manifest_path), manifest_path.string());
    } catch (const base::JsonTextError& e) {
      if (!overwrite) {
        ::close(fd);
        throw OutputError("output folder '" + shown + "': unreadable manifest (" + e.what() +
                          "); pass --overwrite to replace the folder's run");
      }
    }
    const std::string old_hash =
        old.is_object() && old.contains("config_hash") && old["config_hash"].is_string()
            ? old["config_hash"].get<std::string>()
            : "";
    const std::string old_command = old.is_object() && old.contains("command") && old["command"].is_string()
                                        ? old["command"].get<std::string>()
                                        : "";
    if (old.is_object() && old.contains("state") && old["state"].is_string())
      previous_state = old["state"].get<std::string>();
    if (old_hash == hash && old_command == command) {
      previous = Previous::kSameConfig;
    } else if (!overwrite) {
      ::close(fd);
      throw OutputError(
          "output folder '" + shown + "' holds the results of another " +
          (old_command.empty() ? std::string("run") : "'" + base::echo_text(old_command) + "' run") +
          " (configuration " + base::echo_text(old_hash) + ", this one " + hash +
          (old.is_object() && old.contains("config") && old_command == command
               ? ": " + describe_json_differences(old["config"], config)
               : std::string()) +
          "); choose another folder, or pass --overwrite to replace it");
    } else {
      previous = Previous::kReplaced;
    }
  } else {
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.path().filename() != kLockName) {
        previous = Previous::kUnmanaged;
        break;
      }
    }
  }
  nlohmann::json manifest = {{"command", command}, {"config_hash", hash},      {"config", config},
                             {"state", "running"}, {"started_utc", utc_now()}, {"pid", ::getpid()}};
  OutputDir out(dir, fd, std::move(manifest), previous);
  out.hash_ = hash;
  out.previous_state_ = previous_state;
  write_json_atomic(out.manifest_path(), out.manifest_);
  return out;
}

OutputDir::OutputDir(std::string dir, int lock_fd, nlohmann::json manifest, Previous previous)
    : dir_(std::move(dir)), lock_fd_(lock_fd), manifest_(std::move(manifest)), previous_(previous) {}

OutputDir::OutputDir(OutputDir&& other) noexcept
    : dir_(std::move(other.dir_)),
      lock_fd_(other.lock_fd_),
      manifest_(std::move(other.manifest_)),
      previous_(other.previous_),
      previous_state_(std::move(other.previous_state_)),
      hash_(std::move(other.hash_)) {
  other.lock_fd_ = -1;
}

OutputDir::~OutputDir() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // closing the descriptor releases the flock
}

std::string OutputDir::manifest_path() const {
  return (fs::path(dir_) / kManifestName).string();
}

void OutputDir::finish(const nlohmann::json& summary) {
  manifest_["state"] = "complete";
  manifest_["finished_utc"] = utc_now();
  if (!summary.empty()) manifest_["summary"] = summary;
  write_json_atomic(manifest_path(), manifest_);
}

}  // namespace tmdopt::optim
