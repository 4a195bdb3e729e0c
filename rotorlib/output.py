"""Files the project writes: deterministic figures, JSON and text, written atomically.

Deterministic figure output: the same figure gives the same PNG and SVG bytes on every run.

Matplotlib writes the date and its version into SVG and PNG metadata and salts SVG ids at random;
:func:`savefig` removes the metadata, fixes ``svg.hashsalt`` and writes each file atomically
(a temporary file in the same folder, then ``os.replace``), so an interrupted run leaves either the
old file or the new one, never half of one.  A temporary file carries the id of the process writing
it (``.<name>.<pid>.<random>.tmp``); one left by a process that was killed (SIGKILL cannot be
caught) is removed by the next write into that folder (:func:`remove_stale_temporaries`), and by
``make figures`` before it starts.

Nothing that holds NaN or inf is written: :func:`save_json` names the key holding one, and
:func:`savefig` refuses a figure whose plotted data are all NaN (an unstable or failed run drawn as
empty axes).
"""

from __future__ import annotations

import io
import json
import math
import os
import re
import tempfile
from collections.abc import Iterable
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt

__all__ = [
    "SVG_HASHSALT",
    "close",
    "repo_path",
    "savefig",
    "save_json",
    "save_text",
    "remove_stale_temporaries",
    "check_figure_data",
]

#: SVG ids are salted with this fixed string, so the same figure gives the same SVG bytes.
SVG_HASHSALT = "rotorlib"

_METADATA = {
    "png": {"Software": None},
    "svg": {"Date": None, "Creator": None, "Format": None, "Type": None},
    "pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None},
}


def _check_target(name: str, path: str | os.PathLike[str]) -> None:
    """ValueError for an empty path ('' would resolve to the checkout itself, and a file named after it
    beside it) or one that ends in a separator."""
    text = os.fspath(path)
    if not str(text).strip() or str(text).endswith(("/", os.sep)):
        raise ValueError(f"{name}={text!r} is not allowed; need a file name (a folder and a name, e.g. 'figures/fig')")


def repo_path(path: str | os.PathLike[str] = ".") -> Path:
    """``path`` resolved against the repository root when it is relative.

    The root is the nearest folder, from the current directory upwards, holding this project's
    ``pyproject.toml``; notebooks run from ``notebooks/`` and papermill runs from anywhere in the
    checkout, and both write to the same ``figures/``.  Outside a checkout the current directory is
    used.
    """
    path = Path(path)
    if path.is_absolute():
        return path
    here = Path.cwd().resolve()
    for folder in (here, *here.parents):
        candidate = folder / "pyproject.toml"
        if candidate.is_file() and 'name = "rotorlib"' in candidate.read_text(encoding="utf-8"):
            return folder / path
    return here / path


def _plotted_arrays(fig: matplotlib.figure.Figure):
    """The data arrays of every line, collection and image of ``fig`` (text and patches aside)."""
    import numpy as np

    for ax in fig.axes:
        for line in ax.get_lines():
            yield np.asarray(line.get_ydata(), dtype=float)
        for coll in ax.collections:
            offsets = np.asarray(coll.get_offsets(), dtype=float)
            if offsets.size:
                yield offsets
            paths = [np.asarray(p.vertices, dtype=float) for p in coll.get_paths()]
            if paths:
                yield np.concatenate([p.ravel() for p in paths]) if len(paths) > 1 else paths[0].ravel()
        for image in ax.get_images():
            yield np.ma.filled(np.ma.asarray(image.get_array(), dtype=float), np.nan)


def check_figure_data(fig: matplotlib.figure.Figure) -> None:
    """ValueError when ``fig`` draws data and every plotted value is NaN or inf (nothing to see)."""
    import numpy as np

    arrays = [a for a in _plotted_arrays(fig) if a.size]
    if arrays and not any(np.isfinite(a).any() for a in arrays):
        raise ValueError("the figure's plotted data are all NaN or inf; refusing to save an empty result")


def savefig(
    fig: matplotlib.figure.Figure,
    stem: str | os.PathLike[str],
    formats: Iterable[str] = ("png", "svg"),
    settings: dict | None = None,
) -> list[Path]:
    """Save ``fig`` as ``stem.<fmt>`` for each format, byte-for-byte reproducibly and atomically.

    ``stem`` is resolved with :func:`repo_path`; missing folders are created.  ``settings`` (a
    JSON-serialisable mapping, e.g. :attr:`rotorlib.tools.nbparams.Variant.settings`) is written
    into the files' metadata (PNG text chunk and SVG ``Title``/``Description``), so that a figure
    copied out of its folder still says how it was made.  A figure whose plotted data are all
    NaN/inf is refused (ValueError) before anything is written.  Returns the paths written.
    """
    _check_target("stem", stem)
    stem = repo_path(stem)
    formats = tuple(formats)
    for fmt in formats:  # all checked before anything is written
        if fmt not in _METADATA:
            raise ValueError(f"format={fmt!r} is not allowed; choose from {tuple(_METADATA)}")
    check_figure_data(fig)
    metadata = {fmt: dict(meta) for fmt, meta in _METADATA.items()}
    if settings is not None:
        text = json.dumps(settings, sort_keys=True, allow_nan=False, ensure_ascii=True)
        metadata["png"].update({"Title": stem.name, "Description": text})
        metadata["svg"].update({"Title": stem.name, "Description": text})
        metadata["pdf"].update({"Title": stem.name, "Subject": text})
    stem.parent.mkdir(parents=True, exist_ok=True)
    written = []
    with matplotlib.rc_context({"svg.hashsalt": SVG_HASHSALT}):
        for fmt in formats:
            target = stem.with_name(f"{stem.name}.{fmt}")
            if fmt == "svg":
                buf = io.BytesIO()
                fig.savefig(buf, format="svg", metadata=metadata["svg"])
                data = canonical_svg_ids(buf.getvalue())
                _atomic_write(target, "wb", lambda fh, data=data: fh.write(data))
            else:
                _atomic_write(target, "wb", lambda fh, fmt=fmt: fig.savefig(fh, format=fmt, metadata=metadata[fmt]))
            written.append(target)
    return written


