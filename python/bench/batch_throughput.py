#!/usr/bin/env python3
"""Frames per second of specula.batch on this machine against a plain loop in one process.

    PYTHONPATH=build/python python3 python/bench/batch_throughput.py [--frames N] [--scene S]

Each frame is rendered and PNG-encoded (what a batch worker does). Rows: a plain loop on one
Renderer of 1 and of 2 threads; the batch on a LocalCluster of 1 and of 2 single-threaded
workers (specula.batch.local; cluster start and a warm-up pass not counted, the client's
file writes counted); and the overhead per
task: the batch of tiny 8 x 8 frames on 1 worker, per frame, less the plain loop's time for them.
A worker renders with the threads of the batch's rule (run.py): cores over all task slots, so
one worker of one slot on a 2-core machine renders with 2 threads, two workers with 1 each.
"""
import argparse
import json
import os
import sys
import tempfile
import time

import specula
from specula import png
from specula.batch import run_batch
from specula.batch.local import start_local_cluster


def plain_loop(scene_name, frames, width, height, threads):
    scene = specula.builtin_scene(scene_name)
    renderer = specula.Renderer(threads=threads)
    start = time.perf_counter()
    for _ in range(frames):
        png.encode(renderer.render(scene, width=width, height=height), alpha=False)
    return time.perf_counter() - start


def batch(scene_name, frames, width, height, workers):
    with tempfile.TemporaryDirectory() as folder:
        manifest = os.path.join(folder, "m.jsonl")
        with open(manifest, "w") as f:
            for i in range(frames):
                f.write(json.dumps({"scene": scene_name, "width": width, "height": height,
                                    "out": f"f{i:05d}.png"}) + "\n")
        cluster, client = start_local_cluster(workers)
        try:
            warm = os.path.join(folder, "warm")  # imports and scene built once per worker
            run_batch(manifest, warm, client, progress=None)
            result = run_batch(manifest, os.path.join(folder, "out"), client, progress=None)
        finally:
            client.close()
            cluster.close()
    assert not result.failed and len(result.rendered) == frames, result.failed
    return result.seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--scene", default="sphere:20000")
    parser.add_argument("--width", type=int, default=320)
    parser.add_argument("--height", type=int, default=180)
    args = parser.parse_args()
    n, size = args.frames, (args.width, args.height)
    rows = [("plain loop, 1 thread", plain_loop(args.scene, n, *size, 1)),
            ("plain loop, 2 threads", plain_loop(args.scene, n, *size, 2)),
            ("batch, 1 worker x 1 slot", batch(args.scene, n, *size, 1)),
            ("batch, 2 workers x 1 slot", batch(args.scene, n, *size, 2))]
    print(f"{n} frames of {args.scene} at {args.width}x{args.height}, rendered + PNG-encoded, "
          f"{os.cpu_count()} cores")
    for name, seconds in rows:
        print(f"  {name:30s} {n / seconds:8.1f} frames/s  ({seconds * 1000 / n:.2f} ms a frame)")
    print(f"  2 workers / plain loop with 2 threads: {rows[1][1] / rows[3][1]:.2f}x")
    tiny = batch("sphere:200", n, 8, 8, 1) - plain_loop("sphere:200", n, 8, 8, 1)
    print(f"  overhead per task (8x8 frames, 1 worker): {tiny * 1000 / n:.2f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
