#pragma once
/// \file
/// What the control thread and the server's thread of a live session share: commands in, replies out, the
/// latest state, and the session's description. Every queue is a fixed ring of fixed-size records and the
/// state is copied into storage sized once (setShape), so the control thread's side never allocates;
/// each side holds the lock only to copy one record.

#include <stride/live/command.hpp>

#include <array>
#include <cstddef>
#include <mutex>
#include <span>
#include <string>
#include <vector>

namespace stride::live {

/// A fixed-capacity FIFO of T guarded by a mutex: push fails when it is full (never allocates).
template <class T, std::size_t N>
class Ring {
 public:
  /// false when full (the record is not queued).
  bool push(const T& value) {
    std::lock_guard lock(mutex_);
    if (size_ == N) return false;
    slots_[(head_ + size_) % N] = value;
    ++size_;
    return true;
  }
  /// false when empty.
  bool pop(T& value) {
    std::lock_guard lock(mutex_);
    if (size_ == 0) return false;
    value = slots_[head_];
    head_ = (head_ + 1) % N;
    --size_;
    return true;
  }

 private:
  std::mutex mutex_;
  std::array<T, N> slots_{};
  std::size_t head_ = 0, size_ = 0;
};

/// Longest text value of a state's text column (bytes, without the terminating zero).
inline constexpr std::size_t kStateTextCapacity = 47;

/// One published state: a log row (the columns the description names) with its cycle and time.
struct State {
  long cycle = -1;
  double time = 0;
  bool paused = false;
  bool ended = false;  ///< the run is over (its last state)
  std::vector<double> row;
  /// The text of each text column (in column order of the text columns the description names).
  std::vector<std::array<char, kStateTextCapacity + 1>> texts;
};

/// Queues and buffers between the two threads. Commands: server → control; replies: control → server.
class Channel {
 public:
  static constexpr std::size_t kCommandSlots = 256, kReplySlots = 256;

  /// Sizes the state storage (columns, text columns); called before the run, and again after a reload
  /// changes nothing of the shape (the log's columns are fixed for the run).
  void setShape(std::size_t columns, std::size_t text_columns);
  /// The session's description (the hello message's JSON: columns, objects and their parameters, soles…);
  /// set before the run and after a reload, outside the cycle.
  void setDescription(std::string json);
  std::string description() const;

  /// Server side: queues a checked command; false when the queue is full.
  bool submit(const Command& c) { return commands_.push(c); }
  /// Control side: the next command, if any.
  bool nextCommand(Command& c) { return commands_.pop(c); }
  /// Control side: queues a reply (dropped, with false, when the queue is full).
  bool reply(const Reply& r) { return replies_.push(r); }
  /// Server side: the next reply, if any.
  bool nextReply(Reply& r) { return replies_.pop(r); }

  /// Control side: copies the row (its size the shape's) and texts into the pending state. No allocation.
  void publish(long cycle, double time, bool paused, bool ended, std::span<const double> row,
               std::span<const char* const> texts);
  /// Server side: swaps the pending state into `state` when one was published since the last call.
  bool takeState(State& state);
  /// States published since the start (the control side's count).
  long published() const;

 private:
  Ring<Command, kCommandSlots> commands_;
  Ring<Reply, kReplySlots> replies_;
  mutable std::mutex state_mutex_;
  State pending_;
  bool fresh_ = false;
  long published_ = 0;
  mutable std::mutex description_mutex_;
  std::string description_;
};

}  // namespace stride::live
