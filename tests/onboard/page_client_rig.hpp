#pragma once
// A browser's part for the page server's tests, on libwebsockets' client side: HTTPS GETs and
// WebSocket connections to 127.0.0.1 that send what a test says and record what comes back
// (binary messages, text messages, the close code and reason). Everything runs on the test's
// thread: pump() services the client until a condition holds or a bound is reached, and
// between pumps the test plays the control tick (the link's poll and status).

#include <libwebsockets.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hal/linux/monotonic_clock.hpp"

namespace teleop::onboard::testing {

using Bytes = std::vector<std::uint8_t>;

/// One client connection and what it saw.
struct PageClient {
  lws* wsi = nullptr;
  bool http = false;    ///< a GET rather than a WebSocket
  bool open = false;    ///< the WebSocket handshake completed
  bool closed = false;  ///< closed, refused or failed
  bool failed = false;  ///< the connection or the upgrade failed
  int http_status = 0;  ///< GET: the response status
  std::string body;     ///< GET: the body
  int close_code = 0;   ///< the server's close frame, if any
  std::string close_reason;
  std::vector<Bytes> binary;       ///< binary messages received, in order
  std::vector<std::string> texts;  ///< text messages received, in order
  std::vector<Bytes> to_send;      ///< queued messages (binary unless text_next)
  bool text_next = false;
  bool close_now = false;  ///< close at the next writable callback
  Bytes rx;                ///< a message being assembled
};

class PageClients {
 public:
  PageClients() : context_(shared_context()) {}
  /// Every open connection of these clients closes now. The records stay for the process:
  /// the shared context may still call back about a connection that is closing.
  ~PageClients() {
    lws_sul_cancel(&wakeup_);
    for (auto& c : clients_) {
      if (c->wsi != nullptr) {
        lws_set_timeout(c->wsi, PENDING_TIMEOUT_USER_OK, LWS_TO_KILL_SYNC);
      }
      retired().push_back(std::move(c));
    }
  }
  PageClients(const PageClients&) = delete;
  PageClients& operator=(const PageClients&) = delete;

  bool ok() const { return context_ != nullptr; }

  /// Opens a WebSocket to https://127.0.0.1:port`path` (origin "" sends none).
  PageClient& connect(std::uint16_t port, const std::string& path = "/link",
                      const std::string& origin = "") {
    return start(port, path, origin, false);
  }

  /// GETs https://127.0.0.1:port`path`.
  PageClient& get(std::uint16_t port, const std::string& path) {
    return start(port, path, "", true);
  }

  /// Queues one message on `c` and asks to write it.
  void send(PageClient& c, const Bytes& message) {
    c.to_send.push_back(message);
    if (c.wsi != nullptr && c.open) {
      lws_callback_on_writable(c.wsi);
    }
  }

  /// Closes `c` from the client's side (a normal close frame).
  void close(PageClient& c) {
    c.close_now = true;
    if (c.wsi != nullptr) {
      lws_callback_on_writable(c.wsi);
    }
  }

  /// Services the clients until `done()` or `max_ms` [ms] of monotonic time have passed,
  /// calling `between()` (the test's tick) after every service round.
  bool pump(const std::function<bool()>& done, std::uint32_t max_ms,
            const std::function<void()>& between = {}) {
    const std::uint64_t end = hal::monotonic_ns() + std::uint64_t{max_ms} * 1'000'000U;
    while (!done()) {
      if (hal::monotonic_ns() > end) {
        return false;
      }
      // libwebsockets sleeps until its next timer: one 1 ms ahead bounds each round.
      lws_sul_schedule(
          context_, 0, &wakeup_, [](lws_sorted_usec_list_t*) {}, LWS_US_PER_MS);
      lws_service(context_, 0);
      if (between) {
        between();
      }
    }
    return true;
  }

 private:
  static std::vector<std::unique_ptr<PageClient>>& retired() {
    static std::vector<std::unique_ptr<PageClient>> r;
    return r;
  }

  /// One client context for the whole process, as a browser is one process, and never
  /// destroyed: libwebsockets 4.1's client context does not free its TLS state when it is,
  /// which the leak check would report against the server's tests.
  static lws_context* shared_context() {
    static lws_protocols protocols[2] = {
        {"teleop-link-v2", &PageClients::callback, 0, 4096, 0, nullptr, 0},
        {nullptr, nullptr, 0, 0, 0, nullptr, 0}};
    static lws_context* const context = [] {
      lws_set_log_level(LLL_ERR, nullptr);
      lws_context_creation_info info{};
      info.port = CONTEXT_PORT_NO_LISTEN;
      info.protocols = protocols;
      // Only the test's self-signed server is met: the system's CA store is not loaded.
      info.options = LWS_SERVER_OPTION_DO_SSL_GLOBAL_INIT | LWS_SERVER_OPTION_DISABLE_OS_CA_CERTS;
      info.alpn = "http/1.1";
      return lws_create_context(&info);
    }();
    return context;
  }

