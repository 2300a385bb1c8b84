"""Ship modes (naming rule 8): the steering poles are Nomoto's -1/T1 and -1/T2 (seed table)."""

from __future__ import annotations

import math

import pytest

from fossen_cli.analysis.linearize import model_for_modes
from fossen_cli.analysis.modes import modes
from fossen_cli.factory import load_model


def _modes(name):
    model, _ = model_for_modes(load_model(name))
    return modes(model)


@pytest.mark.parametrize("vehicle, T1, T2", [
    ("mariner", 118.0, 7.8),           # nonlinear hull, linearized by the tool (seed cargo-ship row)
    ("cargo_ship_nomoto", 118.0, 7.8),
])
def test_ship_steering_poles_match_seed_nomoto_table(vehicle, T1, T2):
    r = _modes(vehicle)
    assert r.mode("yaw").time_constant_s == pytest.approx(T1, abs=0.05)
    assert r.mode("sway").time_constant_s == pytest.approx(T2, abs=0.05)
    assert r.mode("yaw").stable and r.mode("integrator").wn == pytest.approx(0.0, abs=1e-12)


def test_course_unstable_tanker_yaw_mode_doubles():
    yaw = _modes("oil_tanker_nomoto").mode("yaw")
    assert not yaw.stable
    assert yaw.time_to_double_s == pytest.approx(124.1 * math.log(2), abs=0.05)
    assert "course unstable" in yaw.note


def test_user_ship_linear_file_modes(write_vehicle):
    path = write_vehicle("""
        name: test-hull
        kind: ship-linear
        description: a sway-yaw hull written in the test
        source: test
        main: {L: 100.0, U0: 5.0}
        velocities: [v, r]
        M: [[0.02, 0.0], [0.0, 0.001]]
        N: [[0.02, 0.004], [0.002, 0.002]]
        b: [0.003, -0.0015]
        """)
    r = _modes(str(path))
    names = sorted(m.name for s in r.subsystems for m in s.modes)
    assert names == ["integrator", "sway", "yaw"]
    # det(N) > 0 with this M: both sway-yaw poles stable; poles of -M^-1 N in time unit L/U
    import numpy as np

    lam = np.sort(np.linalg.eigvals(-np.linalg.solve([[0.02, 0.0], [0.0, 0.001]],
                                                     [[0.02, 0.004], [0.002, 0.002]])).real) * 5.0 / 100.0
    assert r.mode("sway").eigenvalues[0].real == pytest.approx(lam[0], rel=1e-9)
    assert r.mode("yaw").eigenvalues[0].real == pytest.approx(lam[1], rel=1e-9)
