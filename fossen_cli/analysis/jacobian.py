"""Numerical Jacobians of a model's right-hand side: A = ∂f/∂x, B = ∂f/∂u.

Central differences with a step scaled per variable: h_i = ε^(1/3) · max(|z_i|, s_i),
where s_i is a typical size of the variable (1 by default, the caller may pass the
magnitudes it knows, e.g. speed for velocities). The truncation error is O(h²) and the
rounding error O(ε/h); ε^(1/3) balances the two (about 6e-6 relative).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["jacobians", "linearize_at"]

_EPS13 = np.finfo(float).eps ** (1.0 / 3.0)


def _steps(z: np.ndarray, scale: Sequence[float] | None) -> np.ndarray:
    s = np.ones_like(z) if scale is None else np.asarray(scale, dtype=float)
    return _EPS13 * np.maximum(np.abs(z), s)


def jacobians(
    fun: Callable[[float, np.ndarray, np.ndarray], np.ndarray],
    x0: np.ndarray,
    u0: np.ndarray,
    t: float = 0.0,
    x_scale: Sequence[float] | None = None,
    u_scale: Sequence[float] | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Central-difference Jacobians of ``fun(t, x, u)`` at (x0, u0).

    Parameters
    ----------
    fun : callable
        ``fun(t, x, u) -> xdot`` (a model's ``f``).
    x0, u0 : array_like
        Point of linearization.
    x_scale, u_scale : sequence of float, optional
        Typical magnitude of each variable; the step is ε^(1/3)·max(|z|, scale).

    Returns
    -------
    A, B : ndarray
        ``∂f/∂x`` (n×n) and ``∂f/∂u`` (n×m).
    """
    x0 = np.asarray(x0, dtype=float)
    u0 = np.asarray(u0, dtype=float)
    n, m = x0.size, u0.size
    A = np.empty((n, n))
    B = np.empty((n, m))
    hx, hu = _steps(x0, x_scale), _steps(u0, u_scale)
    for i in range(n):
        e = np.zeros(n)
        e[i] = hx[i]
        A[:, i] = (fun(t, x0 + e, u0) - fun(t, x0 - e, u0)) / (2 * hx[i])
    for j in range(m):
        e = np.zeros(m)
        e[j] = hu[j]
        B[:, j] = (fun(t, x0, u0 + e) - fun(t, x0, u0 - e)) / (2 * hu[j])
    return A, B


def linearize_at(model, x0=None, u0=None, **kwargs):
    """python-control ``StateSpace`` of ``model`` linearized at (x0, u0), states as outputs.

    Defaults to the model's operating point. Extra keyword arguments go to
    :func:`jacobians`.
    """
    import control

    x0 = model.x0 if x0 is None else x0
    u0 = model.u0 if u0 is None else u0
    A, B = jacobians(model.f, x0, u0, **kwargs)
    n, m = B.shape
    names = model.state_names
    return control.ss(A, B, np.eye(n), np.zeros((n, m)), states=names,
                      inputs=model.input_names, outputs=names, name=model.name)
