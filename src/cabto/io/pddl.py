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
import warnings
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterable, Sequence

from cabto.core import (
    ROOT_TYPE,
    ActionSchema,
    Atom,
    Domain,
    Object,
    Parameter,
    Predicate,
    Task,
    TaskSet,
    TypeHierarchy,
)
from cabto.errors import CabtoError, InputError, ModelError, UnsupportedError
from cabto.io.files import read_text

if TYPE_CHECKING:  # pragma: no cover
    import unified_planning.model as upm

SUPPORTED_REQUIREMENTS = frozenset(
    {":strips", ":typing", ":negative-preconditions", ":action-costs", ":equality"}
)
_REQ_RE = re.compile(r"\(\s*:requirements\b([^)]*)\)", re.I)
_COMMENT_RE = re.compile(r";[^\n]*")
_LINE_RE = re.compile(r"line:?\s*(\d+)", re.I)


def up_env():
    """The unified-planning environment, imported on first use, banner silenced."""
    import unified_planning.shortcuts  # noqa: F401  (registers the engines)
    from unified_planning.environment import get_environment

    env = get_environment()
    env.credits_stream = None  # UP prints an engine banner to stdout otherwise
    # PDDL keeps actions and predicates in separate namespaces (tyreworld has
    # both an action and a predicate `open`); UP warns about it, needlessly.
    env.error_used_name = False
    warnings.filterwarnings("ignore", message=r"Name .* already defined", category=UserWarning)
    return env


def requirements_of(text: str) -> list[str]:
    """The requirement flags a PDDL text declares, lower-cased, in order."""
    text = _COMMENT_RE.sub("", text)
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
    m = re.search(r"\(\s*define\s*\(\s*(domain|problem)\b", _COMMENT_RE.sub("", text), re.I)
    return m.group(1).lower() if m else ""


def domain_name_of_problem(text: str) -> str | None:
    m = re.search(r"\(\s*:domain\s+([^\s()]+)\s*\)", _COMMENT_RE.sub("", text), re.I)
    return m.group(1).lower() if m else None


_UP_MESSAGES = [
    # UP's reader messages, rephrased for people; the line goes in front.
    (re.compile(r"^\w+Error\((['\"])(.*)\1\)$", re.S), r"\2"),
    (re.compile(r"^In FluentExp, fluent: (\S+) has arity (\d+) but (\d+) parameters were passed\.?"),
     r"predicate \1 takes \2 argument(s), got \3"),
    (re.compile(r"^Not able to handle: (.*?) (?:found at|, from|from) line.*", re.S | re.I),
     r"cannot read \1: undeclared predicate or unsupported expression"),
    (re.compile(r"^Found invalid expression: ([^\s.]+)\..*", re.S),
     r"unknown name '\1' (not a declared object, constant or parameter)"),
    (re.compile(r"^Undefined (?:parameter|variable)'s type: ([^\s.]+)\..*", re.S), r"undeclared type '\1'"),
    (re.compile(r"^Missing goal section in problem file\.?", re.S), r"the problem has no (:goal ...) section"),
    (re.compile(r"^Undefined name found: ([^\s.]+)\..*", re.S), r"unknown name '\1'"),
    (re.compile(r"^Name (\S+) already defined!.*", re.S), r"name '\1' is defined twice"),
    (re.compile(r"^The expression '(.*)' is not well-formed", re.S), r"\1: an argument has the wrong type"),
]


def _parse_error(e: BaseException, file: str) -> InputError:
    """Turn whatever UP's reader raised into one located, one-line InputError."""
    line = getattr(e, "lineno", None)
    msg = str(e).strip() or type(e).__name__
    if line is None:
        m = _LINE_RE.search(msg)
        if m:
            line = int(m.group(1))
    first = msg.splitlines()[0] if msg else msg
    if type(e).__name__ in ("ParseException", "ParseSyntaxException"):
        first = f"PDDL syntax error: {getattr(e, 'msg', first)}"
    elif isinstance(e, RecursionError):
        first = "nesting is too deep"
    elif isinstance(e, KeyError):
        first = f"undeclared name {msg}"
    else:
        for pattern, repl in _UP_MESSAGES:
            first = pattern.sub(repl, first)
        first = re.sub(r"\s*\.?\s*(Error )?[Ff]rom line:.*$", "", first)
    return InputError(first, file=file, line=line)


