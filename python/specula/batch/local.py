"""A LocalCluster on this machine for specula frames: N single-threaded worker processes.

Two settings differ from Dask's defaults, both for the throughput of many small independent
tasks. The scheduler hands every frame out at once (worker-saturation inf) instead of holding
tasks back until a worker asks, saving a round trip per task. And the worker processes do not get
MALLOC_TRIM_THRESHOLD_, which the nanny sets by default: with it, glibc maps and unmaps every large
allocation (each frame's image and PNG buffers), so each frame pays fresh page faults and renders
and encodes at about half speed. Workers of an existing cluster want the same (see README).
"""
import logging


def start_local_cluster(workers):
    """(cluster, client) of `workers` single-threaded worker processes on this machine."""
    import dask
    from distributed import Client, LocalCluster

    environ = dict(dask.config.get("distributed.nanny.pre-spawn-environ", {}))
    environ.pop("MALLOC_TRIM_THRESHOLD_", None)
    dask.config.set({"distributed.scheduler.worker-saturation": float("inf"),
                     "distributed.nanny.pre-spawn-environ": environ})
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=logging.ERROR)
    return cluster, Client(cluster)
