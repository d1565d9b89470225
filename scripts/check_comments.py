#!/usr/bin/env python3
"""Checks that code comments state contracts and reasons, not history.

Usage: scripts/check_comments.py [--self-test] [PATH ...]

Scans the comments (C++ // and /* */, CMake and Python #) of the project's C++ sources and
headers, CMake files and Python scripts for three kinds of history, which belong in commit
messages:
  issue      a reference to an issue or pull request: "issue 5", "issue #5", "(#12)"
  measured   a before/after measurement: numbers on both sides of "->" or a Unicode right
             arrow, one of them with a unit (ms, ns, us, s, %, x, Mtri/s, Gpix/s, ...)
  date       a calendar date written as YYYY-MM-DD
String literals and code are not looked at (a->b is code). Each hit prints as
FILE:LINE: RULE: TEXT; the exit status is 1 when there is any, 0 otherwise.
PATH: files or folders to scan (default: the project's source folders, found from this
script's location). --self-test checks the rules and the comment extraction on built-in
samples instead (the suite runs it).
Python standard library only.
"""
import contextlib
import io
import os
import re
import sys
import tempfile
import tokenize

SOURCE_DIRS = ["raster", "shading", "scene", "apps", "bench", "tests", "include", "renderer",
               "examples", "python", "scripts", "cmake"]
TOP_LEVEL_FILES = ["CMakeLists.txt"]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # the project's root
CPP_SUFFIXES = (".cpp", ".cc", ".cxx", ".h", ".hpp", ".hh", ".inl", ".ipp")
CMAKE_SUFFIXES = (".cmake", ".cmake.in")

_NUMBER = r"\d+(?:[.,]\d+)*"
# A unit ends where a letter or digit would continue it ("8x8" is a size, not a ratio).
_UNIT = (r"(?:\s*(?:Mtri/s|Gpix/s|Mpix/s|Mtris/s|GB/s|MB/s|GiB/s|MiB/s|ms|ns|us|µs|s|min|"
         r"cycles?|KiB|MiB|GiB|KB|MB|GB|%|x|×))(?![A-Za-z0-9])")
_ARROW = r"\s*(?:->|→|=>)\s*"
RULES = [
    ("issue", re.compile(r"\b(?:issues?|pull requests?)\s*#?\d+|\bPR\s*#\d+|\(#\d+\)",
                         re.IGNORECASE)),
    ("measured", re.compile(rf"{_NUMBER}{_UNIT}{_ARROW}[~≈]?{_NUMBER}|"
                            rf"{_NUMBER}(?:{_UNIT})?{_ARROW}[~≈]?{_NUMBER}{_UNIT}")),
    ("date", re.compile(r"(?<!\d)(?:19|20)\d\d-(?:0[1-9]|1[0-2])-(?:0[1-9]|[12]\d|3[01])(?!\d)")),
]


def cpp_comments(text):
    """Yields (line, comment text) for each line of each // or /* */ comment of C++ source."""
    i, n, line = 0, len(text), 1
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
            i += 1
        elif text.startswith("//", i):
            end = i
            while True:  # a backslash at the end of the line continues the comment
                nl = text.find("\n", end)
                if nl < 0 or text[nl - 1] != "\\":
                    break
                end = nl + 1
            end = n if nl < 0 else nl
            for k, part in enumerate(text[i + 2:end].split("\n")):
                yield line + k, part
            line += text.count("\n", i, end)
            i = end
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end
            for k, part in enumerate(text[i + 2:end].split("\n")):
                yield line + k, part
            line += text.count("\n", i, end)
            i = end + 2
        elif c == '"' or c == "'":
            j = i - 1  # the identifier or number this quote follows, if any
            while j >= 0 and (text[j].isalnum() or text[j] in "_'."):
                j -= 1
            word = text[j + 1:i]
            if c == "'" and word[:1].isdigit():  # digit separator: 1'000'000
                i += 1
                continue
            if c == '"' and word in ("R", "u8R", "uR", "UR", "LR"):  # raw string
                paren = text.find("(", i)
                delim = ")" + text[i + 1:paren] + '"'
                end = text.find(delim, paren)
                end = n if end < 0 else end + len(delim)
            else:
                end = i + 1
                while end < n and text[end] != c and text[end] != "\n":
                    end += 2 if text[end] == "\\" else 1
                end += 1
            line += text.count("\n", i, end)
            i = end
        else:
            i += 1


