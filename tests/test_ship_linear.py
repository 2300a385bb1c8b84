"""The linear sway–yaw(–roll) kind in the prime system (mariner.md "Linear part") and the
steering model obtained by linearizing a nonlinear ship: two independent routes to the
same numbers."""

from __future__ import annotations

import numpy as np
import pytest

from fossen_cli.analysis.nomoto import nomoto
from fossen_cli.analysis.steering import steering_model
from fossen_cli.errors import VehicleFileError
from fossen_cli.factory import load_model
from fossen_cli.vehicles import load_vehicle


def _num(v: float) -> str:
    return f"{v:.14e}"  # with a decimal point: YAML 1.1 reads '9e-05' as text


def _vector(values) -> str:
    return "[" + ", ".join(_num(v) for v in values) + "]"


def _matrix(rows) -> str:
    return "[" + ", ".join(_vector(row) for row in rows) + "]"


def mariner_linear_prime() -> dict:
    """M, N, b of mariner.md's linear part, built from the bundled nonlinear file's data."""
    d = load_vehicle("mariner").data
    k = d["coefficient_scale"]
    m, Iz, xG = d["mass"]["m"], d["mass"]["Iz"], d["mass"]["xG"]
    am = {n: v * k for n, v in d["added_mass"].items()}
    h = {n: v * k for n, v in d["hydrodynamics"].items()}
    M = [[m - am["Yvdot"], m * xG - am["Yrdot"]], [m * xG - am["Nvdot"], Iz - am["Nrdot"]]]
    N = [[-h["Yv"], -h["Yr"]], [-h["Nv"], -h["Nr"]]]
    b = [h["Yd"], h["Nd"]]
    return {"L": d["main"]["L"], "U0": d["main"]["U0"], "M": M, "N": N, "b": b,
            "sign": d["rudder"]["sign"]}


def _linear_file(write_vehicle, p: dict, extra_velocity: str = "", G=None, name="ship.yaml"):
    vel = "[v, r" + (f", {extra_velocity}" if extra_velocity else "") + "]"
    g_line = f"G: {_vector(G)}\n        " if G is not None else ""
    return write_vehicle(f"""
        name: linear_ship
        kind: ship-linear
        description: linear sway-yaw model written by the test
        source: mariner.md linear part, numbers from the bundled mariner.yaml
        main: {{L: {p['L']}, U0: {p['U0']}}}
        velocities: {vel}
        M: {_matrix(p['M'])}
        N: {_matrix(p['N'])}
        b: {_vector(p['b'])}
        {g_line}rudder: {{sign: {p['sign']:g}}}
        """, name=name)


def test_linear_kind_in_prime_form_reproduces_seed_cargo_ship_row(write_vehicle):
    r = nomoto(load_model(_linear_file(write_vehicle, mariner_linear_prime())))
    c = r.constants
    assert c.K == pytest.approx(0.185, abs=0.0005)
    assert c.T1 == pytest.approx(118.0, abs=0.05)
    assert c.T2 == pytest.approx(7.8, abs=0.05)
    assert c.T3 == pytest.approx(18.5, abs=0.05)
    assert r.pivot_x_over_L == pytest.approx(0.4923, abs=0.00005)
    assert r.step_fits == ()


def test_linearized_nonlinear_mariner_equals_the_prime_linear_model(write_vehicle):
    # prime-form conversion (ship-linear) and central differences of the Abkowitz model
    lin = steering_model(load_model(_linear_file(write_vehicle, mariner_linear_prime())))
    jac = steering_model(load_model("mariner"))
    assert lin.state_names == jac.state_names == ["v", "r", "psi"]
    assert jac.A == pytest.approx(lin.A, rel=1e-6, abs=1e-12)
    assert jac.B == pytest.approx(lin.B, rel=1e-6, abs=1e-12)
    assert jac.origin.startswith("ship-abkowitz linearized")


def test_positive_rudder_turns_to_starboard_in_both_forms(write_vehicle):
    for model in (load_model("mariner"), load_model(_linear_file(write_vehicle, mariner_linear_prime()))):
        assert nomoto(model).constants.K > 0


def test_speed_option_rescales_the_prime_model(write_vehicle):
    path = _linear_file(write_vehicle, mariner_linear_prime())
    a = nomoto(load_model(path)).constants
    b = nomoto(load_model(path, speed=2 * 7.7175)).constants
    assert b.T1 == pytest.approx(a.T1 / 2, rel=1e-9)
    assert b.K == pytest.approx(a.K * 2, rel=1e-9)


