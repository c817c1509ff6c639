// The page's WebSocket to teleop_onboard: wss://<the page's host:port>/link, subprotocol
// "teleop-link-v2", binary frames as ArrayBuffer. The page sends one operator packet per
// message (one per XR frame, or about 90 Hz on the desktop); the robot sends
//   - binary status packets ("TOPS", 684 bytes): used only through OperatorSession's checks;
//   - binary camera frames ("TOPC", camera.js): likewise through acceptCamera;
//   - text JSON {"type":"link","rejected":N,"verdict":"bad_tag"}: the robot rejects this
//     connection's packets (at most once a second);
// and anything else is ignored. A second operator is refused with close code 4001 and a
// reason, which the page shows; it does not reconnect by itself then (the button does), so
// it never takes over when the first operator's connection drops. Any other close
// reconnects after RECONNECT_MS. Timing is driven by check(nowMs), called every frame, so
// the behaviour is a function of the times passed in (no timers of its own).

import { STATUS_MAGIC } from './packet.js';
import { CAMERA_MAGIC } from './camera.js';
import { StatusVerdict, monotonicNs } from './session.js';

export const LINK_PATH = '/link';
export const LINK_SUBPROTOCOL = 'teleop-link-v2';
export const REFUSED_CLOSE_CODE = 4001;
/** No accepted status for this long while sending: the robot is taken to reject us [ms]. */
export const NO_STATUS_WARNING_MS = 1000;
/** A rejection report older than this no longer shows (they come at most at 1 Hz) [ms]. */
export const REJECTED_SHOW_MS = 2500;
export const RECONNECT_MS = 1000;
/** Packets are dropped rather than queued beyond this much unsent data [bytes]. */
export const MAX_BUFFERED_BYTES = 16384;

/** WebSocket.OPEN. */
const WS_OPEN = 1;

export const REJECTED_MESSAGE = 'the robot rejects our packets: wrong key?';
/** The robot answers with genuine statuses, but too late to use (older than the freshness
 *  bound when read): this page, its machine or the network is slow, not the key wrong. */
export const LATE_MESSAGE = 'the robot answers, but its statuses arrive too late: this page or the network is slow';

/** Connection states. */
export const LinkState = Object.freeze({
  IDLE: 'idle',
  CONNECTING: 'connecting',
  OPEN: 'open',
  CLOSED: 'closed',    // reconnects after RECONNECT_MS
  REFUSED: 'refused',  // another operator is connected (close 4001): reconnect() retries
});

/** The link's URL for a page at `location`: wss:// for https pages (ws:// for http). */
export function linkUrl(location) {
  const scheme = location.protocol === 'http:' ? 'ws:' : 'wss:';
  return `${scheme}//${location.host}${LINK_PATH}`;
}

function u32At(bytes) {
  return bytes.length >= 4 ? new DataView(bytes.buffer, bytes.byteOffset, 4).getUint32(0, true) : 0;
}

export class Link {
  /**
   * session: an OperatorSession. Options: url; WebSocketImpl (default globalThis.WebSocket);
   * nowMs (the page's clock [ms], default performance.now); nowNs (monotonicNs);
   * onStatus(status, verdict), onCamera(frame), onChange(state) callbacks.
   */
  constructor(session, opts = {}) {
    this.session_ = session;
    this.url_ = opts.url;
    this.WebSocket_ = opts.WebSocketImpl ?? globalThis.WebSocket;
    this.nowMs_ = opts.nowMs ?? (() => performance.now());
    this.nowNs_ = opts.nowNs ?? monotonicNs;
    this.onStatus_ = opts.onStatus ?? (() => {});
    this.onCamera_ = opts.onCamera ?? (() => {});
    this.onChange_ = opts.onChange ?? (() => {});
    this.ws_ = null;
    this.state_ = LinkState.IDLE;
    this.closeCode_ = null;
    this.closeReason_ = '';
    this.closedAtMs_ = 0;
    this.openedAtMs_ = null;
    this.lastStatusMs_ = null;
    this.lastLateStatusMs_ = null;
    this.lastSendMs_ = null;
    this.rejected_ = null;  // {count, verdict, atMs}
    this.lastPacket_ = null;
    this.pending_ = new Set();  // statuses and frames still being checked
    this.counters_ = { sent: 0, dropped: 0, encodeErrors: 0, ignored: 0, linkReports: 0,
                       connects: 0 };
  }