def hash_comments(text):
    """Yields (line, comment text) for the # comments of a CMake file (strings, bracket
    arguments and bracket comments understood)."""
    i, n, line = 0, len(text), 1
    bracket = re.compile(r"\[(=*)\[")
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
            i += 1
        elif c == "#":
            m = bracket.match(text, i + 1)
            if m:
                close = "]" + m.group(1) + "]"
                end = text.find(close, m.end())
                end = n if end < 0 else end
                for k, part in enumerate(text[m.end():end].split("\n")):
                    yield line + k, part
                line += text.count("\n", i, end)
                i = end + len(close)
            else:
                end = text.find("\n", i)
                end = n if end < 0 else end
                yield line, text[i + 1:end]
                i = end
        elif c == '"':
            end = i + 1
            while end < n and text[end] != '"':
                end += 2 if text[end] == "\\" else 1
            line += text.count("\n", i, end)
            i = end + 1
        elif c == "[" and bracket.match(text, i):
            m = bracket.match(text, i)
            close = "]" + m.group(1) + "]"
            end = text.find(close, m.end())
            end = n if end < 0 else end
            line += text.count("\n", i, end)
            i = end + len(close)
        else:
            i += 1


def python_comments(text):
    """Yields (line, comment text) for the # comments of Python source."""
    try:
        for tok in tokenize.generate_tokens(io.StringIO(text).readline):
            if tok.type == tokenize.COMMENT:
                yield tok.start[0], tok.string[1:]
    except (tokenize.TokenError, SyntaxError, IndentationError):
        # Not valid Python: fall back to lines whose first non-blank character is #.
        for k, part in enumerate(text.split("\n")):
            if part.lstrip().startswith("#"):
                yield k + 1, part.lstrip()[1:]


def comments_of(path, text):
    name = os.path.basename(path)
    if name.endswith(CPP_SUFFIXES):
        return cpp_comments(text)
    if name == "CMakeLists.txt" or name.endswith(CMAKE_SUFFIXES):
        return hash_comments(text)
    if name.endswith(".py"):
        return python_comments(text)
    return iter(())


def hits_in(path, text):
    """(line, rule, comment) for every comment line of `text` that breaks a rule."""
    out = []
    for line, comment in comments_of(path, text):
        for rule, pattern in RULES:
            if pattern.search(comment):
                out.append((line, rule, comment.strip()))
    return out


def source_files(paths):
    for p in paths:
        if os.path.isfile(p):
            yield p
            continue
        for root, dirs, files in os.walk(p):
            dirs[:] = sorted(d for d in dirs if not d.startswith(".") and not d.startswith("build"))
            for f in sorted(files):
                if f.endswith(CPP_SUFFIXES + CMAKE_SUFFIXES + (".py",)) or f == "CMakeLists.txt":
                    yield os.path.join(root, f)


def scan(paths):
    total = 0
    for path in source_files(paths):
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        for line, rule, comment in hits_in(path, text):
            shown = os.path.relpath(path, ROOT) if path.startswith(ROOT + os.sep) else path
            print(f"{shown}:{line}: {rule}: {comment}")
            total += 1
    return total


