"""enskog.run: short hard- and soft-sphere runs (N = 108, a fraction of a second each)
whose summary and time series agree with each other and with the physics (T held by
rescaling, y of hard spheres against Hansen-Goos); the output directory; the GIL released
while a run goes on; Ctrl-C and resume; errors."""
import _thread
import json
import tempfile
import threading
import time

import numpy as np
import pytest

import enskog
from enskog import theory

HARD = {
    "system": {"model": "hard", "n_particles": 108, "phi": 0.3, "init": "fcc"},
    "drive": {"kind": "rescale", "temperature": 1.0},
    "run": {"equilibration_time": 5.0, "time": 150.0, "sample_interval": 0.25, "seed": 3},
    "measure": {"snapshot_final": False},
}
SOFT = {
    "system": {"n_particles": 108, "phi": 0.2, "init": "fcc"},
    "drive": {"kind": "rescale", "temperature": 1.0},
    "run": {"dt": 1e-4, "equilibration_steps": 5000, "steps": 20000, "sample_every": 50, "seed": 2},
    "measure": {"snapshot_final": False},
}
SOFT_MAX_OVERLAP = 0.05  # the default run.max_overlap, above which a run stops
HARD_COLUMNS = ["t", "T", "T_mean", "y", "collisions"]
SOFT_COLUMNS = ["t", "T", "y", "y_contact", "y_cohesive", "contacts", "max_overlap_over_d"]


@pytest.fixture(scope="module")
def hard_result(tmp_path_factory):
    return enskog.run(HARD, out_dir=tmp_path_factory.mktemp("hard") / "run")


def measured(result, equilibration):
    """The time series rows that the summary averages: those after equilibration."""
    return result.timeseries["t"] > equilibration * (1 + 1e-9)


def test_hard_summary_and_timeseries_agree(hard_result):
    r = hard_result
    ts = r.timeseries
    assert list(ts) == HARD_COLUMNS
    assert all(isinstance(v, np.ndarray) and v.dtype == np.float64 for v in ts.values())
    # one row per sample from t = 0, equilibration included
    interval = HARD["run"]["sample_interval"]
    total = HARD["run"]["equilibration_time"] + HARD["run"]["time"]
    assert len(ts["t"]) == round(total / interval) + 1
    np.testing.assert_allclose(np.diff(ts["t"]), interval, atol=1e-6)
    y = r.summary["y"]
    assert set(y) == {"mean", "stderr", "block_length_samples", "blocks", "samples"}
    rows = measured(r, HARD["run"]["equilibration_time"])
    assert y["samples"] == rows.sum() == round(HARD["run"]["time"] / interval)
    # the summary's mean is that of the measured rows (written with 9 digits)
    assert y["mean"] == pytest.approx(ts["y"][rows].mean(), rel=1e-8)
    assert r.summary["T"]["mean"] == pytest.approx(ts["T_mean"][rows].mean(), rel=1e-8)
    assert 0 < y["stderr"] < 0.1 * y["mean"]


def test_hard_physics(hard_result):
    r = hard_result
    # rescaled to the target every drive.interval
    assert r.summary["T"]["mean"] == pytest.approx(HARD["drive"]["temperature"], rel=1e-3)
    # y against the accurate hard-sphere equation of state: 5 standard errors, and 1 % for
    # the finite N = 108
    y = r.summary["y"]
    expected = theory.y_hansen_goos(HARD["system"]["phi"])
    assert abs(y["mean"] - expected) < 5 * y["stderr"] + 0.01 * expected
    rows = measured(r, HARD["run"]["equilibration_time"])
    assert (r.timeseries["collisions"][rows] > 0).all()
    assert r.summary["model"] == "hard"
    assert r.summary["parameters"]["system"]["n_particles"] == 108


def test_the_output_directory(hard_result):
    r = hard_result
    for name in ("config.toml", "timeseries.csv", "summary.json", "rdf.csv"):
        assert (r.out_dir / name).is_file()
    assert r.config == enskog.Config.from_dict(HARD)
    with open(r.out_dir / "summary.json") as f:
        assert json.load(f)["y"] == r.summary["y"]
    again = enskog.Result.load(r.out_dir)
    assert again.summary == r.summary
    assert again.timeseries.keys() == r.timeseries.keys()
    rdf = r.read_csv("rdf.csv")
    assert len(rdf) >= 2 and all(len(v) == len(next(iter(rdf.values()))) for v in rdf.values())
    np.testing.assert_array_equal(enskog.read_csv(r.out_dir / "timeseries.csv")["y"], r.timeseries["y"])
    assert "y=" in repr(r)


def test_soft_run_from_a_config(tmp_path):
    cfg = enskog.Config.from_dict(SOFT)
    r = enskog.run(cfg, tmp_path / "soft")
    ts = r.timeseries
    assert list(ts) == SOFT_COLUMNS
    steps = SOFT["run"]
    assert len(ts["t"]) == (steps["equilibration_steps"] + steps["steps"]) // steps["sample_every"] + 1
    np.testing.assert_allclose(np.diff(ts["t"]), steps["dt"] * steps["sample_every"], atol=1e-6)
    # y is its contact and cohesive parts (no cohesion here: the latter is 0)
    np.testing.assert_allclose(ts["y"], ts["y_contact"] + ts["y_cohesive"], rtol=1e-8, atol=1e-9)
    assert (ts["y_cohesive"] == 0).all()
    rows = ts["t"] > steps["equilibration_steps"] * steps["dt"] * (1 + 1e-9)
    assert r.summary["y"]["samples"] == rows.sum() == steps["steps"] // steps["sample_every"]
    assert r.summary["y"]["mean"] == pytest.approx(ts["y"][rows].mean(), rel=1e-8)
    assert r.summary["contacts"]["mean"] == pytest.approx(ts["contacts"][rows].mean(), rel=1e-8)
    np.testing.assert_allclose(ts["T"][rows], SOFT["drive"]["temperature"], rtol=1e-2)
    # a sample without contacts has no contact virial (N = 108 at phi = 0.2 has few)
    np.testing.assert_array_equal(ts["y"][ts["contacts"] == 0], 0.0)
    assert (ts["y"][ts["contacts"] > 0] > 0).all() and r.summary["y"]["mean"] > 0
    assert (ts["max_overlap_over_d"] < SOFT_MAX_OVERLAP).all()


