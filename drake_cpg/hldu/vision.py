"""The path seen from NAO's own camera: strip pixels → ground points → lateral offset, heading
error and curvature ahead.

Pipeline (pure functions of arrays, called by the `PathVision` system):
1. `strip_mask`: a pixel belongs to the strip when it is red, (R − max(G, B)) / R ≥
   `min_redness` (a ratio, so the light's brightness does not matter).
2. `centre_points`: for every run of strip pixels along an image row, the rays through its two
   edges (`project_to_ground`), from the camera pose X_GC that the robot computes from its own
   encoders and IMU (drake_cpg.nao.camera.HeadCameraKinematics), meet the ground plane z = 0
   of the robot's ground frame G (origin under the torso, x ahead, y left); their midpoint is
   a point of the strip's centre line.
3. A memory of the path: the camera's nearest ground point is ~0.3 m ahead of the torso, and
   on a path whose curvature changes (an S-curve, a spline) the path under the robot is not
   the extrapolation of the part in view. PathVision keeps the centre points of the last
   `memory_s` of frames in an odometry frame O (the first G) and fits them all in the robot's
   G of now, which odometry places in O (`odometry_step`): its yaw is the gyro's
   (drake_cpg.nao.attitude: feet pivot on the ground, notably as the gait starts), its position
   follows from the loaded sole, picked by the foot-pressure sensors, staying where it is on
   the ground while the encoders say where it is in G.
4. `fit_path`: a circle (or line) through the ground points, each weighted by
   exp(−½ (|q| / σ)²) (`ground_weights`: σ = weight_radius_m, or the nearest point's distance
   if larger), so the fit describes the path near the robot. The robot
   at G's origin is `lateral` to the left of its nearest path point P₀, its heading exceeds
   the path's by `heading`, the path bends with `curvature` (1/m, + left). With the path's
   tangent t = (cos h, −sin h) and left normal n = (sin h, cos h) in G, P₀ = −lateral·n and a
   ground point q lies on the path when
       r(q) = (q − P₀)·n − (κ/2) |q − P₀|² = 0,
   the circle through P₀ tangent to t with curvature κ, a line for κ = 0 (no singularity);
   near the path r(q) is q's signed distance from it. Weighted Gauss–Newton on Σ w r² from
   the weighted least-squares line, then once more without the points further than
   `outlier_m` off it.

Signs match drake_cpg.hldu.paths: `lateral` as `lateral_error` (+ left of the path), `heading`
as `heading_error` (robot yaw − path tangent), curvature as PathSpec.curvature.

| system / port                   | size | unit              | layout                        |
|---------------------------------|-----:|-------------------|-------------------------------|
| path_vision / color_image (in)  | —    | ImageRgba8U       | NAO's camera (sampled)        |
| path_vision / estimated_state (in)| 50 | rad, rad/s        | motor angles then rates       |
| path_vision / torso_attitude (in)| 2   | rad               | torso roll, pitch (IMU)       |
| path_vision / torso_yaw (in)    | 1    | rad               | yaw turned (gyro)             |
| path_vision / foot_forces (in)  | 2    | N                 | left, right sole (FSR totals) |
| path_vision / path_estimate     | 3    | m, rad, 1/m       | lateral, heading, curvature   |
| path_vision / path_lost         | 1    | 0 / 1             | 1: no path in the memory      |
"""

# No `from __future__ import annotations`: VisionConfig is loaded by yaml_load_typed.

import math
import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.framework import BasicVector, DiagramBuilder, LeafSystem, OutputPort
from pydrake.systems.sensors import CameraInfo, ImageFileFormat, ImageIo, ImageRgba8U

from drake_cpg.errors import InputError
from drake_cpg.io import atomic_write, require_finite
from drake_cpg.nao.attitude import TorsoAttitude
from drake_cpg.nao.camera import CameraConfig, HeadCameraKinematics, NaoCamera, pixel_rays
from drake_cpg.nao.joints import MOTORS

