"""The client side of a batch: frames to Dask tasks, finished frames to files.

For every frame the client computes its key (manifest.frame_key); a frame whose PNG exists with
the same key in `<out>.key` beside it is skipped. Each file scene is scattered to the workers once
(broadcast, so a worker that dies takes no scene with it); each frame is one task, submitted in
manifest order. The client writes each PNG, then its key, to a temporary name and renames it, so
an interrupted batch leaves only complete frames and reruns only the rest. A failed frame is
listed with its error; the others go on.

Render threads per task, unless a line sets `threads`: on each machine, its cores divided by the
task slots of the workers on it (the sum of their --nthreads), at least 1, so that the workers of
one machine together use its cores once. Start one single-threaded worker per core
(`dask worker ADDRESS --nthreads 1 --nworkers N`) for one render thread per task.
"""
import dataclasses
import hashlib
import os
import sys
import time

import specula

from . import manifest as manifest_file
from .worker import render_frame


_ATTEMPTS = 3  # submissions of a frame whose task or result is lost with its worker


@dataclasses.dataclass
class BatchResult:
    rendered: list = dataclasses.field(default_factory=list)  # out names written this run
    skipped: list = dataclasses.field(default_factory=list)   # out names already complete
    failed: list = dataclasses.field(default_factory=list)    # (line, out or None, message)
    seconds: float = 0.0


def write_atomically(path, data):
    """Writes `data` to a temporary name beside `path` and renames it over `path`: an interrupted
    batch leaves the old file or the new one, never a part (no fsync: a power loss may not)."""
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    tmp = os.path.join(os.path.dirname(path), f".{os.path.basename(path)}.{os.getpid()}.tmp")
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, path)


def is_complete(path, key):
    try:
        with open(path + ".key", encoding="ascii") as f:
            return f.read().strip() == key and os.path.isfile(path)
    except OSError:
        return False


