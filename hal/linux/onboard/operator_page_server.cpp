#include "hal/linux/onboard/operator_page_server.hpp"

#include <arpa/inet.h>
#include <libwebsockets.h>
#include <netinet/in.h>
#include <openssl/ssl.h>
#include <sodium.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

#include "firmware/protocol/guard_verdict.hpp"
#include "firmware/protocol/packet.hpp"
#include "hal/linux/camera_frame.hpp"
#include "hal/linux/monotonic_clock.hpp"

namespace teleop::onboard {

namespace {

constexpr const char* kLinkProtocol = "teleop-link-v2";
constexpr const char* kLinkPath = "/link";
constexpr int kCloseRefused = 4001;    ///< another operator is live
constexpr int kCloseDisplaced = 4002;  ///< this owner went quiet and a new page took the slot
constexpr lws_usec_t kHousekeepingUs = 100 * LWS_US_PER_MS;

std::uint32_t now_ms() noexcept {
  return static_cast<std::uint32_t>(hal::monotonic_ns() / 1'000'000U);
}

bool is_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool is_dir(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

/// True when `cert` and `key` are a PEM certificate and its private key, as OpenSSL (the TLS
/// libwebsockets uses) reads them. Checked before libwebsockets sees them, whose failed
/// context creation does not free what it had made.
bool usable_certificate(const std::string& cert, const std::string& key) {
  SSL_CTX* ctx = SSL_CTX_new(TLS_server_method());
  const bool ok = ctx != nullptr && SSL_CTX_use_certificate_chain_file(ctx, cert.c_str()) == 1 &&
                  SSL_CTX_use_PrivateKey_file(ctx, key.c_str(), SSL_FILETYPE_PEM) == 1 &&
                  SSL_CTX_check_private_key(ctx) == 1;
  SSL_CTX_free(ctx);
  return ok;
}

/// True when a TCP socket can listen on `address`:`port` now (port 0 always can), for the
/// same reason: a clear refusal before libwebsockets tries.
bool port_free(const std::string& address, std::uint16_t port) {
  if (port == 0) {
    return true;
  }
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (::inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1) {
    return false;
  }
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    return false;
  }
  const int one = 1;
  (void)::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  const bool ok =
      ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof(a)) == 0 && ::listen(fd, 1) == 0;
  ::close(fd);
  return ok;
}

/// " 'sha256-...'" for each inline script of the page (its import map): the page's own
/// inline scripts run, and nothing injected into it does. False when the file is unreadable.
bool inline_script_hashes(const std::string& index_html, std::string& out) {
  std::FILE* f = std::fopen(index_html.c_str(), "rb");
  if (f == nullptr) {
    return false;
  }
  std::string html;
  std::array<char, 4096> chunk{};
  for (std::size_t n = 0; (n = std::fread(chunk.data(), 1, chunk.size(), f)) > 0;) {
    html.append(chunk.data(), n);
  }
  std::fclose(f);
  out.clear();
  for (std::size_t at = html.find("<script"); at != std::string::npos;
       at = html.find("<script", at + 1)) {
    const std::size_t open_end = html.find('>', at);
    const std::size_t close = html.find("</script>", open_end);
    if (open_end == std::string::npos || close == std::string::npos) {
      break;
    }
    if (html.substr(at, open_end - at).find("src=") != std::string::npos) {
      continue;  // an external script: 'self' covers it
    }
    const std::string body = html.substr(open_end + 1, close - open_end - 1);
    std::array<unsigned char, crypto_hash_sha256_BYTES> digest{};
    crypto_hash_sha256(digest.data(), reinterpret_cast<const unsigned char*>(body.data()),
                       body.size());
    std::array<char,
               sodium_base64_ENCODED_LEN(crypto_hash_sha256_BYTES, sodium_base64_VARIANT_ORIGINAL)>
        b64{};
    sodium_bin2base64(b64.data(), b64.size(), digest.data(), digest.size(),
                      sodium_base64_VARIANT_ORIGINAL);
    out.append(" 'sha256-").append(b64.data()).append("'");
  }
  return true;
}

/// One WebSocket connection's state, in the per-session memory libwebsockets keeps for it.
struct Connection {
  std::uint32_t id = 0;  ///< never 0 once established
  std::uint32_t opened_ms = 0;
  int close_code = 0;  ///< non-zero: close with this code at the next writable callback
  const char* close_reason = "";
  std::uint32_t rx_size = 0;  ///< the message being assembled, its real size so far
  std::array<std::uint8_t, hal::PagePort::kInboundBytes> rx{};
  std::uint32_t noticed = 0;  ///< rejections already told to the page
  std::uint32_t last_notice_ms = 0;
  bool has_noticed = false;
};

class PageServer final : public OperatorPageServer {
 public:
  PageServer(PageServerConfig config, const hal::SodiumHmac128& auth,
             const hal::FrameMailbox& frames)
      : cfg_(std::move(config)),
        auth_(auth),
        frames_(&frames),
        image_(hal::FrameMailbox::kMaxBytes),
        frame_tx_(LWS_PRE + hal::kFrameHeaderBytes + hal::FrameMailbox::kMaxBytes +
                  hal::kFrameTagBytes) {}

