# The bundled fleet: every bundled vehicle with every analysis that applies to it, judged by
# the matching standard. `fossen report batches/fleet.yaml --out report` (see README, CI use).
name: fleet
description: Bundled vehicles, modal analysis judged by MIL-F-8785C (ships join with their maneuvers)
runs:
  # Boeing 767 at 35 000 ft cruise: class III (large, heavy, low-manoeuvrability airplane),
  # category B (cruise is the non-terminal flight phase of gradual manoeuvres).
  - vehicle: b767.yaml
    analyses: {modes: {}}
    criteria:
      mil-f-8785c: {mil_class: III, flight_phase: B}
  # F-16 lateral model at 502 ft/s, Mach 0.45 (low altitude): class IV (high-manoeuvrability
  # airplane), category A: a fighter at this low-altitude condition flies rapid manoeuvring
  # and precision tracking (air combat, ground attack), the phase its yaw damper is designed
  # for. The model has the servos and washout but no closed loop: bare-airframe modes.
  - vehicle: f16_lateral.yaml
    analyses: {modes: {}}
    criteria:
      mil-f-8785c: {mil_class: IV, flight_phase: A}
