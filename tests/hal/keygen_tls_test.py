"""tools/keygen --tls and --qr end to end. --tls: openssl reads back a self-signed server
certificate for exactly the given names (dotted IPv4 as IP, the rest as DNS), the private key
is 0600 and is the certificate's key, an existing file is never overwritten without --force,
and a bad host is a usage error with nothing written. --qr: the QR code is of the page's URL
with the link key in its fragment (the same matrix qrencode draws for that text), and a bad
URL or key file is refused."""
import os
import pathlib
import stat
import subprocess
import sys
import tempfile

keygen = sys.argv[1]
failures = []


def expect(cond, what):
    if not cond:
        failures.append(what)


def run(args):
    return subprocess.run([keygen, *args], capture_output=True, text=True)


def openssl(*args):
    return subprocess.run(["openssl", *args], capture_output=True, text=True)


with tempfile.TemporaryDirectory() as d:
    crt, key = pathlib.Path(d) / "page.crt", pathlib.Path(d) / "page.key"
    r = run(["--tls", "127.0.0.1,robot.local", str(crt), str(key)])
    expect(r.returncode == 0, f"--tls failed: {r.stderr}")
    expect("SHA-256 fingerprint" in r.stdout, f"no fingerprint printed: {r.stdout!r}")
    text = openssl("x509", "-in", str(crt), "-noout", "-text").stdout
    expect("IP Address:127.0.0.1, DNS:robot.local" in text, f"names: {text}")
    expect("TLS Web Server Authentication" in text, "not a server certificate")
    expect("CA:FALSE" in text, "a CA certificate")
    expect(stat.S_IMODE(key.stat().st_mode) == 0o600, f"key mode {oct(key.stat().st_mode)}")
    pub_cert = openssl("x509", "-in", str(crt), "-noout", "-pubkey").stdout
    pub_key = openssl("pkey", "-in", str(key), "-pubout").stdout
    expect(pub_cert != "" and pub_cert == pub_key, "the key is not the certificate's")
    fingerprint = openssl("x509", "-in", str(crt), "-noout", "-fingerprint", "-sha256").stdout
    expect(fingerprint.split("=")[-1].strip() in r.stdout, "printed fingerprint differs")

    before = crt.read_bytes()
    r = run(["--tls", "127.0.0.1", str(crt), str(key)])
    expect(r.returncode != 0 and "refusing" in r.stderr, "overwrote without --force")
    expect(crt.read_bytes() == before, "certificate changed by a refused run")
    r = run(["--tls", "127.0.0.1", "--force", str(crt), str(key)])
    expect(r.returncode == 0 and crt.read_bytes() != before, "--force did not replace it")

    for bad in ["bad host", "-x", "a..b/c"]:
        r = run(["--tls", bad, str(pathlib.Path(d) / "x.crt"), str(pathlib.Path(d) / "x.key")])
        expect(r.returncode == 2, f"host {bad!r}: exit {r.returncode}")
    r = run(["--tls", "127.0.0.1", str(crt)])
    expect(r.returncode == 2, "--tls with one file is not a usage error")

    link = pathlib.Path(d) / "link.key"
    expect(run([str(link)]).returncode == 0, "no link key")
    hexkey = link.read_text().strip()
    r = run(["--qr", "https://127.0.0.1:47843/", str(link)])
    expect(r.returncode == 0, f"--qr failed: {r.stderr}")
    drawn = subprocess.run(["qrencode", "-t", "ANSIUTF8", "-m", "2", "--",
                            f"https://127.0.0.1:47843/#key={hexkey}"],
                           capture_output=True, text=True).stdout
    expect(drawn != "" and r.stdout.startswith(drawn), "the QR code is not of URL#key=KEY")
    for url in ["http://127.0.0.1:47843/", "https://h/path", "127.0.0.1:1"]:
        expect(run(["--qr", url, str(link)]).returncode == 2, f"URL {url!r} accepted")
    (pathlib.Path(d) / "bad.key").write_text("0123\n")
    expect(run(["--qr", "https://h:1/", str(pathlib.Path(d) / "bad.key")]).returncode == 2,
           "a key file that is not a key was accepted")
    left = sorted(p.name for p in pathlib.Path(d).iterdir() if p.name.startswith(".keygen"))
    expect(left == [], f"temporary files left behind: {left}")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
