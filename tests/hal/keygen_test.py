"""tools/keygen end to end: its key is accepted by load_key_file (through key_file_check),
the file is 0600 whatever the caller's umask, it prints exactly one line, it refuses to
overwrite an existing file without --force (leaving it unchanged), --force writes a new key,
and no temporary file is left behind."""
import os
import pathlib
import stat
import subprocess
import sys
import tempfile

keygen, check = sys.argv[1], sys.argv[2]
failures = []


def expect(cond, what):
    if not cond:
        failures.append(what)


def run(args, umask=0o022):
    return subprocess.run([keygen, *args], capture_output=True, text=True,
                          preexec_fn=lambda: os.umask(umask))


with tempfile.TemporaryDirectory() as d:
    key = pathlib.Path(d) / "link.key"
    r = run([str(key)], umask=0o000)
    expect(r.returncode == 0, f"keygen failed: {r.stderr}")
    expect(r.stdout.count("\n") == 1 and str(key) in r.stdout, f"not one line naming the file: {r.stdout!r}")
    expect(r.stderr == "", f"unexpected stderr: {r.stderr!r}")
    expect(stat.S_IMODE(key.stat().st_mode) == 0o600, f"mode {oct(key.stat().st_mode)}")
    first = key.read_bytes()
    expect(len(first) == 65 and first.endswith(b"\n"), f"content {first!r}")
    c = subprocess.run([check, str(key)], capture_output=True, text=True)
    expect(c.returncode == 0, f"load_key_file refused keygen's key: {c.stdout}")

    r = run([str(key)])
    expect(r.returncode != 0, "overwrote an existing key without --force")
    expect("refusing" in r.stderr, f"no reason given: {r.stderr!r}")
    expect(key.read_bytes() == first, "existing key changed by a refused run")

    r = run(["--force", str(key)])
    expect(r.returncode == 0, f"--force failed: {r.stderr}")
    expect(key.read_bytes() != first, "--force did not write a new key")
    expect(stat.S_IMODE(key.stat().st_mode) == 0o600, "mode after --force")
    expect(subprocess.run([check, str(key)], capture_output=True).returncode == 0,
           "load_key_file refused the --force key")

    r = run([str(pathlib.Path(d) / "missing_dir" / "k")])
    expect(r.returncode != 0, "wrote into a directory that does not exist")
    r = run([])
    expect(r.returncode == 2, "no usage error without FILE")
    expect(sorted(p.name for p in pathlib.Path(d).iterdir()) == ["link.key"],
           f"files left behind: {list(pathlib.Path(d).iterdir())}")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