def _dedupe_predicate_params(text: str) -> str:
    """Rename repeated variables in ``:predicates`` declarations.

    ``(in ?obj ?obj)`` is legal PDDL (logistics uses it) and the names mean
    nothing there, but UP's reader keys parameters by name and would make the
    predicate unary. Renaming keeps offsets and line numbers of the rest intact.
    """
    blank = _COMMENT_RE.sub(lambda m: " " * len(m.group(0)), text)
    m = re.search(r"\(\s*:predicates\b", blank, re.I)
    if not m:
        return text
    depth, end = 0, len(blank)
    for i in range(m.start(), len(blank)):
        if blank[i] == "(":
            depth += 1
        elif blank[i] == ")":
            depth -= 1
            if depth == 0:
                end = i
                break
    out, last = [], m.end()
    out.append(text[:last])
    for decl in re.finditer(r"\(([^()]*)\)", blank[m.end():end]):
        seen: dict[str, int] = {}
        start = m.end() + decl.start(1)
        out.append(text[last:start])
        pieces = re.split(r"(\s+)", text[start:m.end() + decl.end(1)])
        for j, tok in enumerate(pieces):
            if tok.startswith("?"):
                key = tok.lower()
                if key in seen:
                    seen[key] += 1
                    pieces[j] = f"{tok}_{seen[key]}"
                else:
                    seen[key] = 1
        out.append("".join(pieces))
        last = m.end() + decl.end(1)
    out.append(text[last:])
    return "".join(out)


def _parse_up(domain_text: str, problem_text: str | None, file: str):
    from unified_planning.io import PDDLReader

    up_env()
    try:
        return PDDLReader().parse_problem_string(_dedupe_predicate_params(domain_text), problem_text)
    except CabtoError:
        raise
    except RecursionError as e:
        raise _parse_error(e, file) from None
    except Exception as e:  # UP raises SyntaxError, UPException, pyparsing errors, KeyError...
        raise _parse_error(e, file) from None


# -- UP → core ----------------------------------------------------------------

def _strip_suffix(name: str, suffix: str) -> str:
    # cabto writes through UP's PDDLWriter, which appends "-domain"/"-problem" to
    # names; stripping them on read makes write → read the identity.
    return name[: -len(suffix)] if name.endswith(suffix) and len(name) > len(suffix) else name


def _types_of(pb: "upm.Problem") -> TypeHierarchy:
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


def _schemas_of(pb: "upm.Problem", reqs: set[str], file: str) -> tuple[ActionSchema, ...]:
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


def domain_name_of(text: str) -> str:
    m = re.search(r"\(\s*define\s*\(\s*domain\s+([^\s()]+)", _COMMENT_RE.sub("", text), re.I)
    return _strip_suffix(m.group(1).lower(), "-domain") if m else "domain"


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
               for m in re.finditer(r"\(\s*:action\s+([^\s()]+)", _COMMENT_RE.sub("", text), re.I)}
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
        pb = _parse_up(text, None, file)
    except InputError as first_error:
        if problem_text is None:
            raise
        patched = text
        declared = _problem_objects(problem_text)
        for _ in range(len(declared) + 1):
            m = _INVALID_NAME_RE.search(str(first_error))
            name = m.group(1).lower() if m else None
            if name is None or name not in declared:
                raise first_error from None
            patched = _declare_constant(patched, name, declared[name])
            try:
                pb = _parse_up(patched, None, file)
                break
            except InputError as e:
                first_error = e
        else:
            raise first_error from None
        return _domain_from_up(pb, text, reqs, file, infer_constants=True), patched
    return _domain_from_up(pb, text, reqs, file, infer_constants=False), text


_INVALID_NAME_RE = re.compile(r"unknown name '([A-Za-z][\w\-]*)'")


