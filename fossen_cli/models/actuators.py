"""Actuator dynamics shared by the model kinds: a first-order servo with limits.

The servo follows its (angle-limited) command with a time constant and a rate limit:
``rate = clip((clip(cmd, ±max) − actual)/T, ±max_rate)``. The right-hand side is only
piecewise smooth; maneuvers that drive it hard locate the switches with solve_ivp
events (see :mod:`fossen_cli.maneuvers`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["Servo"]


@dataclass(frozen=True)
class Servo:
    """First-order servo. Angles in rad, rates in rad/s; ``None`` limits are absent."""

    time_constant: float
    max_angle: float | None = None
    max_rate: float | None = None

    def command(self, cmd: float) -> float:
        """The command after the angle limit."""
        if self.max_angle is None:
            return cmd
        return min(max(cmd, -self.max_angle), self.max_angle)

    def rate(self, cmd: float, actual: float) -> float:
        """d(actual)/dt for a command ``cmd`` (before limits)."""
        rate = (self.command(cmd) - actual) / self.time_constant
        if self.max_rate is not None:
            rate = min(max(rate, -self.max_rate), self.max_rate)
        return rate

    def clipped(self, cmd: float) -> bool:
        """Whether ``cmd`` exceeds the angle limit (the output should say so)."""
        return self.max_angle is not None and abs(cmd) > self.max_angle * (1 + 1e-12)

    def describe(self, angle_unit_per_rad: float = 180.0 / math.pi) -> str:
        parts = [f"T = {self.time_constant:g} s"]
        if self.max_angle is not None:
            parts.append(f"|angle| ≤ {self.max_angle * angle_unit_per_rad:g}")
        if self.max_rate is not None:
            parts.append(f"|rate| ≤ {self.max_rate * angle_unit_per_rad:g}/s")
        return ", ".join(parts)
