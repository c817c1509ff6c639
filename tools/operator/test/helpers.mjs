// Shared by the page's tests: WebCrypto on Node 18 and 20, the repository's paths, the
// shared packet vectors (tests/protocol/vectors, the format at the top of each file), the
// real input-profile registry from node_modules, and a seeded PRNG.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

export const webcrypto = globalThis.crypto ?? (await import('node:crypto')).webcrypto;

const here = path.dirname(fileURLToPath(import.meta.url));
export const OPERATOR_DIR = path.resolve(here, '..');
export const REPO_DIR = path.resolve(OPERATOR_DIR, '..', '..');
export const VECTORS_DIR = path.join(REPO_DIR, 'tests', 'protocol', 'vectors');
export const REGISTRY_DIST = path.join(OPERATOR_DIR, 'node_modules', '@webxr-input-profiles',
                                       'registry', 'dist');

/** Reads a file of the registry's dist/ as JSON (the page fetches the same files). */
export async function loadRegistryJson(rel) {
  return JSON.parse(readFileSync(path.join(REGISTRY_DIST, rel), 'utf8'));
}

export function hexToBytes(hex) {
  const out = new Uint8Array(hex.length / 2);
  for (let i = 0; i < out.length; ++i) {
    out[i] = parseInt(hex.slice(2 * i, 2 * i + 2), 16);
  }
  return out;
}

/** The blocks of a vector file: [{kind, name, line, fields: Map(name -> words)}]. */
export function readBlocks(file) {
  const blocks = [];
  let open = null;
  readFileSync(file, 'utf8').split('\n').forEach((text, i) => {
    const words = text.trim().split(/\s+/).filter((w) => w.length > 0);
    if (words.length === 0 || words[0].startsWith('#')) {
      return;
    }
    if (open === null) {
      if (!['vector', 'status'].includes(words[0]) || words.length !== 2) {
        throw new Error(`${file}:${i + 1}: expected 'vector NAME' or 'status NAME'`);
      }
      open = { kind: words[0], name: words[1], line: i + 1, fields: new Map() };
    } else if (words[0] === 'end') {
      blocks.push(open);
      open = null;
    } else {
      open.fields.set(words[0], words.slice(1));
    }
  });
  if (open !== null) {
    throw new Error(`${file}: the last block has no 'end'`);
  }
  return blocks;
}

const flag = (w) => {
  if (w !== '0' && w !== '1') throw new Error(`not 0 or 1: ${w}`);
  return w === '1';
};
const real = (w) => {
  const v = Number(w);
  if (!Number.isFinite(v) && !/^[-+]?inf/i.test(w)) throw new Error(`not a real: ${w}`);
  return v;
};

function header(f) {
  return {
    key: hexToBytes(f.get('key')[0]),
    header: { sessionId: BigInt(f.get('session')[0]), counter: BigInt(f.get('counter')[0]),
              timestampNs: BigInt(f.get('timestamp_ns')[0]), peer: BigInt(f.get('peer')[0]) },
    packet: hexToBytes(f.get('packet')[0]),
  };
}

function pose(w) {
  return { tracked: flag(w[0]), position: w.slice(1, 4).map(real),
           orientation: w.slice(4, 8).map(real) };
}

/** operator_input_v2.txt as [{name, line, key, header, input, packet}]. */
export function loadInputVectors() {
  return readBlocks(path.join(VECTORS_DIR, 'operator_input_v2.txt')).map((b) => {
    const f = b.fields;
    const hand = (w) => ({ ...pose(w), grip: real(w[8]), trigger: real(w[9]),
                           pad: [real(w[10]), real(w[11])], menu: flag(w[12]),
                           padPressed: flag(w[13]) });
    return {
      name: b.name, line: b.line, ...header(f),
      input: { device: Number(f.get('device')[0]), estop: flag(f.get('estop')[0]),
               head: pose(f.get('head')), hands: [hand(f.get('left')), hand(f.get('right'))] },
    };
  });
}

/** status_v2.txt as [{name, line, key, header, status, packet}]. */
export function loadStatusVectors() {
  return readBlocks(path.join(VECTORS_DIR, 'status_v2.txt')).map((b) => {
    const f = b.fields;
    const one = (n) => f.get(n)[0];
    const arm = (w) => ({ engaged: flag(w[0]), homing: flag(w[1]), gripperClosed: flag(w[2]),
                          extensionWarning: flag(w[3]), ikStatus: Number(w[4]),
                          extensionM: real(w[5]) });
    const p = (f.get('points') ?? []).map(real);
    const points = [];
    for (let i = 0; i + 1 < p.length; i += 2) {
      points.push([p[i], p[i + 1]]);
    }
    return {
      name: b.name, line: b.line, ...header(f),
      status: {
        tick: Number(one('tick')),
        arms: [arm(f.get('left_arm')), arm(f.get('right_arm'))],
        torsoLiftM: real(one('torso_lift_m')),
        torsoFraction: real(one('torso_fraction')),
        remainingS: real(one('remaining_s')),
        limitsHit: Number(one('limits_hit')),
        inputFlags: Number(one('input_flags')),
        dampingActive: flag(one('damping_active')),
        hasTimeLimit: flag(one('has_time_limit')),
        guardActive: flag(one('guard_active')),
        estop: Number(one('estop')),
        minimap: { proximity: Number(one('proximity')), count: points.length,
                   minDistanceM: real(one('min_distance_m')), points },
      },
    };
  });
}

/** A small deterministic PRNG (mulberry32) in [0, 1). */
export function prng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** The example key of docs/protocol.md and the tests: bytes 0..31. */
export const EXAMPLE_KEY = Uint8Array.from({ length: 32 }, (_, i) => i);
