"""Deterministic, atomic figure and JSON output."""

import hashlib

import matplotlib.pyplot as plt
import pytest

from rotorlib import output, plots


def _figure():
    with plots.style():
        fig, ax = plt.subplots()
        ax.plot([0, 1, 2], [1, 3, 2], label="a")
        ax.legend()
    return fig


def test_svg_does_not_depend_on_rounding_below_what_it_prints(tmp_path):
    """matplotlib hashes an axes' full-precision box into its clip-path id (and a marker's path into
    its id): two boxes 1e-14 apart -- another CPU's rounding -- printed alike gave other ids, so
    the committed SVGs changed on a fresh machine.  The ids are renamed in order of appearance, and
    every reference still names an id of the file."""
    import re

    data = []
    for run, shift in enumerate((0.0, 1e-14)):
        with plots.style():
            fig = plt.figure()
            ax = fig.add_axes((0.1 + shift, 0.1, 0.8, 0.8 - shift))
            ax.plot([0, 1, 2], [1, 3, 2], "o-")
        data.append(output.savefig(fig, tmp_path / f"run{run}" / "fig", formats=("svg",))[0].read_bytes())
        plt.close(fig)
    assert data[0] == data[1]
    ids = set(re.findall(rb'id="([^"]+)"', data[0]))
    refs = set(re.findall(rb'(?:url\(#|href="#)([^")]+)', data[0]))
    assert refs and refs <= ids, refs - ids
    assert b'id="p-1"' in data[0] and b'id="m-1"' in data[0]


def test_same_figure_same_bytes_and_no_dated_metadata(tmp_path):
    digests = []
    for run in range(2):
        paths = output.savefig(_figure(), tmp_path / f"run{run}" / "fig")
        digests.append([hashlib.sha256(p.read_bytes()).hexdigest() for p in paths])
        svg = paths[1].read_text()
        assert "<dc:date>" not in svg and "Matplotlib v" not in svg
        assert b"Software" not in paths[0].read_bytes()
    assert digests[0] == digests[1]
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["fig.png", "fig.png", "fig.svg", "fig.svg", "run0", "run1"]


def test_unknown_format_is_refused_and_leaves_nothing_behind(tmp_path):
    with pytest.raises(ValueError, match=r"format='bmp' is not allowed; choose from \('png', 'svg', 'pdf'\)"):
        output.savefig(_figure(), tmp_path / "fig", formats=("png", "bmp"))
    assert list(tmp_path.iterdir()) == []


def test_failed_write_keeps_the_old_file(tmp_path):
    target = tmp_path / "x.json"
    output.save_json({"a": 1}, target)
    with pytest.raises(ValueError):
        output.save_json({"a": float("nan")}, target)  # NaN is not JSON
    assert target.read_text() == '{\n "a": 1\n}\n'
    assert [p.name for p in tmp_path.iterdir()] == ["x.json"]


def test_relative_paths_resolve_against_the_repository(monkeypatch):
    root = output.repo_path()
    assert (root / "pyproject.toml").is_file()
    monkeypatch.chdir(root / "notebooks")
    assert output.repo_path("figures") == root / "figures"


# --------------------------------------------------------------------------- issue 9: items 1 and 7
def test_a_temporary_left_by_a_killed_writer_is_removed_by_the_next_write(tmp_path):
    """SIGKILL during `make figures` left 0-byte .fig_*.tmp files that git showed; the next write
    into the folder (and `make figures` before it starts) removes those of dead processes and keeps
    a running writer's."""
    import os
    import subprocess
    import sys

    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    dead_pid = int(dead.stdout)
    stale = tmp_path / f".fig.png.{dead_pid}.abc123.tmp"
    stale.write_bytes(b"")
    running = tmp_path / f".fig.svg.{os.getpid()}.def456.tmp"
    running.write_bytes(b"")
    output.save_json({"a": 1}, tmp_path / "x.json")
    assert not stale.exists() and running.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == [running.name, "x.json"]


def test_a_killed_write_leaves_a_temporary_that_the_next_run_removes(tmp_path):
    import signal
    import subprocess
    import sys

    code = (
        "import os, signal, sys\n"
        "from rotorlib import output\n"
        "output.save_text.__globals__['_atomic_write'](\n"
        "    __import__('pathlib').Path(sys.argv[1]), 'w', lambda fh: os.kill(os.getpid(), signal.SIGKILL))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code, str(tmp_path / "fig.png")])
    assert proc.returncode == -signal.SIGKILL
    left = list(tmp_path.glob(".*.tmp"))
    assert len(left) == 1  # what SIGKILL leaves
    assert output.remove_stale_temporaries(tmp_path) == left
    assert list(tmp_path.iterdir()) == []


def test_save_json_refuses_nan_and_inf_naming_where_and_writes_nothing(tmp_path):
    import numpy as np

    with pytest.raises(ValueError, match=r"\['signature'\]\['one_x'\]\[1\] is NaN or inf"):
        output.save_json({"signature": {"one_x": [1.0, float("nan")]}}, tmp_path / "x.json")
    with pytest.raises(ValueError, match=r"\['a'\] is NaN or inf"):
        output.save_json({"a": np.array([1.0, np.inf])}, tmp_path / "x.json")
    assert list(tmp_path.iterdir()) == []


def test_savefig_refuses_a_figure_whose_data_are_all_nan(tmp_path):
    import numpy as np

    with plots.style():
        fig, (a, b) = plt.subplots(1, 2)
        a.plot([0, 1, 2], [np.nan] * 3)
        b.imshow(np.full((3, 3), np.nan))
    with pytest.raises(ValueError, match="all NaN or inf; refusing to save"):
        output.savefig(fig, tmp_path / "fig")
    assert list(tmp_path.iterdir()) == []
    with plots.style():
        fig, a = plt.subplots()
        a.plot([0, 1, 2], [np.nan, 1.0, np.nan])  # partly finite: drawn
    assert len(output.savefig(fig, tmp_path / "fig")) == 2


def test_settings_are_recorded_in_the_files_metadata(tmp_path):
    paths = output.savefig(_figure(), tmp_path / "fig", settings={"overrides": {"d": 0.012}})
    assert b'{"overrides": {"d": 0.012}}' in paths[0].read_bytes()
    assert '{"overrides": {"d": 0.012}}' in paths[1].read_text()


@pytest.mark.parametrize("bad", ["", "  ", "figures/"])
def test_an_empty_file_name_is_refused_and_nothing_is_written(tmp_path, monkeypatch, bad):
    """savefig(fig, '') wrote <checkout>.png beside the checkout."""
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ValueError, match=r"stem=.* is not allowed; need a file name"):
        output.savefig(_figure(), bad)
    with pytest.raises(ValueError, match=r"path=.* is not allowed; need a file name"):
        output.save_json({"a": 1}, bad)
    assert list(tmp_path.iterdir()) == [] and list(tmp_path.parent.glob(f"{tmp_path.name}.*")) == []
