"""``reproduce film`` (:mod:`antiresonance.reproduce.film`): its verdict on the paper's conclusion, from the rows
it tabulates (the run-ups themselves are tested in tests/analysis/test_film_runup.py; the whole study takes about
1.5 min, ``antiresonance reproduce film --out DIR``)."""

from antiresonance.reproduce.film import holds, markdown


def _rows(changes):
    return [{"variant": "a", "eps": eps, "law": "nonlinear moving pads", "d0_over_c": [0.03, 0.04],
             "peak_m": 60e-6 * (1 + c / 100), "change_percent": c, "sideband_m": None, "sideband_speed_rad_s": None,
             "min_film_m": 3e-5, "max_eccentricity_ratio": 0.8} for eps, c in changes.items()]


PAPER = {0.4: -11.0, 0.8: -50.0}


def test_conclusion_holds_only_when_the_peak_falls_as_eps_grows():
    assert holds(_rows({0.4: -12.0, 0.8: -45.0}), PAPER).startswith("holds")
    assert holds(_rows({0.4: +1.8, 0.8: +7.1}), PAPER).startswith("does not hold")
    assert holds(_rows({0.4: -20.0, 0.8: -10.0}), PAPER).startswith("does not hold")  # falls, less at the larger ε
    assert "(paper no number)" in holds(_rows({0.4: -1.0, 0.8: -60.0}), {0.4: None, 0.8: -70.0})


def test_markdown_names_every_law_and_the_verdict():
    result = {"rows": _rows({0.4: -12.0, 0.8: -45.0}), "loads_N": [[-27000.0, 0.0], [-27000.0, 0.0]],
              "omega_ex_rad_s": 942.2, "omega0_rad_s": 319.4, "peak_output": "midspan_y",
              "paper_percent": {"0.4": -11.0, "0.8": -50.0},
              "unmodulated": {"linear": {"peak_m": 6e-5}, "nonlinear": {"peak_m": 6e-5}}}
    text = markdown({"a": result})
    assert "| a | 0.8 | nonlinear moving pads |" in text and "not reached" in text
    assert "The paper's conclusion on the real bearing holds" in text
