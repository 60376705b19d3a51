"""LIPM ZMP preview control: the CoM trajectory whose ZMP tracks a reference.

Kajita, Kanehiro, Kaneko, Fujiwara, Harada, Yokoi, Hirukawa, "Biped walking pattern generation
by using preview control of zero-moment point", ICRA 2003, doi:10.1109/ROBOT.2003.1241826.

Per horizontal axis, the cart-table (linear inverted pendulum) model with the CoM jerk as input,
sampled at Δt:

    x_k = [c, ċ, c̈],   x_{k+1} = A x_k + B u_k,   p_k = C x_k = c − (z_c/g) c̈

    A = [[1, Δt, Δt²/2], [0, 1, Δt], [0, 0, 1]],  B = [Δt³/6, Δt²/2, Δt],  C = [1, 0, −z_c/g]

The servo (integral-action) preview law minimises Σ Q e_k² + R u_k², e_k = p_k − p_ref,k:

    u_k = −G_i Σ_{i≤k} e_i − G_x x_k − Σ_{j=1}^{N_L} G_d(j) p_ref,k+j

with G_i, G_x, G_d from the DARE of the augmented system (Katayama et al. 1985, as in Kajita's
paper), in the increments of [Σe; x]: Ã = [[1, C A], [0, A]], B̃ = [C B; B], Q̃ = diag(Q, 0, 0, 0):

    K = (R + B̃ᵀ P B̃)⁻¹ B̃ᵀ P Ã = [G_i, G_x],   A_c = Ã − B̃ K
    G_d(1) = −G_i,   G_d(j) = −(R + B̃ᵀ P B̃)⁻¹ B̃ᵀ (A_cᵀ)^{j−1} P Ĩ  (j ≥ 2),  Ĩ = [1, 0, 0, 0]ᵀ
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view
from scipy.linalg import solve_discrete_are

from drake_cpg.nao.world import GRAVITY


def cart_table(dt: float, com_height: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(A (3, 3), B (3,), C (3,)) of the sampled cart-table model."""
    A = np.array([[1.0, dt, dt**2 / 2], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
    B = np.array([dt**3 / 6, dt**2 / 2, dt])
    C = np.array([1.0, 0.0, -com_height / GRAVITY])
    return A, B, C


@dataclass(frozen=True)
class PreviewGains:
    integral: float  # G_i, 1/(m·s³) per m of summed error
    state: np.ndarray  # G_x (3,)
    preview: np.ndarray  # G_d(1..N_L) (N_L,)


def preview_gains(dt: float, com_height: float, horizon: float, q: float = 1.0,
                  r: float = 1e-6) -> PreviewGains:
    """Kajita's preview gains for a horizon (s) of N_L = round(horizon/dt) samples."""
    A, B, C = cart_table(dt, com_height)
    At = np.block([[np.ones((1, 1)), (C @ A)[None]], [np.zeros((3, 1)), A]])
    Bt = np.concatenate([[C @ B], B])[:, None]
    Qt = np.diag([q, 0.0, 0.0, 0.0])
    P = solve_discrete_are(At, Bt, Qt, np.array([[r]]))
    S = r + (Bt.T @ P @ Bt).item()
    K = (Bt.T @ P @ At).ravel() / S
    Ac = At - Bt @ K[None]
    n = int(round(horizon / dt))
    X = np.empty((4, n))
    X[:, 0] = -Ac.T @ P[:, 0]
    for j in range(1, n):
        X[:, j] = Ac.T @ X[:, j - 1]
    gd = np.concatenate([[-K[0]], (Bt.T @ X[:, :-1]).ravel() / S])
    return PreviewGains(integral=K[0], state=K[1:], preview=gd)


def track_zmp(zmp_ref: np.ndarray, dt: float, com_height: float, horizon: float
              ) -> tuple[np.ndarray, np.ndarray]:
    """CoM states (M, 3, D) [c, ċ, c̈] and model ZMP (M, D) tracking `zmp_ref` (M, D), sampled
    every dt, starting at rest over zmp_ref[0]. The reference is held at its last value beyond
    its end for the preview."""
    gains = preview_gains(dt, com_height, horizon)
    A, B, C = cart_table(dt, com_height)
    ref = np.asarray(zmp_ref, dtype=float)
    n = len(gains.preview)
    padded = np.concatenate([ref[1:], np.repeat(ref[-1:], n, axis=0)])
    # Feed-forward preview term of every sample at once: Σ_j G_d(j) p_ref,k+j.
    ahead = sliding_window_view(padded, n, axis=0)[: len(ref)] @ gains.preview
    # The closed loop is linear in z_k = [x_k; Σ_{i<k} e_i] driven by w_k = [p_ref,k; ahead_k]:
    # one 4×4 product per sample.
    gx = gains.integral * C + gains.state
    F = np.block([[A - np.outer(B, gx), -gains.integral * B[:, None]],
                  [C[None], np.ones((1, 1))]])
    G = np.block([[gains.integral * B[:, None], -B[:, None]], [-np.ones((1, 1)), np.zeros((1, 1))]])
    z = np.zeros((4, ref.shape[1]))
    z[0] = ref[0]
    w = np.stack([ref, ahead], axis=1)  # (M, 2, D)
    states = np.empty((len(ref), 3, ref.shape[1]))
    for k in range(len(ref)):
        states[k] = z[:3]
        z = F @ z + G @ w[k]
    return states, np.einsum("i,kid->kd", C, states)
