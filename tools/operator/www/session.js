// The operator side of the link, exactly as protocol::OperatorSender (operator_sender.hpp):
// numbers and tags the operator packets of one session, and checks the robot's statuses
// (tag, answers this session, robot session not retired, replay window, freshness, values),
// learning the robot nonce from the first authentic status that answers it and rebinding
// when a status carries another (a robot restart or nonce rotation). Camera frames (TOPC,
// camera.js) are accepted only from the bound robot session, answering this one, with an
// increasing counter. Times are arguments [ns, BigInt]; all u64 arithmetic is modulo 2^64.

import {
  OPERATOR_INPUT_BYTES, ProtocolStatus, STATUS_BYTES, STATUS_MAGIC, TAG_BYTES, checkFrame,
  decodeStatusPayload, readHeader, writeOperatorInput,
} from './packet.js';
import { decodeCameraFrame } from './camera.js';

const U64 = (1n << 64n) - 1n;
const mod64 = (v) => BigInt.asUintN(64, v);

/** Earlier robot nonces an operator refuses to go back to (kRetiredRobotNonces). */
export const RETIRED_ROBOT_NONCES = 4;
/** Counters the replay window remembers behind the newest. */
export const REPLAY_WINDOW_BITS = 256n;

/** The outcomes of acceptStatus, in the order the checks run (StatusVerdict's names). */
export const StatusVerdict = Object.freeze({
  ACCEPTED: 'accepted',
  REBOUND: 'rebound',
  TOO_SHORT: 'too_short',
  BAD_MAGIC: 'bad_magic',
  BAD_LENGTH: 'bad_length',
  BAD_VERSION: 'bad_version',
  BAD_TAG: 'bad_tag',
  WRONG_PEER: 'wrong_peer',
  OLD_SESSION: 'old_session',
  REPLAYED: 'replayed',
  LATE: 'late',
  STALE: 'stale',
  BAD_VALUE: 'bad_value',
});

/** The outcomes of acceptCamera. */
export const CameraVerdict = Object.freeze({
  ACCEPTED: 'accepted',
  MALFORMED: 'malformed',  // not a well-formed TOPC frame (camera.js)
  BAD_TAG: 'bad_tag',
  WRONG_PEER: 'wrong_peer',
  UNBOUND: 'unbound',      // not the bound robot session (or none bound yet)
  REPLAYED: 'replayed',    // counter not above the newest accepted
});

const WINDOW_VERDICT = Object.freeze({ NEWER: 0, LATE: 1, REPLAYED: 2 });

/** ReplayWindow<256>: the newest accepted counter and a bitmap of the 256 up to it. */
export class ReplayWindow {
  constructor() {
    this.reset();
  }

  reset() {
    this.newest = 0n;
    this.bits_ = 0n;  // bit i: counter newest - i seen
  }

  /** 0 newer, 1 late (inside the window, unseen), 2 replayed (seen, too old, or 0). */
  classify(counter) {
    if (counter > this.newest) {
      return WINDOW_VERDICT.NEWER;
    }
    const behind = this.newest - counter;
    if (counter === 0n || behind >= REPLAY_WINDOW_BITS || ((this.bits_ >> behind) & 1n) !== 0n) {
      return WINDOW_VERDICT.REPLAYED;
    }
    return WINDOW_VERDICT.LATE;
  }

  markLate(counter) {
    const behind = this.newest - counter;
    if (counter <= this.newest && behind < REPLAY_WINDOW_BITS) {
      this.bits_ |= 1n << behind;
    }
  }

  accept(counter) {
    if (counter <= this.newest) {
      return;
    }
    const by = counter - this.newest;
    this.bits_ = by >= REPLAY_WINDOW_BITS ? 0n
                                          : (this.bits_ << by) & ((1n << REPLAY_WINDOW_BITS) - 1n);
    this.newest = counter;
    this.bits_ |= 1n;
  }
}

/** Bound on the time the drift allowance integrates over [ns] (kMaxDriftSpanNs). */
const MAX_DRIFT_SPAN_NS = 1n << 50n;
const MAX_DRIFT_PPM = 1000000n;

/** protocol::Freshness: packet age against the least-delayed packet, with drift creep. */
export class Freshness {
  constructor() {
    this.reset();
  }

  reset() {
    this.baseline_ = 0n;
    this.baselineRx_ = 0n;
    this.hasBaseline = false;
  }

