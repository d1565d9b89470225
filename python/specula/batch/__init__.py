"""Batch rendering on a Dask cluster: `python3 -m specula.batch manifest.jsonl --out DIR`.

Each manifest line is one frame, rendered as one Dask task. The client ships each scene's bytes
once (by content hash), workers return PNG bytes, and the client writes every frame atomically
with its key (a hash of the scene bytes, the options, the specula version and the lane path) beside it, so a
rerun skips frames already complete. See manifest.py for the line format and run.py for the rest.
"""
from .manifest import Frame, ManifestError, read_manifest
from .run import BatchResult, run_batch

__all__ = ["BatchResult", "Frame", "ManifestError", "read_manifest", "run_batch"]
