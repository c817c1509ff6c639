// The link's pre-shared key on the page: the same 64 hex digits as the key file
// (docs/link-key.md), entered once or taken from the URL fragment "#key=<hex>" (the URL a
// QR code can carry: a fragment never travels to the server), then kept in localStorage.
// The fragment is removed from the address bar (and the history entry) at once, so the key
// does not linger where others can read it.

export const KEY_STORAGE_NAME = 'teleop.link_key';
export const KEY_HEX_DIGITS = 64;

/** Why a key is refused (parseKeyHex's error). */
export const KeyError = Object.freeze({
  WRONG_LENGTH: 'wrong_length',
  NOT_HEX: 'not_hex',
  ALL_ZERO: 'all_zero',
});

/** One line for the operator per KeyError. */
export function keyErrorMessage(error) {
  switch (error) {
    case KeyError.WRONG_LENGTH:
      return 'a link key is exactly 64 hex digits';
    case KeyError.NOT_HEX:
      return 'a link key holds only the hex digits 0-9 and a-f';
    case KeyError.ALL_ZERO:
      return 'a key of all zeros is a placeholder, not a key';
    default:
      return 'not a link key';
  }
}

/**
 * Parses a key: exactly 64 hex digits, either case; surrounding white space (a pasted
 * file's line end) is ignored, nothing else is. Returns {ok: true, bytes (32), hex
 * (lowercase)} or {ok: false, error (a KeyError)}.
 */
export function parseKeyHex(text) {
  const s = typeof text === 'string' ? text.trim() : '';
  if (s.length !== KEY_HEX_DIGITS) {
    return { ok: false, error: KeyError.WRONG_LENGTH };
  }
  if (!/^[0-9a-fA-F]+$/.test(s)) {
    return { ok: false, error: KeyError.NOT_HEX };
  }
  if (/^0+$/.test(s)) {
    return { ok: false, error: KeyError.ALL_ZERO };
  }
  const bytes = new Uint8Array(32);
  for (let i = 0; i < 32; ++i) {
    bytes[i] = parseInt(s.slice(2 * i, 2 * i + 2), 16);
  }
  return { ok: true, bytes, hex: s.toLowerCase() };
}

/**
 * The key text of a URL fragment ("#key=<hex>", also "key=<hex>" among "&"-separated
 * fields), or null when the fragment carries none.
 */
export function keyTextFromFragment(hash) {
  const h = typeof hash === 'string' ? hash.replace(/^#/, '') : '';
  for (const field of h.split('&')) {
    if (field.startsWith('key=')) {
      try {
        return decodeURIComponent(field.slice(4));
      } catch {
        return field.slice(4);  // a broken %-escape: parseKeyHex refuses it as not hex
      }
    }
  }
  return null;
}

/**
 * Takes a key from the page's location fragment: removes the fragment from the address bar
 * with history.replaceState (valid or not: a key typed wrong is still a secret), stores a
 * valid key. Returns null when the fragment has no key, else parseKeyHex's result.
 */
export function takeKeyFromLocation(location, history, storage) {
  const text = keyTextFromFragment(location.hash);
  if (text === null) {
    return null;
  }
  history.replaceState(history.state, '', `${location.pathname}${location.search}`);
  const r = parseKeyHex(text);
  if (r.ok) {
    storeKey(storage, r.hex);
  }
  return r;
}

/** The stored key (parseKeyHex's result), or null when none is stored. A stored value that
 *  is not a valid key is removed. */
export function loadStoredKey(storage) {
  let text = null;
  try {
    text = storage.getItem(KEY_STORAGE_NAME);
  } catch {
    return null;  // storage disabled (private mode): the key must be entered each time
  }
  if (text === null) {
    return null;
  }
  const r = parseKeyHex(text);
  if (!r.ok) {
    forgetKey(storage);
  }
  return r;
}

/** Stores a key's lowercase hex; false when the storage refuses. */
export function storeKey(storage, hex) {
  try {
    storage.setItem(KEY_STORAGE_NAME, hex);
    return true;
  } catch {
    return false;
  }
}

export function forgetKey(storage) {
  try {
    storage.removeItem(KEY_STORAGE_NAME);
  } catch {
    // nothing stored that could be removed
  }
}