def _problem_objects(problem_text: str) -> dict[str, str]:
    """Object name → type from a problem's ``:objects`` (for the tyreworld fallback)."""
    blank = _COMMENT_RE.sub("", problem_text)
    m = re.search(r"\(\s*:objects\b([^()]*)\)", blank, re.I)
    if not m:
        return {}
    out: dict[str, str] = {}
    pending: list[str] = []
    toks = m.group(1).split()
    i = 0
    while i < len(toks):
        if toks[i] == "-" and i + 1 < len(toks):
            for n in pending:
                out[n.lower()] = toks[i + 1].lower()
            pending = []
            i += 2
            continue
        pending.append(toks[i])
        i += 1
    for n in pending:
        out[n.lower()] = ROOT_TYPE
    return out


def _drop_redeclared(problem_text: str, constants: set[str]) -> str:
    """Remove domain constants that a problem declares again as objects.

    Only the tyreworld fallback needs this: there the "constants" are objects
    that the problem declares. Newlines are kept so line numbers stay right.
    """
    if not constants:
        return problem_text
    m = re.search(r"\(\s*:objects\b([^()]*)\)", problem_text, re.I)
    if not m:
        return problem_text
    objs = _problem_objects(problem_text)
    if not any(c in objs for c in constants):
        return problem_text
    groups: dict[str, list[str]] = {}
    for n, t in objs.items():
        if n not in constants:
            groups.setdefault(t, []).append(n)
    body = " ".join(f"{' '.join(ns)} - {t}" if t != ROOT_TYPE else " ".join(ns) for t, ns in groups.items())
    body += "\n" * m.group(1).count("\n")
    return problem_text[: m.start(1)] + " " + body + problem_text[m.end(1):]


def _declare_constant(domain_text: str, name: str, type_: str) -> str:
    """Insert ``(:constants name - type)`` before ``(:predicates``, on the same line."""
    m = re.search(r"\(\s*:predicates\b", domain_text, re.I)
    if not m:
        return domain_text
    decl = f"(:constants {name} - {type_}) " if type_ != ROOT_TYPE else f"(:constants {name}) "
    # merge with an existing :constants block rather than adding a second one
    c = re.search(r"\(\s*:constants\b", domain_text, re.I)
    if c:
        return domain_text[: c.end()] + f" {name} - {type_} " + domain_text[c.end():]
    return domain_text[: m.start()] + decl + domain_text[m.start():]


def _check_ground_init(text: str, file: str) -> None:
    """A parameter in ``(:init ...)``: UP's reader fails on it with a bare AssertionError."""
    blank = _COMMENT_RE.sub(lambda m: " " * len(m.group(0)), text)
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
            name = re.match(r"\?[^\s()]*", blank[i:]).group(0)
            raise InputError(f"the initial state names a parameter ({name}); init atoms name objects",
                             file=file, line=text.count("\n", 0, i) + 1)


def parse_problem(domain: Domain, domain_text: str, text: str, file: str = "<problem>") -> Task:
    """Parse PDDL problem text for ``domain`` (whose source is ``domain_text``)."""
    if pddl_file_kind(text) != "problem":
        raise InputError("not a PDDL problem: expected '(define (problem NAME) ...)'", file=file, line=1)
    _check_requirements(text, file)
    _check_ground_init(text, file)
    constants = {o.name for o in domain.constants}
    pb = _parse_up(domain_text, _drop_redeclared(text, constants), file)
    objects = tuple(Object(o.name, o.type.name) for o in pb.all_objects if o.name not in constants)
    init = set()
    for fe, val in pb.explicit_initial_values.items():
        if fe.fluent().name == "total-cost" and fe.fluent().arity == 0:
            continue
        if not val.is_bool_constant():
            raise UnsupportedError(f"initial value {fe} := {val} is not supported", file=file)
        if val.bool_constant_value():
            init.add(_atom_of(fe, "init", file))
    goal = set()
    for g in pb.goals:
        for lit in _conjuncts(g):
            if lit.is_not():
                raise UnsupportedError(f"negative goal {lit} is not supported", file=file)
            if not lit.is_fluent_exp():
                raise UnsupportedError(f"goal uses {_feature_name(lit)}", file=file)
            goal.add(_atom_of(lit, "goal", file))
    try:
        task = Task(_strip_suffix(pb.name or Path(file).stem, "-problem"), objects, frozenset(init), frozenset(goal))
        return task.validate(domain)
    except CabtoError as e:
        raise e.located(file=file) from None


