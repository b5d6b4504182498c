"""The no-multiply audit over one disassembly (llvm-objdump -dr --demangle).

For each per-pixel function it builds the control-flow graph, finds the
natural loops (a back edge B -> H where H dominates B; the loop is H plus
every block that reaches B without passing H) and fails if a multiply
instruction or a call to a multiply routine lies inside a loop. Multiplies
outside every loop run once per span and are reported.
"""
import re
import sys

COND = {"eq", "ne", "cs", "hs", "cc", "lo", "mi", "pl", "vs", "vc", "hi", "ls", "ge", "lt", "gt", "le"}
RV_BRANCH = {"beq", "bne", "blt", "bge", "bltu", "bgeu", "beqz", "bnez", "blez", "bgez", "bltz", "bgtz",
             "bgt", "ble", "bgtu", "bleu"}
MUL = re.compile(r"^(mul|muls|mulh|mulhu|mulhsu|umull|smull|umlal|smlal|mla)$")
MUL_CALL = re.compile(r"__mul[sdt]i3|__aeabi_lmul")
# Every function's header, so that no function's instructions run on into
# the previous one's; the name is the last path segment before the hash (a
# header may also carry a suffix such as " (.llvm.123)").
HEADER = re.compile(r"^[0-9a-f]+ <(.*)>:$")
HASH = re.compile(r"::h[0-9a-f]{16}\b.*$")
INSN = re.compile(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$")


def functions(path):
    funcs, name = {}, None
    for line in open(path):
        line = line.rstrip("\n")
        m = HEADER.match(line)
        # Local labels (.LBB0_2) and mapping symbols ($t, $d) are inside a
        # function, not the start of one.
        if m and not m.group(1).startswith((".", "$")):
            base = HASH.sub("", m.group(1)).split("::")[-1]
            # A name seen again is another instance: audited as well.
            n = sum(1 for k in funcs if k == base or k.startswith(base + " #"))
            name = base if n == 0 else f"{base} #{n + 1}"
            funcs[name] = []
            continue
        m = INSN.match(line)
        if name is None or not m:
            continue
        addr, op, rest = int(m.group(1), 16), m.group(2), m.group(3)
        if op.startswith("R_"):  # a relocation: attach to the previous instruction
            if funcs[name]:
                a, o, r, rel = funcs[name][-1]
                funcs[name][-1] = (a, o, r, rel + " " + rest)
            continue
        funcs[name].append((addr, op, rest, ""))
    return funcs


def kind(op, rest):
    """'cond', 'jump', 'ret' or None for a fall-through instruction."""
    op = op.split(".")[0]
    if op == "b" or op == "j" or (op == "jal" and rest.startswith(("zero", "x0"))):
        return "jump"
    if (op.startswith("b") and op[1:] in COND) or op in RV_BRANCH:
        return "cond"
    if op in ("ret", "jr") or (op == "bx" and "lr" in rest) or (op == "pop" and "pc" in rest):
        return "ret"
    return None


def target(rest):
    t = re.findall(r"0x([0-9a-f]+) <", rest)
    return int(t[-1], 16) if t else None


def natural_loops(code):
    addrs = [c[0] for c in code]
    index = {a: i for i, a in enumerate(addrs)}
    leaders = {0}
    for i, (a, op, rest, _) in enumerate(code):
        k = kind(op, rest)
        if k:
            t = target(rest)
            if t in index:
                leaders.add(index[t])
            if i + 1 < len(code):
                leaders.add(i + 1)
    starts = sorted(leaders)
    block_of = {}
    blocks = []
    for b, s in enumerate(starts):
        e = starts[b + 1] if b + 1 < len(starts) else len(code)
        blocks.append(range(s, e))
        for i in range(s, e):
            block_of[i] = b
    succ = {b: set() for b in range(len(blocks))}
    for b, r in enumerate(blocks):
        last = r[-1]
        a, op, rest, _ = code[last]
        k = kind(op, rest)
        t = target(rest)
        if k in ("cond", "jump") and t in index:
            succ[b].add(block_of[index[t]])
        if k in (None, "cond") and last + 1 < len(code):
            succ[b].add(block_of[last + 1])
    # Dominators, iteratively, over blocks reachable from the entry.
    reach, stack = {0}, [0]
    while stack:
        for s in succ[stack.pop()]:
            if s not in reach:
                reach.add(s)
                stack.append(s)
    pred = {b: {p for p in reach if b in succ[p]} for b in reach}
    dom = {b: set(reach) for b in reach}
    dom[0] = {0}
    changed = True
    while changed:
        changed = False
        for b in reach - {0}:
            new = {b} | set.intersection(*(dom[p] for p in pred[b])) if pred[b] else {b}
            if new != dom[b]:
                dom[b], changed = new, True
    loops = []
    for b in reach:
        for h in succ[b]:
            if h in dom[b]:  # back edge b -> h
                # Walk back from b; h is in the body already, so the walk
                # never leaves the loop (and a self-loop adds nothing).
                body = {h}
                stack = [] if b == h else [b]
                body.update(stack)
                while stack:
                    for p in pred[stack.pop()]:
                        if p not in body:
                            body.add(p)
                            stack.append(p)
                loops.append({i for blk in body for i in blocks[blk]})
    return loops


def is_mul(op, rest, rel):
    return bool(MUL.match(op.split(".")[0])) or bool(MUL_CALL.search(rest + rel))


def main():
    target_name, path = sys.argv[1], sys.argv[2]
    loops_wanted = sys.argv[3].split(",")
    known = set(sys.argv[4].split(",")) if len(sys.argv) > 4 and sys.argv[4] else set()
    funcs = functions(path)
    ok = True
    instances = [k for f in loops_wanted for k in funcs if k == f or k.startswith(f + " #")]
    missing = [f for f in loops_wanted if f not in funcs]
    for f in missing + instances:
        code = funcs.get(f)
        base = f.split(" #")[0]
        if not code:
            print(f"audit: {target_name}: {f} not found", file=sys.stderr)
            ok = False
            continue
        loops = natural_loops(code)
        in_loop = set().union(*loops) if loops else set()
        inside = [f"{code[i][1]} {code[i][2]}".strip() for i in sorted(in_loop) if is_mul(*code[i][1:])]
        outside = [i for i in range(len(code)) if i not in in_loop and is_mul(*code[i][1:])]
        if not loops:
            print(f"audit: {target_name}: {f}: no loop found", file=sys.stderr)
            ok = False
        elif inside and base in known:
            print(f"audit: {target_name}: {f}: KNOWN compiler multiply in the loop: {inside} "
                  f"(LLVM turns 2x + x into x * 3 and keeps a 1-cycle muls on this target)")
        elif inside:
            print(f"audit: {target_name}: {f}: MULTIPLY IN THE PER-PIXEL LOOP: {inside}", file=sys.stderr)
            ok = False
        else:
            if base in known:
                print(f"audit: {target_name}: {f}: the known compiler multiply is gone; drop it from the list",
                      file=sys.stderr)
                ok = False
            hoisted = f", {len(outside)} multiply hoisted before the loop (once per span)" if outside else ""
            print(f"audit: {target_name}: {f}: {len(code)} instructions, {len(loops)} loop(s), "
                  f"no multiply in a loop{hoisted}")
    control = funcs.get("fill_direct", [])
    if any(is_mul(*c[1:]) for c in control) and natural_loops(control):
        print(f"audit: {target_name}: control fill_direct multiplies in its loop, as it must")
    else:
        print(f"audit: {target_name}: control fill_direct shows no multiply in a loop: the audit is broken",
              file=sys.stderr)
        ok = False
    sys.exit(0 if ok else 1)


main()
