// The queues and the state buffer between a live session's control thread and its server.
#include <stride/live/channel.hpp>

#include <algorithm>
#include <cstring>
#include <utility>

namespace stride::live {

const char* toString(CommandKind kind) {
  switch (kind) {
    case CommandKind::Set: return "set";
    case CommandKind::Active: return "active";
    case CommandKind::Push: return "push";
    case CommandKind::Pause: return "pause";
    case CommandKind::Resume: return "resume";
    case CommandKind::Step: return "step";
    case CommandKind::Reload: return "reload";
  }
  return "?";
}

void Channel::setShape(std::size_t columns, std::size_t text_columns) {
  std::lock_guard lock(state_mutex_);
  pending_.row.assign(columns, 0.0);
  pending_.texts.assign(text_columns, {});
}

void Channel::setDescription(std::string json) {
  std::lock_guard lock(description_mutex_);
  description_ = std::move(json);
}

std::string Channel::description() const {
  std::lock_guard lock(description_mutex_);
  return description_;
}

void Channel::publish(long cycle, double time, bool paused, bool ended, std::span<const double> row,
                      std::span<const char* const> texts) {
  std::lock_guard lock(state_mutex_);
  pending_.cycle = cycle;
  pending_.time = time;
  pending_.paused = paused;
  pending_.ended = ended;
  std::copy_n(row.begin(), std::min(row.size(), pending_.row.size()), pending_.row.begin());
  for (std::size_t i = 0; i < pending_.texts.size() && i < texts.size(); ++i)
    copyText(pending_.texts[i], texts[i], std::strlen(texts[i]));
  fresh_ = true;
  ++published_;
}

bool Channel::takeState(State& state) {
  std::lock_guard lock(state_mutex_);
  if (!fresh_) return false;
  std::swap(state, pending_);
  // The swapped-in storage is the caller's previous state: give it the shape again (allocates only when the
  // caller's state was never sized, i.e. on the server's thread).
  if (pending_.row.size() != state.row.size()) pending_.row.assign(state.row.size(), 0.0);
  if (pending_.texts.size() != state.texts.size()) pending_.texts.assign(state.texts.size(), {});
  fresh_ = false;
  return true;
}

long Channel::published() const {
  std::lock_guard lock(state_mutex_);
  return published_;
}

}  // namespace stride::live
