"""Tiny helpers to write the project's notebooks from reviewable Python generator scripts.

Each ``notebooks/src/NN_name.py`` lists its cells with :func:`md` and :func:`code` and calls
:func:`write`; then the notebook is executed in place (``make -C notebooks NN_name.ipynb`` or
``jupyter nbconvert --execute --inplace``) so that its committed outputs are the ones nbval checks.
"""

from __future__ import annotations

import sys
from pathlib import Path

import nbformat

KERNELSPEC = {"name": "rotorlib", "display_name": "Python (rotorlib)", "language": "python"}


def md(text: str) -> nbformat.NotebookNode:
    return nbformat.v4.new_markdown_cell(text.strip("\n"))


def code(text: str, *tags: str) -> nbformat.NotebookNode:
    cell = nbformat.v4.new_code_cell(text.strip("\n"))
    if tags:
        cell.metadata["tags"] = list(tags)
    return cell


def write(path: str | Path, cells: list) -> None:
    nb = nbformat.v4.new_notebook()
    nb.cells = cells
    nb.metadata["kernelspec"] = KERNELSPEC
    nb.metadata["language_info"] = {"name": "python"}
    for i, cell in enumerate(nb.cells):  # stable ids: diffs show content, not random ids
        cell["id"] = f"cell-{i:02d}"
    nbformat.validate(nb)
    nbformat.write(nb, str(path))
    print(f"wrote {Path(path).name}", file=sys.stderr)
