"""Meshcat replays and matplotlib figures, written atomically."""

from __future__ import annotations

import io
import os
import sys
from contextlib import contextmanager

import numpy as np
from pydrake.geometry import Meshcat, MeshcatParams, Rgba

from drake_cpg.io import atomic_write


def make_meshcat(live: bool) -> Meshcat:
    """A Meshcat server on localhost with the camera at NAO's scale (a 0.57 m robot is a
    speck from the default view); `live` prints its URL for a browser."""
    meshcat = Meshcat(MeshcatParams(host="localhost"))
    meshcat.SetCameraPose(camera_in_world=[-0.9, -1.6, 1.1], target_in_world=[0.6, 0.5, 0.15])
    if live:
        print(f"Meshcat: {meshcat.web_url()}", flush=True)
    return meshcat


def draw_path(meshcat: Meshcat, xy: np.ndarray) -> None:
    """The commanded path as a line on the ground (HLDU's path, drawn in the scene)."""
    points = np.vstack([np.asarray(xy, dtype=float).T, np.full(len(xy), 0.002)])
    meshcat.SetLine("/drake_cpg/path", points, line_width=4.0, rgba=Rgba(0.1, 0.35, 0.9, 1.0))


def hold_for_viewer(meshcat: Meshcat | None) -> None:
    """Keeps a live Meshcat server up after a run until the user presses Enter (only when a
    person is at the terminal: scripts and CI never wait)."""
    if meshcat is None or not sys.stdin.isatty():
        return
    meshcat.PublishRecording()
    try:
        input(f"Replay at {meshcat.web_url()} — press Enter to quit. ")
    except (EOFError, KeyboardInterrupt):
        pass


@contextmanager
def recording(meshcat: Meshcat | None, path: str | os.PathLike | None):
    """Records what the visualiser publishes inside the block; writes a self-contained HTML
    replay to `path` afterwards (nothing is written if the block raises)."""
    if meshcat is None or path is None:
        yield
        return
    meshcat.StartRecording(set_visualizations_while_recording=False)
    yield
    meshcat.StopRecording()
    meshcat.PublishRecording()
    atomic_write(path, meshcat.StaticHtml())


def save_figure(fig, path: str | os.PathLike) -> None:
    """Writes a matplotlib figure as PNG via a temporary file."""
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    atomic_write(path, buf.getvalue())


def new_figure(rows: int, cols: int = 1, *, size=(10.0, 2.4)):
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(rows, cols, figsize=(size[0], size[1] * rows), sharex=True,
                             squeeze=False)
    return fig, axes[:, 0] if cols == 1 else axes