def load_pddl(domain_path: str | Path, problem_paths: Sequence[str | Path] = ()) -> PDDLModel:
    """Read a domain file and any number of problem files for it."""
    dtext = read_text(domain_path, "PDDL domain file")
    ptexts = [(str(p), read_text(p, "PDDL problem file")) for p in problem_paths]
    domain, usable = _parse_domain(dtext, str(domain_path), ptexts[0][1] if ptexts else None)
    tasks = [parse_problem(domain, usable, text, file) for file, text in ptexts]
    return PDDLModel(domain, tuple(tasks))


def load_domain(path: str | Path) -> Domain:
    return load_pddl(path).domain


# -- binding a PDDL domain to a task set's vocabulary ---------------------------

def bind_to_taskset(domain: Domain, ts: TaskSet, file: str | None = None) -> Domain:
    """Rename a parsed domain's names to the task set's spelling and check it fits.

    PDDL names are case-insensitive (UP's reader lower-cases them), task-set
    names keep their case; predicates, types and constants are matched ignoring
    case. A predicate the task set does not declare, or declares with other
    argument types, is an error naming it.
    """
    types = {t.lower(): t for t in ts.types.names}
    types[ROOT_TYPE] = ROOT_TYPE
    preds = {p.name.lower(): p for p in ts.predicates}
    objs = {o.name.lower(): o for o in ts.objects}

    def ty(name: str, where: str) -> str:
        try:
            return types[name.lower()]
        except KeyError:
            raise ModelError(f"{where}: type {name!r} is not a type of task set {ts.name!r}", file=file) from None

    for t in domain.types.names:
        ty(t, "domain types")
    for p in domain.predicates:
        tp = preds.get(p.name.lower())
        if tp is None:
            raise ModelError(f"predicate {p.name!r} is not in the vocabulary of task set {ts.name!r}", file=file)
        mine = tuple(ty(t, f"predicate {p.name!r}") for t in p.types)
        if mine != tp.types:
            raise ModelError(
                f"predicate {p.name!r} has argument types ({', '.join(mine)}) in the domain "
                f"but ({', '.join(tp.types)}) in task set {ts.name!r}", file=file)

    def atom(a: Atom, where: str) -> Atom:
        args = []
        for x in a.args:
            if x.startswith("?"):
                args.append(x)
            elif x.lower() in objs:
                args.append(objs[x.lower()].name)
            else:
                raise ModelError(f"{where}: constant {x!r} is not an object of task set {ts.name!r}", file=file)
        return Atom(preds[a.predicate.lower()].name, tuple(args))

    schemas = []
    for s in domain.schemas:
        w = f"action {s.name!r}"
        schemas.append(ActionSchema(
            s.name,
            tuple(Parameter(p.name, ty(p.type, w)) for p in s.parameters),
            frozenset(atom(a, w) for a in s.pre),
            frozenset(atom(a, w) for a in s.add),
            frozenset(atom(a, w) for a in s.delete),
            frozenset(atom(a, w) for a in s.neg_pre),
            s.cost,
            s.description,
            s.distinct,
        ))
    bound = ts.domain(schemas, name=domain.name)
    try:
        return bound.validate()
    except CabtoError as e:
        raise e.located(file=file) from None


