"""`fossen nomoto` and `fossen bode` on the command line: JSON contracts, files, errors."""

from __future__ import annotations

import csv
import io
import json

import pytest

NOMOTO_KEYS = {"vehicle", "speed_mps", "L_m", "second_order", "first_order", "nondimensional",
               "course_stable", "stability_criterion", "poles", "pivot_point", "step_fits"}


def test_nomoto_json_has_the_contract_keys_for_the_mariner(cli):
    res = cli("nomoto", "mariner", "--json")
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert NOMOTO_KEYS <= set(doc)
    assert set(doc["second_order"]) == {"K", "T1", "T2", "T3"}
    assert set(doc["first_order"]) == {"K", "T"}
    assert set(doc["nondimensional"]) == {"K", "T", "T1", "T2", "T3"}
    assert set(doc["pivot_point"]) == {"x_m", "x_over_L"}
    assert doc["second_order"]["K"] == pytest.approx(0.185, abs=0.0005)
    assert doc["pivot_point"]["x_over_L"] == pytest.approx(0.4923, abs=0.00005)
    assert doc["course_stable"] is True
    assert all(len(p) == 2 for p in doc["poles"])
    assert [f["rudder_deg"] for f in doc["step_fits"]] == [5.0, -5.0]
    for f in doc["step_fits"]:
        assert {"rudder_deg", "K", "T", "rms_deg_s"} <= set(f)


def test_nomoto_json_for_the_tanker_vehicle(cli):
    doc = json.loads(cli("nomoto", "oil_tanker_nomoto", "--json").stdout)
    assert doc["course_stable"] is False
    assert doc["stability_criterion"] < 0
    assert doc["pivot_point"] is None and doc["step_fits"] == []
    assert doc["first_order"]["T"] == pytest.approx(-153.7, abs=0.05)
    assert doc["L_m"] == 350.0 and doc["speed_mps"] == 8.1


def test_nomoto_text_says_how_the_fitted_k_differs(cli):
    res = cli("nomoto", "mariner", "--step", "10")
    assert res.exit_code == 0
    assert "course stable" in res.stdout
    assert "+10 deg" in res.stdout and "% lower" in res.stdout
    assert "0.4923 L forward" in res.stdout