  ~PageServer() override {
    if (context_ != nullptr) {
      stop_.store(true);
      lws_cancel_service(context_);
      if (thread_.joinable()) {
        thread_.join();
      }
      lws_context_destroy(context_);
    }
  }
  PageServer(const PageServer&) = delete;
  PageServer& operator=(const PageServer&) = delete;

  bool start(std::string& error) {
    www_ = cfg_.page_dir + "/www";
    three_ = cfg_.page_dir + "/node_modules/three/build";
    registry_ = cfg_.page_dir + "/node_modules/@webxr-input-profiles/registry/dist";
    if (!is_file(www_ + "/index.html")) {
      error = "no operator page in " + cfg_.page_dir + " (www/index.html)";
      return false;
    }
    if (!is_dir(three_) || !is_dir(registry_)) {
      error = "the operator page's npm packages are not in " + cfg_.page_dir +
              "/node_modules (run: npm ci --prefix " + cfg_.page_dir + ")";
      return false;
    }
    if (!is_file(cfg_.tls_cert_file) || !is_file(cfg_.tls_key_file)) {
      error = "cannot read the page's TLS certificate and key (" + cfg_.tls_cert_file + ", " +
              cfg_.tls_key_file + "; tools/keygen --tls makes them)";
      return false;
    }
    if (!usable_certificate(cfg_.tls_cert_file, cfg_.tls_key_file)) {
      error = "the page's certificate and key are not a PEM certificate and its private key (" +
              cfg_.tls_cert_file + ", " + cfg_.tls_key_file + ")";
      return false;
    }
    if (!port_free(cfg_.listen_address, cfg_.listen_port)) {
      error = "cannot serve the operator page on " + cfg_.listen_address + ":" +
              std::to_string(cfg_.listen_port) + " (port in use, or not a local address)";
      return false;
    }
    if (!inline_script_hashes(www_ + "/index.html", script_src_)) {
      error = "cannot read " + www_ + "/index.html";
      return false;
    }
    csp_ = "default-src 'self'; script-src 'self'" + script_src_ +
           "; connect-src 'self'; img-src 'self' blob: data:; style-src 'self'; object-src "
           "'none'; base-uri 'none'; frame-ancestors 'none'";
    build_tables();
    lws_set_log_level(LLL_ERR, nullptr);
    lws_context_creation_info info{};
    info.port = cfg_.listen_port;
    info.iface = cfg_.listen_address.c_str();
    info.protocols = protocols_.data();
    info.mounts = &mounts_[0];
    info.headers = &headers_[0];
    info.options = LWS_SERVER_OPTION_DO_SSL_GLOBAL_INIT | LWS_SERVER_OPTION_VALIDATE_UTF8 |
                   LWS_SERVER_OPTION_DISABLE_IPV6;
    info.ssl_cert_filepath = cfg_.tls_cert_file.c_str();
    info.ssl_private_key_filepath = cfg_.tls_key_file.c_str();
    info.ssl_options_set =
        static_cast<long>(SSL_OP_NO_TLSv1 | SSL_OP_NO_TLSv1_1 | SSL_OP_NO_TICKET);
    info.alpn = "http/1.1";  // the WebSocket as browsers open it everywhere: one transport
    info.timeout_secs = 5;   // a half-open or slow client is dropped, not kept
    info.fd_limit_per_thread = 64;
    info.count_threads = 1;
    info.user = this;
    context_ = lws_create_context(&info);
    if (context_ == nullptr) {
      error = "cannot serve the operator page on " + cfg_.listen_address + ":" +
              std::to_string(cfg_.listen_port) + " (port in use, or the certificate is not valid)";
      return false;
    }
    lws_vhost* vh = lws_get_vhost_by_name(context_, "default");
    const int port = vh != nullptr ? lws_get_vhost_listen_port(vh) : -1;
    if (port <= 0) {
      error = "cannot serve the operator page: no listening port";
      return false;
    }
    bound_port_ = static_cast<std::uint16_t>(port);
    port_.set_wake(&PageServer::wake, this);
    lws_sul_schedule(context_, 0, &housekeeping_.sul, &PageServer::on_housekeeping,
                     kHousekeepingUs);
    thread_ = std::thread([this] {
      while (!stop_.load()) {
        if (lws_service(context_, 0) < 0) {
          break;
        }
      }
    });
    return true;
  }

