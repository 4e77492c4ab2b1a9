"""PDDL interop through unified-planning: read domains/problems, write them.

Reading accepts STRIPS with ``:typing``, domain constants, ``:negative-preconditions``
(when the domain declares it) and ``:action-costs`` with constant costs; anything
else is rejected with a message naming the requirement. Writing goes through
unified-planning's ``PDDLWriter``; the output parses with UP's reader and with
the ``pddl`` package, and Fast Downward solves it.

unified-planning is imported lazily (it costs ~0.8 s), so commands that do not
touch PDDL start fast.
"""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any
from collections.abc import Sequence

from cabto.core import ROOT_TYPE, ActionSchema, Atom, Domain, Object, Parameter, Predicate, Task, TypeHierarchy
from cabto.errors import CabtoError, InputError, UnsupportedError
from cabto.io.files import read_text
from cabto.io.pddl.up_adapter import (COMMENT_RE, drop_redeclared, parse_up, parse_up_with_problem_objects,
                                      strip_suffix)

if TYPE_CHECKING:  # pragma: no cover
    import unified_planning.model as upm

SUPPORTED_REQUIREMENTS = frozenset(
    {":strips", ":typing", ":negative-preconditions", ":action-costs", ":equality"}
)
_REQ_RE = re.compile(r"\(\s*:requirements\b([^)]*)\)", re.I)
_REQ_RE = re.compile(r"\(\s*:requirements\b([^)]*)\)", re.I)


def requirements_of(text: str) -> list[str]:
    """The requirement flags a PDDL text declares, lower-cased, in order."""
    text = COMMENT_RE.sub("", text)
    out: list[str] = []
    for m in _REQ_RE.finditer(text):
        out.extend(t.lower() for t in m.group(1).split())
    return out


def _check_requirements(text: str, file: str) -> set[str]:
    reqs = requirements_of(text)
    for r in reqs:
        if r not in SUPPORTED_REQUIREMENTS:
            raise UnsupportedError(
                f"requirement {r} is not supported; cabto reads STRIPS with "
                f"{', '.join(sorted(SUPPORTED_REQUIREMENTS - {':strips'}))}",
                file=file,
                line=_line_of_token(text, r),
            )
    return set(reqs)


def _line_of_token(text: str, token: str) -> int | None:
    idx = text.lower().find(token)
    return text.count("\n", 0, idx) + 1 if idx >= 0 else None


def pddl_file_kind(text: str) -> str:
    """'domain', 'problem', or '' when the text is neither."""
    m = re.search(r"\(\s*define\s*\(\s*(domain|problem)\b", COMMENT_RE.sub("", text), re.I)
    return m.group(1).lower() if m else ""


def domain_name_of_problem(text: str) -> str | None:
    m = re.search(r"\(\s*:domain\s+([^\s()]+)\s*\)", COMMENT_RE.sub("", text), re.I)
    return m.group(1).lower() if m else None


def _types_of(pb: upm.Problem) -> TypeHierarchy:
    parents: list[tuple[str, str]] = []
    for t in pb.user_types:
        if t.name == ROOT_TYPE:
            continue
        parent = t.father.name if t.father is not None else ROOT_TYPE
        parents.append((t.name, parent))
    return TypeHierarchy(tuple(parents))


def _atom_of(fnode: Any, where: str, file: str) -> Atom:
    if not fnode.is_fluent_exp():
        raise UnsupportedError(f"{where}: {fnode} is not a predicate atom", file=file)
    args = []
    for a in fnode.args:
        if a.is_parameter_exp():
            args.append("?" + a.parameter().name)
        elif a.is_object_exp():
            args.append(a.object().name)
        else:
            raise UnsupportedError(f"{where}: argument {a} of {fnode} is not a parameter or object", file=file)
    return Atom(fnode.fluent().name, tuple(args))


def _conjuncts(fnode: Any) -> list[Any]:
    if fnode.is_and():
        out = []
        for a in fnode.args:
            out.extend(_conjuncts(a))
        return out
    if fnode.is_true():
        return []
    return [fnode]


def _feature_name(fnode: Any) -> str:
    if fnode.is_or():
        return "disjunctive preconditions (:disjunctive-preconditions)"
    if fnode.is_equals():
        return "equality (:equality)"
    if fnode.is_exists() or fnode.is_forall():
        return "quantified preconditions (:quantified-preconditions)"
    if fnode.is_implies() or fnode.is_iff():
        return "implications (:disjunctive-preconditions)"
    return f"the condition {fnode}"


def _is_total_cost(fluent: Any, reqs: set[str]) -> bool:
    """The `total-cost` function of :action-costs, which cabto reads as action costs."""
    return ":action-costs" in reqs and fluent.name == "total-cost" and fluent.arity == 0


