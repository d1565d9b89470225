"""python3 -m specula.batch on a loopback LocalCluster of 2 workers: 40 frames, one worker killed
while it renders, every frame still written and byte-identical to a local render, broken lines
failing alone, a rerun skipping what is complete (and redoing what workers on the other lane
path rendered), and a worker of another version refusing."""
import faulthandler
import json
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time

import pytest

import specula
from specula import png
from specula.batch import run_batch, worker
from specula.batch.local import start_local_cluster


SLOW = "slow.png"  # the frame during which a worker is killed: about a second on one thread


def manifest_lines(models):
    lines = []
    for i in range(39):
        frame = {"scene": ["sphere:2000", "default", "sphere:5000:2"][i % 3],
                 "width": 64 + 8 * (i % 5), "height": 48, "threads": 1}
        if i % 4 == 1:
            frame.update(model="phong", n=16.0 * (i + 1), cosn="exact")
        if i % 7 == 3:
            frame.update(ssaa=2)
        lines.append(frame)
    if models is not None:  # a file with an external buffer and texture, shipped to the workers
        lines[10] = {"scene": str(models / "Duck" / "glTF" / "Duck.gltf"), "width": 96,
                     "height": 72, "threads": 1}
    lines.insert(4, {"scene": "sphere:300000", "width": 1280, "height": 720, "ssaa": 4,
                     "threads": 1, "out": SLOW})
    text = [json.dumps(line) for line in lines]
    text.insert(20, '{"scene": "sphere:2000", "width": ')           # not JSON
    text.insert(30, json.dumps({"scene": "broken.gltf", "out": "broken.png"}))
    return text


def local_png(frame):
    scene = (specula.builtin_scene(frame["scene"]) if not frame["scene"].endswith(".gltf")
             else specula.load_gltf(frame["scene"]))
    options = {k: v for k, v in frame.items() if k not in ("scene", "out", "threads")}
    return png.encode(specula.render(scene, threads=1, **options), alpha=False)


def kill_the_worker_rendering(client, key_part, killed, stop):
    """Kills (SIGKILL) the worker process while it executes the task whose key has key_part."""
    def executing(dask_worker):
        return [str(getattr(ts, "key", ts)) for ts in dask_worker.state.executing]
    while not stop.is_set():
        for address, keys in client.run(executing).items():
            if any(key_part in k for k in keys):
                time.sleep(0.2)
                os.kill(client.run(os.getpid, workers=[address])[address], signal.SIGKILL)
                killed.append(address)
                return
        time.sleep(0.02)


@pytest.fixture
def models_or_none():
    path = os.environ.get("SPECULA_MODELS_DIR")
    return pathlib.Path(path) if path and (pathlib.Path(path) / "Duck").is_dir() else None


def test_batch_survives_a_killed_worker_and_resumes(tmp_path, models_or_none):
    faulthandler.dump_traceback_later(150, exit=True)  # a hung cluster fails the test
    try:
        lines = manifest_lines(models_or_none)
        (tmp_path / "broken.gltf").write_bytes(b"{not a gltf file")
        manifest = tmp_path / "frames.jsonl"
        manifest.write_text("\n".join(lines) + "\n")
        out = tmp_path / "out"
        cluster, client = start_local_cluster(2)
        try:
            killed, stop = [], threading.Event()
            killer = threading.Thread(target=kill_the_worker_rendering,
                                      args=(client, SLOW, killed, stop))
            killer.start()
            result = run_batch(str(manifest), str(out), client, progress=None)
            stop.set()
            killer.join()
            assert killed, "no worker was killed while it rendered the slow frame"

            frames = [json.loads(t) for t in lines if t.startswith("{") and "broken" not in t
                      and t.endswith("}")]
            assert len(frames) == 40
            assert [(line, message.split(":")[0]) for line, _, message in result.failed] == [
                (21, "not JSON"), (31, "broken.gltf")]
            assert len(result.rendered) == 40 and not result.skipped
            for number, frame in enumerate(frames):
                name = frame.get("out")
                if name is None:
                    line = lines.index(json.dumps(frame)) + 1
                    name = f"frame_{line:05d}.png"
                assert (out / name).read_bytes() == local_png(frame), name
                assert (out / (name + ".key")).is_file()

            (out / SLOW).unlink()  # the rerun renders only the missing frame
            again = run_batch(str(manifest), str(out), client, progress=None)
            assert again.rendered == [SLOW] and len(again.skipped) == 39
            assert [line for line, _, _ in again.failed] == [21, 31]
        finally:
            client.close()
            cluster.close()
    finally:
        faulthandler.cancel_dump_traceback_later()


