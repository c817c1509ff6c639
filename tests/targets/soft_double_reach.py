#!/usr/bin/env python3
"""Fails when a software double-precision routine is reachable from a root function.

Usage: soft_double_reach.py --elf IMAGE.elf [--root REGEX] [--objdump TOOL]

Builds the direct call graph of the image from its disassembly (`bl`/`b` to a symbol,
branches inside a function ignored) and walks it from every function whose demangled name
matches --root (default: Core<...>::step). Any reachable libgcc double routine
(__aeabi_d*, __aeabi_*2d, __adddf3, __muldf3, __*df2, ...) is reported with the path that
reaches it, and the exit status is 1. Indirect calls (blx rN) are counted and reported:
the check is only as complete as the direct graph (the core has no function pointers).

The M3 image's check (docs/targets.md): the fixed-point tick must not do double
arithmetic at run time (no FPU, and every Fixed(double) conversion of a non-constant is
a libgcc call).
"""
import argparse
import collections
import re
import subprocess
import sys

SOFT_DOUBLE = re.compile(
    r"^(__aeabi_d[a-z0-9]*|__aeabi_[a-z0-9]*2d|__aeabi_cd[a-z]*|__aeabi_cdr[a-z]*|"
    r"__(add|sub|mul|div|neg)df3|__(eq|ne|lt|le|gt|ge|un|cmp)df2|__fix(uns)?df[sd]i|"
    r"__float(un)?[sd]idf|__extendsfdf2|__truncdfsf2)$")
FUNC = re.compile(r"^[0-9a-f]+ <(.+)>:$")
BRANCH = re.compile(r"\s(?:bl|b|b\.w|b[a-z]{2}(?:\.w|\.n)?|cbn?z)\s+[0-9a-f]+ <(?P<sym>.+?)(?:\+0x[0-9a-f]+)?>\s*$")
INDIRECT = re.compile(r"\sblx\s+r\d+")


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--elf", required=True)
    ap.add_argument("--root", default=r"::Core<.*>::step\(")
    ap.add_argument("--objdump", default="arm-none-eabi-objdump")
    args = ap.parse_args()
    dis = subprocess.run([args.objdump, "-d", "-C", args.elf], check=True,
                         capture_output=True, text=True).stdout
    calls = collections.defaultdict(set)
    indirect = collections.Counter()
    cur = None
    for line in dis.splitlines():
        m = FUNC.match(line)
        if m:
            cur = m.group(1)
            continue
        if cur is None:
            continue
        m = BRANCH.search(line)
        if m and m.group("sym") != cur:
            calls[cur].add(m.group("sym"))
        elif INDIRECT.search(line):
            indirect[cur] += 1
    root_re = re.compile(args.root)
    roots = [f for f in calls if root_re.search(f)]
    if not roots:
        print(f"soft_double_reach: no function matches {args.root!r}", file=sys.stderr)
        return 2
    parent = {r: None for r in roots}
    queue = collections.deque(roots)
    while queue:
        f = queue.popleft()
        for g in sorted(calls.get(f, ())):
            if g not in parent:
                parent[g] = f
                queue.append(g)
    bad = sorted(f for f in parent if SOFT_DOUBLE.match(f))
    # Report the first caller outside libgcc for each routine: that is the code to fix.
    status = 0
    for f in bad:
        chain = []
        g = f
        while g is not None:
            chain.append(g)
            g = parent[g]
        if parent[f] is not None and SOFT_DOUBLE.match(parent[f]):
            continue  # reached through another soft-double routine: already reported
        path = " <- ".join(c[:100] for c in chain[1:4])
        print(f"soft double reachable from the root: {f} <- {path}")
        status = 1
    for f in sorted(parent):
        if indirect[f]:
            print(f"note: {indirect[f]} indirect call(s) in {f[:160]} (not followed)")
    print(f"soft_double_reach: {len(parent)} functions reachable from {len(roots)} root(s), "
          f"{len(bad)} soft-double routine(s)")
    return status


if __name__ == "__main__":
    sys.exit(main())