def _schemas_of(pb: upm.Problem, reqs: set[str], file: str) -> tuple[ActionSchema, ...]:
    from unified_planning.model import InstantaneousAction
    from unified_planning.model.metrics import MinimizeActionCosts

    costs: dict[str, float] = {}
    for m in pb.quality_metrics:
        if isinstance(m, MinimizeActionCosts):
            for a in pb.actions:
                c = m.get_action_cost(a)
                if c is None:
                    continue
                if not c.is_constant():
                    raise UnsupportedError(f"action {a.name!r}: cost {c} is not a constant", file=file)
                costs[a.name] = float(c.constant_value())
    schemas = []
    for a in pb.actions:
        where = f"action {a.name!r}"
        if not isinstance(a, InstantaneousAction):
            raise UnsupportedError(f"{where}: durative and other non-STRIPS actions are not supported", file=file)
        params = tuple(Parameter("?" + p.name, p.type.name if p.type.is_user_type() else ROOT_TYPE)
                       for p in a.parameters)
        pre: set[Atom] = set()
        neg: set[Atom] = set()
        distinct: set[tuple[str, str]] = set()
        for c in a.preconditions:
            for lit in _conjuncts(c):
                if lit.is_not() and lit.arg(0).is_equals():
                    x, y = lit.arg(0).args
                    if not (x.is_parameter_exp() and y.is_parameter_exp()):
                        raise UnsupportedError(f"{where}: {lit}: only two parameters may be required to differ",
                                               file=file)
                    distinct.add(tuple(sorted(("?" + x.parameter().name, "?" + y.parameter().name))))
                elif lit.is_not():
                    if ":negative-preconditions" not in reqs:
                        raise UnsupportedError(
                            f"{where}: negative precondition {lit} needs the :negative-preconditions requirement",
                            file=file,
                        )
                    neg.add(_atom_of(lit.arg(0), where, file))
                elif lit.is_fluent_exp():
                    pre.add(_atom_of(lit, where, file))
                else:
                    raise UnsupportedError(f"{where}: uses {_feature_name(lit)}", file=file)
        add: set[Atom] = set()
        delete: set[Atom] = set()
        for e in a.effects:
            if e.is_increase() and _is_total_cost(e.fluent.fluent(), reqs):
                if not e.value.is_constant():
                    raise UnsupportedError(f"{where}: cost {e.value} is not a constant", file=file)
                costs[a.name] = float(e.value.constant_value())
                continue
            if e.is_conditional():
                raise UnsupportedError(f"{where}: conditional effects (:conditional-effects)", file=file)
            if e.is_forall():
                raise UnsupportedError(f"{where}: universal effects (:conditional-effects)", file=file)
            if not e.value.is_bool_constant():
                raise UnsupportedError(f"{where}: numeric effect {e} is not supported", file=file)
            atom = _atom_of(e.fluent, where, file)
            (add if e.value.bool_constant_value() else delete).add(atom)
        # PDDL semantics: an atom both added and deleted ends up true.
        delete -= add
        schemas.append(ActionSchema(a.name, params, frozenset(pre), frozenset(add), frozenset(delete),
                                    frozenset(neg), costs.get(a.name, 1.0), distinct=frozenset(distinct)))
    return tuple(schemas)


@dataclass(frozen=True)
class PDDLModel:
    """A domain with the tasks of its problem files."""

    domain: Domain
    tasks: tuple[Task, ...] = ()
    #: task name -> the atoms its goal says must not hold (read only where asked for: import)
    negative_goals: dict[str, frozenset[Atom]] = field(default_factory=dict)


def domain_name_of(text: str) -> str:
    m = re.search(r"\(\s*define\s*\(\s*domain\s+([^\s()]+)", COMMENT_RE.sub("", text), re.I)
    return strip_suffix(m.group(1).lower(), "-domain") if m else "domain"


def _domain_from_up(pb: Any, text: str, reqs: set[str], file: str, infer_constants: bool) -> Domain:
    for f in pb.fluents:
        if not f.type.is_bool_type() and not _is_total_cost(f, reqs):
            raise UnsupportedError(f"function {f.name!r}: numeric fluents (:fluents) are not supported", file=file)
    preds = tuple(
        Predicate(f.name, tuple(Parameter("?" + p.name, p.type.name if p.type.is_user_type() else ROOT_TYPE)
                                for p in f.signature))
        for f in pb.fluents if f.type.is_bool_type()
    )
    # UP lower-cases names; PDDL is case-insensitive, so keep the author's
    # spelling of action names (they become BT node IDs).
    spelled = {m.group(1).lower(): m.group(1)
               for m in re.finditer(r"\(\s*:action\s+([^\s()]+)", COMMENT_RE.sub("", text), re.I)}
    schemas = tuple(dataclasses.replace(sc, name=spelled.get(sc.name, sc.name))
                    for sc in _schemas_of(pb, reqs, file))
    objects = [Object(o.name, o.type.name) for o in pb.all_objects]
    if infer_constants:
        used = {x for sc in schemas for a in sc.pre | sc.add | sc.delete | sc.neg_pre
                for x in a.args if not x.startswith("?")}
        objects = [o for o in objects if o.name in used]
    try:
        return Domain(domain_name_of(text), _types_of(pb), preds, schemas, tuple(objects)).validate()
    except UnsupportedError:
        raise
    except CabtoError as e:
        raise e.located(file=file) from None


