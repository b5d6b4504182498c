"""Prints a function's disassembly with each instruction's trace count.

    llvm-objdump -d --no-show-raw-insn -C <elf> | python3 annotate_profile.py <counts file> <function substring>
"""
import re
import sys

counts = {}
for line in open(sys.argv[1]):
    pc, n = line.split()
    counts[int(pc, 16)] = int(n)
inside = False
for line in sys.stdin:
    if re.match(r"^[0-9a-f]+ <", line):
        # Mapping symbols ($t, $d) continue the function they are in.
        if re.match(r"^[0-9a-f]+ <\$[a-z]", line):
            continue
        inside = sys.argv[2] in line
        if inside:
            print(line.rstrip())
        continue
    if inside:
        m = re.match(r"^\s*([0-9a-f]+):", line)
        n = counts.get(int(m.group(1), 16), 0) if m else 0
        print(f"{n:>9} {line.rstrip()}")
