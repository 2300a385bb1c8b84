"""The mode-naming rule and the mode figures on vehicle files written inside the tests."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from test_vehicle_files import GOOD, SS

from fossen_cli.analysis.modes import modes
from fossen_cli.factory import load_model


def _names(result, subsystem):
    return sorted(m.name for s in result.subsystems if s.name == subsystem for m in s.modes)


def test_user_jet_modes_named_and_figures_match_python_control_damp(write_vehicle):
    model = load_model(write_vehicle(GOOD))
    result = modes(model)
    assert _names(result, "longitudinal") == ["phugoid", "short-period"]
    assert _names(result, "lateral") == ["dutch-roll", "roll", "spiral"]
    # python-control's damp() is an independent computation of wn and zeta
    wn, zeta, poles = control.damp(model.linear, doprint=False)
    for sub in result.subsystems:
        for m in sub.modes:
            for lam in m.eigenvalues:
                k = int(np.argmin(np.abs(poles - lam)))
                assert abs(poles[k] - lam) < 1e-9
                assert m.wn == pytest.approx(wn[k], rel=1e-12)
                assert m.zeta == pytest.approx(zeta[k], rel=1e-12)


def test_periods_and_times_follow_their_definitions(write_vehicle):
    result = modes(load_model(write_vehicle(GOOD)))
    ph = result.mode("phugoid")
    lam = ph.eigenvalues[0]
    assert ph.eigenvalues[1] == pytest.approx(np.conj(lam))
    assert ph.natural_period_s == pytest.approx(2 * math.pi / abs(lam))
    assert ph.period_s == pytest.approx(2 * math.pi / abs(lam.imag))
    assert ph.time_constant_s == pytest.approx(1 / abs(lam.real))
    assert ph.time_to_half_s == pytest.approx(math.log(2) / abs(lam.real))
    assert ph.time_to_double_s is None and ph.stable
    roll = result.mode("roll")
    assert roll.natural_period_s is None and roll.period_s is None
    assert roll.zeta == pytest.approx(1.0)


def test_unstable_spiral_reports_time_to_double(write_vehicle):
    # L_r large: L_beta N_r - L_r N_beta < 0, the classical spiral-divergence condition
    result = modes(load_model(write_vehicle(GOOD.replace("L_r: 0.3", "L_r: 1.5"))))
    spiral = result.mode("spiral")
    lam = spiral.eigenvalues[0].real
    assert lam > 0 and not spiral.stable
    assert spiral.time_to_half_s is None
    assert spiral.time_to_double_s == pytest.approx(math.log(2) / lam)
    assert spiral.zeta == pytest.approx(-1.0)


def test_large_negative_M_u_splits_the_phugoid_into_the_tuck_mode(write_vehicle):
    # seed 2.10: a large Mu turns the phugoid into two real roots, one unstable
    result = modes(load_model(write_vehicle(GOOD.replace("M_u: 0.0", "M_u: -0.01"))))
    tuck = [m for m in result.subsystems[0].modes if m.name == "tuck"]
    assert len(tuck) == 2
    assert sorted(np.sign(m.eigenvalues[0].real) for m in tuck) == [-1, 1]
    assert result.mode("short-period").eigenvalues[0].imag != 0


def test_cg_behind_neutral_point_gives_third_oscillatory_mode(write_vehicle):
    # seed 2.10: M_alpha > 0 (statically unstable); a phugoid root and a short-period root pair up
    result = modes(load_model(write_vehicle(GOOD.replace("M_alpha: -4.0", "M_alpha: 0.5"))))
    names = _names(result, "longitudinal")
    assert names == ["phugoid", "short-period", "third-oscillatory"]
    third = result.mode("third-oscillatory")
    assert len(third.eigenvalues) == 2


def test_degree_file_gives_the_same_model_as_radian_file(write_vehicle):
    # every angle-related derivative converted by the physics of what it connects
    k = 180.0 / math.pi
    deg = (GOOD.replace("angle: rad", "angle: deg")
           .replace("X_alpha: 20.0", f"X_alpha: {20.0 / k!r}")
           .replace("Z_alpha: -800.0", f"Z_alpha: {-800.0 / k!r}")
           .replace("Y_beta: -70.0", f"Y_beta: {-70.0 / k!r}")
           .replace("M_delta_e: -3.0", "M_delta_e: -3.0"))
    a = load_model(write_vehicle(GOOD, "rad.yaml")).linear
    b = load_model(write_vehicle(deg, "deg.yaml")).linear
    np.testing.assert_allclose(b.A, a.A, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(b.B, a.B, rtol=1e-12, atol=1e-15)


def test_actuators_add_servo_states_labelled_actuator(write_vehicle):
    # limits in the file's angle unit (deg here), the model computes in rad
    text = GOOD.replace("angle: rad", "angle: deg") + """
actuators:
  - {input: delta_e, time_constant: 0.05, limits: [-25, 25], rate_limit: 60}
  - {input: delta_r, time_constant: 0.1}
"""
    model = load_model(write_vehicle(text))
    assert "delta_e" in model.state_names and "delta_r" in model.state_names
    assert "delta_e_cmd" in model.input_names and "delta_a" in model.input_names
    servo = model.state("delta_e")
    assert servo.role == "actuator"
    assert servo.limits == pytest.approx((-25 * math.pi / 180, 25 * math.pi / 180))
    result = modes(model)
    acts = sorted(m.eigenvalues[0].real for s in result.subsystems for m in s.modes
                  if m.name == "actuator")
    assert acts == pytest.approx([-20.0, -10.0])
    assert _names(result, "lateral").count("dutch-roll") == 1


def test_state_space_quantity_maps_custom_names(write_vehicle):
    text = SS.replace("{name: beta, unit: rad}", "{name: sideslip, unit: rad, quantity: beta}")
    text = text.replace("{name: r, unit: rad/s}", "{name: yawrate, unit: rad/s, quantity: r}")
    result = modes(load_model(write_vehicle(text)))
    assert _names(result, "model") == ["dutch-roll"]


def test_states_of_unknown_meaning_are_unidentified(write_vehicle):
    text = SS.replace("{name: beta, unit: rad}", "{name: a1, unit: m}")
    text = text.replace("{name: r, unit: rad/s}", "{name: a2, unit: m}")
    result = modes(load_model(write_vehicle(text)))
    assert _names(result, "model") == ["unidentified"]


def test_defective_eigenvectors_are_not_named(write_vehicle):
    text = SS.replace("A: [[-0.3, -1.0], [4.0, -0.5]]", "A: [[-1.0, 1.0], [0.0, -1.0]]")
    result = modes(load_model(write_vehicle(text)))
    assert _names(result, "model") == ["unidentified", "unidentified"]