ESTIMATE_SIZE = 3  # lateral m, heading rad, curvature 1/m
# Drawn over the detected strip pixels in recorded frames.
MARK_RGB = (0, 255, 255)


@dataclass
class VisionConfig:
    """How the strip is found and fitted."""

    min_redness: float = 0.5  # (R − max(G, B)) / R of a strip pixel, in (0, 1)
    min_pixels: int = 40  # fewer strip pixels on the ground: the path is lost
    min_extent_m: float = 0.3  # diagonal of the fitted points' bounding box at least, m
    max_range_m: float = 2.0  # ground points further from the robot are ignored, m
    outlier_m: float = 0.05  # refit without points further than this off the first fit, m
    # A ground point's weight falls as a Gaussian of this width (m). 20 s vision walks: 0.2 m
    # smoothed the spline's curvature peaks (2.3 1/m) to 1.7 and the walk left the 5 cm band
    # (6.0 cm lateral RMSE); 0.12 m: 4.2 cm, the heading estimates within 1.1-1.3° RMS on the
    # R = 1 m arc and the S-curve; 0.1 m: 3.6 cm, but 2.4° on the arc.
    weight_radius_m: float = 0.12
    memory_s: float = 3.0  # the frames remembered (0: each frame alone), s
    memory_points: int = 40  # kept of each frame's centre points

    def validate(self) -> None:
        require_finite("vision min_redness", self.min_redness, positive=True, hi=0.99)
        if not isinstance(self.min_pixels, int) or self.min_pixels < 3:
            raise InputError(f"vision min_pixels must be a whole number >= 3, got "
                             f"{self.min_pixels!r}")
        require_finite("vision min_extent_m", self.min_extent_m, nonnegative=True, hi=10.0)
        require_finite("vision max_range_m", self.max_range_m, positive=True, hi=100.0)
        require_finite("vision outlier_m", self.outlier_m, positive=True, hi=10.0)
        require_finite("vision weight_radius_m", self.weight_radius_m, positive=True, hi=100.0)
        require_finite("vision memory_s", self.memory_s, nonnegative=True, hi=30.0)
        if not isinstance(self.memory_points, int) or self.memory_points < 3:
            raise InputError(f"vision memory_points must be a whole number >= 3, got "
                             f"{self.memory_points!r}")


@dataclass
class PathFix:
    """What one frame says: the estimate (m, rad, 1/m), how many strip pixels it shows, and
    whether it lost the path (then the estimate is meaningless)."""

    lateral: float
    heading: float
    curvature: float
    pixels: int
    lost: bool

    def vector(self) -> np.ndarray:
        return np.array([self.lateral, self.heading, self.curvature])


def strip_mask(rgba: np.ndarray, min_redness: float = 0.5) -> np.ndarray:
    """(H, W) bool: the strip's pixels in an (H, W, 3 or 4) uint8 image."""
    rgb = np.asarray(rgba)[..., :3].astype(np.int32)
    red = rgb[..., 0]
    excess = red - np.maximum(rgb[..., 1], rgb[..., 2])
    return (excess > 0) & (excess >= min_redness * red)


