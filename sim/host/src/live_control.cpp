// The live run's cycle boundary: commands, pause and step, pacing, the stream.
#include "live_control.hpp"

#include "live_apply.hpp"

#include <spdlog/spdlog.h>

#include <exception>
#include <thread>

namespace stride::sim::detail {

LiveControl::LiveControl(const LiveOptions& options, const core::ColumnRegistry& columns, const std::filesystem::path& out)
    : options_(options), channel_(*options.channel), columns_(columns), record_(out), pacer_(options.speed, options.start_paused) {
  for (std::size_t q = 0; q < columns.specs().size(); ++q)
    if (columns.specs()[q].format == core::ColumnFormat::Text) text_quantities_.push_back(q);
  texts_.assign(text_quantities_.size(), "");
  channel_.setShape(static_cast<std::size_t>(columns.columnCount()), text_quantities_.size());
}

void LiveControl::answer(const live::Command& c, long k, double t, bool ok, const std::string& message) {
  live::Reply r;
  r.client = c.client;
  r.id = c.id;
  r.ok = ok;
  r.kind = c.kind;
  r.cycle = k;
  r.time = t;
  live::copyText(r.message, message.data(), message.size());
  if (!channel_.reply(r)) spdlog::warn("live: the reply queue is full; a reply to the page was dropped");
  record_.add(c, k, t, ok, message);
  if (!ok) spdlog::warn("live: t = {:.3f} s: {} refused: {}", t, live::toString(c.kind), message);
}

void LiveControl::event(live::CommandKind kind, long k, double t, bool ok, const std::string& message, double torque_step,
                        double torque_jump) {
  live::Reply r;
  r.event = true;
  r.ok = ok;
  r.kind = kind;
  r.cycle = k;
  r.time = t;
  r.torque_step = torque_step;
  r.torque_jump = torque_jump;
  live::copyText(r.message, message.data(), message.size());
  channel_.reply(r);
}

void LiveControl::take(core::Controller& controller, Engine& engine, const Model& model, long k, double t) {
  live::Command c;
  while (channel_.nextCommand(c)) {
    switch (c.kind) {
      case live::CommandKind::Pause:
        pacer_.pause();
        answer(c, k, t, true, "paused before cycle " + std::to_string(k));
        break;
      case live::CommandKind::Resume:
        pacer_.resume(t);
        answer(c, k, t, true, "running");
        break;
      case live::CommandKind::Step:
        if (!pacer_.paused()) {
          answer(c, k, t, false, "step: the run is not paused (expected pause first)");
          break;
        }
        pacer_.step(c.cycles);
        answer(c, k, t, true, std::to_string(c.cycles) + " cycle(s)");
        break;
      case live::CommandKind::Reload:
        if (reload_) reload_(c);
        else answer(c, k, t, false, "reload: this run does not reload its hierarchy");
        break;
      default:
        try {
          answer(c, k, t, true, applyCommand(c, controller, engine, model, t));
          if (c.kind == live::CommandKind::Set && changed_) changed_(c.object.data());
        } catch (const std::exception& e) {
          answer(c, k, t, false, e.what());
        }
    }
  }
}

void LiveControl::boundary(core::Controller& controller, Engine& engine, const Model& model, long k, double t,
                           const std::atomic<bool>* cancel) {
  take(controller, engine, model, k, t);
  bool published_pause = false;
  while (!pacer_.mayRun()) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return;
    if (!published_pause && last_k_ >= 0) {  // the page learns that the run is paused (once it has a row)
      send(last_k_, last_t_, false);
      published_pause = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    take(controller, engine, model, k, t);
    if (idle_) idle_(controller, k, t);
  }
  pacer_.waitFor(t);
}

void LiveControl::publish(long k, double t, bool last) {
  last_k_ = k;  // the last cycle run (a pause publishes its row)
  last_t_ = t;
  send(k, t, last);  // every cycle: the server sends the latest at its stream's rate
}

void LiveControl::send(long k, double t, bool last) {
  for (std::size_t i = 0; i < text_quantities_.size(); ++i) texts_[i] = columns_.text(text_quantities_[i]);
  channel_.publish(k, t, pacer_.paused(), last, columns_.row(), texts_);
}

}  // namespace stride::sim::detail
