"""cabto's learner as an action-model learner: IPC domains with opaque names, learned through the
example plugin's symbolic world (benchmarks/bench_aml.py compares it with the published learners)."""

import pytest

from cabto.core import Atom
from cabto.evaluation.aml import learn, model_differences, opaque_world, same_up_to_renaming
from cabto.lm.bindings import spread_bindings

from conftest import IPC


def test_the_opaque_world_keeps_no_word_of_the_domain():
    w = opaque_world(IPC / "gripper", train=2)
    text = (IPC / "gripper" / "domain.pddl").read_text().lower()
    names = ([p.name for p in w.taskset.predicates] + [s.name for s in w.domain.schemas]
             + [o.name for o in w.taskset.objects] + [t for t, _ in w.taskset.types.parents])
    assert all(len(n) <= 4 and n[0] in "paotc" and n[1:].isdigit() for n in names), names
    assert not any(word in " ".join(names) for word in ("ball", "room", "pick", "carry", "free"))
    assert "carry" in text  # (the source did have words)
    assert "gripper" not in (w.taskset.name + w.domain.name).lower()  # nor do the names of the set and domain
    # two problems side by side: one goal each, their objects apart, the other problems held out
    assert len(w.taskset.goals) == 2 and len(w.heldout) == 2
    assert not {o.name for o in w.heldout[0].objects} & {o.name for o in w.taskset.objects}


def test_a_learned_domain_that_differs_is_told_apart():
    w = opaque_world(IPC / "blocks", train=1, heldout=0)
    truth = w.domain
    assert same_up_to_renaming(truth.schemas, truth)
    s = truth.schemas[0]
    weaker = [x if x is not s else type(s)(s.name, s.parameters, frozenset(list(s.pre)[1:]), s.add, s.delete)
              for x in truth.schemas]
    assert model_differences(weaker, truth) and model_differences(truth.schemas[1:], truth)
    renamed = {p.name: f"?z{i}" for i, p in enumerate(s.parameters)}

    def sub(atoms):
        return frozenset(Atom(a.predicate, tuple(renamed.get(x, x) for x in a.args)) for a in atoms)

    same = type(s)(s.name, tuple(type(p)(renamed[p.name], p.type) for p in s.parameters), sub(s.pre), sub(s.add),
                   sub(s.delete))
    assert same_up_to_renaming([same, *truth.schemas[1:]], truth)  # parameter names do not matter


def test_bindings_are_spread_over_every_object_not_the_first_few():
    objs = [f"o{i}" for i in range(18)]
    out = spread_bindings([objs] * 3, 400, set(), "salt")
    assert len(out) == 400 and len({b[0] for b in out}) == 18
    assert all(len(set(b)) == 3 for b in out) and out == sorted(out)
    assert out == spread_bindings([objs] * 3, 400, set(), "salt")  # the same in every run
    few = spread_bindings([objs[:3]] * 2, 400, {"o1"}, "salt")
    assert few == [("o0", "o1"), ("o1", "o0"), ("o1", "o2"), ("o2", "o1")]  # all, in order, where they fit
    assert all("o5" in b for b in spread_bindings([objs] * 3, 50, {"o5"}, "s"))


@pytest.mark.parametrize("name", [
    "blocks",
    pytest.param("gripper", marks=pytest.mark.xfail(strict=True, reason=(
        "untyped gripper (pick/drop take a ball, a room and a gripper, told apart only by static unary "
        "predicates): the learner draws argument triples at random among 18 untyped objects, about 3 in "
        "100 of which are ball-room-gripper, and the simulator's random start then rarely has the ball "
        "and the robot in that room with that gripper free, so pick and drop are never seen to succeed "
        "and get no model"))),
])
def test_the_learner_recovers_the_domain_exactly_from_the_symbolic_world(name):
    """Opaque names, the true domain as the robot: the learned models are its actions, no more, no less."""
    w = opaque_world(IPC / name, train=2)
    got = learn(w, seed=0)
    assert not model_differences(got.schemas, w.domain), model_differences(got.schemas, w.domain)
    assert len(got.models) == len(w.domain.schemas)  # one model per action, none split or spare
    assert got.complete and got.executions > 0
