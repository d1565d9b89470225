#!/usr/bin/env python3
"""Compares the symbols a shared library exports with the committed list (cmake/abi_symbols.txt).

    check_exports.py LIBRARY LIST           exit 1, printing the differences, when they differ
    check_exports.py LIBRARY LIST --update  rewrite LIST from LIBRARY

A symbol that appears is a new public API (add it to the list on purpose); one that disappears
breaks the ABI (see the SONAME policy in CMakeLists.txt). Uses nm from binutils.
"""
import subprocess
import sys


def exported(library):
    out = subprocess.run(["nm", "-DC", "--defined-only", library], check=True,
                         capture_output=True, text=True).stdout
    # "0000000000012340 T specula::version()" -> "specula::version()"
    names = {line.split(" ", 2)[2] for line in out.splitlines() if line.count(" ") >= 2}
    return sorted(names)


def main(argv):
    if len(argv) not in (3, 4) or (len(argv) == 4 and argv[3] != "--update"):
        print(__doc__, file=sys.stderr)
        return 2
    library, listing = argv[1], argv[2]
    now = exported(library)
    if len(argv) == 4:
        with open(listing, "w") as f:
            f.write("\n".join(now) + "\n")
        return 0
    with open(listing) as f:
        committed = [line.rstrip("\n") for line in f if line.strip()]
    added = sorted(set(now) - set(committed))
    removed = sorted(set(committed) - set(now))
    for name in added:
        print(f"{library}: exports {name}, which {listing} does not list")
    for name in removed:
        print(f"{library}: no longer exports {name} (listed in {listing})")
    if added or removed:
        print(f"if the change is intended: {argv[0]} {library} {listing} --update")
        return 1
    print(f"{len(now)} exported symbols, as listed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