# Built-in samples: (file name, source text, expected rules, one per hit, in order).
SELF_TEST = [
    ("a.cpp", "// raster pass 6.8 -> 6.3 ms, ~2-3 % a frame\n", ["measured"]),
    ("a.cpp", "int x;  // 10 ns → 7 ns per batch\n", ["measured"]),
    ("a.cpp", "/* speed-up 1.0x -> 2.5x */\n", ["measured"]),
    ("a.cpp", "// 12.5 Mtri/s -> 20 Mtri/s\n", ["measured"]),
    ("a.cpp", "// fixes issue 5\n", ["issue"]),
    ("a.cpp", "// see Issue #17 for the numbers\n", ["issue"]),
    ("a.cpp", "// the fast path (#12)\n", ["issue"]),
    ("a.cpp", "/* first line\n   measured on 2026-12-20 */\n", ["date"]),
    ("a.cpp", 'f("x"); // 2025-01-31\n', ["date"]),
    ("a.h", "// a\\\n continued issue 9\n", ["issue"]),
    ("a.cpp", "int d = 10'000;  // issue 7\nchar q = '\\'';  // 2026-01-02\n", ["issue", "date"]),
    ("CMakeLists.txt", "set(A 1)  # since issue 3\n", ["issue"]),
    ("CMakeLists.txt", "#[[ bracket comment\n 5 ms -> 4 ms ]]\n", ["measured"]),
    ("x.cmake", "# 2026-12-20\n", ["date"]),
    ("s.py", "x = 1  # 40 % -> 35 %\n", ["measured"]),
    ("s.py", "# issue #4\ny = 2\n", ["issue"]),
    # Must not hit: code, string literals, sizes, versions, formats, references to a scene.
    ("a.cpp", "p->next = q->next;  // a->b is code\n", []),
    ("a.cpp", 'const char* s = "issue 5 took 6 ms -> 3 ms on 2026-12-20";\n', []),
    ("a.cpp", "auto r = R\"(// issue 5\n 2026-12-20)\";\n", []),
    ("a.cpp", "char c = '\"'; // quote char\nint d = 1'000'000;  // digit separators\n", []),
    ("a.cpp", "// 8x8 blocks -> 64x64 tiles; 24.8 fixed point; x -> y maps a lane\n", []),
    ("a.cpp", "// clamp to [0, 1] -> then scale by 255; step 3 -> 4\n", []),
    ("a.cpp", "// a 64 KiB tile buffer stays in L2; 8 ms budget per frame\n", []),
    ("a.cpp", "#include <x>  // version 1.2.3, 1920x1080\n", []),
    ("CMakeLists.txt", 'message("issue 5")  # plain comment\nset(V [[#issue 6]])\n', []),
    ("s.py", "s = '# issue 7'  # a string holding a hash\nt = \"\"\"2026-12-20\"\"\"\n", []),
]


def self_test():
    failures = 0
    for name, text, expected in SELF_TEST:
        got = [rule for _, rule, _ in hits_in(name, text)]
        if got != expected:
            print(f"self-test: {name} {text!r}: expected {expected}, got {got}")
            failures += 1
    # The command itself on a folder: FILE:LINE: RULE lines and exit 1 for a hit, 0 without; files
    # of other kinds are not read.
    with tempfile.TemporaryDirectory() as folder:
        files = {"clean.cpp": "int a;  // 24.8 fixed point\n", "notes.txt": "issue 5\n",
                 "sub/CMakeLists.txt": "# plain\n"}
        for name, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(folder, name)), exist_ok=True)
            with open(os.path.join(folder, name), "w", encoding="utf-8") as f:
                f.write(text)
        for extra, want_status, want_line in [(None, 0, None), ("sub/x.py", 1, "x.py:2: date: ")]:
            if extra:
                with open(os.path.join(folder, extra), "w", encoding="utf-8") as f:
                    f.write("x = 1\n# 2026-12-20\n")
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                status = main([folder])
            lines = out.getvalue().splitlines()
            if status != want_status or (want_line and not any(want_line in l for l in lines)):
                print(f"self-test: scan of {sorted(files)} + {extra}: status {status}, "
                      f"output {lines}")
                failures += 1
    total = len(SELF_TEST) + 2
    print(f"self-test: {total - failures} of {total} cases as expected")
    return 1 if failures else 0


def main(argv):
    if "--self-test" in argv:
        return self_test()
    paths = [a for a in argv if not a.startswith("-")]
    if not paths:
        paths = [os.path.join(ROOT, d) for d in SOURCE_DIRS if os.path.isdir(os.path.join(ROOT, d))]
        paths += [os.path.join(ROOT, f) for f in TOP_LEVEL_FILES
                  if os.path.isfile(os.path.join(ROOT, f))]
    hits = scan(paths)
    if hits:
        print(f"{hits} comment(s) narrate history: state the contract or the reason instead "
              "(measurements and history go into commit messages)")
    return 1 if hits else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