  hal::PagePort& port() noexcept override { return port_; }
  std::uint16_t listen_port() const noexcept override { return bound_port_; }
  PageServerCounters counters() const noexcept override {
    PageServerCounters c;
    c.connections = connections_.load();
    c.refused = refused_.load();
    c.displaced = displaced_.load();
    c.bad_upgrade = bad_upgrade_.load();
    c.ring_full = ring_full_.load();
    c.notices = notices_.load();
    c.statuses = statuses_.load();
    c.frames = frames_sent_.load();
    return c;
  }

 private:
  static void wake(void* self) noexcept {
    lws_cancel_service(static_cast<PageServer*>(self)->context_);
  }

  static PageServer& of(lws* wsi) {
    return *static_cast<PageServer*>(lws_context_user(lws_get_context(wsi)));
  }

  static void on_housekeeping(lws_sorted_usec_list_t* sul) {
    // The sul is the first member of its holder, whose second is the server.
    PageServer* self = reinterpret_cast<Housekeeping*>(sul)->self;
    if (self->owner_wsi_ != nullptr &&
        (self->notice_due(*self->owner_) || self->frame_due(*self->owner_))) {
      lws_callback_on_writable(self->owner_wsi_);
    }
    lws_sul_schedule(self->context_, 0, &self->housekeeping_.sul, &PageServer::on_housekeeping,
                     kHousekeepingUs);
  }

  static int on_link(lws* wsi, lws_callback_reasons reason, void* user, void* in, std::size_t len) {
    PageServer& self = of(wsi);
    auto* c = static_cast<Connection*>(user);
    switch (reason) {
      case LWS_CALLBACK_FILTER_PROTOCOL_CONNECTION:
        return self.upgrade_allowed(wsi) ? 0 : 1;
      case LWS_CALLBACK_ESTABLISHED:
        self.on_open(wsi, *c);
        return 0;
      case LWS_CALLBACK_RECEIVE:
        self.on_receive(wsi, *c, static_cast<const std::uint8_t*>(in), len);
        return 0;
      case LWS_CALLBACK_SERVER_WRITEABLE:
        return self.on_writable(wsi, *c);
      case LWS_CALLBACK_CLOSED:
        if (c == self.owner_) {
          self.owner_ = nullptr;
          self.owner_wsi_ = nullptr;
        }
        return 0;
      case LWS_CALLBACK_EVENT_WAIT_CANCELLED:
        self.on_wake();
        return 0;
      default:
        return 0;
    }
  }

