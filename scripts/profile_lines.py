"""Sums a firmware profile's instruction counts per source line of one
function, its inlined code included: where inside a function a frame's
instructions go.

    scripts/profile-firmware <target> <scene> <mode>      # writes profile-counts.txt
    python3 scripts/profile_lines.py <elf> <counts file> <function suffix> [lines]
    python3 scripts/profile_lines.py $T/thumbv7em-none-eabihf/release/quadshade-firmware \\
        $T/profile-counts.txt 'ShadedTriangle$LT$_$GT$::layered' 20

Every executed address is symbolised with its inline chain
(llvm-symbolizer); an address counts for the line of the innermost frame
of its chain whose function name ends with the suffix, so a line that
calls inlined code counts that code too (calls out of line do not).
"""
import re
import sys
from collections import Counter

from profile_symbols import inline_blocks


def counts_of(path):
    """Every traced address and its count."""
    counts = {}
    for line in open(path):
        pc, n = line.split()
        counts[int(pc, 16)] = int(n)
    return counts


def inline_chains(elf, pcs):
    """Each address's inline chain, innermost first: (function, file:line)."""
    for block in inline_blocks(elf, pcs):
        lines = block.split("\n")
        yield [
            (re.sub(r"::h[0-9a-f]{16}$", "", lines[i]), lines[i + 1])
            for i in range(0, len(lines) - 1, 2)
        ]


def main():
    elf, counts_file, suffix = sys.argv[1:4]
    shown = int(sys.argv[4]) if len(sys.argv) > 4 else 25
    counts = counts_of(counts_file)
    pcs = sorted(counts)
    per_line = Counter()
    for pc, chain in zip(pcs, inline_chains(elf, pcs)):
        for function, location in chain:
            if function.endswith(suffix):
                # file:line of the path, without the column
                per_line[location.split("/")[-1].rsplit(":", 1)[0]] += counts[pc]
                break
    print("total", sum(per_line.values()))
    for line, n in per_line.most_common(shown):
        print(f"{n:>9} {line}")


main()
