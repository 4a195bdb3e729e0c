"""Shared test set-up: a non-interactive matplotlib backend and rcParams reset after each test."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

import matplotlib  # noqa: E402
import pytest  # noqa: E402


@pytest.fixture(autouse=True)
def _reset_matplotlib():
    yield
    import matplotlib.pyplot as plt

    plt.close("all")
    matplotlib.rcdefaults()