  /** Estimated age [ns, signed BigInt]; 0 without a baseline. */
  ageNs(timestampNs, rxNs, driftPpm) {
    if (!this.hasBaseline) {
      return 0n;
    }
    const offset = mod64(rxNs - timestampNs);
    return BigInt.asIntN(64, offset - this.creptBaseline_(rxNs, driftPpm));
  }

  accept(timestampNs, rxNs, driftPpm) {
    if (!this.hasBaseline || this.ageNs(timestampNs, rxNs, driftPpm) < 0n) {
      this.baseline_ = mod64(rxNs - timestampNs);
      this.baselineRx_ = rxNs;
      this.hasBaseline = true;
    }
  }

  creptBaseline_(rxNs, driftPpm) {
    const ppm = driftPpm < MAX_DRIFT_PPM ? driftPpm : MAX_DRIFT_PPM;
    let elapsed = mod64(rxNs - this.baselineRx_);
    if (BigInt.asIntN(64, elapsed) < 0n) {
      elapsed = 0n;
    }
    elapsed = elapsed < MAX_DRIFT_SPAN_NS ? elapsed : MAX_DRIFT_SPAN_NS;
    return mod64(this.baseline_ + (elapsed / 1000000n) * ppm + ((elapsed % 1000000n) * ppm) / 1000000n);
  }
}

/** A random session id: 64 bits from crypto.getRandomValues, never 0. */
export function randomSessionId(cryptoImpl = globalThis.crypto) {
  const a = new BigUint64Array(1);
  do {
    cryptoImpl.getRandomValues(a);
  } while (a[0] === 0n);
  return a[0];
}

/** This page's monotonic clock [ns, BigInt] (performance.now(), microsecond-ish steps). */
export function monotonicNs() {
  return BigInt(Math.round(performance.now() * 1e6));
}

/** One operator session. */
export class OperatorSession {
  /**
   * auth: an HmacAuth (packet.js); sessionId: BigInt, never 0;
   * cfg: {maxAgeNs (100 ms), driftPpm (1000)} as SenderConfig.
   */
  constructor(auth, sessionId, cfg = {}) {
    if (typeof sessionId !== 'bigint' || sessionId === 0n || sessionId > U64) {
      throw new RangeError('a session id is a non-zero u64');
    }
    this.auth_ = auth;
    this.sessionId = sessionId;
    this.maxAgeNs = cfg.maxAgeNs ?? 100000000n;
    this.driftPpm = cfg.driftPpm ?? 1000n;
    this.counter = 0n;     // of the last packet encoded
    this.robotNonce = 0n;  // 0 until a status taught it
    this.window_ = new ReplayWindow();
    this.fresh_ = new Freshness();
    this.left_ = new Array(RETIRED_ROBOT_NONCES).fill(0n);
    this.leftNext_ = 0;
    this.cameraNewest_ = 0n;
    this.counts_ = Object.fromEntries(Object.values(StatusVerdict).map((v) => [v, 0]));
    this.cameraCounts_ = Object.fromEntries(Object.values(CameraVerdict).map((v) => [v, 0]));
  }

  /**
   * The next operator packet, stamped nowNs and bound to the robot nonce learned so far.
   * Resolves to {status, bytes}; the counter advances only on 'ok'. The counter is taken
   * before the tag is awaited, so overlapping calls never share one.
   */
  async encode(input, nowNs) {
    const h = { sessionId: this.sessionId, counter: this.counter + 1n, timestampNs: nowNs,
                peer: this.robotNonce };
    const r = writeOperatorInput(input, h);
    if (r.status !== ProtocolStatus.OK) {
      return r;
    }
    this.counter = h.counter;
    r.bytes.set(await this.auth_.tag(r.bytes.subarray(0, OPERATOR_INPUT_BYTES - TAG_BYTES)),
                OPERATOR_INPUT_BYTES - TAG_BYTES);
    return r;
  }

