"""What a Dask worker runs for one frame: render it and return its PNG bytes.

A worker keeps the scenes it has loaded (by content hash) and one Renderer per thread, so a scene
shipped once is parsed once per worker and no frame starts threads.
"""
import collections
import os
import tempfile
import threading
from urllib.parse import urlparse

import specula
from specula import png

_SCENES_KEPT = 8
_scenes = collections.OrderedDict()  # (content hash, scene index) -> Scene, oldest use first
_scenes_lock = threading.Lock()
_local = threading.local()


def render_threads(threads_by_host):
    """Render threads for a task on this worker: the client's share for this machine (cores over
    the task slots of every worker on it), else cores over this worker's own slots."""
    try:
        from distributed import get_worker
        worker = get_worker()
    except (ImportError, ValueError):
        return 0
    host = urlparse(worker.address).hostname
    if host in threads_by_host:
        return threads_by_host[host]
    return max(1, (os.cpu_count() or 1) // max(1, worker.nthreads))


def _load(scene_hash, builtin, payload, scene_index):
    key = (scene_hash, scene_index)
    with _scenes_lock:
        if key in _scenes:
            _scenes.move_to_end(key)
            return _scenes[key]
    if builtin is not None:
        scene = specula.builtin_scene(builtin)
    else:
        with tempfile.TemporaryDirectory(prefix="specula-scene-") as folder:
            for name, data in payload["files"].items():
                path = os.path.join(folder, name)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "wb") as f:
                    f.write(data)
            scene = specula.load_gltf(payload["main"], name=payload["name"], base_folder=folder,
                                      scene=scene_index)
    with _scenes_lock:
        _scenes[key] = scene
        while len(_scenes) > _SCENES_KEPT:
            _scenes.popitem(last=False)
    return scene


def _renderer(threads):
    renderers = getattr(_local, "renderers", None)
    if renderers is None:
        renderers = _local.renderers = {}
    if threads not in renderers:
        renderers[threads] = specula.Renderer(threads=threads)
    return renderers[threads]


def render_frame(client_version, scene_hash, builtin, payload, scene_index, options, threads,
                 threads_by_host):
    """(PNG bytes (8-bit sRGB RGB), this worker's lane path) of one frame. Raises specula.Error
    with the library's message, or RuntimeError when this worker's specula is not the client's
    version."""
    if specula.version() != client_version:
        raise RuntimeError(f"this worker runs specula {specula.version()}, the client "
                           f"{client_version}: install the same version on every worker")
    scene = _load(scene_hash, builtin, payload, scene_index)
    if threads is None:
        threads = render_threads(threads_by_host)
    image = _renderer(threads).render(scene, **options)
    return png.encode(image, alpha=False), specula.lane_path()