def taskset_from_pddl(model: PDDLModel, name: str | None = None, platform: str = "single-arm",
                      file: str | None = None) -> TaskSet:
    """A task set from a domain and its problems, which must share objects and init."""
    from cabto.core import Platform

    if not model.tasks:
        raise InputError("at least one problem file is needed to make a task set", file=file)
    first = model.tasks[0]
    for t in model.tasks[1:]:
        if set(t.objects) != set(first.objects):
            raise InputError(
                f"problems {first.name!r} and {t.name!r} have different objects; "
                "the goals of a task set share one set of objects and one initial state", file=file)
        if t.init != first.init:
            raise InputError(
                f"problems {first.name!r} and {t.name!r} have different initial states; "
                "the goals of a task set share one initial state", file=file)
    names = [t.name for t in model.tasks]
    if len(set(names)) != len(names):
        raise InputError("two problems have the same name; goal names must be distinct", file=file)
    d = model.domain
    ts = TaskSet(
        name or d.name, d.types, d.predicates, d.constants + first.objects, first.init,
        tuple((t.name, t.goal) for t in model.tasks), Platform(platform),
        f"Imported from PDDL domain {d.name!r}.",
    )
    return ts.validate()


# -- core → UP → PDDL text -----------------------------------------------------

def to_up_problem(domain: Domain, task: Task | None = None) -> "upm.Problem":
    """Build a unified-planning Problem for ``domain`` (and ``task`` if given)."""
    env = up_env()
    from unified_planning.model import Fluent, InstantaneousAction, Object as UPObject, Problem
    from unified_planning.model.metrics import MinimizeActionCosts

    tm = env.type_manager
    em = env.expression_manager
    typed = bool(domain.types.names)
    # In a typed domain that also uses `object` as an argument type, `object`
    # must be a real UP type above the declared ones; in an untyped domain it
    # is UP's flat `object`; otherwise top-level types have no father.
    root_used = any(p.type == ROOT_TYPE for pr in domain.predicates for p in pr.params) or any(
        p.type == ROOT_TYPE for s in domain.schemas for p in s.parameters) or any(
        o.type == ROOT_TYPE for o in domain.constants + (task.objects if task else ()))
    root = tm.UserType(ROOT_TYPE) if (root_used or not typed) else None
    utypes: dict[str, Any] = {ROOT_TYPE: root}

    def param_type(name: str):
        if name not in utypes:
            parent = domain.types.parent(name)
            utypes[name] = tm.UserType(name, param_type(parent) if parent != ROOT_TYPE else root)
        return utypes[name]

    pb = Problem(task.name if task else domain.name, env)
    for t in domain.types.names:
        # UP has no public call to declare a type nothing uses yet; its own PDDL
        # reader uses this one, and without it such a type would be dropped.
        pb._add_user_type(param_type(t))
    fluents = {}
    for p in domain.predicates:
        f = Fluent(p.name, tm.BoolType(), OrderedDict((prm.name.lstrip("?"), param_type(prm.type)) for prm in p.params), env)
        fluents[p.name] = f
        pb.add_fluent(f, default_initial_value=False)
    objects: dict[str, Any] = {}
    for o in domain.constants + (task.objects if task else ()):
        if o.name in objects:  # a task object that is also a domain constant is declared once
            continue
        objects[o.name] = UPObject(o.name, param_type(o.type), env)
        pb.add_object(objects[o.name])

    costs = {}
    for s in domain.schemas:
        act = InstantaneousAction(s.name, OrderedDict((p.name.lstrip("?"), param_type(p.type)) for p in s.parameters), env)
        params = {"?" + p.name: p for p in act.parameters}

        def fx(a: Atom):
            return fluents[a.predicate](*[params[x] if x.startswith("?") else objects[x] for x in a.args])

        for a in sorted(s.pre):
            act.add_precondition(fx(a))
        for a in sorted(s.neg_pre):
            act.add_precondition(em.Not(fx(a)))
        for x, y in sorted(s.distinct):
            act.add_precondition(em.Not(em.Equals(params[x], params[y])))
        for a in sorted(s.add):
            act.add_effect(fx(a), True)
        for a in sorted(s.delete):
            act.add_effect(fx(a), False)
        pb.add_action(act)
        costs[act] = em.Int(int(s.cost)) if float(s.cost).is_integer() else em.Real(s.cost)
    if domain.uses_costs:
        pb.add_quality_metric(MinimizeActionCosts(costs, environment=env))
    if task is not None:
        def gx(a: Atom):
            return fluents[a.predicate](*[objects[x] for x in a.args])

        for a in sorted(task.init):
            pb.set_initial_value(gx(a), True)
        for a in sorted(task.goal):
            pb.add_goal(gx(a))
    return pb


