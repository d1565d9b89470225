#!/usr/bin/env python3
"""Checks that a lane set's AVX2 code cannot reach the baseline path (docs/design.md "Lane dispatch").

usage: check_lane_isolation.py --baseline OBJ... --sets SET_OBJ...

  --baseline  objects that must run on any x86-64 (the glue, the portable set's partial links):
              none may contain an AVX instruction (VEX/EVEX encoded, or a ymm/zmm register).
  --sets      partially linked lane-set objects (name ends in _<set>.o): each may define as
              global symbols only its entry points (specula_lane_set_<set>, specula_main_<set>),
              so that the final link can resolve no other reference to its code, and keeps no
              .init_array/.ctors (its initialisers run only once the set is chosen).
Exit status 1 with one line per problem, 0 when every object passes.
"""
import argparse
import re
import subprocess
import sys

# x86 mnemonics that start with "v" but are not AVX (segment verification, VMX).
NOT_AVX = {"verr", "verw", "vmcall", "vmlaunch", "vmresume", "vmxoff", "vmxon", "vmptrld",
           "vmptrst", "vmread", "vmwrite", "vmclear", "vmfunc", "vmmcall", "vmrun", "vmload",
           "vmsave"}
INSTRUCTION = re.compile(r"^\s*[0-9a-f]+:\s+(?:\{[a-z0-9]+\}\s*)?([a-z][a-z0-9.]*)\s*(.*)$")


def avx_instructions(path):
    text = subprocess.run(["objdump", "-d", "--no-show-raw-insn", path], check=True,
                          capture_output=True, text=True).stdout
    found, function = [], "?"
    for line in text.splitlines():
        if line.endswith(">:"):
            function = line.split("<", 1)[1][:-2]
            continue
        m = INSTRUCTION.match(line)
        if not m:
            continue
        mnemonic, operands = m.groups()
        if (mnemonic.startswith("v") and mnemonic not in NOT_AVX) or "%ymm" in operands \
                or "%zmm" in operands or "{vex" in line or "{evex" in line:
            found.append(f"{function}: {mnemonic} {operands}")
    return found


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--baseline", nargs="*", default=[])
    parser.add_argument("--sets", nargs="*", default=[])
    args = parser.parse_args(argv)
    baseline, sets = args.baseline, args.sets
    problems = []
    for path in baseline:
        found = avx_instructions(path)
        if found:
            problems.append(f"{path}: {len(found)} AVX instructions in baseline code, first: {found[0]}")
    for path in sets:
        name = re.search(r"_([a-z0-9]+)\.o$", path).group(1)
        allowed = {f"specula_lane_set_{name}"}
        symbols = subprocess.run(["nm", "-g", "--defined-only", path], check=True,
                                 capture_output=True, text=True).stdout.split("\n")
        for line in filter(None, symbols):
            symbol = line.split()[-1]
            if symbol not in allowed and f"specula_main_{name}" not in symbol:
                problems.append(f"{path}: global symbol {symbol} (only the entry points may be)")
        sections = subprocess.run(["readelf", "-SW", path], check=True, capture_output=True,
                                  text=True).stdout
        for section in (".init_array", ".ctors", ".preinit_array"):
            if re.search(r"\s" + re.escape(section) + r"(\s|\.)", sections):
                problems.append(f"{path}: has {section} (its initialisers would run at load)")
    for p in problems:
        print(p)
    print(f"checked {len(baseline)} baseline and {len(sets)} lane-set objects: "
          f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
