"""python3 -m specula.batch MANIFEST.jsonl --out DIR [--scheduler ADDRESS] [--workers N]

Renders every frame of the manifest (specula/batch/manifest.py) into DIR as Dask tasks: on an
existing cluster (--scheduler tcp://host:port), or on a LocalCluster of N single-threaded worker
processes on this machine (default: one per core). Frames already complete in DIR are skipped.
Prints progress on stderr and the failed frames, each with its error, at the end. Exit status: 0
when every frame is complete, 1 when some failed, 2 for a usage error.
"""
import argparse
import os
import sys

from .local import start_local_cluster
from .run import run_batch


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m specula.batch",
                                     description="Render the frames of a manifest on Dask.")
    parser.add_argument("manifest", help="JSON lines, one frame each")
    parser.add_argument("--out", required=True, help="output folder (created if missing)")
    parser.add_argument("--scheduler", help="address of an existing Dask scheduler, "
                        "e.g. tcp://10.0.0.1:8786 (default: a LocalCluster on this machine)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="LocalCluster workers, one render thread each (default: the cores)")
    args = parser.parse_args(argv)
    if not os.path.isfile(args.manifest):
        parser.error(f"{args.manifest}: no such file")
    if args.workers < 1:
        parser.error(f"--workers {args.workers}: must be at least 1")

    if args.scheduler:
        from distributed import Client
        client, cluster = Client(args.scheduler), None
    else:
        cluster, client = start_local_cluster(args.workers)
    try:
        result = run_batch(args.manifest, args.out, client)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    print(f"specula.batch: {len(result.rendered)} rendered, {len(result.skipped)} already "
          f"complete, {len(result.failed)} failed, in {result.seconds:.1f} s", file=sys.stderr)
    for line, out, message in result.failed:
        print(f"  line {line}{f' ({out})' if out else ''}: {message}", file=sys.stderr)
    return 1 if result.failed else 0


if __name__ == "__main__":
    sys.exit(main())
