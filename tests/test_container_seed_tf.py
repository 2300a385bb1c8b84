"""The container ship's linear transfer functions printed in the seed (container.md, 7.4),
as state-space vehicles written by the test: frequency response, low-frequency Nomoto
constants of the coupled yaw model, roll mode and the non-minimum-phase roll zero."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fossen_cli.analysis.frequency import bode
from fossen_cli.analysis.modes import modes
from fossen_cli.analysis.nomoto import low_frequency_gain_and_time
from fossen_cli.factory import load_model

# seed 7.4, U = 7.0 m/s; r/δ = YAW_NUM/YAW_DEN, ψ/δ = r/δ / s
YAW_NUM = 0.0024 * np.polymul([1, 0.0436], [1, 0.162, 0.035])
YAW_DEN = np.polymul(np.polymul([1, 0.0261], [1, 0.116]), [1, 0.136, 0.036])
ROLL_NUM = 0.0032 * np.polymul([1, -0.036], [1, 0.077])
ROLL_DEN = np.polymul(np.polymul([1, 0.026], [1, 0.116]), [1, 0.136, 0.036])


def _observer_form(num, den):
    """x' = A x + b δ with the output as the first state: A[:, 0] = −a, ones above the diagonal."""
    den = np.asarray(den, dtype=float) / den[0]
    n = den.size - 1
    b = np.zeros(n)
    b[n - len(num):] = np.asarray(num, dtype=float)
    A = np.zeros((n, n))
    A[:, 0] = -den[1:]
    A[np.arange(n - 1), np.arange(1, n)] = 1.0
    return A, b


def _rows(M) -> str:
    return "[" + ", ".join("[" + ", ".join(f"{v:.15e}" for v in row) + "]" for row in np.atleast_2d(M)) + "]"


def _vehicle(write_vehicle, num, den, output: str, heading: bool = False):
    A, b = _observer_form(num, den)
    n = A.shape[0]
    if heading:  # ψ' = r = x0
        A = np.block([[A, np.zeros((n, 1))], [np.eye(1, n), np.zeros((1, 1))]])
        b = np.append(b, 0.0)
        n += 1
    names = [output] + [f"x{i}" for i in range(1, n - int(heading))] + (["psi"] if heading else [])
    states = ", ".join(f"{{name: {s}, unit: rad}}" for s in names)
    return write_vehicle(f"""
        name: container_seed_{output}
        kind: state-space
        description: seed 7.4 transfer function {output}/delta of the container ship
        source: T. I. Fossen, lecture notes section 7.4 (Son and Nomoto 1981), U = 7.0 m/s
        states: [{states}]
        inputs: [{{name: delta, unit: rad}}]
        A: {_rows(A)}
        B: {_rows(b[:, None])}
        """, name=f"{output}.yaml")


def test_container_heading_vehicle_reproduces_the_seed_polynomials(write_vehicle):
    model = load_model(_vehicle(write_vehicle, YAW_NUM, YAW_DEN, "r", heading=True))
    (resp,) = bode(model, input_name="delta", output_name="psi").responses
    s = 1j * resp.w
    G = np.polyval(YAW_NUM, s) / (s * np.polyval(YAW_DEN, s))
    assert resp.magnitude_db == pytest.approx(20 * np.log10(np.abs(G)), abs=1e-6)
    assert resp.phase_deg[0] == pytest.approx(-90.0, abs=2.0)  # one integrator, K > 0


def test_container_coupled_yaw_low_frequency_constants_from_the_polynomials(write_vehicle):
    model = load_model(_vehicle(write_vehicle, YAW_NUM, YAW_DEN, "r"))
    K_tool, T_tool = low_frequency_gain_and_time(np.asarray(model.linear.A),
                                                 np.asarray(model.linear.B)[:, 0], 0)
    # exact: K = G(0); T = Σ pole time constants − Σ zero time constants (a1/a0 for quadratics)
    K = 0.0024 * 0.0436 * 0.035 / (0.0261 * 0.116 * 0.036)
    T = 1 / 0.0261 + 1 / 0.116 + 0.136 / 0.036 - 1 / 0.0436 - 0.162 / 0.035
    assert K_tool == pytest.approx(K, rel=1e-9)
    assert T_tool == pytest.approx(T, rel=1e-9)
    # The seed's "≈ 0.032(1 + 16.9 s)/(s(1 + 24.0 s)(1 + 9.2 s))" is its decoupled sway–yaw
    # model (seed 7.4: "all interactions are neglected"), not a reduction of this polynomial:
    # K = 0.0336 vs 0.032 and T = 23.1 s vs 16.3 s.
    assert K == pytest.approx(0.0336, abs=5e-5)
    assert T == pytest.approx(23.15, abs=0.01)


def test_container_seed_nomoto_form_agrees_with_the_polynomial_only_to_its_gain(write_vehicle):
    # the factored form as a Nomoto vehicle: same low-frequency slope, gains 0.42 dB apart
    nomoto_path = write_vehicle("""
        name: container_seed_nomoto
        kind: nomoto
        description: seed 7.4 factored yaw model of the container ship
        source: T. I. Fossen, lecture notes section 7.4, U = 7.0 m/s
        main: {L: 175.0, U: 7.0}
        nomoto: {K: 0.032, T1: 24.0, T2: 9.2, T3: 16.9}
        """, name="nomoto.yaml")
    poly = load_model(_vehicle(write_vehicle, YAW_NUM, YAW_DEN, "r", heading=True))
    a = bode(poly, output_name="psi", wmin=1e-5, wmax=1e-3).responses[0]
    b = [r for r in bode(load_model(nomoto_path), output_name="psi", wmin=1e-5, wmax=1e-3).responses
         if r.model == "nomoto-2nd-order"][0]
    gap = a.magnitude_db - b.magnitude_db
    assert gap == pytest.approx(np.full_like(gap, 20 * math.log10(0.03360197 / 0.032)), abs=0.01)


def test_container_roll_mode_matches_the_seed_figures(write_vehicle):
    # ω_roll = 0.189 rad/s, ζ_roll = 0.36 (seed); the polynomial's 0.036 has two digits, which
    # fixes ω only to ±0.0013 rad/s
    model = load_model(_vehicle(write_vehicle, ROLL_NUM, ROLL_DEN, "phi"))
    (sub,) = modes(model).subsystems
    (osc,) = [m for m in sub.modes if len(m.eigenvalues) == 2]
    assert osc.wn == pytest.approx(0.189, abs=0.0013)
    assert osc.zeta == pytest.approx(0.36, abs=0.005)


def test_container_roll_is_non_minimum_phase(write_vehicle):
    # right-half-plane zero z = 0.036 rad/s: the phase falls by 360 deg in all, not by 180
    model = load_model(_vehicle(write_vehicle, ROLL_NUM, ROLL_DEN, "phi"))
    (resp,) = bode(model, output_name="phi", wmin=1e-4, wmax=1e2).responses
    assert resp.phase_deg[0] == pytest.approx(-180.0, abs=1.0)  # K_roll < 0
    assert resp.phase_deg[-1] == pytest.approx(-540.0, abs=1.0)
    dc = np.polyval(ROLL_NUM, 0) / np.polyval(ROLL_DEN, 0)
    assert resp.magnitude_db[0] == pytest.approx(20 * math.log10(abs(dc)), abs=0.01)