def test_worker_of_another_version_fails_the_frame_clearly():
    with pytest.raises(RuntimeError, match=f"this worker runs specula {specula.version()}, "
                                           "the client 0.0.0: install the same version"):
        worker.render_frame("0.0.0", "h", "sphere:200", None, -1, {"width": 8, "height": 8},
                            1, {})


def test_command_line_reports_failures_and_exit_status(tmp_path):
    manifest = tmp_path / "m.jsonl"
    manifest.write_text('{"scene": "sphere:200", "width": 16, "height": 8}\n{"scene": 3}\n')
    run = subprocess.run([sys.executable, "-m", "specula.batch", str(manifest), "--out",
                          str(tmp_path / "out"), "--workers", "1"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 1, run.stderr
    assert "1 rendered, 0 already complete, 1 failed" in run.stderr
    assert "line 2: 'scene' must name a glTF file or a built-in scene" in run.stderr
    assert png.decode((tmp_path / "out" / "frame_00001.png").read_bytes()).shape == (8, 16, 3)
    usage = subprocess.run([sys.executable, "-m", "specula.batch", str(tmp_path / "none.jsonl"),
                            "--out", str(tmp_path)], capture_output=True, text=True, timeout=60)
    assert usage.returncode == 2 and "none.jsonl: no such file" in usage.stderr


def test_lane_path_names_the_lanes_this_process_renders_with():
    assert specula.lane_path() in ("avx2", "portable")
    forced = os.environ.get("SPECULA_LANES")
    if forced:
        assert specula.lane_path() == forced


def test_worker_returns_its_lane_path_and_the_key_depends_on_it():
    data, lanes = worker.render_frame(specula.version(), "h", "sphere:200", None, -1,
                                      {"width": 8, "height": 8}, 1, {})
    assert data.startswith(b"\x89PNG") and lanes == specula.lane_path()
    from specula.batch import manifest as manifest_file
    frame = manifest_file.parse_line('{"scene": "sphere:200", "width": 8, "height": 8}', 1, ".")
    keys = {manifest_file.frame_key("h", frame, specula.version(), p) for p in ("avx2", "portable")}
    assert len(keys) == 2


def test_frames_from_workers_on_the_other_lane_path_are_rendered_again_on_resume(tmp_path):
    if specula.lane_path() != "avx2":
        pytest.skip("needs a client on the AVX2 lanes to run workers on the portable ones")
    manifest = tmp_path / "m.jsonl"
    manifest.write_text("".join(json.dumps({"scene": "sphere:500", "width": 24, "height": 16,
                                            "out": f"f{i}.png", "threads": 1}) + "\n"
                                for i in range(3)))
    out = tmp_path / "out"
    os.environ["SPECULA_LANES"] = "portable"  # inherited by the worker processes only
    try:
        cluster, client = start_local_cluster(1)
    finally:
        del os.environ["SPECULA_LANES"]
    try:
        first = run_batch(str(manifest), str(out), client, progress=None)
        assert sorted(first.rendered) == ["f0.png", "f1.png", "f2.png"] and not first.failed
        portable = {name: (out / name).read_bytes() for name in first.rendered}
    finally:
        client.close()
        cluster.close()
    cluster, client = start_local_cluster(1)
    try:
        again = run_batch(str(manifest), str(out), client, progress=None)
        assert sorted(again.rendered) == ["f0.png", "f1.png", "f2.png"] and not again.skipped
        for name, data in portable.items():  # the two paths give the same bytes
            assert (out / name).read_bytes() == data, name
        third = run_batch(str(manifest), str(out), client, progress=None)
        assert not third.rendered and len(third.skipped) == 3
    finally:
        client.close()
        cluster.close()