  /// Only "/link", and from a browser only from a page of this server: a page elsewhere
  /// open in the operator's browser cannot reach the robot through it.
  bool upgrade_allowed(lws* wsi) {
    std::array<char, 256> uri{};
    std::array<char, 256> origin{};
    std::array<char, 256> host{};
    const bool ok_uri =
        lws_hdr_copy(wsi, uri.data(), static_cast<int>(uri.size()), WSI_TOKEN_GET_URI) > 0 &&
        std::strcmp(uri.data(), kLinkPath) == 0;
    bool ok_origin = true;
    if (lws_hdr_total_length(wsi, WSI_TOKEN_ORIGIN) > 0) {
      const int no =
          lws_hdr_copy(wsi, origin.data(), static_cast<int>(origin.size()), WSI_TOKEN_ORIGIN);
      const int nh = lws_hdr_copy(wsi, host.data(), static_cast<int>(host.size()), WSI_TOKEN_HOST);
      std::string expected = "https://";
      expected.append(host.data());
      ok_origin = no > 0 && nh > 0 && expected == origin.data();
    }
    if (!ok_uri || !ok_origin) {
      bad_upgrade_.fetch_add(1);
      return false;
    }
    return true;
  }

  bool owner_live(std::uint32_t now) const {
    if (owner_ == nullptr) {
      return false;
    }
    if (now - owner_->opened_ms < cfg_.handshake_grace_ms) {
      return true;
    }
    std::uint32_t accepted_ms = 0;
    return port_.last_accepted(owner_->id, accepted_ms) && now - accepted_ms < cfg_.owner_idle_ms;
  }

  void on_open(lws* wsi, Connection& c) {
    connections_.fetch_add(1);
    next_id_ = next_id_ == UINT32_MAX ? 1 : next_id_ + 1;
    c.id = next_id_;
    c.opened_ms = now_ms();
    if (owner_live(c.opened_ms)) {
      c.close_code = kCloseRefused;
      c.close_reason = "another operator is connected";
      refused_.fetch_add(1);
      lws_callback_on_writable(wsi);
      return;
    }
    if (owner_ != nullptr) {
      owner_->close_code = kCloseDisplaced;
      owner_->close_reason = "another page took over: no packet of this one was accepted";
      displaced_.fetch_add(1);
      lws_callback_on_writable(owner_wsi_);
    }
    owner_ = &c;
    owner_wsi_ = wsi;
  }

  void on_receive(lws* wsi, Connection& c, const std::uint8_t* data, std::size_t len) {
    if (&c != owner_ || c.close_code != 0) {
      return;  // a refused or displaced connection drives nothing
    }
    if (lws_is_first_fragment(wsi) != 0) {
      c.rx_size = 0;
    }
    // Bytes past the slot are counted, not kept.
    const std::size_t at = std::min<std::size_t>(c.rx_size, c.rx.size());
    std::memcpy(c.rx.data() + at, data, std::min(len, c.rx.size() - at));
    c.rx_size += static_cast<std::uint32_t>(std::min<std::size_t>(len, UINT32_MAX - c.rx_size));
    if (lws_is_final_fragment(wsi) == 0 || lws_remaining_packet_payload(wsi) != 0) {
      return;
    }
    // A message larger than a slot keeps its real size, so the link counts it oversize.
    const std::span<const std::uint8_t> kept(c.rx.data(),
                                             std::min<std::size_t>(c.rx_size, c.rx.size()));
    if (!port_.inbound.push(kept, c.id, c.rx_size)) {
      ring_full_.fetch_add(1);
    }
    c.rx_size = 0;
  }

  bool notice_due(const Connection& c) const {
    protocol::Verdict last{};
    const std::uint32_t n = port_.rejected(c.id, last);
    return n != c.noticed &&
           (!c.has_noticed || now_ms() - c.last_notice_ms >= cfg_.notice_period_ms);
  }