def _roll_prime(coupling: float) -> tuple[dict, list]:
    """Mariner sway–yaw with a roll degree of freedom appended (synthetic roll data)."""
    p = mariner_linear_prime()
    M = np.zeros((3, 3))
    M[:2, :2] = p["M"]
    M[2, 2] = 1.0e-5
    N = np.zeros((3, 3))
    N[:2, :2] = p["N"]
    N[2, 2] = 2.0e-6
    N[2, 0] = coupling * 3.0e-5   # heel moment from sway
    N[0, 2] = coupling * 1.0e-5   # sway force from roll rate
    G = [coupling * 4.0e-5, coupling * 3.0e-5, 8.0e-6]  # roll restoring, with coupling into Y, N
    b = list(p["b"]) + [coupling * -0.5e-5]
    return {**p, "M": M.tolist(), "N": N.tolist(), "b": b}, G


def test_roll_model_without_coupling_has_the_sway_yaw_nomoto(write_vehicle):
    p, G = _roll_prime(0.0)
    r = nomoto(load_model(_linear_file(write_vehicle, p, "p", G)))
    plain = nomoto(load_model(_linear_file(write_vehicle, mariner_linear_prime(), name="plain.yaml")))
    assert r.constants.T1 == pytest.approx(plain.constants.T1, rel=1e-9)
    assert r.coupled_K == pytest.approx(plain.constants.K, rel=1e-9)
    assert r.coupled_T == pytest.approx(plain.constants.T, rel=1e-9)
    assert len(r.poles) == 4  # v, r, p, phi


def test_roll_coupled_steady_turn_matches_the_prime_equations(write_vehicle):
    p, G = _roll_prime(1.0)
    model = load_model(_linear_file(write_vehicle, p, "p", G))
    r = nomoto(model)
    # steady turn in the prime system: N ν' + G φ = b δ with p' = 0 (solve for v', r', φ)
    N, b = np.array(p["N"]), np.array(p["b"]) * p["sign"]
    Aeq = np.column_stack([N[:, 0], N[:, 1], np.array(G)])
    v1, r1, phi1 = np.linalg.solve(Aeq, b)
    L, U = p["L"], p["U0"]
    assert r.coupled_K == pytest.approx(r1 * U / L, rel=1e-6)
    assert r.pivot_x_m == pytest.approx(-(v1 * U) / (r1 * U / L), rel=1e-6)
    assert r.pivot_x_over_L != pytest.approx(0.4923, abs=1e-3)  # roll moves the pivot point
    # the reduced 2nd-order model keeps the coupled steady turn (K = G(0)), unlike the
    # decoupled sway–yaw block, whose K ignores roll
    A2 = np.asarray(model.linear.A)[:2, :2]
    b2 = np.asarray(model.linear.B)[:2, 0]
    decoupled_K = -np.linalg.solve(A2, b2)[1]
    assert r.constants.K == pytest.approx(r.coupled_K, rel=1e-9)
    assert decoupled_K != pytest.approx(r.coupled_K, rel=1e-3)
    assert "reduced to 2nd order" in r.origin


def test_ship_linear_rejects_bad_shapes_with_file_and_line(write_vehicle):
    p = mariner_linear_prime()
    p["N"] = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]
    path = _linear_file(write_vehicle, p)
    with pytest.raises(VehicleFileError) as exc:
        load_model(path)
    assert str(exc.value).startswith(f"{path}:")
    assert "N" in str(exc.value) and "expected 2x2" in str(exc.value)


def test_ship_linear_without_yaw_rate_is_refused(write_vehicle):
    path = write_vehicle("""
        name: bad
        kind: ship-linear
        description: no yaw rate
        source: test
        main: {L: 100.0, U0: 5.0}
        velocities: [v, p]
        M: [[1.0, 0.0], [0.0, 1.0]]
        N: [[1.0, 0.0], [0.0, 1.0]]
        b: [1.0, 1.0]
        """)
    with pytest.raises(VehicleFileError, match="velocities: must contain 'r'"):
        load_model(path)


def test_container_nomoto_reduction_keeps_the_coupled_steady_turn():
    # the roll pole pair nearly cancels against a zero pair in r/δ: the reduced model's K is
    # G(0) and its first-order T is within 1 % of the exact low-frequency T = -G'(0)/G(0)
    r = nomoto(load_model("container"), duration_s=50.0)
    assert r.constants.K == pytest.approx(r.coupled_K, rel=1e-9)
    assert r.constants.K > 0 and r.course_stable
    assert r.constants.T == pytest.approx(r.coupled_T, rel=0.01)
    assert r.constants.T1 > r.constants.T2 > 0
