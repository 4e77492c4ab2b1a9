"""The formal model: immutability, semantics and validation messages."""

import dataclasses

import pytest

from cabto.core import (
    ActionSchema, Atom, Object, Parameter, Predicate, TaskSet, TypeHierarchy, Vocabulary,
    make_predicate, parse_atom,
)
from cabto.errors import ModelError


@pytest.fixture
def vocab():
    types = TypeHierarchy.from_mapping({"support": "object", "block": "support", "surface": "support"})
    preds = (
        make_predicate("On", ["block", "support"]),
        make_predicate("Clear", ["block"]),
        make_predicate("IsHandEmpty", []),
        make_predicate("IsHolding", ["block"]),
    )
    return Vocabulary(types, preds, (Object("table", "surface"),))


def stack(**kw):
    base = dict(
        name="Stack",
        parameters=(Parameter("?x", "block"), Parameter("?y", "block")),
        pre=frozenset({parse_atom("IsHolding(?x)"), parse_atom("Clear(?y)")}),
        add=frozenset({parse_atom("On(?x, ?y)"), parse_atom("IsHandEmpty()")}),
        delete=frozenset({parse_atom("IsHolding(?x)"), parse_atom("Clear(?y)")}),
    )
    base.update(kw)
    return ActionSchema(**base)


def test_parse_atom_forms():
    assert parse_atom("On(a, table)") == Atom("On", ("a", "table"))
    assert parse_atom("On(a,table)") == Atom("On", ("a", "table"))
    assert parse_atom("IsHandEmpty()") == parse_atom("IsHandEmpty") == Atom("IsHandEmpty")
    assert str(Atom("On", ("a", "b"))) == "On(a, b)"
    for bad in ["On a table", "On(a b)", "(a)", "On(a, 1x)", "On(a"]:
        with pytest.raises(ModelError):
            parse_atom(bad)


def test_split_atoms_separates_atoms_not_arguments():
    from cabto.core.atoms import split_atoms

    assert split_atoms("On(a, b), Clean(a) & IsHandEmpty") == ["On(a, b)", "Clean(a)", "IsHandEmpty"]
    assert split_atoms(" On(a,b) ") == ["On(a,b)"]
    for bad, why in [("On(a, b", "unbalanced"), ("On(a, b),", "empty atom"), ("On(a, b)) & (", "unbalanced"),
                     ("On(a, b) && C", "empty atom")]:
        with pytest.raises(ModelError, match=why):
            split_atoms(bad)


def test_value_objects_are_immutable_and_hashable(vocab):
    s = stack()
    assert hash(s) == hash(stack())
    assert {s, stack()} == {s}
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.name = "other"  # type: ignore[misc]
    assert hash(vocab.types) == hash(TypeHierarchy.from_mapping(
        {"block": "support", "surface": "support", "support": "object"}))


def test_type_hierarchy():
    th = TypeHierarchy.from_mapping({"support": "object", "block": "support"})
    assert th.is_subtype("block", "support") and th.is_subtype("block", "object")
    assert not th.is_subtype("support", "block")
    with pytest.raises(ModelError, match="cycle"):
        TypeHierarchy.from_mapping({"a": "b", "b": "a"})
    with pytest.raises(ModelError, match="not declared"):
        TypeHierarchy.from_mapping({"a": "ghost"})


def test_valid_schema_passes(vocab):
    stack().validate(vocab)


@pytest.mark.parametrize(
    "change, message",
    [
        (dict(pre=frozenset({parse_atom("Onn(?x, ?y)")})), r"action 'Stack' pre: atom Onn\(\?x, \?y\): undeclared predicate 'Onn'"),
        (dict(pre=frozenset({parse_atom("Clear(?x, ?y)")})), r"atom Clear\(\?x, \?y\): Clear takes 1 argument"),
        (dict(add=frozenset({parse_atom("On(?x, ?z)")})), r"action 'Stack' add: atom On\(\?x, \?z\): '\?z' is not a parameter"),
        (dict(add=frozenset({parse_atom("Clear(table)")})), r"argument 'table' has type 'surface', but Clear expects 'block'"),
        (dict(delete=frozenset({parse_atom("On(?x, floor)")})), r"action 'Stack' del: atom On\(\?x, floor\): unknown object 'floor'"),
        (dict(parameters=(Parameter("?x", "block"), Parameter("?y", "gizmo"))), r"parameter '\?y': type 'gizmo' is not declared"),
        (dict(parameters=(Parameter("?x", "block"), Parameter("?y", ""))), r"parameter '\?y' has no type"),
        (dict(parameters=(Parameter("?x", "block"), Parameter("?x", "block"))), r"parameter '\?x' is declared twice"),
        (dict(delete=frozenset({parse_atom("On(?x, ?y)")})), r"atom On\(\?x, \?y\) is both added and deleted"),
        (dict(neg_pre=frozenset({parse_atom("Clear(?y)")})), r"Clear\(\?y\) is required both true and false"),
        (dict(cost=-1.0), r"cost must be a non-negative"),
    ],
)
def test_schema_validation_names_schema_and_atom(vocab, change, message):
    with pytest.raises(ModelError, match=message):
        stack(**change).validate(vocab)


def test_ground_and_apply():
    g = stack().ground(["a", "b"])
    assert g.name == "Stack(a, b)"
    s = frozenset({parse_atom("IsHolding(a)"), parse_atom("Clear(b)"), parse_atom("On(b, table)")})
    assert g.applicable(s)
    nxt = g.apply(s)
    assert nxt == frozenset({parse_atom("On(a, b)"), parse_atom("IsHandEmpty()"), parse_atom("On(b, table)")})
    assert not g.applicable(nxt)


def test_vocabulary_rejects_duplicates_and_bad_types():
    th = TypeHierarchy.from_mapping({"t": "object"})
    with pytest.raises(ModelError, match="declared twice"):
        Vocabulary(th, (make_predicate("P", []), make_predicate("P", ["t"])))
    with pytest.raises(ModelError, match="object 'a' is declared twice"):
        Vocabulary(th, (), (Object("a", "t"), Object("a", "t")))
    with pytest.raises(ModelError, match="type 'u' is not declared"):
        Vocabulary(th, (Predicate("P", (Parameter("?x", "u"),)),))


def test_taskset_validation_and_tasks(vocab):
    ts = TaskSet("mini", vocab.types, vocab.predicates, (Object("a", "block"), Object("table", "surface")),
                 frozenset({parse_atom("On(a, table)")}), (("g", frozenset({parse_atom("Clear(a)")})),))
    ts.validate()
    assert ts.task("g").goal == frozenset({parse_atom("Clear(a)")})
    with pytest.raises(ModelError, match="no goal 'x'"):
        ts.task("x")
    bad = dataclasses.replace(ts, goals=(("g", frozenset({parse_atom("Clear(b)")})),))
    with pytest.raises(ModelError, match="goal 'g': atom Clear\\(b\\): unknown object 'b'"):
        bad.validate()
    domain = ts.domain([stack(add=frozenset({parse_atom("On(?x, table)")}), delete=frozenset())])
    assert [o.name for o in domain.constants] == ["table"]