  /**
   * Checks one status datagram (Uint8Array) received at rxNs. Resolves to
   * {verdict, status}: status (decodeStatusPayload's object) for 'accepted' and 'rebound',
   * else null. Nothing but the verdict's count changes otherwise ('late' also marks its
   * counter seen).
   */
  async acceptStatus(datagram, rxNs) {
    switch (checkFrame(datagram, STATUS_MAGIC, STATUS_BYTES)) {
      case ProtocolStatus.OK:
        break;
      case ProtocolStatus.TOO_SHORT:
        return this.count_(StatusVerdict.TOO_SHORT);
      case ProtocolStatus.BAD_MAGIC:
        return this.count_(StatusVerdict.BAD_MAGIC);
      case ProtocolStatus.BAD_VERSION:
        return this.count_(StatusVerdict.BAD_VERSION);
      default:
        return this.count_(StatusVerdict.BAD_LENGTH);
    }
    const ok = await this.auth_.verify(datagram.subarray(0, STATUS_BYTES - TAG_BYTES),
                                       datagram.subarray(STATUS_BYTES - TAG_BYTES));
    // Everything below runs without a pause, so each status is checked against the state
    // the previous one left.
    if (!ok) {
      return this.count_(StatusVerdict.BAD_TAG);
    }
    const h = readHeader(datagram);
    if (h.peer !== this.sessionId) {
      return this.count_(StatusVerdict.WRONG_PEER);
    }
    // Session 0 is no robot's nonce; before the first status the learned nonce is 0 too.
    if (h.sessionId === 0n) {
      return this.count_(StatusVerdict.OLD_SESSION);
    }
    const rebind = h.sessionId !== this.robotNonce;
    if (rebind) {
      if (this.left_.includes(h.sessionId)) {
        return this.count_(StatusVerdict.OLD_SESSION);
      }
      if (h.counter === 0n) {
        return this.count_(StatusVerdict.REPLAYED);
      }
    } else {
      const w = this.window_.classify(h.counter);
      if (w === WINDOW_VERDICT.REPLAYED) {
        return this.count_(StatusVerdict.REPLAYED);
      }
      if (w === WINDOW_VERDICT.LATE) {
        this.window_.markLate(h.counter);
        return this.count_(StatusVerdict.LATE);
      }
      const age = this.fresh_.ageNs(h.timestampNs, rxNs, this.driftPpm);
      if (age > 0n && age > this.maxAgeNs) {
        return this.count_(StatusVerdict.STALE);
      }
    }
    const s = decodeStatusPayload(datagram);
    if (s === null) {
      return this.count_(StatusVerdict.BAD_VALUE);
    }
    if (rebind) {
      if (this.robotNonce !== 0n) {
        this.left_[this.leftNext_] = this.robotNonce;
        this.leftNext_ = (this.leftNext_ + 1) % RETIRED_ROBOT_NONCES;
      }
      this.robotNonce = h.sessionId;
      this.window_.reset();
      this.fresh_.reset();
      this.cameraNewest_ = 0n;
    }
    this.window_.accept(h.counter);
    this.fresh_.accept(h.timestampNs, rxNs, this.driftPpm);
    return this.count_(rebind ? StatusVerdict.REBOUND : StatusVerdict.ACCEPTED, s);
  }

  /**
   * Checks one camera frame (TOPC): well formed, a good tag, robot session = the bound
   * nonce, peer = this session, counter above the newest accepted. Resolves to
   * {verdict, frame} (camera.js's decoded frame for 'accepted', else null).
   */
  async acceptCamera(datagram) {
    const f = decodeCameraFrame(datagram);
    if (f === null) {
      return this.countCamera_(CameraVerdict.MALFORMED);
    }
    const n = datagram.length;
    const ok = await this.auth_.verify(datagram.subarray(0, n - TAG_BYTES),
                                       datagram.subarray(n - TAG_BYTES));
    if (!ok) {
      return this.countCamera_(CameraVerdict.BAD_TAG);
    }
    if (f.peer !== this.sessionId) {
      return this.countCamera_(CameraVerdict.WRONG_PEER);
    }
    if (this.robotNonce === 0n || f.sessionId !== this.robotNonce) {
      return this.countCamera_(CameraVerdict.UNBOUND);
    }
    if (f.counter <= this.cameraNewest_) {
      return this.countCamera_(CameraVerdict.REPLAYED);
    }
    this.cameraNewest_ = f.counter;
    return this.countCamera_(CameraVerdict.ACCEPTED, f);
  }

  /** How many statuses got verdict v. */
  countOf(v) {
    return this.counts_[v] ?? 0;
  }

  /** Copies of every status and camera verdict count. */
  counts() {
    return { status: { ...this.counts_ }, camera: { ...this.cameraCounts_ } };
  }

  count_(verdict, status = null) {
    ++this.counts_[verdict];
    return { verdict, status };
  }

  countCamera_(verdict, frame = null) {
    ++this.cameraCounts_[verdict];
    return { verdict, frame };
  }
}