  /** Opens the WebSocket (again after a close). */
  connect() {
    if (this.ws_ !== null) {
      return;
    }
    ++this.counters_.connects;
    const ws = new this.WebSocket_(this.url_, LINK_SUBPROTOCOL);
    ws.binaryType = 'arraybuffer';
    this.ws_ = ws;
    this.set_(LinkState.CONNECTING);
    ws.onopen = () => {
      if (this.ws_ !== ws) {
        return;
      }
      this.openedAtMs_ = this.nowMs_();
      this.lastStatusMs_ = null;
      this.set_(LinkState.OPEN);
    };
    ws.onmessage = (ev) => {
      if (this.ws_ === ws) {
        this.onMessage_(ev.data);
      }
    };
    ws.onclose = (ev) => {
      if (this.ws_ !== ws) {
        return;
      }
      this.ws_ = null;
      this.closeCode_ = ev.code;
      this.closeReason_ = ev.reason ?? '';
      this.closedAtMs_ = this.nowMs_();
      this.openedAtMs_ = null;
      this.set_(ev.code === REFUSED_CLOSE_CODE ? LinkState.REFUSED : LinkState.CLOSED);
    };
    // An error is always followed by a close, which decides what happens next.
    ws.onerror = () => {};
  }

  /** Connects again now (after a refusal, the operator's explicit retry). */
  reconnect() {
    if (this.ws_ === null) {
      this.connect();
    }
  }

  /** Closes for good (until connect()). */
  close() {
    const ws = this.ws_;
    this.ws_ = null;
    this.set_(LinkState.IDLE);
    if (ws) {
      ws.close(1000, 'operator page closed');
    }
  }

  /**
   * Encodes one sanitized input (sanitize.js) as the session's next packet and sends it.
   * Resolves to true when sent; false when the link is not open, too much is still
   * unsent (the next packet is newer), or the input does not encode.
   */
  async sendInput(input) {
    const ws = this.ws_;
    if (!ws || this.state_ !== LinkState.OPEN || ws.readyState !== WS_OPEN) {
      return false;
    }
    if (ws.bufferedAmount > MAX_BUFFERED_BYTES) {
      ++this.counters_.dropped;
      return false;
    }
    const r = await this.session_.encode(input, this.nowNs_());
    if (r.status !== 'ok') {
      ++this.counters_.encodeErrors;
      return false;
    }
    // A close may have begun while the tag was computed (CLOSING: send would only complain).
    if (this.ws_ !== ws || this.state_ !== LinkState.OPEN || ws.readyState !== WS_OPEN) {
      return false;
    }
    ws.send(r.bytes);
    this.lastPacket_ = r.bytes;
    this.lastSendMs_ = this.nowMs_();
    ++this.counters_.sent;
    return true;
  }

  /** Reconnects a closed link when its time has come; call every frame. */
  check(nowMs = this.nowMs_()) {
    if (this.state_ === LinkState.CLOSED && nowMs - this.closedAtMs_ >= RECONNECT_MS) {
      this.connect();
    }
  }