_WRITER_CLASS = None


def _writer_class():
    """UP's PDDLWriter, keeping parameter names as the user wrote them.

    UP makes every name in a file unique, so ``?x - rover`` in one predicate and
    ``?x - lander`` in another come out as ``?x`` and ``?x_0``. Parameters are
    scoped to their predicate or action in PDDL, so that renaming is needless
    and breaks the write → read round trip; only parameters are exempted.
    """
    global _WRITER_CLASS
    if _WRITER_CLASS is None:
        from unified_planning.io import PDDLWriter
        from unified_planning.io.pddl_writer import _get_pddl_name
        from unified_planning.model import Action as UPAction, Parameter as UPParameter

        class ScopedParameterWriter(PDDLWriter):
            def _get_mangled_name(self, item):
                # Parameters are scoped to their predicate or action, and actions
                # have a namespace of their own (tyreworld's action and predicate
                # are both `open`): neither needs UP's file-wide renaming.
                if isinstance(item, UPParameter):
                    return _get_pddl_name(item, self.pddl_keywords)
                if isinstance(item, UPAction):  # keep the case the author chose
                    name = _get_pddl_name(item, self.pddl_keywords)
                    return item.name if item.name.lower() == name else name
                # UP renames a type called `object` to `object_`; ours is PDDL's root.
                if getattr(item, "name", None) == ROOT_TYPE and getattr(item, "is_user_type", lambda: False)():
                    return ROOT_TYPE
                return super()._get_mangled_name(item)

        _WRITER_CLASS = ScopedParameterWriter
    return _WRITER_CLASS


def _writer(pb: "upm.Problem", domain: Domain):
    w = _writer_class()(pb, needs_requirements=True)
    if any(p != ROOT_TYPE for _, p in domain.types.parents):
        # UP infers hierarchical typing from the types that objects and
        # parameters use; declared subtypes that nothing uses yet would be
        # written flat, losing their parent.
        w.problem_kind.set_typing("HIERARCHICAL_TYPING")
    return w


def _rename_header(text: str, kind: str, name: str, domain_name: str) -> str:
    # UP's writer names the domain "<problem name>-domain" and the problem
    # "<problem name>-problem"; a domain and its problems must agree on the
    # domain's name and each problem keeps its own, so set both names here.
    text = re.sub(rf"\(define \({kind} [^)\s]+\)", f"(define ({kind} {name})", text, count=1)
    if kind == "problem":
        text = re.sub(r"\(:domain [^)\s]+\)", f"(:domain {domain_name})", text, count=1)
    return text


def domain_to_pddl(domain: Domain) -> str:
    """PDDL domain text for ``domain``."""
    pb = to_up_problem(domain)
    text = _writer(pb, domain).get_domain()
    # With `object` a real type, UP lists it as a subtype of itself.
    text = re.sub(r"(?m)^\s*object - object\n", "", text)
    return _rename_header(text, "domain", domain.name, domain.name)


def task_to_pddl(domain: Domain, task: Task) -> str:
    """PDDL problem text for ``task`` over ``domain``."""
    pb = to_up_problem(domain, task)
    text = _writer(pb, domain).get_problem()
    return _rename_header(text, "problem", task.name, domain.name)


def write_pddl(domain: Domain, tasks: Iterable[Task], out: str | Path) -> list[Path]:
    """Write ``out/domain.pddl`` and ``out/problems/<task>.pddl`` atomically."""
    from cabto.io.files import write_atomic

    out = Path(out)
    written = [write_atomic(out / "domain.pddl", domain_to_pddl(domain))]
    for t in tasks:
        written.append(write_atomic(out / "problems" / f"{t.name}.pddl", task_to_pddl(domain, t)))
    return written
