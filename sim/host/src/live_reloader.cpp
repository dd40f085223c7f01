// Loading a hierarchy for a live run off the control thread.
#include "live_reloader.hpp"

#include "host_setup.hpp"
#include "live_record.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

namespace stride::sim::detail {

namespace fs = std::filesystem;

fs::path underDirectory(const fs::path& dir, const std::string& file) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(dir, ec);
  const fs::path p = fs::weakly_canonical(fs::path(file).is_absolute() ? fs::path(file) : dir / file, ec);
  if (ec) return {};
  const auto [end, _] = std::mismatch(root.begin(), root.end(), p.begin(), p.end());
  return end == root.end() && p != root ? p : fs::path();
}

LiveReloader::LiveReloader(const std::string& hierarchy, fs::path out, Check check)
    : config_dir_(fs::weakly_canonical(fs::path(hierarchy)).parent_path()), out_(std::move(out)), check_(std::move(check)) {
  running(hierarchy);
  thread_ = std::thread([this] { loop(); });
}

LiveReloader::~LiveReloader() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void LiveReloader::running(const std::string& file) {
  std::lock_guard lock(mutex_);
  watched_ = fs::weakly_canonical(file);
  std::error_code ec;
  watched_time_ = fs::last_write_time(watched_, ec);
}

std::string LiveReloader::request(const std::string& file, std::uint64_t client, std::int64_t id) {
  std::lock_guard lock(mutex_);
  const fs::path p = file.empty() ? watched_ : underDirectory(config_dir_, file);
  if (p.empty())
    return "reload: '" + file + "' is not under the config directory " + config_dir_.string() +
           " (expected a hierarchy file there)";
  if (!fs::is_regular_file(p)) return "reload: " + p.string() + ": no such file (expected a hierarchy file)";
  if (pending_) return "reload: a load is under way; wait for its verdict";
  pending_ = true;
  request_file_ = p;
  request_client_ = client;
  request_id_ = id;
  wake_.notify_all();
  return {};
}

bool LiveReloader::take(Outcome& out) {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !done_) return false;
  out = std::move(*done_);
  done_.reset();
  return true;
}

LiveReloader::Outcome LiveReloader::load(const fs::path& file, std::uint64_t client, std::int64_t id) {
  Outcome o;
  o.file = file.string();
  o.client = client;
  o.id = id;
  try {
    const std::string text = readHierarchyText(file.string());
    core::ConfigDocument doc = hierarchyDocument(text, file.string());
    const std::vector<core::IncludedFile> included = doc.included;
    auto controller = std::make_unique<core::Controller>(std::move(doc));
    o.message = check_(*controller);
    if (!o.message.empty()) {
      o.message = file.string() + ": does not fit the run: " + o.message;
      return o;
    }
    const std::string stem = "reload_" + std::to_string(++copies_);
    o.copy = (out_ / (stem + ".xml")).string();
    writeCopy(o.copy, text);
    o.includes = writeIncludeCopies(out_, stem, included);
    o.controller = std::move(controller);
  } catch (const std::exception& e) {
    o.message = e.what();
  }
  return o;
}

void LiveReloader::loop() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, std::chrono::milliseconds(250));
    if (stop_ || done_) continue;  // the last outcome is not taken yet
    fs::path file;
    std::uint64_t client = 0;
    std::int64_t id = -1;
    if (pending_) {
      file = request_file_;
      client = request_client_;
      id = request_id_;
    } else {
      std::error_code ec;
      const auto time = fs::last_write_time(watched_, ec);
      if (ec || time == watched_time_) continue;
      watched_time_ = time;  // a save: loaded once, refused or taken
      file = watched_;
    }
    lock.unlock();
    spdlog::info("live: loading {}", file.string());
    Outcome o = load(file, client, id);
    lock.lock();
    pending_ = false;
    done_ = std::make_unique<Outcome>(std::move(o));
  }
}

}  // namespace stride::sim::detail
