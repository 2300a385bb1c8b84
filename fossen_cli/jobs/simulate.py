"""The ``simulate`` job: satellite attitude regulation (or torque-free motion)."""

from __future__ import annotations

from fossen_cli.jobs import Analysis, JobResult, model_of
from fossen_cli.vehicles.schema import Boolean, Number, Vector

__all__ = ["run_simulate", "ANALYSIS"]


def run_simulate(vehicle, *, files: bool = True, attitude=None, rates=None, duration: float | None = None,
                 free: bool = False) -> JobResult:
    """Attitude run from ``attitude`` (roll, pitch, yaw deg) and ``rates`` (deg/s).

    Defaults come from the vehicle file's ``simulation`` section. Returns the
    ``fossen simulate --json`` document, its text and (``files``) ``attitude.csv`` and
    ``attitude.png``.
    """
    from fossen_cli.maneuvers.attitude import attitude_run
    from fossen_cli.output.attitude import attitude_csv, attitude_json, attitude_png, attitude_text
    from fossen_cli.units import rad

    run = attitude_run(model_of(vehicle), None if attitude is None else [rad(a) for a in attitude],
                       None if rates is None else [rad(r) for r in rates], duration, controlled=not free)
    out = {"attitude.csv": attitude_csv(run), "attitude.png": attitude_png(run)} if files else {}
    return JobResult(attitude_json(run), attitude_text(run), out)


ANALYSIS = Analysis(
    name="simulate",
    run=run_simulate,
    kinds=("satellite",),
    options={"attitude": Vector(required=False, length=3), "rates": Vector(required=False, length=3),
             "duration": Number(required=False, positive=True), "free": Boolean(required=False)},
    headline=lambda doc: {"final_error_deg": doc["final_error_deg"],
                          "settling_time_s": doc["settling_time_s"]},
    description="satellite attitude run: quaternion PD regulation or torque-free motion",
)