def test_nomoto_out_writes_csv_and_png(cli, tmp_path):
    out = tmp_path / "out"
    res = cli("nomoto", "mariner", "--out", out)
    assert res.exit_code == 0
    rows = list(csv.DictReader(io.StringIO((out / "nomoto.csv").read_text())))
    assert {r["rudder_deg"] for r in rows} == {"5", "-5"}
    assert len(rows) == 2 * 401
    last = [r for r in rows if r["rudder_deg"] == "5"][-1]
    assert float(last["t_s"]) == 200.0
    assert float(last["residual_deg_s"]) == pytest.approx(
        float(last["r_sim_deg_s"]) - float(last["r_fit_deg_s"]), abs=1e-9)
    assert (out / "nomoto_fit.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_nomoto_out_for_a_linear_vehicle_writes_the_model_step_responses(cli, tmp_path):
    res = cli("nomoto", "cargo_ship_nomoto", "--out", tmp_path)
    assert res.exit_code == 0
    rows = list(csv.DictReader(io.StringIO((tmp_path / "nomoto.csv").read_text())))
    # r(∞) = K δ: at 200 s the 1st-order model is at 1 − e^(−200/107.3) of it
    K, T, d = 0.185, 107.3, 5.0
    assert float(rows[-1]["r_nomoto1_deg_s"]) == pytest.approx(K * d * (1 - 2.718281828 ** (-200 / T)),
                                                               rel=1e-3)
    assert rows[-1]["r_sim_deg_s"] == ""


def test_nomoto_of_an_aircraft_is_refused_with_exit_2(cli, tmp_path):
    res = cli("nomoto", "b767", "--out", tmp_path / "x")
    assert res.exit_code == 2
    assert "not a ship or Nomoto model" in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()


def test_bode_json_contract(cli):
    res = cli("bode", "cargo_ship_nomoto", "--json")
    assert res.exit_code == 0
    doc = json.loads(res.stdout)
    assert {"vehicle", "responses"} <= set(doc)
    pairs = {(r["input"], r["output"], r["model"]) for r in doc["responses"]}
    assert pairs == {("delta", "r", "nomoto-2nd-order"), ("delta", "r", "nomoto-1st-order"),
                     ("delta", "psi", "nomoto-2nd-order"), ("delta", "psi", "nomoto-1st-order")}
    for r in doc["responses"]:
        assert {"input", "output", "model", "w", "magnitude_db", "phase_deg"} <= set(r)
        assert len(r["w"]) == len(r["magnitude_db"]) == len(r["phase_deg"])
        assert r["w"][0] == pytest.approx(1e-4) and r["w"][-1] == pytest.approx(10.0)


def test_bode_input_output_and_band_options(cli):
    doc = json.loads(cli("bode", "mariner", "--output", "v", "--wmin", "0.001", "--wmax", "1",
                         "--json").stdout)
    assert [(r["input"], r["output"], r["model"]) for r in doc["responses"]] == [("delta", "v", "linear")]
    assert doc["responses"][0]["w"][0] == pytest.approx(1e-3)


@pytest.mark.parametrize("option, name, valid", [
    ("--input", "delta_c", "valid: delta"), ("--output", "q", "valid: v, r, psi")])
def test_bode_unknown_name_lists_the_valid_ones_and_exits_2(cli, tmp_path, option, name, valid):
    res = cli("bode", "mariner", option, name, "--out", tmp_path / "b")
    assert res.exit_code == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and name in lines[0] and valid in lines[0]
    assert not (tmp_path / "b").exists()


def test_bode_bad_band_exits_2(cli):
    res = cli("bode", "b767", "--wmin", "1", "--wmax", "0.1")
    assert res.exit_code == 2 and "wmin" in res.stderr


def test_bode_out_writes_csv_and_png(cli, tmp_path):
    res = cli("bode", "oil_tanker_nomoto", "--out", tmp_path)
    assert res.exit_code == 0
    rows = list(csv.DictReader(io.StringIO((tmp_path / "bode.csv").read_text())))
    assert set(rows[0]) == {"model", "input", "output", "w_rad_s", "magnitude_db", "phase_deg"}
    psi = [r for r in rows if r["output"] == "psi" and r["model"] == "nomoto-2nd-order"]
    assert float(psi[0]["phase_deg"]) == pytest.approx(-269.1, abs=0.1)
    assert (tmp_path / "bode.png").read_bytes()[:4] == b"\x89PNG"


def test_bad_nomoto_file_is_one_line_with_file_and_line(cli, write_vehicle):
    path = write_vehicle("""
        name: bad
        kind: nomoto
        description: both orders given
        source: test
        nomoto:
          K: 0.1
          T: 30.0
          T1: 40.0
          T2: 5.0
        """)
    res = cli("nomoto", path)
    assert res.exit_code == 2
    assert res.stderr.strip() == f"{path}:7: nomoto.T: give T (1st order) or T1, T2, T3 (2nd order), not both"


def test_speed_option_is_refused_by_nomoto_vehicles(cli):
    res = cli("nomoto", "cargo_ship_nomoto", "--speed", "5")
    assert res.exit_code == 2 and "does not take --speed" in res.stderr


def test_complex_sway_yaw_poles_exit_3_for_nomoto_but_bode_still_draws(cli, write_vehicle):
    path = write_vehicle("""
        name: oscillating
        kind: ship-linear
        description: sway-yaw model with complex poles
        source: written by the test
        main: {L: 100.0, U0: 5.0}
        velocities: [v, r]
        M: [[1.0, 0.0], [0.0, 1.0]]
        N: [[0.1, 1.0], [-1.0, 0.1]]
        b: [0.1, -0.05]
        """)
    res = cli("nomoto", path)
    assert res.exit_code == 3
    assert res.stderr.strip() == ("fossen: oscillating: r/δ has complex poles -0.005+0.05j, "
                                  "-0.005-0.05j: no real Nomoto time constants T1, T2")
    doc = json.loads(cli("bode", path, "--json").stdout)
    assert {r["model"] for r in doc["responses"]} == {"linear", "nomoto-1st-order"}
