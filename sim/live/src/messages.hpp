#pragma once
// The server's messages to the page as JSON text: a state, a reply or event, an error of a message.
#include <stride/live/channel.hpp>

#include <string>

namespace stride::live::detail {

/// {"type":"state","cycle":…,"time":…,"paused":…,"ended":…,"row":[…],"text":[…]} (NaN as null).
std::string stateMessage(const State& state);
/// {"type":"ack"|"error"|"event",…} of a control-thread reply.
std::string replyMessage(const Reply& reply);
/// {"type":"error","id":…,"message":…}: a message refused before it reached the control thread.
std::string errorMessage(std::int64_t id, const std::string& message);
/// `text` as a JSON string literal (quoted, escaped).
std::string jsonString(const std::string& text);

}  // namespace stride::live::detail
