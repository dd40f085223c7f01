// The live server: one io_context on one thread; HTTP sessions for the page's files, WebSocket sessions
// for the state and the commands, a timer that sends the latest state and the control thread's replies.
#include <stride/live/server.hpp>

#include "files.hpp"
#include "messages.hpp"

#include <stride/live/parse_command.hpp>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <map>
#include <stdexcept>
#include <thread>
#include <utility>

namespace stride::live {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

constexpr std::size_t kMaxMessageBytes = 64 * 1024;  // a command is a few hundred bytes
constexpr std::size_t kReadChunkBytes = 16 * 1024;   // what one read may add to the buffer
constexpr std::size_t kMaxQueuedStates = 4;          // a page further behind misses states
constexpr double kReplyTick = 0.004;                 // s between two looks at the control thread's replies

/// Compares without stopping at the first difference (the time says nothing of the token).
bool sameToken(const std::string& a, const std::string& b) {
  unsigned char d = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ (i < b.size() ? b[i] : 0));
  return d == 0;
}

std::string queryValue(const std::string& target, const std::string& key) {
  const auto q = target.find('?');
  if (q == std::string::npos) return {};
  std::size_t at = q + 1;
  while (at <= target.size()) {
    const auto end = std::min(target.find('&', at), target.size());
    const std::string pair = target.substr(at, end - at);
    if (pair.rfind(key + "=", 0) == 0) return pair.substr(key.size() + 1);
    at = end + 1;
  }
  return {};
}

}  // namespace

class WsSession;

struct Server::Impl {
  Impl(Channel& c, ServerOptions o) : channel(c), options(std::move(o)), acceptor(io), timer(io) {}
  Channel& channel;
  ServerOptions options;
  net::io_context io;
  tcp::acceptor acceptor;
  net::steady_timer timer;
  std::thread thread;
  std::map<std::uint64_t, std::shared_ptr<WsSession>> pages;
  std::uint64_t next_client = 1;
  State state;
  std::chrono::steady_clock::time_point last_state{};
  std::atomic<long> states_sent{0};
  unsigned short port = 0;
  bool stopping = false;

  void accept();
  void tick();
  void flush();
  void broadcast(const std::string& message, bool is_state);
  /// Why the upgrade request may not open a WebSocket ("" when it may).
  std::string refusal(const detail::Request& req) const;
};

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket socket, Server::Impl& server, std::uint64_t id) : ws_(std::move(socket)), server_(server), id_(id) {}

  void accept(detail::Request req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    // No limit of the stream's own (it would close the connection): a message is read in chunks, and one
    // longer than kMaxMessageBytes is discarded as it arrives and answered with an error (onChunk).
    ws_.read_message_max(0);
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->server_.pages[self->id_] = self;
      spdlog::info("live: page {} connected", self->id_);
      self->send(self->server_.channel.description(), false);
      self->read();
    });
  }

  void send(std::string message, bool is_state) {
    if (is_state && queue_.size() > kMaxQueuedStates) return;
    queue_.push_back(std::move(message));
    if (queue_.size() == 1) write();
  }

  void close() {
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ec);
  }

 private:
  void read() {
    ws_.async_read_some(buffer_, kReadChunkBytes, [self = shared_from_this()](beast::error_code ec, std::size_t n) {
      if (ec) return self->drop(ec);
      self->onChunk(n);
      self->read();
    });
  }

  /// Keeps at most kMaxMessageBytes of a message; at its end, the message or the error for its size.
  void onChunk(std::size_t bytes) {
    received_ += bytes;
    if (received_ > kMaxMessageBytes) buffer_.consume(buffer_.size());
    if (!ws_.is_message_done()) return;
    const std::size_t size = std::exchange(received_, 0);
    if (size <= kMaxMessageBytes) return onMessage();
    spdlog::warn("live: page {}: refused a message of {} bytes", id_, size);
    send(detail::errorMessage(-1, "message: " + std::to_string(size) + " bytes (expected at most " +
                                      std::to_string(kMaxMessageBytes) + ": a command is a few hundred)"),
         false);
  }

  void onMessage() {
    const std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    if (!ws_.got_text()) return send(detail::errorMessage(-1, "message: binary (expected a JSON text message)"), false);
    auto parsed = parseCommand(text, id_);
    if (const auto* error = std::get_if<ParseError>(&parsed)) {
      spdlog::warn("live: page {}: refused: {}", id_, error->message);
      return send(detail::errorMessage(error->id, error->message), false);
    }
    if (!server_.channel.submit(std::get<Command>(parsed)))
      send(detail::errorMessage(std::get<Command>(parsed).id, "the command queue is full (256 commands wait): try again"), false);
  }

  void write() {
    ws_.text(true);
    ws_.async_write(net::buffer(queue_.front()), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->drop(ec);
      self->queue_.pop_front();
      if (!self->queue_.empty()) self->write();
    });
  }

  void drop(beast::error_code ec) {
    if (server_.pages.erase(id_) && ec != websocket::error::closed)
      spdlog::info("live: page {} disconnected ({})", id_, ec.message());
  }

  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  std::size_t received_ = 0;  // bytes of the message being read
  std::deque<std::string> queue_;
  Server::Impl& server_;
  std::uint64_t id_;
};

