"""The muscle-driven NLP through the compiled-NLP cache (issue 14 part 9): its key says
what shapes it, and the compiled NLP gives the plan the in-process one gives."""
import dataclasses

import pytest
import yaml

from planner.inputs.settings import PlanSettings
from planner.inputs.subject import Subject
from planner.model.arm import ArmModel
from planner.muscles.arm import MuscleArm
from planner.muscles.catalogue import MuscleSet, load_muscles
from planner.ocp import solver_cache
from planner.problems import muscle_terms
from planner.problems.kind import solve_once
from planner.problems.muscle_arm import MuscleOneArm, MuscleProblem, muscle_nlp_key
from tests.conftest import EXAMPLES

# Few muscles: the compiled code's size grows with the muscles, not with the mesh.
FEW = ("DELT1", "PECM1", "TRIlong")


def loaded_subject():
    data = yaml.safe_load((EXAMPLES / "loaded-shoulder-pain.yaml").read_text())
    return Subject.from_mapping(data)


def few_muscles(arm: ArmModel, names=FEW) -> MuscleArm:
    full = load_muscles()
    subset = MuscleSet(tuple(full[n] for n in names), full.girdle, full.source)
    return MuscleArm.build(arm.subject, arm.pin_model, arm.layout, muscles=subset)


def actuation(muscles: MuscleArm, nq: int) -> muscle_terms.MuscleActuation:
    return muscle_terms.MuscleActuation(muscles.functions, len(muscles.names), nq,
                                        len(muscles.paths), len(muscles.props))


class FewMuscles(MuscleOneArm):
    """The muscle-driven arm with FEW muscles, its NLP built or loaded as asked."""

    def __init__(self, muscles: MuscleArm, use_cache: bool):
        super().__init__()
        self.muscles, self.use_cache = muscles, use_cache

    def problem(self, arm, settings):
        weights = muscle_terms.plan_weights(arm.subject, settings)
        present = tuple(t for t in muscle_terms.LOAD_TERMS if weights.get(t, 0.0))
        self.built = MuscleProblem(arm.dynamics, actuation(self.muscles, arm.nq),
                                   settings.intervals, settings.scheme,
                                   settings.max_iterations, present, use_cache=self.use_cache)
        return self.built

    def context(self, subject, arm, settings, yaw_guess_rad=None):
        ctx = super().context(subject, arm, settings, yaw_guess_rad)
        return dataclasses.replace(ctx, muscles=self.muscles)


@pytest.fixture(scope="module")
def arm():
    return ArmModel.build(loaded_subject(), "C", "anatomical")


def key(arm, muscles, intervals=100, load_terms=("shoulder_load",)):
    return muscle_nlp_key(arm.dynamics, actuation(muscles, arm.nq), intervals,
                          "hermite-simpson", 3000, load_terms)


def test_the_key_follows_what_shapes_the_nlp(arm):
    few = few_muscles(arm)
    assert key(arm, few) == key(arm, few_muscles(arm))       # the same expressions again
    assert key(arm, few) != key(arm, few, intervals=50)
    assert key(arm, few) != key(arm, few, load_terms=("elbow_load",))
    assert key(arm, few) != key(arm, few_muscles(arm, FEW[:2]))
    # The still start (max-load's lift, planner.problems.still_ends) is another NLP.
    assert key(arm, few) != muscle_nlp_key(arm.dynamics, actuation(few, arm.nq), 100,
                                           "hermite-simpson", 3000, ("shoulder_load",), True)
    # Another subject of the same shape shares it: its numbers are parameters.
    other = ArmModel.build(dataclasses.replace(loaded_subject(), upper_arm_m=0.29,
                                               body_mass_kg=90.0), "C", "anatomical")
    assert key(other, few_muscles(other)) == key(arm, few)


@pytest.mark.skipif(solver_cache.compiler() is None, reason="no C compiler on this machine")
def test_the_compiled_muscle_nlp_gives_the_in_process_plan(arm, tmp_path, monkeypatch):
    monkeypatch.setenv(solver_cache.CACHE_ENV, str(tmp_path / "cache"))
    settings = PlanSettings(model="C", inertia="anatomical", actuation="muscle", intervals=6,
                            starts=1, refine=False)
    subject, few = loaded_subject(), few_muscles(arm)
    in_process = FewMuscles(few, use_cache=True)       # nothing compiled yet: built here
    built = solve_once(in_process, subject, settings)
    assert built.solver["nlp_compiled"] is False
    assert in_process.built.compile(optimize=0).exists()
    compiled = FewMuscles(few, use_cache=True)
    loaded = solve_once(compiled, subject, settings)
    assert loaded.solver["nlp_compiled"] is True
    assert loaded.solver["iterations"] == built.solver["iterations"]
    assert loaded.objective == pytest.approx(built.objective, rel=1e-10)
    for name, value in built.cost_terms.items():
        assert loaded.cost_terms[name] == pytest.approx(value, rel=1e-8, abs=1e-12)


def test_cache_warm_compiles_the_nlp_a_muscle_plan_uses(tmp_path, monkeypatch, capsys):
    """`plan-lift cache warm --actuation muscle --subject S` names the key of the NLP a
    plan of S builds (its protected joint's load terms on): a sound library under that
    key is found, not compiled again."""
    from cli.main import EXIT_OK, main
    from planner.problems.muscle_arm import MUSCLE_ARM, muscle_problem
    monkeypatch.setenv(solver_cache.CACHE_ENV, str(tmp_path / "cache"))
    settings = PlanSettings(model="C", actuation="muscle", intervals=4)
    arm = ArmModel.build(loaded_subject(), "C", settings.inertia, settings.exercise)
    keys = []

    class NotBuilt(Exception):
        pass

    def record(key, ocp, level, **options):   # the key the plan asks for; no build (~30 s)
        keys.append(key)
        raise NotBuilt
    monkeypatch.setattr(solver_cache, "load_or_build", record)
    muscle_problem.cache_clear()
    with pytest.raises(NotBuilt):
        MUSCLE_ARM.problem(arm, settings)
    monkeypatch.undo()
    monkeypatch.setenv(solver_cache.CACHE_ENV, str(tmp_path / "cache"))
    library = solver_cache.library_path(keys[0], 0)
    library.parent.mkdir(parents=True)
    library.write_bytes(b"stands in for a compiled library")
    solver_cache.digest_path(library).write_text(solver_cache._sha256(library) + "\n")
    assert main(["cache", "warm", "--actuation", "muscle", "--subject",
                 str(EXAMPLES / "loaded-shoulder-pain.yaml"), "--intervals", "4",
                 "--optimize", "0"]) == EXIT_OK
    assert f"already compiled: {library}" in capsys.readouterr().out
