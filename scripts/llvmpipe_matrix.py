#!/usr/bin/python3
"""specula against llvmpipe, side by side: runs bench_llvmpipe over a matrix of frames and writes
a Markdown table (bench/bench_llvmpipe.cpp says what each side draws and how).

Per row, each side runs as its own process, alternated (llvmpipe, specula pow-float, specula auto,
then again, --processes times), each pinned with taskset to the first T CPUs this process may run
on (T = the row's threads: specula --threads T, llvmpipe LP_NUM_THREADS=T). Times: median of
every frame after the first of every process, with the quartiles as the spread; the first frame
of each process (median over processes) apart. The images of the last process of each side are
compared over the pixels both cover (PSNR, max 8-bit difference).

    /usr/bin/python3 scripts/llvmpipe_matrix.py --out llvmpipe.md          # the full matrix
    /usr/bin/python3 scripts/llvmpipe_matrix.py --quick --out quick.md     # a reduced one
    /usr/bin/python3 scripts/llvmpipe_matrix.py --check                    # equal work only

--check draws every scene, light count, n and model of the full matrix at 320x180, one frame a
side, and exits 1 unless every image is within 40 dB PSNR and 2 levels (8-bit) of llvmpipe's over
the pixels both cover and at most 0.5 % of the pixels are covered by one side only (the ctest of
the comparison; a specular term 10 % off already moves pixels by 5-7 levels).
"""
import argparse
import datetime
import itertools
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

FULL = dict(
    sizes=[(1280, 720), (1920, 1080)],
    scenes=["sphere:1000", "sphere:100000", "sphere:1000000", "default", "large"],
    lights=[1, 4], ns=[32, 1000], models=["phong", "blinn"], threads=[1, 2])
QUICK = dict(
    sizes=[(1280, 720)], scenes=["sphere:1000", "sphere:100000", "sphere:1000000"],
    lights=[4], ns=[32], models=["blinn"], threads=[1, 2])
CHECK = dict(
    sizes=[(320, 180)], scenes=["sphere:1000", "default"], lights=[1, 4], ns=[32, 1000],
    models=["phong", "blinn"], threads=[1])
SIDES = [("llvmpipe", None), ("specula", "pow-float"), ("specula", "auto")]


def quartiles(values):
    q = statistics.quantiles(values, n=4) if len(values) > 1 else [values[0]] * 3
    return q[0], statistics.median(values), q[2]


def run_side(binary, cpus, side, cosn, row, frames, image):
    scene, (w, h), lights, n, model, threads = row
    cmd = ["taskset", "-c", ",".join(map(str, cpus)), binary, "--side", side, "--scene", scene,
           "--lights", str(lights), "--n", str(n), "--model", model, "--width", str(w),
           "--height", str(h), "--threads", str(threads), "--frames", str(frames), "--image", image]
    if cosn:
        cmd += ["--cosn", cosn]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    fields = dict(f.split("=", 1) for f in out.split())
    return float(fields["first_ms"]), [float(x) for x in fields["ms"].split(",")]


def compare(binary, a, b):
    out = subprocess.run([binary, "--compare", a, b], check=True, capture_output=True,
                         text=True).stdout
    return dict(f.split("=", 1) for f in out.split())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--bin", default="build/bin/bench_llvmpipe")
    ap.add_argument("--quick", action="store_true", help="the reduced matrix (1280x720, spheres)")
    ap.add_argument("--check", action="store_true",
                    help="equal work only: small frames, fails below 40 dB (see above)")
    ap.add_argument("--frames", type=int, default=20, help="timed frames per process after the first")
    ap.add_argument("--processes", type=int, default=3, help="processes per side and row")
    ap.add_argument("--out", help="Markdown file (default: stdout)")
    args = ap.parse_args()
    m = CHECK if args.check else QUICK if args.quick else FULL
    if args.check:
        args.frames, args.processes = 1, 1
    failures = []
    allowed = sorted(os.sched_getaffinity(0))
    rows = [r for r in itertools.product(m["scenes"], m["sizes"], m["lights"], m["ns"],
                                         m["models"], m["threads"]) if r[5] <= len(allowed)]
    started = time.time()
    started_utc = datetime.datetime.now(datetime.timezone.utc)
    load = os.getloadavg()
    lines = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, row in enumerate(rows):
            scene, (w, h), lights, n, model, threads = row
            cpus = allowed[:threads]
            results = {}
            images = {}
            for p in range(args.processes):
                for side, cosn in SIDES:
                    key = cosn or side
                    images[key] = os.path.join(tmp, key + ".pam")
                    first, ms = run_side(args.bin, cpus, side, cosn, row, args.frames, images[key])
                    results.setdefault(key, ([], []))
                    results[key][0].append(first)
                    results[key][1].extend(ms)
            cell = {}
            for key, (firsts, ms) in results.items():
                q1, med, q3 = quartiles(ms)
                cell[key] = (med, f"{med:.1f} [{q1:.1f}-{q3:.1f}]", statistics.median(firsts))
            diff = {key: compare(args.bin, images["llvmpipe"], images[key])
                    for key in ("pow-float", "auto")}
            for key, d in diff.items():
                covered, only_one = int(d["covered"]), int(d["only_one"])
                if (float(d["psnr_db"]) < 40.0 or int(d["max_diff"]) > 2
                        or only_one > 0.005 * max(covered, 1)):
                    failures.append(f"{row} {key}: PSNR {d['psnr_db']} dB, max difference "
                                    f"{d['max_diff']}, {only_one} of {covered} pixels covered "
                                    "by one side only")
            lp = cell["llvmpipe"][0]
            lines.append(
                f"| {scene} | {w}x{h} | {lights} | {n} | {model} | {threads} "
                f"| {cell['llvmpipe'][1]} | {cell['llvmpipe'][2]:.0f} "
                f"| {cell['pow-float'][1]} | {cell['pow-float'][2]:.0f} "
                f"| {cell['auto'][1]} | {cell['auto'][2]:.0f} "
                f"| {lp / cell['pow-float'][0]:.2f}x | {lp / cell['auto'][0]:.2f}x "
                f"| {diff['pow-float']['psnr_db']} / {diff['auto']['psnr_db']} "
                f"| {diff['pow-float']['max_diff']} / {diff['auto']['max_diff']} "
                f"| {diff['pow-float']['only_one']} |")
            print(f"[{k + 1}/{len(rows)}] {lines[-1]}", file=sys.stderr, flush=True)
    cpu = platform.processor()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    head = [
        f"Machine: {cpu}, {len(allowed)} CPUs usable; started {started_utc:%Y-%m-%d %H:%M} UTC; "
        f"load average at start {load[0]:.1f}; {time.time() - started:.0f} s.",
        f"Command: `/usr/bin/python3 scripts/llvmpipe_matrix.py {' '.join(sys.argv[1:])}` "
        f"({args.processes} processes per side, alternated, {args.frames} frames each after the first).",
        "Times in ms: median [quartiles] of the frames after the first; `first` is the first frame "
        "(median over processes). Ratio = llvmpipe / specula. PSNR (dB) and max 8-bit difference "
        "against llvmpipe over the pixels both cover (pow-float / auto); `only one` = pixels only "
        "one side covers.",
        "",
        "| scene | size | lights | n | model | threads | llvmpipe ms | first | specula pow-float ms "
        "| first | specula auto ms | first | ratio pow-float | ratio auto | PSNR dB | max diff | only one |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    text = "\n".join(head + lines) + "\n"
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    for f in failures:
        print("not equal work: " + f, file=sys.stderr)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
