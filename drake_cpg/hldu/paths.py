"""Commanded paths on the ground and the robot's position relative to them.

Every path starts at the origin heading +x (the robot's start pose). Pure functions of arrays:

| function            | in                          | out                                        |
|---------------------|-----------------------------|--------------------------------------------|
| `lateral_error`     | xy (N, 2) m                 | signed distance to the path (N,) m, + left |
| `progress`          | xy (N, 2) m                 | arc length of the nearest path point (N,) m |
| `heading_error`     | xy (N, 2) m, yaw (N,) rad   | yaw − path tangent heading (N,) rad        |
| `sample`            | arc lengths (N,) m          | path points (N, 2) m                       |
| `fit_circle`        | xy (N, 2) m                 | centre (2,) m, radius m                    |
"""

# No `from __future__ import annotations`: PathSpec is loaded by yaml_load_typed.

import math
from dataclasses import dataclass

import numpy as np

from drake_cpg.errors import InputError
from drake_cpg.io import require_finite

KINDS = ("straight", "arc")


@dataclass
class PathSpec:
    """A commanded path. arc: a circle of `radius` through the origin, tangent to +x, turning
    left (`turn` = "left", centre at (0, R)) or right (centre at (0, −R))."""

    kind: str = "straight"
    radius: float = 1.0  # m, arcs only
    turn: str = "left"  # arcs only: "left" or "right"
    speed: float = 0.2  # commanded speed along the path, m/s

    def validate(self) -> None:
        if self.kind not in KINDS:
            raise InputError(f"path must be one of {', '.join(KINDS)}, got {self.kind!r}")
        if self.kind == "arc":
            require_finite("radius", self.radius, positive=True)
            if self.turn not in ("left", "right"):
                raise InputError(f"turn must be left or right, got {self.turn!r}")
        require_finite("speed", self.speed, positive=True, hi=2.0)

    @property
    def curvature(self) -> float:
        """Signed curvature, 1/m (+ turning left)."""
        if self.kind == "straight":
            return 0.0
        return (1.0 if self.turn == "left" else -1.0) / self.radius


def _centre(path: PathSpec) -> np.ndarray:
    return np.array([0.0, 1.0 / path.curvature])


def _xy(xy) -> np.ndarray:
    xy = np.asarray(xy, dtype=float)
    if xy.ndim != 2 or xy.shape[1] != 2:
        raise InputError(f"positions must be an (N, 2) array, got shape {xy.shape}")
    return xy


def lateral_error(path: PathSpec, xy) -> np.ndarray:
    """Signed distance from the path (m), positive to the left of the direction of travel."""
    xy = _xy(xy)
    if path.curvature == 0.0:
        return xy[:, 1].copy()
    k = path.curvature
    r = np.linalg.norm(xy - _centre(path), axis=1)
    # Left of a left turn is inside the circle.
    return np.sign(k) * (1.0 / abs(k) - r)


def progress(path: PathSpec, xy) -> np.ndarray:
    """Arc length (m) of the nearest path point, unwrapped along the sequence (so several laps
    of an arc keep counting)."""
    xy = _xy(xy)
    if path.curvature == 0.0:
        return xy[:, 0].copy()
    k = path.curvature
    d = xy - _centre(path)
    # Angle swept from the start point (0, 0), seen from the centre, in the direction of travel.
    angle = np.unwrap(np.arctan2(d[:, 0], -np.sign(k) * d[:, 1]))
    return angle / abs(k)


def path_heading(path: PathSpec, s) -> np.ndarray:
    return path.curvature * np.asarray(s, dtype=float)


def heading_error(path: PathSpec, xy, yaw) -> np.ndarray:
    """Robot yaw minus the path tangent's heading at its nearest point, wrapped to (−π, π]."""
    e = np.asarray(yaw, dtype=float) - path_heading(path, progress(path, xy))
    return np.angle(np.exp(1j * e))


def sample(path: PathSpec, s) -> np.ndarray:
    """Path points (N, 2) at arc lengths s (m)."""
    s = np.asarray(s, dtype=float)
    if path.curvature == 0.0:
        return np.stack([s, np.zeros_like(s)], axis=1)
    k = path.curvature
    return np.stack([np.sin(k * s) / k, (1.0 - np.cos(k * s)) / k], axis=1)


def fit_circle(xy) -> tuple[np.ndarray, float]:
    """Least-squares circle through points (Kåsa's algebraic fit); radius inf for a line."""
    xy = _xy(xy)
    if len(xy) < 3:
        raise InputError("a circle fit needs at least 3 points")
    A = np.column_stack([2 * xy, np.ones(len(xy))])
    b = (xy**2).sum(axis=1)
    (cx, cy, c), _, rank, _ = np.linalg.lstsq(A, b, rcond=1e-10)
    r2 = c + cx**2 + cy**2
    if rank < 3 or not math.isfinite(r2) or r2 <= 0:  # collinear points: a line
        return np.array([math.nan, math.nan]), math.inf
    return np.array([cx, cy]), float(math.sqrt(r2))
