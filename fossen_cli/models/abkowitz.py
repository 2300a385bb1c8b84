"""Nonlinear 3-DOF maneuvering model in the Abkowitz / third-order Taylor form.

Surge, sway and yaw forces are sums of coefficients times monomials of the primed
states (seed 7.1.3); each coefficient's name spells its monomial: ``Yvvr`` multiplies
v'²·r', ``Xudd`` u'·δ², ``Y0uu`` the constant-term family u'² (a ``0`` after the force
letter marks asymmetry terms; it does not change the monomial). Any set of such names is
accepted. The prime system uses the instantaneous speed U = sqrt((U0 + u)² + v²):
u' = u/U, v' = v/U, r' = rL/U, with u the surge *perturbation* about U0.

States x = [u, v, r, x, y, psi, delta], input delta_c. The rudder sign convention of the
source is declared in the vehicle file (``rudder.sign``): the model's rudder is positive
for a turn to starboard (heading increasing), the source's δ is ``sign`` times it.
"""

from __future__ import annotations

import math
import re

import numpy as np

from fossen_cli.models.actuators import Servo
from fossen_cli.models.base import Model, Signal
from fossen_cli.units import ANGLE, to_si
from fossen_cli.vehicles import Vehicle
from fossen_cli.vehicles.schema import MapOf, Number, Section

__all__ = ["KIND", "DESCRIPTION", "SCHEMA", "build", "parse_monomial", "ADDED_MASS"]

KIND = "ship-abkowitz"
DESCRIPTION = "nonlinear ship maneuvering model, Abkowitz/Taylor coefficients (prime system)"

_NAME = re.compile(r"^([XYN])(0?)([uvrd]*)$")
_VARS = "uvrd"
ADDED_MASS = ("Xudot", "Yvdot", "Yrdot", "Nvdot", "Nrdot")

SCHEMA = {
    "main": Section(fields={
        "L": Number(positive=True, doc="length between perpendiculars (length unit)"),
        "U0": Number(positive=True, doc="nominal (approach) speed (length unit/s)"),
    }),
    "mass": Section(fields={
        "m": Number(positive=True, doc="m' = m / (rho/2 L^3)"),
        "Iz": Number(positive=True, doc="Iz' = Iz / (rho/2 L^5)"),
        "xG": Number(doc="xG' = xG / L"),
    }, doc="nondimensional rigid-body data (prime system)"),
    "added_mass": Section(fields={k: Number() for k in ADDED_MASS},
                          doc="nondimensional added-mass derivatives, scaled by coefficient_scale"),
    "coefficient_scale": Number(required=False, default=1.0, positive=True,
                                doc="factor applied to added_mass and hydrodynamics (e.g. 1e-5)"),
    "hydrodynamics": MapOf(value=Number(), doc="coefficient name -> value (name spells the monomial)"),
    "rudder": Section(fields={
        "time_constant": Number(positive=True, doc="servo time constant (s)"),
        "max_angle": Number(positive=True, doc="rudder angle limit (angle unit)"),
        "max_rate": Number(positive=True, doc="rudder rate limit (angle unit/s)"),
        "sign": Number(required=False, default=1.0, doc="source delta = sign * tool rudder (+1 or -1)"),
    }),
}


def parse_monomial(name: str) -> tuple[str, tuple[int, int, int, int]] | None:
    """``'Yvvr'`` → ``('Y', (0, 2, 1, 0))``: force letter and powers of (u, v, r, delta)."""
    m = _NAME.match(name)
    if not m:
        return None
    letters = m.group(3)
    return m.group(1), tuple(letters.count(c) for c in _VARS)


def _terms(vehicle: Vehicle, coefficients: dict, scale: float):
    """Per force: exponent matrix (k×4) and coefficient vector (k)."""
    out = {f: ([], []) for f in "XYN"}
    seen: dict = {}
    for name, value in coefficients.items():
        parsed = parse_monomial(name)
        path = ("hydrodynamics", name)
        if parsed is None:
            hint = " (added-mass terms go in added_mass)" if name.endswith("dot") else ""
            raise vehicle.error(path, "not a coefficient name: X, Y or N followed by the letters u, v, "
                                      f"r, d of its monomial (optionally 0 first){hint}")
        force, powers = parsed
        if (force, powers) in seen:
            raise vehicle.error(path, f"same monomial as '{seen[(force, powers)]}'")
        seen[(force, powers)] = name
        if sum(powers) == 0 and not _NAME.match(name).group(2):
            raise vehicle.error(path, "a constant term is written with 0 (e.g. 'Y0')")
        out[force][0].append(powers)
        out[force][1].append(value * scale)
    return {f: (np.array(e, dtype=int).reshape(-1, 4), np.array(c, dtype=float))
            for f, (e, c) in out.items()}


