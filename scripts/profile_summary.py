"""Sums a QEMU `-d exec` trace (one instruction per line) per function.

    python3 profile_summary.py <elf> [counts file]  < trace

Every executed address is symbolised with its inline chain
(llvm-symbolizer), so functions inlined into others still count: `self`
is where the instruction's code was written, `inclusive of inlined code`
every function on its inline chain, `inclusive of calls` every function
not inlined that is on the call stack (followed through the trace). The top 45 of each are printed, and the callers of
the memory copies with their call counts.
"""
import re
import subprocess
import sys
from collections import Counter

from profile_symbols import inline_blocks

elf = sys.argv[1]
trace = re.compile(r"Trace \d+: 0x[0-9a-f]+ \[[0-9a-f]+/([0-9a-f]+)/")
nm = subprocess.run(["llvm-nm", "--defined-only", elf], capture_output=True, text=True, check=True).stdout
copies = {
    int(a, 16) & ~1
    for a, _, name in (l.split(None, 2) for l in nm.splitlines() if len(l.split(None, 2)) == 3)
    if re.search(r"memcpy|memmove|memset", name)
}
entries = {}
for l in nm.splitlines():
    parts = l.split(None, 2)
    if len(parts) == 3 and parts[1] in "tTwW" and not parts[2].startswith("$"):
        entries[int(parts[0], 16) & ~1] = parts[2]
counts = Counter()
calls = Counter()
# Inclusive over calls: a stack of (entry, return addresses); an
# instruction counts once for every function on the stack.
called = Counter()
stack = []
previous = None
for line in sys.stdin:
    m = trace.match(line)
    if m:
        pc = int(m.group(1), 16)
        counts[pc] += 1
        if pc in copies and previous is not None and previous not in copies:
            calls[previous] += 1
        for depth in range(len(stack) - 1, -1, -1):
            if pc in stack[depth][1]:
                del stack[depth:]
                break
        if pc in entries and previous is not None:
            stack.append((pc, (previous + 2, previous + 4)))
        for entry in {e for e, _ in stack}:
            called[entry] += 1
        previous = pc
for pc in calls:
    counts.setdefault(pc, 0)
if len(sys.argv) > 2:
    # Every address and its count, for annotating a disassembly.
    with open(sys.argv[2], "w") as f:
        for pc in sorted(counts):
            f.write(f"{pc:x} {counts[pc]}\n")
pcs = sorted(counts)
blocks = inline_blocks(elf, pcs)


def short(name):
    name = re.sub(r"::h[0-9a-f]{16}$", "", name)
    return re.sub(r"<[^<>]*>", "", re.sub(r"<[^<>]*>", "", name))


own = Counter()
inclusive = Counter()
callers = Counter()
for pc, block in zip(pcs, blocks):
    lines = block.split("\n")
    chain = [short(lines[i]) for i in range(0, len(lines), 2)]
    if pc in calls:
        where = " <- ".join(f"{c} ({lines[2 * i + 1].rsplit('/', 1)[-1]})" for i, c in enumerate(chain[:3]))
        callers[where] += calls[pc]
    n = counts[pc]
    own[chain[0]] += n
    for f in set(chain):
        inclusive[f] += n
total = sum(counts.values())
print(f"{total} instructions traced")
through_calls = Counter()
for entry, n in called.items():
    through_calls[short(subprocess.run(["llvm-cxxfilt"], input=entries[entry], capture_output=True, text=True).stdout.strip())] += n
for title, table in (
    ("self", own),
    ("inclusive of inlined code", inclusive),
    ("inclusive of calls (functions not inlined)", through_calls),
    ("memcpy, memmove, memset calls by caller", callers),
):
    print(f"\n{title}:")
    for name, n in table.most_common(45):
        print(f"{n:>12} {100 * n / total:6.2f} %  {name}")