def parse_domain(text: str, file: str = "<domain>", problem_text: str | None = None) -> Domain:
    """Parse PDDL domain text into a validated core Domain.

    Some published domains (IPC tyreworld) name objects in their actions that
    only the problem file declares; given ``problem_text``, such a domain is
    parsed with it and those objects become the domain's constants.
    """
    return _parse_domain(text, file, problem_text)[0]


def _parse_domain(text: str, file: str, problem_text: str | None) -> tuple[Domain, str]:
    """The domain, and domain text that UP can parse problems against."""
    kind = pddl_file_kind(text)
    if kind != "domain":
        raise InputError("not a PDDL domain: expected '(define (domain NAME) ...)'", file=file, line=1)
    reqs = _check_requirements(text, file)
    try:
        pb = parse_up(text, None, file)
    except InputError as first_error:
        if problem_text is None:
            raise
        pb, patched = parse_up_with_problem_objects(text, problem_text, file, first_error)
        return _domain_from_up(pb, text, reqs, file, infer_constants=True), patched
    return _domain_from_up(pb, text, reqs, file, infer_constants=False), text


def _check_ground_init(text: str, file: str) -> None:
    """A parameter in ``(:init ...)``: UP's reader fails on it with a bare AssertionError."""
    blank = COMMENT_RE.sub(lambda m: " " * len(m.group(0)), text)
    m = re.search(r"\(\s*:init\b", blank, re.I)
    if not m:
        return
    depth = 0
    for i in range(m.start(), len(blank)):
        ch = blank[i]
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
            if depth == 0:
                return
        elif ch == "?":
            # (always a match: blank[i] is "?")
            name = re.match(r"\?[^\s()]*", blank[i:]).group(0)  # type: ignore[union-attr]
            raise InputError(f"the initial state names a parameter ({name}); init atoms name objects",
                             file=file, line=text.count("\n", 0, i) + 1)


def parse_problem(domain: Domain, domain_text: str, text: str, file: str = "<problem>") -> Task:
    """Parse PDDL problem text for ``domain`` (whose source is ``domain_text``)."""
    task, negatives = parse_problem_parts(domain, domain_text, text, file)
    if negatives:
        a = sorted(negatives)[0]
        lit = f"(not {a.predicate}({', '.join(a.args)}))" if a.args else f"(not {a.predicate})"
        raise UnsupportedError(f"negative goal {lit} is not supported", file=file)
    return task


def parse_problem_parts(domain: Domain, domain_text: str, text: str,
                        file: str = "<problem>") -> tuple[Task, frozenset[Atom]]:
    """Parse PDDL problem text for ``domain``: its task, and the atoms its goal negates."""
    if pddl_file_kind(text) != "problem":
        raise InputError("not a PDDL problem: expected '(define (problem NAME) ...)'", file=file, line=1)
    _check_requirements(text, file)
    _check_ground_init(text, file)
    constants = {o.name for o in domain.constants}
    pb = parse_up(domain_text, drop_redeclared(text, constants), file)
    objects = tuple(Object(o.name, o.type.name) for o in pb.all_objects if o.name not in constants)
    init = set()
    for fe, val in pb.explicit_initial_values.items():
        if fe.fluent().name == "total-cost" and fe.fluent().arity == 0:
            continue
        if not val.is_bool_constant():
            raise UnsupportedError(f"initial value {fe} := {val} is not supported", file=file)
        if val.bool_constant_value():
            init.add(_atom_of(fe, "init", file))
    goal, negated = set(), set()
    for g in pb.goals:
        for lit in _conjuncts(g):
            if lit.is_not() and lit.arg(0).is_fluent_exp():
                negated.add(_atom_of(lit.arg(0), "goal", file))
                continue
            if not lit.is_fluent_exp():
                raise UnsupportedError(f"goal uses {_feature_name(lit)}", file=file)
            goal.add(_atom_of(lit, "goal", file))
    try:
        task = Task(strip_suffix(pb.name or Path(file).stem, "-problem"), objects, frozenset(init), frozenset(goal))
        return task.validate(domain), frozenset(negated)
    except CabtoError as e:
        raise e.located(file=file) from None


def load_pddl(domain_path: str | Path, problem_paths: Sequence[str | Path] = (),
              negative_goals: bool = False) -> PDDLModel:
    """Read a domain file and any number of problem files for it; with ``negative_goals`` the
    atoms a goal negates are kept apart (:attr:`PDDLModel.negative_goals`), else they are an error."""
    dtext = read_text(domain_path, "PDDL domain file")
    ptexts = [(str(p), read_text(p, "PDDL problem file")) for p in problem_paths]
    domain, usable = _parse_domain(dtext, str(domain_path), ptexts[0][1] if ptexts else None)
    if not negative_goals:
        return PDDLModel(domain, tuple(parse_problem(domain, usable, text, file) for file, text in ptexts))
    parts = [parse_problem_parts(domain, usable, text, file) for file, text in ptexts]
    return PDDLModel(domain, tuple(t for t, _ in parts), {t.name: n for t, n in parts if n})


def load_domain(path: str | Path) -> Domain:
    return load_pddl(path).domain
