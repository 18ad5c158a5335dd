"""The Python module (src/python): bad input, an MD run equal to the CLI's bit for bit, a flux run,
streaming samples and stopping, Ctrl-C, the GIL released, and reading run directories."""

import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import granclock

EXE = os.environ["GRANCLOCK_EXE"]

# A short MD run that crosses the windows from the start (hot), with a snapshot and profiles.
MD_SET = {"gas.N0": 300, "drive.v_prime": 0.8, "run.t_end": 400.0, "run.t_skip": 100.0, "run.dt_sample": 10.0,
          "run.seed": 5, "md.rebase_interval": 16.0, "md.checkpoint_every": 2, "md.snapshot_every": 10}


def cli(*args):
    r = subprocess.run([EXE, *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r


def set_args(d):
    out = []
    for k, v in d.items():
        out += ["--set", f"{k}={granclock._value_text(v)}"]
    return out


def read(path):
    with open(path, "rb") as f:
        return f.read()


def test_bad_input_raises_the_cli_message():
    with pytest.raises(granclock.ConfigError) as e:
        granclock.config(set={"gas.N0": -3})
    assert "gas.N0" in str(e.value) and "allowed" in str(e.value) and "-3" in str(e.value)
    r = subprocess.run([EXE, "md", "--set", "gas.N0=-3", "--out", "/nonexistent/x"], capture_output=True, text=True)
    assert r.returncode == 2
    assert str(e.value) in r.stderr  # the same message as the CLI's
    with pytest.raises(granclock.ConfigError, match="no_such"):
        granclock.config(set={"gas.no_such": 1})
    with pytest.raises(granclock.ConfigError, match="cell.window_H"):
        granclock.MdRun(set={"cell.window_H": 1.0})  # a slot narrower than a sphere: the MD's own check
    with pytest.raises(granclock.ConfigError):
        granclock.read_run("/nonexistent/run")
    assert issubclass(granclock.ConfigError, ValueError)


def test_config_reads_back_and_takes_overrides():
    cfg = granclock.config(set={"drive.v_prime": 0.65, "flux.law": "measured"})
    assert cfg["drive.v_prime"] == 0.65
    assert cfg["flux.law"] == "measured"
    cfg2 = cfg.with_set({"gas.phi_h": 0.3})
    assert cfg2["gas.phi_h"] == 0.3 and cfg2["drive.v_prime"] == 0.65 and cfg["gas.phi_h"] == 0.2
    with pytest.raises(KeyError, match="gas.nope"):
        cfg["gas.nope"]
    text = granclock.config(toml="[drive]\nv_prime = 0.55\n", set={"gas.N0": 500})
    assert text["drive.v_prime"] == 0.55 and text["gas.N0"] == 500
    with pytest.raises(granclock.ConfigError, match="v_prime"):
        granclock.config(toml="[drive]\nv_prime = -1\n")


def test_md_run_equals_the_cli_bit_for_bit(tmp_path):
    cli("md", *set_args(MD_SET), "--out", str(tmp_path / "cli"), "--no-plot")
    run = granclock.MdRun(set=MD_SET, out=tmp_path / "py")
    samples = []
    assert run.run(on_sample=lambda s: samples.append(s)) == "finished"
    assert run.finished
    for name in ("config.toml", "counts.csv", "crossings.csv", "profiles.csv", "snapshots/snapshot_0.xyz",
                 "snapshots/snapshot_40.xyz"):
        assert read(tmp_path / "cli" / name) == read(tmp_path / "py" / name), name
    ref = granclock.read_run(tmp_path / "cli")
    for key in ("t", "Nl", "Nh", "T"):
        assert np.array_equal(run.counts[key], ref["counts"][key], equal_nan=True), key
    assert len(run.crossings["t"]) > 10
    for key, col in run.crossings.items():
        assert np.array_equal(col, ref["crossings"][key]), key
    for key, col in run.profiles.items():
        assert np.array_equal(col, ref["profiles"][key], equal_nan=True), key
    assert run.summary["state"] == ref["summary"]["state"]
    assert run.summary["run"]["pair_collisions"] == ref["summary"]["run"]["pair_collisions"]
    # The streamed samples are the run's samples.
    assert [s.k for s in samples] == list(range(41))
    assert np.array_equal(np.array([s.Nl for s in samples]), run.counts["Nl"])
    assert all(s.Nl.sum() + s.Nh.sum() == 300 for s in samples)


def test_flux_run_equals_the_cli(tmp_path):
    flux_set = {"run.t_end": 3000.0, "run.t_skip": 500.0, "drive.v_prime": 0.85}
    cli("flux", *set_args(flux_set), "--out", str(tmp_path / "cli"), "--no-plot")
    res = granclock.run_flux(set=flux_set)
    ref = granclock.read_run(tmp_path / "cli")
    for key in ("t", "Nl", "Nh", "T"):
        assert np.array_equal(res["counts"][key], ref["counts"][key], equal_nan=True), key
    assert res["summary"]["state"] == ref["summary"]["state"]
    assert res["counts"]["Nl"].shape == (61, 3)


def test_a_run_stopped_from_its_callback_continues_as_the_uninterrupted_run():
    whole = granclock.run_md(set=MD_SET)
    parts = granclock.MdRun(set=MD_SET)
    assert parts.run(on_sample=lambda s: s.k < 5) == "stopped"
    assert not parts.finished
    t_stop = parts.time
    assert 40.0 <= t_stop < 400.0  # at the re-basing after sample 5
    assert parts.run() == "finished"
    for key in ("t", "Nl", "Nh", "T"):
        assert np.array_equal(parts.counts[key], whole.counts[key], equal_nan=True), key
    for key in whole.crossings:
        assert np.array_equal(parts.crossings[key], whole.crossings[key]), key


def test_ctrl_c_stops_a_run_promptly_and_cleanly(tmp_path):
    script = tmp_path / "long.py"
    script.write_text(
        "import sys, granclock\n"
        "run = granclock.MdRun(set={'gas.N0': 1600, 'run.t_end': 1e6, 'run.t_skip': 0.0})\n"
        "def tell(s):\n"
        "    if s.k == 1: print('running', flush=True)\n"
        "try:\n"
        "    run.run(on_sample=tell)\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted', run.time, run.finished, len(run.counts['t']), flush=True)\n"
        "    sys.exit(0)\n"
        "sys.exit(1)\n")
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "running"
    time.sleep(0.5)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    waited = time.monotonic() - sent
    assert p.returncode == 0, err
    words = out.split()
    assert words[0] == "interrupted" and words[2] == "False", out
    assert float(words[1]) < 1e6
    assert waited < 2.0, f"the stop took {waited:.2f} s"


def test_the_engine_runs_without_the_gil():
    ticks = 0
    done = threading.Event()

    def md():
        granclock.run_md(set={"gas.N0": 1600, "run.t_end": 300.0, "run.t_skip": 0.0})
        done.set()

    worker = threading.Thread(target=md)
    start = time.monotonic()
    worker.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.005)
    worker.join()
    elapsed = time.monotonic() - start
    assert elapsed > 0.3, "the run should take long enough to see the main thread run"
    # Holding the GIL the whole run would leave the main thread a tick or two.
    assert ticks > 0.2 * elapsed / 0.005, (ticks, elapsed)


def test_read_run_reports_a_damaged_file(tmp_path):
    cli("md", *set_args(MD_SET), "--out", str(tmp_path / "run"), "--no-plot")
    counts = tmp_path / "run" / "counts.csv"
    text = counts.read_text().splitlines()
    counts.write_text("\n".join(text[:3] + ["1,2,3"] + text[4:]) + "\n")
    with pytest.raises(granclock.ConfigError, match="counts.csv:4"):
        granclock.read_run(tmp_path / "run")