# matplotlib names clip paths, markers, hatches and images by a hash of their full-precision
# coordinates: a 1e-13 difference in an axes' box (another CPU's rounding) renames them
_SVG_HASH_ID = re.compile(rb'(id="|url\(#|href="#)((?:p|m|h|image)[0-9a-f]{10})(?=[")])')


def canonical_svg_ids(svg: bytes) -> bytes:
    """The SVG with matplotlib's hashed ids (``p``/``m``/``h``/``image`` + 10 hex digits, in ``id``,
    ``url(#...)`` and ``href``) renamed in order of first appearance (``p`` -> ``p-1``, ...): the
    file then depends on what is drawn, not on rounding below the coordinates it prints."""
    names: dict[bytes, bytes] = {}
    counts: dict[bytes, int] = {}

    def rename(match: re.Match) -> bytes:
        old = match.group(2)
        if old not in names:
            prefix = old[:-10]
            counts[prefix] = counts.get(prefix, 0) + 1
            names[old] = prefix + b"-" + str(counts[prefix]).encode()
        return match.group(1) + names[old]

    return _SVG_HASH_ID.sub(rename, svg)


_TEMPORARY = re.compile(r"^\..+\.(\d+)\.[^.]+\.tmp$")


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return True
    return True


def remove_stale_temporaries(folder: str | os.PathLike[str]) -> list[Path]:
    """Remove the temporary files of :func:`savefig`/:func:`save_text` left in ``folder`` by a
    process that no longer runs (killed mid-write); those of running writers are kept.  Returns
    the paths removed (none when the folder does not exist)."""
    folder = Path(folder)
    removed = []
    if not folder.is_dir():
        return removed
    import time

    for path in folder.glob(".*.tmp"):
        match = _TEMPORARY.match(path.name)
        if match:
            stale = not _alive(int(match.group(1)))
        else:  # written before temporaries carried a pid: stale when untouched for 10 minutes
            try:
                stale = time.time() - path.stat().st_mtime > 600
            except FileNotFoundError:
                continue
        if stale:
            path.unlink(missing_ok=True)
            removed.append(path)
    return removed


def _atomic_write(target: Path, mode: str, write) -> None:
    """``write(file)`` into a temporary file beside ``target``, then ``os.replace`` it: an
    interrupted or failed write leaves the old file (or none), never half of one; temporaries of
    killed writers in that folder are removed first."""
    remove_stale_temporaries(target.parent)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.{os.getpid()}.", suffix=".tmp")
    try:
        kwargs = {} if "b" in mode else {"encoding": "utf-8", "newline": "\n"}
        with os.fdopen(fd, mode, **kwargs) as fh:
            write(fh)
        os.chmod(tmp, 0o644)
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def save_text(text: str, path: str | os.PathLike[str]) -> Path:
    """Write ``text`` to ``path`` (resolved with :func:`repo_path`) atomically, UTF-8, LF endings."""
    _check_target("path", path)
    target = repo_path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    _atomic_write(target, "w", lambda fh: fh.write(text))
    return target


def _non_finite(obj: object, where: str = "") -> str | None:
    """The key path of the first NaN/inf number in ``obj`` (None when there is none)."""
    try:
        import numpy as np
    except ImportError:  # pragma: no cover
        np = None
    if isinstance(obj, float) or (np is not None and isinstance(obj, np.floating)):
        return None if math.isfinite(obj) else where or "the value"
    if np is not None and isinstance(obj, np.ndarray):
        return None if obj.dtype.kind not in "fc" or np.isfinite(obj).all() else where or "the array"
    if isinstance(obj, dict):
        items = obj.items()
    elif isinstance(obj, (list, tuple)):
        items = enumerate(obj)
    else:
        return None
    for k, v in items:
        found = _non_finite(v, f"{where}[{k!r}]")
        if found:
            return found
    return None


def save_json(obj: object, path: str | os.PathLike[str]) -> Path:
    """Write ``obj`` as indented JSON with sorted keys (byte-stable), atomically.

    A NaN or inf anywhere in ``obj`` is refused (ValueError naming where it is) before anything is
    written: JSON has no such numbers, and a result holding one is a failed result.
    """
    bad = _non_finite(obj)
    if bad:
        raise ValueError(f"{bad} is NaN or inf; refusing to write {Path(path).name} with a non-finite result")
    return save_text(json.dumps(obj, indent=1, sort_keys=True, allow_nan=False) + "\n", path)


def close(fig: matplotlib.figure.Figure) -> None:
    """Close ``fig`` (notebooks display it first when run interactively)."""
    plt.close(fig)