def project_to_ground(u, v, info: CameraInfo, X_GC: RigidTransform
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Where the rays through pixels (u, v) (column, row indices, centres as in
    drake_cpg.nao.camera.pixel_rays) meet the ground z = 0 of G: (N, 2) points (m) and an (N,)
    bool of the rays that do (downward rays; the others' points are NaN)."""
    rays_G = X_GC.rotation().matrix() @ pixel_rays(u, v, info)
    origin = X_GC.translation()
    down = rays_G[2] < -1e-9
    t = np.where(down, -origin[2] / np.where(down, rays_G[2], -1.0), np.nan)
    points = origin[:2, None] + t * rays_G[:2]
    return points.T, down


def path_residuals(params, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """r(q) of the module docstring at (lateral, heading, curvature) for points (N, 2), and
    its Jacobian (N, 3)."""
    e, h, k = params
    t = np.array([math.cos(h), -math.sin(h)])
    n = np.array([math.sin(h), math.cos(h)])
    qn, qt = points @ n, points @ t
    d2 = (points**2).sum(axis=1) + 2 * e * qn + e * e  # |q − P₀|²
    r = qn + e - 0.5 * k * d2
    J = np.column_stack([1.0 - k * (qn + e), qt * (1.0 - k * e), -0.5 * d2])
    return r, J


def fit_path(points, outlier_m: float = 0.05, weights=None, iterations: int = 20
             ) -> np.ndarray:
    """(lateral m, heading rad, curvature 1/m) of the path through ground points (N ≥ 3, 2) in
    G (module docstring), each point weighted by `weights` (N,) (None: all alike); NaN where
    the points do not determine it."""
    q = np.asarray(points, dtype=float)
    failed = np.full(3, np.nan)
    if q.ndim != 2 or q.shape[1] != 2 or len(q) < 3:
        return failed
    w = np.ones(len(q)) if weights is None else np.asarray(weights, dtype=float)
    root = np.sqrt(w)
    # Start: the weighted least-squares line y = a + b x.
    A = np.column_stack([np.ones(len(q)), q[:, 0]])
    (a, b), _, rank, _ = np.linalg.lstsq(A * root[:, None], q[:, 1] * root, rcond=None)
    if rank < 2:  # all points at one x: no direction to start from
        return failed
    h = -math.atan(b)
    x = np.array([-a * math.cos(h), h, 0.0])
    for keep_all in (True, False):
        if not keep_all:
            near = np.abs(path_residuals(x, q)[0]) <= outlier_m
            q, root = q[near], root[near]
            if len(q) < 3:
                return failed
        for _ in range(iterations):
            r, J = path_residuals(x, q)
            step, _, rank, _ = np.linalg.lstsq(J * root[:, None], -r * root, rcond=None)
            x = x + step
            if rank < 3 or not np.all(np.isfinite(x)):
                return failed
            if np.abs(step).max() < 1e-10:
                break
    x[1] = math.remainder(x[1], 2 * math.pi)
    return x


def ground_weights(points: np.ndarray, radius_m: float) -> np.ndarray:
    """The fit's weights of ground points q (N, 2) in G: exp(−½ (|q| / σ)²), σ the radius or
    the nearest point's distance if that is larger (a fit that extrapolates to the robot
    over a distance d must span at least d, or its curvature is noise: a frame alone, before
    the memory holds the path under the robot)."""
    d2 = (points**2).sum(axis=1)
    return np.exp(-0.5 * d2 / max(radius_m**2, float(d2.min())))


def se2_compose(a, b) -> np.ndarray:
    """The planar pose (x, y, yaw) a ∘ b: b expressed in the frame a is expressed in."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return np.array([a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1],
                     math.remainder(a[2] + b[2], 2 * math.pi)])


def se2_inverse(a) -> np.ndarray:
    c, s = math.cos(a[2]), math.sin(a[2])
    return np.array([-c * a[0] - s * a[1], s * a[0] - c * a[1], -a[2]])


def se2_apply(a, points: np.ndarray) -> np.ndarray:
    """Points (N, 2) in the frame of pose a, expressed where a is."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return points @ np.array([[c, s], [-s, c]]) + a[:2]


def propagate_estimate(estimate, moved) -> np.ndarray:
    """The estimate (lateral m, heading rad, curvature 1/m) of a robot that has since moved by
    `moved` (x, y, yaw in the G it was estimated in) along the same circle: with w the
    robot's offset from P₀, a = w·t, b = w·n and f = b − (κ/2)(a² + b²) (r of the module
    docstring), lateral = 2f / (1 + √(1 − 2κf)) (the exact distance from the circle) and the
    path's tangent has turned by atan2(κa, 1 − κb) at the new nearest point."""
    e, h, k = estimate
    t = np.array([math.cos(h), -math.sin(h)])
    n = np.array([math.sin(h), math.cos(h)])
    w = np.asarray(moved[:2], dtype=float) + e * n
    a, b = w @ t, w @ n
    f = b - 0.5 * k * (a * a + b * b)
    lateral = 2 * f / (1 + math.sqrt(max(1 - 2 * k * f, 0.0)))
    heading = math.remainder(h + moved[2] - math.atan2(k * a, 1 - k * b), 2 * math.pi)
    return np.array([lateral, heading, k])


def odometry_step(feet_O: np.ndarray, soles_G: np.ndarray, stance: int, yaw: float
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Odometry: (G in O (x m, y m, yaw rad), where the feet are in O (2, 2)) now, from where
    they were in O at the last step (2, 2), where the soles are in G now (2, 2, from the
    encoders), the loaded foot (0 left, 1 right: it has not moved on the ground since) and G's
    yaw in O (rad)."""
    c, s = math.cos(yaw), math.sin(yaw)
    G_O = np.array([*(feet_O[stance] - np.array([[c, -s], [s, c]]) @ soles_G[stance]), yaw])
    return G_O, se2_apply(G_O, soles_G)


def strip_runs(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The strip's pieces of image rows: row, first and last column (N,) of every run of mask
    pixels that does not touch the left or right image border (a run cut by the border has
    lost its far edge)."""
    padded = np.pad(mask, ((0, 0), (1, 1))).astype(np.int8)
    rows, cols = np.nonzero(np.diff(padded, axis=1))  # run starts and ends alternate per row
    row, first, last = rows[0::2], cols[0::2], cols[1::2] - 1
    inside = (first > 0) & (last < mask.shape[1] - 1)
    return row[inside], first[inside], last[inside]


def centre_points(mask: np.ndarray, X_GC: RigidTransform, info: CameraInfo,
                  max_range_m: float) -> np.ndarray:
    """Points (N, 2) m of the strip's centre line on the ground of G, one per row run: the
    midpoint of the ground segment between the run's two edges. A camera row is a straight
    line on the ground, and the midpoint of any straight cut across a band lies on the band's
    centre line (near enough for a band as curved as NAO's paths), so perspective and the
    band's angle in the image do not bias it; a centroid of the strip pixels would be biased
    wherever the image border cuts the band obliquely."""
    row, first, last = strip_runs(mask)
    # Edges: half a pixel outside the run's outer pixel centres.
    left, ok_l = project_to_ground(first - 0.5, row, info, X_GC)
    right, ok_r = project_to_ground(last + 0.5, row, info, X_GC)
    points = (left + right)[ok_l & ok_r] / 2
    return points[np.hypot(points[:, 0], points[:, 1]) <= max_range_m]


def frame_points(rgba: np.ndarray, X_GC: RigidTransform, info: CameraInfo,
                 config: VisionConfig) -> tuple[np.ndarray | None, int]:
    """(centre points (N, 2) in G, strip pixels) of one frame; no points (None) when fewer than
    min_pixels strip pixels or fewer than 3 centre points are seen."""
    mask = strip_mask(rgba, config.min_redness)
    pixels = int(mask.sum())
    if pixels < config.min_pixels:
        return None, pixels
    points = centre_points(mask, X_GC, info, config.max_range_m)
    return (points if len(points) >= 3 else None), pixels


def fit_near_robot(points: np.ndarray, config: VisionConfig) -> np.ndarray:
    """fit_path of ground points in G, weighted by ground_weights; NaN when the points'
    bounding box has a diagonal under min_extent_m (too short a piece to tell a bend)."""
    if len(points) < 3 or math.hypot(*np.ptp(points, axis=0)) < config.min_extent_m:
        return np.full(3, np.nan)
    return fit_path(points, config.outlier_m, ground_weights(points, config.weight_radius_m))


def estimate_path(rgba: np.ndarray, X_GC: RigidTransform, info: CameraInfo,
                  config: VisionConfig) -> PathFix:
    """One frame's estimate, alone (no memory): lost when frame_points finds none or
    fit_near_robot fails."""
    points, pixels = frame_points(rgba, X_GC, info, config)
    lost = PathFix(0.0, 0.0, 0.0, pixels, True)
    if points is None:
        return lost
    x = fit_near_robot(points, config)
    if not np.all(np.isfinite(x)):
        return lost
    return PathFix(float(x[0]), float(x[1]), float(x[2]), pixels, False)


class PathVision(LeafSystem):
    """The HLDU's eyes: the path estimate from the camera's frames and the robot's memory of
    them (module docstring, ports in its table), updated every tick: `tick_s` (NAO's 100 Hz
    sensor cycle), or the longest shorter step that divides the camera period.

    Every tick moves G in O by odometry. At a camera tick k·P the sampled image is the one
    captured at (k − 1)·P: its centre points, placed in O with the camera pose and the G stored
    at that capture, join the memory, and the memory's points of the last memory_s are fitted
    in the G of now; then the pose of now is stored for the next frame. Between fits, every
    tick carries the last fit to where odometry says the robot is now (`propagate_estimate`),
    so the estimate always describes the robot at its instant, not the frame's. A frame that
    shows no path adds nothing; path_lost rises once the memory holds no path (memory_s after
    the last frame that showed it), the estimate then held, zeros before any, never NaN.
    Without finite encoders, attitude or yaw, the odometry holds and no frame is captured.
    """

    def __init__(self, camera: CameraConfig, config: VisionConfig | None = None,
                 tick_s: float = 0.01):
        super().__init__()
        camera.validate()
        self._config = config = config or VisionConfig()
        config.validate()
        tick_s = require_finite("vision tick_s", tick_s, positive=True, hi=0.1)
        # The longest tick up to tick_s that divides the camera period (a 30 Hz camera: 8.3 ms).
        self._ticks_per_frame = max(1, math.ceil(camera.period_s / tick_s - 1e-9))
        self._tick = camera.period_s / self._ticks_per_frame
        self._info = camera.camera_info()
        self._kinematics = HeadCameraKinematics(camera.camera)
        self._slots = round(config.memory_s / camera.period_s) + 1  # the memory's frames
        self.color_image_input = self.DeclareAbstractInputPort(
            "color_image", AbstractValue.Make(ImageRgba8U(camera.width, camera.height)))
        self.estimated_state_input = self.DeclareVectorInputPort("estimated_state",
                                                                 2 * len(MOTORS))
        self.torso_attitude_input = self.DeclareVectorInputPort("torso_attitude", 2)
        self.torso_yaw_input = self.DeclareVectorInputPort("torso_yaw", 1)
        self.foot_forces_input = self.DeclareVectorInputPort("foot_forces", 2)
        # estimate: lateral, heading, curvature, lost; fit: the last fit's estimate, G in O
        # then, whether there is one; capture: X_GC (rotation row-major, translation),
        # whether it is set, G in O then; odometry: G in O, the feet in O, whether it
        # started, the gyro's yaw at its start; memory: each frame's points in O, how many.
        self._estimate = self.DeclareDiscreteState(np.array([0.0, 0.0, 0.0, 1.0]))
        self._fit = self.DeclareDiscreteState(7)
        self._capture = self.DeclareDiscreteState(16)
        self._odometry = self.DeclareDiscreteState(9)
        self._memory = self.DeclareDiscreteState(self._slots * config.memory_points * 2)
        self._counts = self.DeclareDiscreteState(self._slots)
        self.DeclarePeriodicDiscreteUpdateEvent(self._tick, 0.0, self.Update)
        estimate_ticket = {self.discrete_state_ticket(self._estimate)}
        self.path_estimate_output = self.DeclareVectorOutputPort(
            "path_estimate", ESTIMATE_SIZE, self.CalcEstimate, estimate_ticket)
        self.path_lost_output = self.DeclareVectorOutputPort(
            "path_lost", 1, self.CalcLost, estimate_ticket)
        self.processing_s = 0.0  # wall time spent in updates (not state)

    def Update(self, context, discrete_state):
        start = time.perf_counter()
        self._update(context, discrete_state)
        self.processing_s += time.perf_counter() - start

    def _update(self, context, discrete_state):
        odometry = context.get_discrete_state(self._odometry).get_value().copy()
        q = self.estimated_state_input.Eval(context)[:len(MOTORS)]
        attitude = self.torso_attitude_input.Eval(context)
        yaw = self.torso_yaw_input.Eval(context)[0]
        X_GC = None
        if np.all(np.isfinite(q)) and np.all(np.isfinite(attitude)) and math.isfinite(yaw):
            X_GC, soles = self._kinematics.ground_poses(q, attitude[0], attitude[1])
            if odometry[7]:
                forces = self.foot_forces_input.Eval(context)
                G_O, feet = odometry_step(odometry[3:7].reshape(2, 2), soles,
                                          int(forces[1] > forces[0]),
                                          math.remainder(yaw - odometry[8], 2 * math.pi))
            else:  # O starts at the first G
                G_O, feet, odometry[8] = np.zeros(3), soles, yaw
            odometry = np.concatenate([G_O, feet.ravel(), [1.0, odometry[8]]])
            discrete_state.set_value(self._odometry, odometry)
        G_O = odometry[:3]
        fit = context.get_discrete_state(self._fit).get_value()
        tick = round(context.get_time() / self._tick)
        if tick % self._ticks_per_frame == 0:
            fit = self._frame(context, discrete_state, tick // self._ticks_per_frame, G_O,
                              X_GC, fit)
        estimate = context.get_discrete_state(self._estimate).get_value().copy()
        estimate[3] = 1.0
        if fit[6]:
            estimate[:3] = propagate_estimate(fit[:3], se2_compose(se2_inverse(fit[3:6]), G_O))
            estimate[3] = 0.0
        discrete_state.set_value(self._estimate, estimate)

    def _frame(self, context, discrete_state, frame: int, G_O: np.ndarray, X_GC, fit
               ) -> np.ndarray:
        """Stores the frame's points, refits the memory; returns the fit."""
        capture = context.get_discrete_state(self._capture).get_value()
        M = self._config.memory_points
        memory = context.get_discrete_state(self._memory).get_value().reshape(
            self._slots, M, 2).copy()
        counts = context.get_discrete_state(self._counts).get_value().copy()
        slot = frame % self._slots
        counts[slot] = 0
        if capture[12] == 1.0:
            X = RigidTransform(RotationMatrix(capture[:9].reshape(3, 3)), capture[9:12])
            points, _ = frame_points(self.color_image_input.Eval(context).data, X, self._info,
                                     self._config)
            if points is not None:
                keep = points[np.unique(np.linspace(0, len(points) - 1, M).round().astype(int))]
                memory[slot, :len(keep)] = se2_apply(capture[13:16], keep)
                counts[slot] = len(keep)
        fit = fit.copy()
        if not counts.any():
            fit[6] = 0.0
        else:
            remembered = np.concatenate([memory[i, :int(n)] for i, n in enumerate(counts)])
            x = fit_near_robot(se2_apply(se2_inverse(G_O), remembered), self._config)
            if np.all(np.isfinite(x)):  # else the last fit goes on
                fit = np.concatenate([x, G_O, [1.0]])
        discrete_state.set_value(self._fit, fit)
        discrete_state.set_value(self._memory, memory.ravel())
        discrete_state.set_value(self._counts, counts)
        new_capture = np.zeros(16)
        if X_GC is not None:
            new_capture = np.concatenate([X_GC.rotation().matrix().ravel(), X_GC.translation(),
                                          [1.0], G_O])
        discrete_state.set_value(self._capture, new_capture)
        return fit

    def odometry_pose(self, context) -> np.ndarray:
        """Where odometry puts the robot: G's pose (x m, y m, yaw rad) in O, the first G."""
        return context.get_discrete_state(self._odometry).get_value()[:3].copy()

    def CalcEstimate(self, context, output: BasicVector):
        output.SetFromVector(context.get_discrete_state(self._estimate).get_value()[:3])

    def CalcLost(self, context, output: BasicVector):
        output.SetFromVector(context.get_discrete_state(self._estimate).get_value()[3:])


def AddPathVision(builder: DiagramBuilder, camera: NaoCamera, estimated_state: OutputPort,
                  attitude: TorsoAttitude, foot_forces: OutputPort,
                  config: VisionConfig | None = None, tick_s: float = 0.01) -> PathVision:
    """Adds PathVision (named path_vision) on a NAO camera, the joint encoders, the torso
    attitude and yaw (drake_cpg.nao.attitude.AddTorsoAttitude) and the soles' foot-pressure
    totals."""
    vision = builder.AddNamedSystem("path_vision", PathVision(camera.config, config, tick_s))
    builder.Connect(camera.color_image, vision.color_image_input)
    builder.Connect(estimated_state, vision.estimated_state_input)
    builder.Connect(attitude.torso_attitude_output, vision.torso_attitude_input)
    builder.Connect(attitude.torso_yaw_output, vision.torso_yaw_input)
    builder.Connect(foot_forces, vision.foot_forces_input)
    return vision


def mark_strip(rgba: np.ndarray, min_redness: float = 0.5) -> np.ndarray:
    """(H, W, 3) uint8 copy of an image with the detected strip pixels painted MARK_RGB."""
    rgb = np.array(np.asarray(rgba)[..., :3], dtype=np.uint8)
    rgb[strip_mask(rgba, min_redness)] = MARK_RGB
    return rgb


def png_bytes(rgb: np.ndarray) -> bytes:
    """An (H, W, 3) uint8 image as PNG (Drake's ImageIo)."""
    rgb = np.asarray(rgb, dtype=np.uint8)
    image = ImageRgba8U(rgb.shape[1], rgb.shape[0])
    image.mutable_data[..., :3] = rgb
    image.mutable_data[..., 3] = 255
    return bytes(ImageIo().Save(image, ImageFileFormat.kPng))


class CameraRecorder(LeafSystem):
    """Writes what the robot saw, the detected strip painted MARK_RGB, as
    `<directory>/frame_<kkkkk>.png` for the k-th camera frame (k = 0, 1, …). Input color_image:
    the camera's sampled image; it publishes half a period after each sample."""

    def __init__(self, camera: CameraConfig, directory: str | os.PathLike,
                 config: VisionConfig | None = None):
        super().__init__()
        camera.validate()
        self._config = config or VisionConfig()
        self._config.validate()
        self._directory = _writable_directory(directory)
        self._period = camera.period_s
        self.color_image_input = self.DeclareAbstractInputPort(
            "color_image", AbstractValue.Make(ImageRgba8U(camera.width, camera.height)))
        self.DeclarePeriodicPublishEvent(camera.period_s, camera.period_s / 2, self.Write)

    def Write(self, context):
        k = math.floor(context.get_time() / self._period)
        rgb = mark_strip(self.color_image_input.Eval(context).data, self._config.min_redness)
        atomic_write(self._directory / f"frame_{k:05d}.png", png_bytes(rgb))


def _writable_directory(directory: str | os.PathLike) -> Path:
    path = Path(directory)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise InputError(f"cannot create camera record directory {path}: {e.strerror}") from None
    if not os.access(path, os.W_OK):
        raise InputError(f"camera record directory {path} is not writable")
    return path


def AddCameraRecorder(builder: DiagramBuilder, camera: NaoCamera, directory: str | os.PathLike,
                      config: VisionConfig | None = None) -> CameraRecorder:
    """Adds a CameraRecorder (named camera_recorder) writing PNG frames into `directory`
    (created if missing; an unusable directory is an InputError)."""
    recorder = builder.AddNamedSystem("camera_recorder",
                                      CameraRecorder(camera.config, directory, config))
    builder.Connect(camera.color_image, recorder.color_image_input)
    return recorder