  /**
   * What the GUI shows about the link at nowMs: {state, closeCode, closeReason, warning
   * (a line or null), rejected ({count, verdict} of the last report, or null),
   * statusAgeMs (since the last accepted status, or null)}.
   */
  view(nowMs = this.nowMs_()) {
    let warning = null;
    const r = this.rejected_;
    const recentReport = r !== null && nowMs - r.atMs <= REJECTED_SHOW_MS;
    if (this.state_ === LinkState.OPEN) {
      const since = this.lastStatusMs_ ?? this.openedAtMs_;
      const sending = this.lastSendMs_ !== null && nowMs - this.lastSendMs_ < NO_STATUS_WARNING_MS;
      if (recentReport) {
        warning = r.verdict === 'bad_tag' || r.verdict === undefined
          ? REJECTED_MESSAGE
          : `the robot rejects our packets (${r.verdict})`;
      } else if (sending && since !== null && nowMs - since >= NO_STATUS_WARNING_MS) {
        const late = this.lastLateStatusMs_ !== null &&
          nowMs - this.lastLateStatusMs_ < NO_STATUS_WARNING_MS;
        warning = late ? LATE_MESSAGE : REJECTED_MESSAGE;
      }
    } else if (this.state_ === LinkState.REFUSED) {
      warning = `refused by the robot: ${this.closeReason_ || `close code ${this.closeCode_}`}`;
    } else if (this.state_ === LinkState.CLOSED) {
      warning = `link closed (${this.closeCode_}${this.closeReason_ ? `: ${this.closeReason_}` : ''}): reconnecting`;
    }
    return {
      state: this.state_,
      closeCode: this.closeCode_,
      closeReason: this.closeReason_,
      warning,
      rejected: recentReport ? { count: r.count, verdict: r.verdict } : null,
      statusAgeMs: this.lastStatusMs_ === null ? null : nowMs - this.lastStatusMs_,
    };
  }

  /** Resolves when every message received so far has been checked and handed on. */
  whenIdle() {
    return Promise.all([...this.pending_]).then(() => undefined);
  }

  /** The last packet sent (Uint8Array) or null. */
  lastPacket() {
    return this.lastPacket_;
  }

  /** Copies of the link's counters and the session's verdict counts. */
  counters() {
    return { ...this.counters_, ...this.session_.counts() };
  }

  set_(state) {
    if (this.state_ !== state) {
      this.state_ = state;
      this.onChange_(state);
    }
  }

  onMessage_(data) {
    if (typeof data === 'string') {
      this.onText_(data);
      return;
    }
    if (!(data instanceof ArrayBuffer)) {
      ++this.counters_.ignored;
      return;
    }
    const bytes = new Uint8Array(data);
    const m = u32At(bytes);
    if (m === STATUS_MAGIC) {
      const rxNs = this.nowNs_();
      this.track_(this.session_.acceptStatus(bytes, rxNs).then(({ verdict, status }) => {
        if (verdict === StatusVerdict.ACCEPTED || verdict === StatusVerdict.REBOUND) {
          this.lastStatusMs_ = this.nowMs_();
          this.onStatus_(status, verdict);
        } else if (verdict === StatusVerdict.STALE || verdict === StatusVerdict.LATE) {
          this.lastLateStatusMs_ = this.nowMs_();  // genuine (its tag passed), but too old
        }
      }));
    } else if (m === CAMERA_MAGIC) {
      this.track_(this.session_.acceptCamera(bytes).then(({ frame }) => {
        if (frame) {
          this.onCamera_(frame);
        }
      }));
    } else {
      ++this.counters_.ignored;
    }
  }

  track_(p) {
    const done = p.catch(() => {}).finally(() => this.pending_.delete(done));
    this.pending_.add(done);
  }

  onText_(text) {
    let msg = null;
    try {
      msg = JSON.parse(text);
    } catch {
      msg = null;
    }
    if (msg === null || typeof msg !== 'object' || msg.type !== 'link') {
      ++this.counters_.ignored;
      return;
    }
    ++this.counters_.linkReports;
    this.rejected_ = {
      count: Number.isFinite(msg.rejected) ? msg.rejected : 0,
      verdict: typeof msg.verdict === 'string' ? msg.verdict : undefined,
      atMs: this.nowMs_(),
    };
  }
}
