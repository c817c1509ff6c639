// The link key on the page: parsing (the key file's format, docs/link-key.md), the URL
// fragment "#key=<hex>" taken once and removed from the address bar, localStorage.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { KEY_STORAGE_NAME, KeyError, forgetKey, keyErrorMessage, keyTextFromFragment,
         loadStoredKey, parseKeyHex, storeKey, takeKeyFromLocation } from '../www/key.js';

const HEX = '000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f';

class MemoryStorage {
  constructor() { this.m = new Map(); }
  getItem(k) { return this.m.has(k) ? this.m.get(k) : null; }
  setItem(k, v) { this.m.set(k, String(v)); }
  removeItem(k) { this.m.delete(k); }
}

test('a key is 64 hex digits, either case, surrounding white space ignored', () => {
  const r = parseKeyHex(HEX.toUpperCase());
  assert.equal(r.ok, true);
  assert.equal(r.hex, HEX);
  assert.deepEqual([...r.bytes], Array.from({ length: 32 }, (_, i) => i));
  assert.equal(parseKeyHex(`  ${HEX}\r\n`).ok, true, 'a pasted file with its line end');
});

test('wrong length, non-hex and all zero are refused', () => {
  assert.deepEqual(parseKeyHex(HEX.slice(1)), { ok: false, error: KeyError.WRONG_LENGTH });
  assert.deepEqual(parseKeyHex(`${HEX}0`), { ok: false, error: KeyError.WRONG_LENGTH });
  assert.deepEqual(parseKeyHex(''), { ok: false, error: KeyError.WRONG_LENGTH });
  assert.deepEqual(parseKeyHex(undefined), { ok: false, error: KeyError.WRONG_LENGTH });
  assert.deepEqual(parseKeyHex(`${HEX.slice(0, 63)}g`), { ok: false, error: KeyError.NOT_HEX });
  assert.deepEqual(parseKeyHex(`${HEX.slice(0, 30)} ${HEX.slice(31)}`),
                   { ok: false, error: KeyError.NOT_HEX }, 'no space inside');
  assert.deepEqual(parseKeyHex(`0x${HEX.slice(2)}`), { ok: false, error: KeyError.NOT_HEX });
  assert.deepEqual(parseKeyHex('0'.repeat(64)), { ok: false, error: KeyError.ALL_ZERO });
  for (const e of Object.values(KeyError)) {
    assert.ok(keyErrorMessage(e).length > 10);
  }
});

test('the fragment carries the key as key=<hex>', () => {
  assert.equal(keyTextFromFragment(`#key=${HEX}`), HEX);
  assert.equal(keyTextFromFragment(`#mode=vr&key=${HEX}`), HEX);
  assert.equal(keyTextFromFragment('#other=1'), null);
  assert.equal(keyTextFromFragment(''), null);
  assert.equal(keyTextFromFragment('#key=%zz'), '%zz', 'a broken escape stays as it is');
});

test('a key in the fragment is stored and the fragment removed with replaceState', () => {
  const storage = new MemoryStorage();
  const calls = [];
  const history = { state: null, replaceState: (...a) => calls.push(a) };
  const location = { hash: `#key=${HEX}`, pathname: '/', search: '?delta_arm_m=0.6' };
  const r = takeKeyFromLocation(location, history, storage);
  assert.equal(r.ok, true);
  assert.deepEqual(calls, [[null, '', '/?delta_arm_m=0.6']]);
  assert.equal(storage.getItem(KEY_STORAGE_NAME), HEX);
  assert.equal(loadStoredKey(storage).hex, HEX);
});

test('a bad key in the fragment is removed from the address bar but not stored', () => {
  const storage = new MemoryStorage();
  const calls = [];
  const history = { state: null, replaceState: (...a) => calls.push(a) };
  const r = takeKeyFromLocation({ hash: '#key=1234', pathname: '/', search: '' }, history, storage);
  assert.deepEqual(r, { ok: false, error: KeyError.WRONG_LENGTH });
  assert.equal(calls.length, 1);
  assert.equal(storage.getItem(KEY_STORAGE_NAME), null);
  assert.equal(takeKeyFromLocation({ hash: '', pathname: '/', search: '' }, history, storage), null);
  assert.equal(calls.length, 1, 'no fragment: the address bar is left alone');
});

test('storage: a stored bad value is removed; a refusing storage is survived', () => {
  const storage = new MemoryStorage();
  assert.equal(loadStoredKey(storage), null);
  storage.setItem(KEY_STORAGE_NAME, 'garbage');
  assert.deepEqual(loadStoredKey(storage), { ok: false, error: KeyError.WRONG_LENGTH });
  assert.equal(storage.getItem(KEY_STORAGE_NAME), null);
  assert.equal(storeKey(storage, HEX), true);
  forgetKey(storage);
  assert.equal(loadStoredKey(storage), null);
  const refusing = { getItem() { throw new Error('denied'); }, setItem() { throw new Error('denied'); },
                     removeItem() { throw new Error('denied'); } };
  assert.equal(loadStoredKey(refusing), null);
  assert.equal(storeKey(refusing, HEX), false);
  assert.doesNotThrow(() => forgetKey(refusing));
});