/// One HTTP connection: files, or the upgrade to a WebSocket at /live.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, Server::Impl& server) : stream_(std::move(socket)), server_(server) {}

  void read() {
    request_ = {};
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, request_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return;
      self->onRequest();
    });
  }

 private:
  void onRequest() {
    if (websocket::is_upgrade(request_)) {
      const std::string why = server_.refusal(request_);
      if (!why.empty()) {
        spdlog::warn("live: WebSocket refused: {}", why);
        return respond(detail::textResponse(request_, http::status::forbidden, why));
      }
      stream_.expires_never();
      auto page = std::make_shared<WsSession>(stream_.release_socket(), server_, server_.next_client++);
      return page->accept(std::move(request_));
    }
    respond(detail::fileResponse(request_, server_.options.page_dir, server_.options.robot_urdf));
  }

  void respond(detail::Response response) {
    auto res = std::make_shared<detail::Response>(std::move(response));
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
      if (ec || res->need_eof()) {
        beast::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->read();
    });
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  detail::Request request_;
  Server::Impl& server_;
};

std::string Server::Impl::refusal(const detail::Request& req) const {
  const std::string target(req.target());
  if (target.substr(0, target.find('?')) != "/live") return "no WebSocket at " + target + " (expected /live)";
  if (!options.token.empty() && !sameToken(queryValue(target, "token"), options.token))
    return "wrong or missing token (expected the token given to stride-sim --token, as ?token= of the page's address)";
  // A page of another site must not drive the robot through the user's browser: same origin only.
  const auto origin = req.find(http::field::origin);
  const auto host = req.find(http::field::host);
  if (origin != req.end() && (host == req.end() || origin->value() != "http://" + std::string(host->value())))
    return "origin " + std::string(origin->value()) + " is not this server's";
  return {};
}

void Server::Impl::accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec) return;  // closed by stop()
    beast::error_code ignored;
    socket.set_option(tcp::no_delay(true), ignored);  // small messages go out at once (no 40 ms Nagle delay)
    std::make_shared<HttpSession>(std::move(socket), *this)->read();
    accept();
  });
}

void Server::Impl::broadcast(const std::string& message, bool is_state) {
  for (auto& [id, page] : pages) page->send(message, is_state);
}

void Server::Impl::flush() {
  const auto now = std::chrono::steady_clock::now();
  // Due one tick early: the ticks are kReplyTick apart, a state waits at most one of them.
  const bool state_due =
      stopping || now - last_state >= std::chrono::duration<double>(1.0 / options.stream_hz - 0.5 * kReplyTick);
  if (state_due && channel.takeState(state)) {
    last_state = now;
    const std::string message = detail::stateMessage(state);
    broadcast(message, true);
    states_sent += static_cast<long>(pages.size());
  }
  Reply r;
  while (channel.nextReply(r)) {
    const std::string message = detail::replyMessage(r);
    if (r.client == 0) {
      broadcast(message, false);
      // A hierarchy taken changes the objects and their parameters: every page gets the new description.
      if (r.event && r.ok && r.kind == CommandKind::Reload) broadcast(channel.description(), false);
    } else if (const auto page = pages.find(r.client); page != pages.end()) {
      page->second->send(message, false);
    }
  }
}

void Server::Impl::tick() {
  flush();
  if (stopping) return;
  // Replies go out within a few milliseconds; states at the stream's rate.
  timer.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(std::min(kReplyTick, 1.0 / options.stream_hz))));
  timer.async_wait([this](beast::error_code ec) {
    if (!ec) tick();
  });
}

bool isLoopback(const std::string& address) {
  beast::error_code ec;
  const auto a = net::ip::make_address(address, ec);
  return !ec && a.is_loopback();
}

Server::Server(Channel& channel, ServerOptions options) : impl_(std::make_unique<Impl>(channel, std::move(options))) {
  auto& o = impl_->options;
  beast::error_code ec;
  const auto address = net::ip::make_address(o.bind, ec);
  if (ec) throw std::invalid_argument("--bind " + o.bind + ": not an IP address (expected e.g. 127.0.0.1 or 0.0.0.0)");
  if (!address.is_loopback() && o.token.empty())
    throw std::invalid_argument("--bind " + o.bind + " is not this machine only: it needs --token TOKEN, which the page must present");
  if (!(o.stream_hz > 0)) throw std::invalid_argument("the stream rate must be > 0 per second");
  const tcp::endpoint endpoint(address, o.port);
  impl_->acceptor.open(endpoint.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(endpoint, ec);
  if (!ec) impl_->acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) throw std::runtime_error("cannot listen on " + o.bind + ":" + std::to_string(o.port) + ": " + ec.message());
  impl_->port = impl_->acceptor.local_endpoint().port();
}

Server::~Server() { stop(); }

void Server::start() {
  impl_->accept();
  impl_->tick();
  impl_->thread = std::thread([this] { impl_->io.run(); });
}

void Server::stop() {
  if (!impl_->thread.joinable()) return;
  net::post(impl_->io, [this] {
    impl_->stopping = true;
    impl_->flush();  // the last state and the last replies
    beast::error_code ec;
    impl_->acceptor.close(ec);
    impl_->timer.cancel();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // their writes
  net::post(impl_->io, [this] {
    for (auto& [id, page] : impl_->pages) page->close();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  impl_->io.stop();
  impl_->thread.join();
  impl_->pages.clear();
}

unsigned short Server::port() const { return impl_->port; }

std::string Server::url() const {
  std::string host = impl_->options.bind;
  if (host.find(':') != std::string::npos) host = "[" + host + "]";
  std::string url = "http://" + host + ":" + std::to_string(impl_->port) + "/";
  return impl_->options.token.empty() ? url : url + "?token=" + impl_->options.token;
}

long Server::statesSent() const { return impl_->states_sent.load(); }

}  // namespace stride::live
