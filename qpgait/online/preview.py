"""Kajita's preview servo stepped one sample at a time (the online form of the controller).

:class:`qpgait.gait.PreviewController` tracks a whole reference at once (vectorised, FFT). Online,
the same law is applied sample by sample, with a state that persists across replans:

    e(k) = C X(k) - r(k),   s(k) = s(k-1) + e(k)
    u(k) = -G_I s(k) - G_x X(k) - Σ_{j=1..N} G_d(j) r(k+j)
    X(k+1) = A X(k) + B u(k)

per axis (x and y share the gains), ``X = [x, ẋ, ẍ]`` [m, m/s, m/s²], ``u`` the jerk [m/s³].
A change of the future reference ``r(k+1..k+N)`` changes ``u`` from the next sample on; the state
(and so the CoM position, velocity and acceleration) never jumps.

Like :meth:`~qpgait.gait.PreviewController.track`, the arithmetic is done relative to an origin
(the truncated preview sum is not translation invariant); with the same origin and the same
reference the online law reproduces the offline trajectory to round-off.
"""

from __future__ import annotations

import numpy as np

from qpgait.errors import ParameterError
from qpgait.gait import PreviewController

__all__ = ["OnlinePreview"]


class OnlinePreview:
    """The preview servo's state ``(X, Σe)`` for x and y, advanced one sample per :meth:`step`.

    Args:
        controller: the preview controller (gains, ``dt``, ``z_c``, ``N``).
        p_world_zmp0: standing ZMP point ``(x, y)`` [m]: the origin of the arithmetic, and the
            CoM's initial position (at rest).

    Attributes:
        X: CoM state [[x, y], [ẋ, ẏ], [ẍ, ÿ]] relative to :attr:`origin`, shape (3, 2).
        sum_e: summed ZMP error ``Σ_{i<k} e(i)`` [m·samples], shape (2,).
        jerk: the jerk applied over the last sample [m/s³], shape (2,).
        origin: the origin [m], shape (2,).
    """

    def __init__(self, controller: PreviewController, p_world_zmp0: np.ndarray) -> None:
        if not isinstance(controller, PreviewController):
            raise ParameterError(
                f"got {type(controller).__name__}; must be a PreviewController", field="controller"
            )
        self.pc = controller
        self.N = int(controller.N)
        self.dt = float(controller.dt)
        self._A, self._B, self._C = controller.A, controller.B, controller.C
        self._Gi, self._Gx = float(controller.G_I), controller.G_x.copy()
        self._Gd = controller.G_d.copy()
        self._sum_gd = float(self._Gd.sum())
        self.origin = np.zeros(2)
        self.X = np.zeros((3, 2))
        self.sum_e = np.zeros(2)
        self.jerk = np.zeros(2)
        self.reset(p_world_zmp0)

    def reset(self, p_world_zmp0: np.ndarray) -> None:
        """At rest above ``p_world_zmp0`` [m], which becomes the origin; no summed error."""
        self.origin = np.asarray(p_world_zmp0, dtype=float).reshape(2).copy()
        self.X[:] = 0.0
        self.sum_e[:] = 0.0
        self.jerk[:] = 0.0

    def preroll(self, r: np.ndarray) -> None:
        """Start at rest above ``r[0]`` and apply the law for ``N`` samples of ``r`` (world [m],
        shape (2N + 1, 2)), as :func:`~qpgait.gait.track_from_rest` does before a walk's t = 0.

        Vectorised through :meth:`~qpgait.gait.PreviewController.track` (the same law, to
        round-off): the state after ``N`` samples and the summed error of those samples.
        """
        r = np.asarray(r, dtype=float)
        n = self.N
        if r.shape != (2 * n + 1, 2):
            raise ParameterError(f"got shape {r.shape}; must be ({2 * n + 1}, 2)", field="r")
        res = self.pc.track(r)
        self.origin = r[0].copy()
        self.X = np.stack([res.pos[n], res.vel[n], res.acc[n]]) - np.stack(
            [self.origin, np.zeros(2), np.zeros(2)]
        )
        self.sum_e = (res.zmp[:n] - res.zmp_ref[:n]).sum(axis=0)
        self.jerk = res.jerk[n - 1].copy()

    def rebase(self, origin: np.ndarray) -> None:
        """Move the origin to ``origin`` [m] without changing the control law's next output.

        Shifting the origin by δ changes ``u`` by ``(G_x[0] + Σ G_d) δ`` (the truncated preview);
        the summed error absorbs it, so the CoM trajectory is unchanged.
        """
        new = np.asarray(origin, dtype=float).reshape(2)
        delta = new - self.origin
        self.X[0] -= delta
        self.sum_e += (self._Gx[0] + self._sum_gd) * delta / self._Gi
        self.origin = new.copy()

    def step(self, r_window: np.ndarray) -> None:
        """Advance one sample.

        Args:
            r_window: the reference ``r(k), r(k+1), ..., r(k+N)`` in the world [m], shape
                (N + 1, 2) (``r(k)`` is the current sample's).
        """
        r = r_window - self.origin
        X = self.X
        e = self._C @ X - r[0]
        s = self.sum_e + e
        u = -self._Gi * s - self._Gx @ X - self._Gd @ r[1:]
        self.X = self._A @ X + np.outer(self._B, u)
        self.sum_e = s
        self.jerk = u

    def _batch(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Matrices of ``n`` closed-loop samples (cached per ``n``).

        With the state ``z(k) = [X(k); s(k-1)]`` (4 rows, one column per axis), one sample is
        ``z(k+1) = F z(k) + g_r r(k) + g_f f(k)``, ``f(k) = Σ_{j=1..N} G_d(j) r(k+j)`` the
        preview sum, where

            F = [[A − B (G_I C + G_x), −G_I B], [C, 1]],   g_r = [G_I B; −1],   g_f = [−B; 0].

        Returns ``(P, M)`` with ``[z(k+1); ...; z(k+n)] = P z(k) + M [r(k); ...; r(k+n−1+N)]``,
        shapes (4n, 4) and (4n, n + N).
        """
        # kept on the controller: every walker of one controller shares them (they depend on
        # its gains only), so a new walker's first batches cost nothing
        cache = self.pc.__dict__.setdefault("_online_batches", {})
        mats = cache.get(n)
        if mats is None:
            N = self.N
            A, Gi, Gx = self._A, self._Gi, self._Gx
            B, C = np.asarray(self._B).reshape(3), np.asarray(self._C).reshape(3)
            F = np.zeros((4, 4))
            F[:3, :3] = A - np.outer(B, Gi * C + Gx)
            F[:3, 3] = -Gi * B
            F[3, :3] = C
            F[3, 3] = 1.0
            g_r = np.append(Gi * B, -1.0)
            g_f = np.append(-B, 0.0)
            powers = [np.eye(4)]
            for _ in range(n):
                powers.append(F @ powers[-1])
            P = np.vstack(powers[1:])
            M = np.zeros((4 * n, n + N))
            for i in range(1, n + 1):
                rows = slice(4 * (i - 1), 4 * i)
                for j in range(i):
                    Fp = powers[i - 1 - j]
                    M[rows, j] += Fp @ g_r
                    M[rows, j + 1 : j + 1 + N] += np.outer(Fp @ g_f, self._Gd)
            mats = cache[n] = (P, M)
        return mats

    def step_many(self, r: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Advance ``n`` samples at once: the same law as ``n`` calls of :meth:`step` (to
        round-off), in a few matrix products (see :meth:`_batch`).

        Args:
            r: the reference ``r(k), ..., r(k + n − 1 + N)`` in the world [m], shape (n + N, 2).
            n: samples to advance (>= 1).

        Returns:
            ``(X_last, u_last)``: the world CoM state before the last sample [m, m/s, m/s²]
            (3, 2) and the jerk over it [m/s³] (2,) — what :meth:`step`'s last call saw and applied.
        """
        N = self.N
        if n == 1:
            X = self.state()
            self.step(r[: N + 1])
            return X, self.jerk.copy()
        r = r[: n + N] - self.origin
        P, M = self._batch(n)
        z = np.empty((4, 2))
        z[:3] = self.X
        z[3] = self.sum_e
        Z = P @ z + M @ r  # (4n, 2): z(k+1) .. z(k+n)
        z_prev = Z[4 * n - 8 : 4 * n - 4]  # z(k+n-1)
        X_prev = z_prev[:3]
        # u(k+n-1) = -G_I s(k+n-1) - G_x X - f(k+n-1), s(k+n-1) = s(k+n-2) + C X - r(k+n-1)
        s_last = z_prev[3] + self._C @ X_prev - r[n - 1]
        u = -self._Gi * s_last - self._Gx @ X_prev - self._Gd @ r[n : n + N]
        self.X = Z[4 * n - 4 : 4 * n - 1].copy()
        self.sum_e = Z[4 * n - 1].copy()
        self.jerk = u
        X_world = X_prev.copy()
        X_world[0] += self.origin
        return X_world, u

    def state(self) -> np.ndarray:
        """World CoM state ``[[x, y], [ẋ, ẏ], [ẍ, ÿ]]`` [m, m/s, m/s²] at the current sample."""
        out = self.X.copy()
        out[0] += self.origin
        return out

    def com_at(self, tau: float, X: np.ndarray, jerk: np.ndarray) -> np.ndarray:
        """The cart-table CoM ``(x, y)`` [m] a time ``tau`` [s] (0 <= tau <= dt) after a sample of
        world state ``X`` over which the jerk ``jerk`` acts (the exact constant-jerk cubic)."""
        return X[0] + tau * (X[1] + tau * (X[2] / 2.0 + tau * jerk / 6.0))

    @property
    def zmp(self) -> np.ndarray:
        """Cart-table ZMP ``C X`` of the current sample, world [m], shape (2,)."""
        return self._C @ self.X + self.origin
