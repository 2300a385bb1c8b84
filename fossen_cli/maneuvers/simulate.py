"""The one simulation entry point every maneuver uses: solve_ivp with stated tolerances.

The command is a function of time and state; maneuvers whose command switches (a
zigzag's rudder reversals) pass events and integrate segment by segment so the solver
never steps across a switch.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from fossen_cli.errors import NumericalError
from fossen_cli.models.base import Model

__all__ = ["Trajectory", "simulate", "DEFAULT_RTOL", "DEFAULT_ATOL"]

DEFAULT_RTOL = 1e-8
DEFAULT_ATOL = 1e-9


@dataclass(frozen=True)
class Trajectory:
    """A simulated run: time, states (n×k), commands (m×k), the dense solution."""

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    solution: object  # scipy OdeSolution (dense output)
    t_events: tuple = ()
    y_events: tuple = ()

    def state(self, name: str) -> np.ndarray:
        return self.x[self.state_names.index(name)]

    def at(self, t) -> np.ndarray:
        """States at time(s) ``t`` from the dense solution."""
        return self.solution(t)


def simulate(
    model: Model,
    command: Callable[[float, np.ndarray], np.ndarray],
    t_span: tuple[float, float],
    x0: np.ndarray | None = None,
    events: Sequence[Callable] = (),
    rtol: float = DEFAULT_RTOL,
    atol: float | np.ndarray = DEFAULT_ATOL,
    max_step: float = np.inf,
    method: str = "RK45",
    t_eval: np.ndarray | None = None,
) -> Trajectory:
    """Integrate ``x' = model.f(t, x, command(t, x))`` with solve_ivp.

    Parameters
    ----------
    command : callable
        ``command(t, x) -> u`` (length = number of inputs).
    events : sequence of callable
        solve_ivp events ``g(t, x)`` (attributes ``terminal``/``direction`` honoured).
    rtol, atol : float
        solve_ivp error control (local error ≤ atol + rtol·|x| per step).

    Raises
    ------
    NumericalError
        When the solver fails or the state becomes non-finite.
    """
    x0 = np.array(model.x0 if x0 is None else x0, dtype=float)

    def fun(t, x):
        return model.f(t, x, command(t, x))

    with np.errstate(over="raise", invalid="raise"):
        try:
            sol = solve_ivp(fun, t_span, x0, method=method, rtol=rtol, atol=atol,
                            max_step=max_step, events=list(events) or None, dense_output=True,
                            t_eval=t_eval)
        except FloatingPointError as exc:
            raise NumericalError(f"{model.name}: simulation diverged ({exc})") from None
    if sol.status < 0 or not np.all(np.isfinite(sol.y)):
        raise NumericalError(f"{model.name}: simulation failed at t = {sol.t[-1]:.6g} s: {sol.message}")
    u = np.column_stack([command(t, x) for t, x in zip(sol.t, sol.y.T)]) if sol.t.size else \
        np.zeros((len(model.inputs), 0))
    return Trajectory(sol.t, sol.y, u, tuple(model.state_names), tuple(model.input_names),
                      sol.sol, tuple(sol.t_events or ()), tuple(sol.y_events or ()))