  int on_writable(lws* wsi, Connection& c) {
    if (c.close_code != 0) {
      lws_close_reason(wsi, static_cast<lws_close_status>(c.close_code),
                       reinterpret_cast<unsigned char*>(const_cast<char*>(c.close_reason)),
                       std::strlen(c.close_reason));
      return -1;
    }
    if (&c != owner_) {
      return 0;
    }
    // Statuses in order (an unbound answer before the first regular one); one write per call.
    while (const auto* m = port_.outbound.front()) {
      if (m->connection != c.id) {
        port_.outbound.release();  // for an earlier owner: nobody to send it to
        continue;
      }
      std::memcpy(tx_.data() + LWS_PRE, m->bytes.data(), m->size);
      const int n = lws_write(wsi, tx_.data() + LWS_PRE, m->size, LWS_WRITE_BINARY);
      port_.outbound.release();
      if (n < static_cast<int>(m->size)) {
        return -1;
      }
      statuses_.fetch_add(1);
      // What the page is bound to, for the camera pictures: the robot nonce and the operator
      // session of the newest status.
      const protocol::Header h = protocol::get_header(m->view());
      bound_nonce_ = h.session_id;
      bound_session_ = h.peer;
      bound_connection_ = c.id;
      if (!port_.outbound.empty()) {
        lws_callback_on_writable(wsi);
      }
      return 0;
    }
    if (frame_due(c) && lws_send_pipe_choked(wsi) == 0) {
      return send_frame(wsi);
    }
    if (notice_due(c)) {
      protocol::Verdict last{};
      const std::uint32_t n = port_.rejected(c.id, last);
      const int len = std::snprintf(
          reinterpret_cast<char*>(tx_.data() + LWS_PRE), tx_.size() - LWS_PRE,
          R"({"type":"link","rejected":%u,"verdict":"%s"})", n, protocol::to_string(last));
      c.noticed = n;
      c.last_notice_ms = now_ms();
      c.has_noticed = true;
      notices_.fetch_add(1);
      if (lws_write(wsi, tx_.data() + LWS_PRE, static_cast<std::size_t>(len), LWS_WRITE_TEXT) <
          len) {
        return -1;
      }
    }
    return 0;
  }

  /// A picture goes only to an owner whose packets are being accepted, bound by a status.
  bool frame_due(const Connection& c) const {
    std::uint32_t accepted_ms = 0;
    const std::uint32_t now = now_ms();
    const auto period_ms = static_cast<std::uint32_t>(1000.0 / cfg_.frame_rate_hz);
    return bound_connection_ == c.id && port_.last_accepted(c.id, accepted_ms) &&
           now - accepted_ms < cfg_.owner_idle_ms &&
           (!has_sent_frame_ || now - last_frame_ms_ >= period_ms) &&
           frames_->sequence() != frame_seen_;
  }

  int send_frame(lws* wsi) {
    std::uint64_t stamp = 0;
    const std::size_t n = frames_->take(frame_seen_, image_, stamp);
    if (n == 0) {
      return 0;
    }
    const hal::FrameHeader h{bound_nonce_, ++frame_counter_, hal::monotonic_ns(), bound_session_};
    const std::span<std::uint8_t> out(frame_tx_.data() + LWS_PRE, frame_tx_.size() - LWS_PRE);
    const std::size_t size =
        hal::encode_camera_frame(std::span<const std::uint8_t>(image_.data(), n), h, auth_, out);
    has_sent_frame_ = true;
    last_frame_ms_ = now_ms();
    if (size == 0) {
      return 0;  // neither JPEG nor PNG: the robot side already counts such pictures
    }
    if (lws_write(wsi, out.data(), size, LWS_WRITE_BINARY) < static_cast<int>(size)) {
      return -1;
    }
    frames_sent_.fetch_add(1);
    return 0;
  }

  void on_wake() {
    if (owner_wsi_ != nullptr) {
      lws_callback_on_writable(owner_wsi_);
      return;
    }
    while (port_.outbound.front() != nullptr) {
      port_.outbound.release();  // no page connected: these statuses have nobody to go to
    }
  }