def build(vehicle: Vehicle, speed: float | None = None) -> Model:
    """Build the Abkowitz model of a checked ``ship-abkowitz`` vehicle.

    Parameters
    ----------
    speed : float, optional
        Approach speed U0 in m/s replacing the file's nominal speed.
    """
    d = vehicle.data
    ang = ANGLE[vehicle.units["angle"]]
    length = vehicle.units["length"]
    L = to_si(d["main"]["L"], "length", length)
    U0 = to_si(d["main"]["U0"], "length", length) if speed is None else float(speed)
    scale = d["coefficient_scale"]
    am = {k: v * scale for k, v in d["added_mass"].items()}
    m, Iz, xG = d["mass"]["m"], d["mass"]["Iz"], d["mass"]["xG"]
    sign = d["rudder"]["sign"]
    if sign not in (-1.0, 1.0):
        raise vehicle.error(("rudder", "sign"), f"must be +1 or -1, got {sign:g}")
    servo = Servo(d["rudder"]["time_constant"], d["rudder"]["max_angle"] * ang,
                  d["rudder"]["max_rate"] * ang)
    terms = _terms(vehicle, d["hydrodynamics"], scale)

    m11 = m - am["Xudot"]
    m22 = m - am["Yvdot"]
    m23 = m * xG - am["Yrdot"]
    m32 = m * xG - am["Nvdot"]
    m33 = Iz - am["Nrdot"]
    det = m22 * m33 - m23 * m32
    if m11 <= 0 or det <= 0:
        raise vehicle.error(("mass",), "mass plus added mass is not positive definite")
    EX, CX = terms["X"]
    EY, CY = terms["Y"]
    EN, CN = terms["N"]
    top = int(max(EX.max(initial=0), EY.max(initial=0), EN.max(initial=0)))

    def forces(up, vp, rp, dp):
        # powers[k, j] = (variable k)^j; each term is a product of four table entries
        base = np.array([up, vp, rp, dp])
        powers = base[:, None] ** np.arange(top + 1)[None, :]
        idx = np.arange(4)
        X = CX @ np.prod(powers[idx, EX], axis=1) if CX.size else 0.0
        Y = CY @ np.prod(powers[idx, EY], axis=1) if CY.size else 0.0
        N = CN @ np.prod(powers[idx, EN], axis=1) if CN.size else 0.0
        return X, Y, N

    def rhs(t, x, u_in):
        u, v, r, _, _, psi, delta = x
        U = math.sqrt((U0 + u) ** 2 + v ** 2)
        X, Y, N = forces(u / U, v / U, r * L / U, sign * delta)
        k = U * U / L
        c, s = math.cos(psi), math.sin(psi)
        return np.array([
            X * k / m11,
            (m33 * Y - m23 * N) * k / det,
            (m22 * N - m32 * Y) * k / (L * det),
            c * (U0 + u) - s * v,
            s * (U0 + u) + c * v,
            r,
            servo.rate(u_in[0], delta),
        ])

    states = (
        Signal("u", "m/s", description="surge speed perturbation about U0"),
        Signal("v", "m/s", description="sway speed"),
        Signal("r", "rad/s", description="yaw rate"),
        Signal("x", "m", role="integrator", description="north position"),
        Signal("y", "m", role="integrator", description="east position"),
        Signal("psi", "rad", role="integrator", description="heading"),
        Signal("delta", "rad", role="actuator", limits=(-servo.max_angle, servo.max_angle),
               rate_limit=servo.max_rate, description=f"rudder angle, + to starboard; {servo.describe()}"),
    )
    inputs = (Signal("delta_c", "rad", role="command", limits=(-servo.max_angle, servo.max_angle),
                     description="rudder command, + turns to starboard"),)
    return Model(
        name=vehicle.name, kind=KIND, states=states, inputs=inputs, outputs=states, rhs=rhs,
        condition={"L (m)": L, "U0 (m/s)": U0, "rudder": servo.describe()},
        parameters={"domain": "ship", "L_m": L, "U0_mps": U0, "servo": servo, "rudder_state": "delta",
                    "rudder_input": "delta_c", "speed_state": "u", "speed_is_perturbation": True},
    )