def threads_by_host(client):
    """{host: render threads per task}: each machine's cores over its workers' task slots."""
    workers = client.scheduler_info()["workers"]
    cores = client.run(os.cpu_count)
    slots, host_cores = {}, {}
    for address, info in workers.items():
        slots[info["host"]] = slots.get(info["host"], 0) + info["nthreads"]
        host_cores[info["host"]] = cores.get(address) or 1
    return {host: max(1, host_cores[host] // slots[host]) for host in slots}


class _Progress:
    """One line on a terminal (rewritten in place), else a line per tenth of the frames."""

    def __init__(self, stream, total):
        self.stream, self.total, self.done, self.failed = stream, total, 0, 0
        self.tty = stream is not None and stream.isatty()
        self.printed = -1

    def update(self, ok):
        self.done += ok
        self.failed += not ok
        self.show()

    def show(self, final=False):
        if self.stream is None:
            return
        finished = self.done + self.failed
        width = 30
        filled = width * finished // max(1, self.total)
        text = (f"[{'#' * filled}{'.' * (width - filled)}] done {self.done}, failed "
                f"{self.failed}, remaining {self.total - finished}")
        if self.tty:
            self.stream.write("\r" + text + ("\n" if final else ""))
        elif finished * 10 // max(1, self.total) > self.printed:
            self.printed = finished * 10 // max(1, self.total)
            self.stream.write(text + "\n")
        self.stream.flush()


def run_batch(manifest, out_dir, client, progress=sys.stderr):
    """Renders every frame of `manifest` not yet complete in `out_dir` on `client`'s cluster."""
    from concurrent.futures import CancelledError

    from distributed import as_completed
    from distributed.scheduler import KilledWorker

    start = time.perf_counter()
    result = BatchResult()
    frames, errors = manifest_file.read_manifest(manifest)
    result.failed += [(line, None, str(e)) for line, e in errors]
    version = specula.version()
    # A frame counts as complete when its stored key is the one this client's lanes would give:
    # frames rendered by workers on the other lane path are rendered again (both paths give the
    # same bytes, tests/test_lane_path.cpp, so this costs time, never a wrong frame).
    lane_path = specula.lane_path()

    scenes, todo = {}, []  # scene file -> (hash, payload) or ManifestError; frames to render
    for frame in frames:
        if frame.scene_path is None:
            scene_hash, payload = hashlib.sha256(f"builtin:{frame.scene}".encode()).hexdigest(), None
        else:
            if frame.scene_path not in scenes:
                try:
                    scenes[frame.scene_path] = manifest_file.scene_payload(frame.scene_path)
                except manifest_file.ManifestError as e:
                    scenes[frame.scene_path] = e
            loaded = scenes[frame.scene_path]
            if isinstance(loaded, Exception):
                result.failed.append((frame.line, frame.out, str(loaded)))
                continue
            scene_hash, payload = loaded
        key = manifest_file.frame_key(scene_hash, frame, version, lane_path)
        if is_complete(os.path.join(out_dir, frame.out), key):
            result.skipped.append(frame.out)
        else:
            todo.append((frame, scene_hash, payload, key))

    progress_line = _Progress(progress, len(todo) + len(result.failed))
    progress_line.failed = len(result.failed)
    progress_line.show()
    shipped = {}  # scene hash -> future of its payload, scattered once (again if it is lost)

    def ship(scene_hash, payload, generation):
        name = f"specula-scene-{scene_hash}-{generation}"
        shipped[scene_hash] = client.scatter({name: payload}, broadcast=True, hash=False)[name]

    for _, scene_hash, payload, _ in todo:
        if payload is not None and scene_hash not in shipped:
            ship(scene_hash, payload, 0)
    host_threads = threads_by_host(client) if todo else {}

    def submit(index, frame, scene_hash, payload, key, attempt):
        return client.submit(
            render_frame, version, scene_hash, frame.scene if payload is None else None,
            shipped.get(scene_hash), frame.scene_index, frame.options, frame.threads,
            host_threads, key=f"specula-frame-{frame.out}-{key[:16]}-{attempt}",
            priority=-index, pure=False)

    futures = {}  # future -> (index, frame, scene hash, payload, key, attempt)
    for index, (frame, scene_hash, payload, key) in enumerate(todo):
        futures[submit(index, frame, scene_hash, payload, key, 0)] = (
            index, frame, scene_hash, payload, key, 0)
    pending = as_completed(list(futures))
    for future in pending:
        index, frame, scene_hash, payload, key, attempt = futures.pop(future)
        path = os.path.join(out_dir, frame.out)
        try:
            data, worker_lanes = future.result()
            if worker_lanes != lane_path:
                key = manifest_file.frame_key(scene_hash, frame, version, worker_lanes)
            write_atomically(path, data)
            write_atomically(path + ".key", (key + "\n").encode("ascii"))
            result.rendered.append(frame.out)
            progress_line.update(True)
        except (CancelledError, KilledWorker) as e:
            # Lost with a worker (its result, or the task itself too often), not the frame's
            # fault: submitted again, a bounded number of times.
            if attempt + 1 < _ATTEMPTS:
                # A scene scattered to a worker that died may be lost with it: the frames that
                # need it would be cancelled again, so it is shipped anew first.
                if payload is not None and shipped[scene_hash].status != "finished":
                    ship(scene_hash, payload, attempt + 1)
                again = submit(index, frame, scene_hash, payload, key, attempt + 1)
                futures[again] = (index, frame, scene_hash, payload, key, attempt + 1)
                pending.add(again)
            else:
                result.failed.append((frame.line, frame.out, f"{type(e).__name__}: {e}"))
                progress_line.update(False)
        except Exception as e:  # a frame's error is reported with it; the others go on
            message = str(e) if isinstance(e, specula.Error) else f"{type(e).__name__}: {e}"
            result.failed.append((frame.line, frame.out, message))
            progress_line.update(False)
        future.release()
    progress_line.show(final=True)
    result.failed.sort(key=lambda f: f[0])
    result.seconds = time.perf_counter() - start
    return result
