"""granclock from Python: the flux model and the event-driven MD of a compartmentalised granular gas.

The same library as the `granclock` program: configurations are validated by the same key table
(errors are granclock.ConfigError, a ValueError, with the CLI's messages naming the key, the value
and the range), an MD run given a directory writes the files `granclock md --out DIR` writes, and
results come back as numpy arrays and dicts. See docs/PYTHON.md.

    import granclock
    cfg = granclock.config(set={"gas.N0": 800, "drive.v_prime": 0.8, "run.t_end": 2000, "run.t_skip": 500})
    run = granclock.MdRun(cfg)
    run.run(on_sample=lambda s: print(s.t, s.Nl + s.Nh))   # return False to stop
    run.counts["Nl"]          # (samples, K) light counts
"""

import json
import os
import tomllib
from dataclasses import dataclass

import numpy as np

from . import _core
from ._core import ConfigError

__all__ = ["ConfigError", "Config", "config", "MdRun", "Sample", "run_md", "run_flux", "read_run"]


def _value_text(value):
    """A Python value as the text of a --set override."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)  # the shortest text that reads back to the same double
    return str(value)


class Config:
    """A validated configuration: every key of docs/CONFIG.md, defaults included."""

    def __init__(self, core):
        self._core = core

    def toml(self):
        """The resolved configuration as TOML text (what config.toml of a run holds)."""
        return self._core.toml()

    def dict(self):
        """The resolved configuration as a nested dict: cfg.dict()["gas"]["N0"]."""
        return tomllib.loads(self.toml())

    def __getitem__(self, key):
        """A key's value by its dotted name: cfg["drive.v_prime"]."""
        section, _, name = key.partition(".")
        try:
            return self.dict()[section][name]
        except KeyError:
            raise KeyError(f"no configuration key '{key}' (the keys: granclock config --keys)") from None

    def with_set(self, set):
        """A new configuration: this one with the overrides of `set` applied and validated."""
        return config(set=set, base=self)

    def __repr__(self):
        d = self.dict()
        return (f"granclock.Config(N0={d['gas']['N0']}, phi_h={d['gas']['phi_h']}, "
                f"v_prime={d['drive']['v_prime']}, t_end={d['run']['t_end']})")


def config(file=None, set=None, base=None, toml=None):
    """A configuration from a TOML file, or TOML text (`toml`; neither: the defaults of
    docs/MODEL.md), with overrides.

    `set` is a dict {"section.key": value} or a list of "section.key=value" strings, applied like
    the CLI's --set. Raises ConfigError naming the key, the value and the allowed range.
    """
    overrides = []
    if isinstance(set, dict):
        overrides = [f"{k}={_value_text(v)}" for k, v in set.items()]
    elif set is not None:
        overrides = [str(s) for s in set]
    if sum(x is not None for x in (file, base, toml)) > 1:
        raise ValueError("give one of file, toml and base")
    text = toml if base is None else base.toml()  # a base: every key of it, re-validated with the overrides
    return Config(_core.load_config(None if file is None else os.fspath(file), overrides, text))



def _as_config(cfg, set):
    if cfg is None:
        return config(set=set)
    if isinstance(cfg, (str, os.PathLike)):
        return config(file=cfg, set=set)
    return cfg.with_set(set) if set else cfg


@dataclass(frozen=True)
class Sample:
    """One sample of an MD run: index k, time t, and per compartment the light and heavy counts
    and the granular temperature (NaN in an empty compartment)."""

    k: int
    t: float
    Nl: np.ndarray
    Nh: np.ndarray
    T: np.ndarray


