"""hzdhlip: HZD gaits, H-LIP stepping and the closed loop in MuJoCo (docs/python.md).

The compiled module _hzdhlip holds the bindings; this file adds simulate(), which reads the
closed loop's CSV log into numpy arrays.
"""
import csv
import os
import tempfile

import numpy

from ._hzdhlip import *  # noqa: F401,F403
from ._hzdhlip import __version__, _simulate  # noqa: F401


def simulate(setup, scenario_file, log=True):
    """Runs one scenario (a YAML file) with a SimSetup.

    Returns (metrics, log): metrics as `hzdhlip sim --json` names them, and the per-tick
    log as a dict of numpy arrays keyed by the CSV's column names (None when log=False).
    """
    if not log:
        return _simulate(setup, os.fspath(scenario_file)), None
    with tempfile.TemporaryDirectory(prefix="hzdhlip-") as tmp:
        path = os.path.join(tmp, "log.csv")
        metrics = _simulate(setup, os.fspath(scenario_file), path)
        return metrics, _read_log(path)


def _read_log(path):
    """The CSV log as {column: numpy array}: float columns, text ones (stance) as str."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    columns = {}
    for i, name in enumerate(rows[0]):
        values = [r[i] for r in rows[1:]]
        try:
            columns[name] = numpy.array(values, dtype=float)
        except ValueError:
            columns[name] = numpy.array(values)
    return columns
