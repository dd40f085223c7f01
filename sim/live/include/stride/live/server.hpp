#pragma once
/// \file
/// The live session's server (Boost.Beast on one thread of its own): the page's files over HTTP and, at
/// /live, the WebSocket that streams the state and takes the page's commands (docs/viewer.md, "Live sessions").
///
/// It binds to 127.0.0.1 unless told otherwise; a server bound elsewhere needs a token, which the page
/// presents as `?token=` of its address (and so of the WebSocket's). A WebSocket from a page of another
/// origin is refused. Each message is parsed and checked here (parseCommand); a bad one gets an error reply
/// and changes nothing. The state goes out at most `stream_hz` times a second (the latest one: a page that
/// reads slowly misses states, it never delays the control thread).

#include <stride/live/channel.hpp>

#include <filesystem>
#include <memory>
#include <string>

namespace stride::live {

struct ServerOptions {
  std::string bind = "127.0.0.1";  ///< address to listen on
  unsigned short port = 0;          ///< 0: a free port
  std::string token;                ///< required of every WebSocket when not empty; must not be empty off 127.0.0.1
  std::filesystem::path page_dir;   ///< the built page (index.html, viewer.js, viewer.css)
  std::filesystem::path robot_urdf; ///< served under /robot/ with its folder
  double stream_hz = 30;            ///< most states a second sent to each page
};

class Server {
 public:
  /// Binds the address and port (throws std::invalid_argument for an address that is not one, or off
  /// 127.0.0.1 without a token; std::runtime_error naming the address when it cannot bind).
  Server(Channel& channel, ServerOptions options);
  ~Server();  ///< stops the thread and closes every connection
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Starts the server's thread.
  void start();
  /// Sends what is still queued (the last state, the replies), then stops the thread (idempotent).
  void stop();
  unsigned short port() const;
  /// The page's address (with the token when there is one).
  std::string url() const;
  /// States sent to pages so far (each page counts once per state).
  long statesSent() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// True when `address` is a loopback address (127.0.0.0/8, ::1).
bool isLoopback(const std::string& address);

}  // namespace stride::live