  void build_tables() {
    mime_[0] = {&mime_[1], nullptr, ".mjs", "text/javascript"};
    mime_[1] = {&mime_[2], nullptr, ".json", "application/json"};
    mime_[2] = {nullptr, nullptr, ".svg", "image/svg+xml"};
    // The page loads only its own scripts and connects only to this server.
    headers_[0] = {&headers_[1], nullptr, "content-security-policy:", csp_.c_str()};
    headers_[1] = {&headers_[2], nullptr, "x-content-type-options:", "nosniff"};
    headers_[2] = {nullptr, nullptr, "referrer-policy:", "no-referrer"};
    const std::array<const std::string*, 3> origins = {&three_, &registry_, &www_};
    const std::array<const char*, 3> points = {"/vendor/three", "/vendor/registry", "/"};
    for (std::size_t i = 0; i < mounts_.size(); ++i) {
      lws_http_mount& m = mounts_[i];
      m = lws_http_mount{};
      m.mount_next = i + 1 < mounts_.size() ? &mounts_[i + 1] : nullptr;
      m.mountpoint = points[i];
      m.mountpoint_len = static_cast<unsigned char>(std::strlen(points[i]));
      m.origin = origins[i]->c_str();
      m.def = "index.html";
      m.origin_protocol = LWSMPRO_FILE;
      m.extra_mimetypes = &mime_[0];
    }
    protocols_[0] = {"http", lws_callback_http_dummy, 0, 0, 0, nullptr, 0};
    protocols_[1] = {kLinkProtocol, &PageServer::on_link, sizeof(Connection), 2048, 0, nullptr, 0};
    protocols_[2] = {nullptr, nullptr, 0, 0, 0, nullptr, 0};
  }

  PageServerConfig cfg_;
  std::string script_src_;  // the page's own inline scripts, by hash
  std::string csp_;
  const hal::SodiumHmac128& auth_;
  const hal::FrameMailbox* frames_;
  std::vector<std::uint8_t> image_;     // the picture being sent
  std::vector<std::uint8_t> frame_tx_;  // its message, after LWS_PRE
  std::uint64_t frame_seen_ = 0;
  std::uint64_t frame_counter_ = 0;
  std::uint32_t last_frame_ms_ = 0;
  bool has_sent_frame_ = false;
  std::uint64_t bound_nonce_ = 0;
  std::uint64_t bound_session_ = 0;
  std::uint32_t bound_connection_ = 0;
  std::string www_;
  std::string three_;
  std::string registry_;
  hal::PagePort port_;
  lws_context* context_ = nullptr;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::uint16_t bound_port_ = 0;
  std::array<lws_http_mount, 3> mounts_{};
  std::array<lws_protocol_vhost_options, 3> mime_{};
  std::array<lws_protocol_vhost_options, 3> headers_{};
  std::array<lws_protocols, 3> protocols_{};
  /// The periodic check of the owner's rejection notices (libwebsockets' timer list).
  struct Housekeeping {
    lws_sorted_usec_list_t sul;
    PageServer* self;
  };
  Housekeeping housekeeping_{{}, this};
  // Server thread only: the slot's owner and the next connection id.
  Connection* owner_ = nullptr;
  lws* owner_wsi_ = nullptr;
  std::uint32_t next_id_ = 0;
  std::array<std::uint8_t, LWS_PRE + protocol::kStatusBytes> tx_{};
  std::atomic<std::uint32_t> connections_{0};
  std::atomic<std::uint32_t> refused_{0};
  std::atomic<std::uint32_t> displaced_{0};
  std::atomic<std::uint32_t> bad_upgrade_{0};
  std::atomic<std::uint32_t> ring_full_{0};
  std::atomic<std::uint32_t> notices_{0};
  std::atomic<std::uint32_t> statuses_{0};
  std::atomic<std::uint32_t> frames_sent_{0};
};

}  // namespace

std::unique_ptr<OperatorPageServer> start_operator_page_server(const PageServerConfig& config,
                                                               const hal::SodiumHmac128& auth,
                                                               const hal::FrameMailbox& frames,
                                                               std::string& error) {
  if (!(config.frame_rate_hz > 0.0 && config.frame_rate_hz <= 60.0)) {
    error = "the camera's rate to the page must be in (0, 60] Hz";
    return nullptr;
  }
  auto server = std::make_unique<PageServer>(config, auth, frames);
  if (!server->start(error)) {
    return nullptr;
  }
  return server;
}

}  // namespace teleop::onboard
