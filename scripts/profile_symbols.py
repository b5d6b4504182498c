"""The inline chains of a firmware's addresses, for the profile scripts."""
import subprocess


def inline_blocks(elf, pcs):
    """llvm-symbolizer's answer for each address of `pcs`, in order: its
    inline chain, innermost first, as alternating function and file:line
    lines."""
    out = subprocess.run(
        ["llvm-symbolizer", "--obj", elf, "--inlines", "--demangle", "--functions=linkage"],
        input="".join(f"0x{pc:x}\n" for pc in pcs),
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    blocks = out.strip("\n").split("\n\n")
    assert len(blocks) == len(pcs), (len(blocks), len(pcs))
    return blocks
