"""`fossen linearize` of a nonlinear ship: about its approach course (neutral helm)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fossen_cli.analysis.linearize import linearize
from fossen_cli.analysis.steering import steering_model
from fossen_cli.factory import load_model
from fossen_cli.maneuvers.ship import approach, ship_interface


@pytest.mark.parametrize("vehicle", ["mariner", "container"])
def test_ship_linearized_about_its_approach_equilibrium(vehicle):
    model = load_model(vehicle)
    lin = linearize(model)
    assert [s.name for s in lin.subsystems] == ["surge", "steering"]
    steer = next(s for s in lin.subsystems if s.name == "steering")
    assert {"v", "r", "delta"} <= set(steer.state_names)
    names = model.state_names
    # independent check of the sway-yaw block: the rudder-zero Jacobian (steering model)
    # differs from the neutral-helm one only through the small asymmetry helm
    sm = steering_model(model)
    iv, ir = names.index("v"), names.index("r")
    A = lin.A
    A2 = sm.A[np.ix_([sm.index("v"), sm.index("r")], [sm.index("v"), sm.index("r")])]
    np.testing.assert_allclose(A[np.ix_([iv, ir], [iv, ir])], A2, rtol=0.05, atol=1e-6)


def test_mariner_neutral_helm_makes_the_rhs_vanish(cli):
    doc = json.loads(cli("linearize", "mariner", "--json").stdout)
    assert "neutral helm -1.108 deg" in doc["jacobian"]
    model = load_model("mariner")
    app = approach(ship_interface(model, "test"))
    xdot = model.f(0.0, app.x0, app.u0)
    dynamic = [model.state_names.index(n) for n in ("u", "v", "r", "delta")]
    assert np.max(np.abs(xdot[dynamic])) < 1e-10
    assert abs(xdot[model.state_names.index("psi")]) < 1e-12
