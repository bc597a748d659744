"""The plan summary's small lines: what a build cost and how close the bar came to the chest."""
from cli.summary import build_line, chest_line


def test_the_build_line_shows_the_first_build_not_a_reused_one():
    # A later start reuses the process's arm model and NLP: its own build times are ~0.
    solver = {"model_build_s": 0.0, "nlp_build_s": 0.0, "model_first_build_s": 0.41,
              "nlp_first_build_s": 1.73, "nlp_compiled": False}
    assert build_line(solver) == "model built in 0.41 s, NLP built in 1.73 s, once per process"
    solver["nlp_compiled"] = True
    assert "NLP loaded compiled in 1.73 s" in build_line(solver)


def test_a_plan_without_first_build_times_keeps_its_own():
    assert build_line({"model_build_s": 0.2, "nlp_build_s": 0.5}).startswith(
        "model built in 0.20 s, NLP built in 0.50 s")


def _chest(lowest_m):
    return {"contact": "start", "chest_depth_m": 0.08, "start_bar_above_chest_m": 0.0,
            "lowest_bar_above_chest_m": lowest_m}


def test_the_chest_bound_met_to_the_solvers_tolerance_is_not_minus_zero():
    assert "lowest 0.00 cm above it" in chest_line(_chest(-3e-9))


def test_a_bar_through_the_chest_still_shows_its_sign():
    assert "lowest -0.50 cm above it" in chest_line(_chest(-0.005))