class MdRun:
    """An event-driven MD run (md::Run). With `out`, it writes the run directory of
    `granclock md --out OUT` (config.toml now; crossings.csv, snapshots and checkpoints as it goes;
    counts.csv, profiles.csv and summary.json when it finishes).

    run() releases the GIL while the engine runs. A callback on_sample(sample) sees every sample
    and may return False to stop the run; stop() asks the same from elsewhere; Ctrl-C stops it and
    raises KeyboardInterrupt. A stopped run stops at the engine's next re-basing (a fraction of a
    second) and run() continues it exactly as if it had not stopped.
    """

    def __init__(self, config=None, set=None, out=None):
        self.config = _as_config(config, set)
        self._run = _core.MdRun(self.config._core, None if out is None else os.fspath(out))

    def run(self, on_sample=None):
        """Runs to run.t_end ("finished") or until stopped ("stopped")."""
        callback = None
        if on_sample is not None:
            def callback(k, t, nl, nh, temp):
                return on_sample(Sample(k, t, np.array(nl), np.array(nh), np.array(temp)))
        return self._run.run(callback)

    def stop(self):
        """Asks a run in progress (from its callback or another thread) to stop."""
        self._run.stop()

    @property
    def time(self):
        return self._run.time

    @property
    def finished(self):
        return self._run.finished

    @property
    def counts(self):
        """{"t": (n,), "Nl", "Nh", "T": (n, K)}: the samples so far (counts.csv)."""
        return self._run.counts()

    @property
    def crossings(self):
        """Every window crossing so far (crossings.csv): arrays t, id, species (0 light, 1 heavy),
        from, to (1-based compartments), y, z."""
        return self._run.crossings()

    @property
    def profiles(self):
        """Time-averaged profiles (profiles.csv): compartment, species, z_lo, z_hi, n, T, count."""
        return self._run.profiles()

    @property
    def summary(self):
        """summary.json as a dict: the state (ASY, HOM, OSC, ...), switches, dwell times, run statistics."""
        return json.loads(self._run.summary_json())


def run_md(config=None, set=None, out=None, on_sample=None):
    """Runs the MD to its end and returns the MdRun (its counts, crossings, profiles, summary)."""
    run = MdRun(config, set=set, out=out)
    run.run(on_sample)
    return run


def run_flux(config=None, set=None, out=None):
    """Runs the flux model; returns {"counts": arrays, "summary": dict}. With `out`, writes the run
    directory of `granclock flux --out OUT` (without its figure)."""
    cfg = _as_config(config, set)
    counts, summary = _core.run_flux(cfg._core, None if out is None else os.fspath(out))
    return {"counts": counts, "summary": json.loads(summary)}


def _read_profiles(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.rstrip("\n").split(",") for line in f if line.strip()]
    cols = {name: [r[i] for r in rows] for i, name in enumerate(header)}
    out = {}
    for name, values in cols.items():
        if name == "species":
            out[name] = np.array([0 if v == "light" else 1 for v in values], dtype=np.int32)
        elif name == "compartment":
            out[name] = np.array([int(v) for v in values], dtype=np.int32)
        else:
            out[name] = np.array([float(v) for v in values])
    return out


_FILES = _core.file_names()  # {"config": "config.toml", "counts": "counts.csv", ...}


def read_run(directory):
    """Any run directory (MD or flux model, from the CLI, a sweep or Python) as a dict: config,
    counts, summary, and for an MD run crossings and profiles. A damaged file raises ConfigError
    (or RuntimeError for crossings.csv) naming the file and the line."""
    d = os.fspath(directory)
    if not os.path.isdir(d):
        raise ConfigError(f"read_run: no directory '{d}'")

    def path(key):
        return os.path.join(d, _FILES[key])

    result = {"config": config(file=path("config")), "counts": _core.read_counts(path("counts"))}
    result["summary"] = None
    if os.path.exists(path("summary")):
        with open(path("summary")) as f:
            result["summary"] = json.load(f)
    if os.path.exists(path("crossings")):
        result["crossings"] = _core.read_crossings(path("crossings"))
    if os.path.exists(path("profiles")):
        result["profiles"] = _read_profiles(path("profiles"))
    return result