  PageClient& start(std::uint16_t port, const std::string& path, const std::string& origin,
                    bool http) {
    clients_.push_back(std::make_unique<PageClient>());
    PageClient& c = *clients_.back();
    c.http = http;
    paths_.push_back(std::make_unique<std::string>(path));
    hosts_.push_back(std::make_unique<std::string>("127.0.0.1:" + std::to_string(port)));
    origins_.push_back(std::make_unique<std::string>(origin));
    lws_client_connect_info ci{};
    ci.context = context_;
    ci.address = "127.0.0.1";
    ci.port = port;
    ci.path = paths_.back()->c_str();
    ci.host = hosts_.back()->c_str();
    ci.origin = origin.empty() ? nullptr : origins_.back()->c_str();
    ci.ssl_connection =
        LCCSCF_USE_SSL | LCCSCF_ALLOW_SELFSIGNED | LCCSCF_SKIP_SERVER_CERT_HOSTNAME_CHECK;
    ci.protocol = http ? nullptr : "teleop-link-v2";
    ci.method = http ? "GET" : nullptr;
    ci.local_protocol_name = "teleop-link-v2";
    ci.alpn = "http/1.1";
    ci.userdata = &c;
    ci.pwsi = &c.wsi;
    if (lws_client_connect_via_info(&ci) == nullptr) {
      c.failed = true;
      c.closed = true;
    }
    return c;
  }

  static int callback(lws* wsi, lws_callback_reasons reason, void* user, void* in,
                      std::size_t len) {
    auto* c = static_cast<PageClient*>(user);
    if (c == nullptr) {
      return lws_callback_http_dummy(wsi, reason, user, in, len);
    }
    const auto* bytes = static_cast<const std::uint8_t*>(in);
    switch (reason) {
      case LWS_CALLBACK_CLIENT_ESTABLISHED:
        c->open = true;
        if (!c->to_send.empty()) {
          lws_callback_on_writable(wsi);
        }
        return 0;
      case LWS_CALLBACK_CLIENT_CONNECTION_ERROR:
        c->failed = true;
        c->closed = true;
        c->wsi = nullptr;
        return 0;
      case LWS_CALLBACK_CLIENT_RECEIVE:
        c->rx.insert(c->rx.end(), bytes, bytes + len);
        if (lws_is_final_fragment(wsi) != 0 && lws_remaining_packet_payload(wsi) == 0) {
          if (lws_frame_is_binary(wsi) != 0) {
            c->binary.push_back(c->rx);
          } else {
            c->texts.emplace_back(c->rx.begin(), c->rx.end());
          }
          c->rx.clear();
        }
        return 0;
      case LWS_CALLBACK_WS_PEER_INITIATED_CLOSE:
        if (len >= 2) {
          c->close_code = (bytes[0] << 8) | bytes[1];
          c->close_reason.assign(reinterpret_cast<const char*>(bytes) + 2, len - 2);
        }
        return 0;
      case LWS_CALLBACK_CLIENT_CLOSED:
        c->closed = true;
        c->wsi = nullptr;
        return 0;
      case LWS_CALLBACK_CLIENT_WRITEABLE: {
        if (c->close_now) {
          lws_close_reason(wsi, LWS_CLOSE_STATUS_NORMAL, nullptr, 0);
          return -1;
        }
        if (c->to_send.empty()) {
          return 0;
        }
        const Bytes m = c->to_send.front();
        c->to_send.erase(c->to_send.begin());
        std::vector<std::uint8_t> buf(LWS_PRE + m.size());
        std::memcpy(buf.data() + LWS_PRE, m.data(), m.size());
        const auto mode = c->text_next ? LWS_WRITE_TEXT : LWS_WRITE_BINARY;
        if (lws_write(wsi, buf.data() + LWS_PRE, m.size(), mode) < static_cast<int>(m.size())) {
          return -1;
        }
        if (!c->to_send.empty()) {
          lws_callback_on_writable(wsi);
        }
        return 0;
      }
      case LWS_CALLBACK_ESTABLISHED_CLIENT_HTTP:
        c->http_status = static_cast<int>(lws_http_client_http_response(wsi));
        return 0;
      case LWS_CALLBACK_RECEIVE_CLIENT_HTTP_READ:
        c->body.append(static_cast<const char*>(in), len);
        return 0;
      case LWS_CALLBACK_RECEIVE_CLIENT_HTTP: {
        char buf[LWS_PRE + 4096];
        char* p = buf + LWS_PRE;
        int n = static_cast<int>(sizeof(buf) - LWS_PRE);
        return lws_http_client_read(wsi, &p, &n) < 0 ? -1 : 0;
      }
      case LWS_CALLBACK_COMPLETED_CLIENT_HTTP:
      case LWS_CALLBACK_CLOSED_CLIENT_HTTP:
        c->closed = true;
        c->wsi = nullptr;
        return 0;
      default:
        return 0;
    }
  }

  lws_context* context_ = nullptr;
  lws_sorted_usec_list_t wakeup_{};
  std::vector<std::unique_ptr<PageClient>> clients_;
  std::vector<std::unique_ptr<std::string>> paths_;
  std::vector<std::unique_ptr<std::string>> hosts_;
  std::vector<std::unique_ptr<std::string>> origins_;
};

}  // namespace teleop::onboard::testing