def test_same_seed_same_run_and_a_temporary_default_directory(tmp_path, monkeypatch):
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))  # where mkdtemp puts them
    short = {**HARD, "run": {**HARD["run"], "time": 20.0}}
    a = enskog.run(short)
    b = enskog.run(enskog.Config.from_dict(short))
    assert a.out_dir != b.out_dir and a.out_dir.parent == b.out_dir.parent == tmp_path
    assert a.out_dir.name.startswith("enskog-run-")
    assert (a.out_dir / "timeseries.csv").read_bytes() == (b.out_dir / "timeseries.csv").read_bytes()
    c = enskog.run(short, overrides=["run.seed=4"])
    assert not np.array_equal(a.timeseries["y"], c.timeseries["y"])


def test_a_non_empty_directory_needs_force(tmp_path):
    short = {**HARD, "run": {**HARD["run"], "time": 5.0}}
    enskog.run(short, tmp_path)
    with pytest.raises(enskog.Error, match="not empty"):
        enskog.run(short, tmp_path)
    assert enskog.run(short, tmp_path, force=True).summary["y"]["samples"] == 20


def test_bad_input_to_run(tmp_path, monkeypatch):
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))  # must stay absent
    with pytest.raises(enskog.Error, match="contact.restitution"):
        enskog.run({"contact": {"restitution": 0.0}}, tmp_path / "a")
    assert not (tmp_path / "a").exists()  # refused before anything is written
    with pytest.raises(enskog.Error, match="unknown key 'run.stepz'"):
        enskog.run(SOFT, tmp_path / "b", overrides=["run.stepz=5"])
    with pytest.raises(enskog.Error, match="needs a config"):
        enskog.run()
    with pytest.raises(enskog.Error, match="resume"):
        enskog.run(SOFT, resume=True)
    with pytest.raises(TypeError):
        enskog.run(42)
    with pytest.raises(enskog.Error, match="summary.json"):
        enskog.Result.load(tmp_path)
    with pytest.raises(enskog.Error, match="system.phi"):
        enskog.run({"system": {"phi": 0.8}})
    assert not (tmp_path / "tmp").exists()  # no temporary directory made for a bad config


# About a second on one core (550000 collisions per second); lengthened below until a
# run is long enough to interrupt on this machine, whatever its speed.
LONG = {**HARD, "system": {**HARD["system"], "n_particles": 500},
        "run": {**HARD["run"], "time": 1000.0, "sample_interval": 1.0}}


def _long_enough(out, seconds):
    """LONG with its run.time doubled until one run takes `seconds` here: the config,
    that run's output folder, its result and its duration."""
    config = LONG
    for attempt in range(10):
        start = time.monotonic()
        folder = out / f"sizing_{attempt}"
        result = enskog.run(config, folder)
        took = time.monotonic() - start
        if took >= seconds:
            return config, folder, result, took
        config = {**config, "run": {**config["run"], "time": 2 * config["run"]["time"]}}
    pytest.fail(f"a run of {config['run']['time']} time units still took under {seconds} s")


def test_the_gil_is_released_while_running(tmp_path):
    config, _, _, _ = _long_enough(tmp_path, 0.3)
    done = threading.Event()
    gaps = []

    def work():
        enskog.run(config, tmp_path / "gil")
        done.set()

    worker = threading.Thread(target=work)
    start = last = time.monotonic()
    worker.start()
    while not done.is_set():  # this thread runs only while the other has released the GIL
        now = time.monotonic()
        gaps.append(now - last)
        last = now
        time.sleep(0.001)
    worker.join()
    duration = time.monotonic() - start
    assert max(gaps) < 0.5 * duration


def test_ctrl_c_stops_with_a_checkpoint_and_resume_finishes(tmp_path):
    config, full_dir, full, took = _long_enough(tmp_path, 0.5)
    timer = threading.Timer(0.3 * took, _thread.interrupt_main)  # as SIGINT would
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        enskog.run(config, tmp_path / "cut")
    timer.join()
    # stopped part way, at a sample, with a checkpoint
    rows = (tmp_path / "cut" / "timeseries.csv").read_text().count("\n")
    assert 1 < rows < 0.8 * len(full.timeseries["t"])
    assert (tmp_path / "cut" / "checkpoint.bin").is_file()
    assert not (tmp_path / "cut" / "summary.json").exists()
    resumed = enskog.run(out_dir=tmp_path / "cut", resume=True)  # the next run is not interrupted
    assert (tmp_path / "cut" / "timeseries.csv").read_bytes() == (full_dir / "timeseries.csv").read_bytes()
    assert resumed.summary["y"] == full.summary["y"]
