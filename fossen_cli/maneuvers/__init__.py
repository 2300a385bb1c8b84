"""Maneuvers: scripted simulations of a model (zigzag, turning circle, steps, ...).

All of them integrate through :func:`fossen_cli.maneuvers.simulate.simulate`. The
``run_*`` functions are what the CLI calls: options in the units users type (deg, s,
m/s), checked, the model loaded, the maneuver run.
"""

from __future__ import annotations

__all__ = ["maneuver_model", "run_zigzag", "run_turn", "ZIGZAG_RUDDER_DEG", "ZIGZAG_HEADING_DEG",
           "ZIGZAG_DURATION_S", "TURN_RUDDER_DEG", "TURN_DURATION_S"]

# defaults of the tests, used by the functions below, the jobs and the CLI alike
ZIGZAG_RUDDER_DEG = 20.0
ZIGZAG_HEADING_DEG = 20.0
ZIGZAG_DURATION_S = 600.0
TURN_RUDDER_DEG = 35.0
TURN_DURATION_S = 700.0


def maneuver_model(vehicle, speed_mps: float | None, maneuver: str):
    """The model of ``vehicle`` (file name, Vehicle or Model) for ``maneuver``, at approach
    speed ``speed_mps`` (m/s) if given.

    Raises InputError for a bad speed or a kind that cannot maneuver.
    """
    from fossen_cli.jobs import model_of
    from fossen_cli.maneuvers.history import check_positive
    from fossen_cli.maneuvers.ship import ship_interface

    if speed_mps is not None:
        check_positive(speed_mps, "--speed", "m/s")
    model = model_of(vehicle)
    ship_interface(model, maneuver)  # a kind that cannot maneuver says so before --speed is tried
    return model if speed_mps is None else model_of(vehicle, speed=speed_mps)


def run_zigzag(vehicle, rudder_deg: float = ZIGZAG_RUDDER_DEG, heading_deg: float = ZIGZAG_HEADING_DEG,
               duration_s: float = ZIGZAG_DURATION_S, speed_mps: float | None = None):
    """``fossen zigzag``: an A/B zigzag of a vehicle file (see :func:`maneuvers.zigzag.zigzag`)."""
    from fossen_cli.maneuvers.history import check_angle, check_positive
    from fossen_cli.maneuvers.zigzag import zigzag

    rudder = check_angle(rudder_deg, "--rudder", 0.0, 90.0, signed=True)
    heading = check_angle(heading_deg, "--heading", 0.0, 90.0, signed=False)
    check_positive(duration_s, "--duration", "s")
    return zigzag(maneuver_model(vehicle, speed_mps, "zigzag"), rudder, heading, duration_s)


def run_turn(vehicle, rudder_deg: float = TURN_RUDDER_DEG, duration_s: float = TURN_DURATION_S,
             speed_mps: float | None = None):
    """``fossen turn``: a turning circle of a vehicle file (see :func:`maneuvers.turning.turning_circle`)."""
    from fossen_cli.maneuvers.history import check_angle, check_positive
    from fossen_cli.maneuvers.turning import turning_circle

    rudder = check_angle(rudder_deg, "--rudder", 0.0, 90.0, signed=True)
    check_positive(duration_s, "--duration", "s")
    return turning_circle(maneuver_model(vehicle, speed_mps, "turning circle"), rudder, duration_s)
