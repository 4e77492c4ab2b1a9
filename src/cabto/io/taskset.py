"""The task-set file format (YAML, validated by pydantic).

A task-set file describes a task set P for grounding: the robot platform, the
objects (typed, each with a short description that LM prompts use), the
predicate vocabulary (argument types and a one-line meaning each), the initial
state, the named goals, and optional scene hints for simulators. It holds no
action models: finding those is cabto's job. ``cabto schema taskset`` prints
the JSON Schema; ``docs/taskset-format.md`` explains it with an example.

Atoms are written as in the paper: ``On(a, table)``, ``IsHandEmpty()``.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from cabto.core import (
    ROOT_TYPE,
    Atom,
    Object,
    Parameter,
    Platform,
    Predicate,
    TaskSet,
    TypeHierarchy,
    Vocabulary,
    format_atoms,
    parse_atom,
)
from cabto.core.types import default_param_names
from cabto.errors import CabtoError, InputError
from cabto.io.files import read_text, write_atomic
from cabto.io.names import NAME_RULE, shown, twin, valid_name
from cabto.io.yamlfile import Path_, dotted, line_of, load_yaml
from cabto.scene.geometry import parse_colour, parse_position, parse_size
from cabto.scene.kind import Kind
from cabto.scene.reading import parse_role

FORMAT_VERSION = 1

_T = TypeVar("_T")


class GeometrySpec(BaseModel):
    """What an object looks like, for simulators (each part optional); an object's own fields, or an
    entry of the ``scene: geometry:`` hint."""

    model_config = ConfigDict(extra="forbid")
    size: float | list[float] | None = Field(
        None, description="Its size for simulators: [x, y, z] extents in metres, or one number for a cube; "
        "without it a nominal size from its kind and words.")
    colour: str | list[float] | None = Field(
        None, description="Its colour: a name (red, green, blue, yellow, orange, purple, white, black, brown, "
        "grey, pink) or [r, g, b] in 0..1.")
    position: list[float] | None = Field(
        None, description="Where it stands: [x, y] in metres in the simulator's world frame (the first arm's "
        "base at the origin, x away from it over the table); the height follows from what it stands on. "
        "On the mobile platform a table's or fixture's position is its station.")

    @field_validator("size")
    @classmethod
    def _size(cls, v: float | list[float] | None) -> list[float] | None:
        return None if v is None else list(parse_size(v))

    @field_validator("colour")
    @classmethod
    def _colour(cls, v: str | list[float] | None) -> list[float] | None:
        return None if v is None else list(parse_colour(v))

    @field_validator("position")
    @classmethod
    def _position(cls, v: list[float] | None) -> list[float] | None:
        return None if v is None else list(parse_position(v))


class ObjectSpec(GeometrySpec):
    """An object of the scene."""

    model_config = ConfigDict(extra="forbid")
    type: str = Field(description="The object's type (declared under `types`, or `object`).")
    description: str = Field("", description="A short natural-language description, for LM prompts.")
    kind: Kind | None = Field(None, description="What the object is physically, for simulators: arm, surface, "
                                 "place, item, box, vessel, door, drawer, appliance or switch. Without it the "
                                 "kind is inferred from the type, name, description and the atoms (`cabto scene` "
                                 "shows how); a declared kind always wins.")


class PredicateSpec(BaseModel):
    """A predicate of the vocabulary."""

    model_config = ConfigDict(extra="forbid")
    args: list[str] = Field(default_factory=list, description="The argument types, in order.")
    meaning: str = Field("", description="What the predicate means, in one line.")
    role: str | dict[str, list[str]] | None = Field(
        None, description="What the predicate means physically, for simulators: on, in, holding, handempty, clear, "
        "empty, full, halffull, open, closed, switchedon, switchedoff, or none (a scene constant); 'not ROLE' "
        "for its negation. A relation may say what each argument is: {on: [thing, support]}, {on: [support, "
        "thing]}, {in: [thing, container]}, {holding: [arm, thing]}. Without it the role is read from the "
        "meaning, the name and the atoms (`cabto scene` shows how); a declared role always wins.")


class TaskSetFile(BaseModel):
    """A cabto task set: objects, predicates, one initial state and named goals."""

    model_config = ConfigDict(extra="forbid", title="cabto task set")

    version: int = Field(FORMAT_VERSION, description="Format version; 1 is the only one so far.")
    name: str = Field(description="The task set's name (ASCII letters, digits, '_' and '-', starting with a "
                      "letter, at most 100 characters).")
    description: str = Field("", description="What the task set is about.")
    platform: Platform = Field(description="The robot platform: single-arm, dual-arm or mobile.")
    types: dict[str, str] = Field(
        default_factory=dict,
        description="Type hierarchy: each type mapped to its parent (`object` is the root).",
    )
    objects: dict[str, ObjectSpec | str] = Field(
        description="Objects by name: a type, or {type, description}."
    )
    predicates: dict[str, PredicateSpec] = Field(description="The predicate vocabulary, by name.")
    init: list[str] = Field(description="The initial state: the atoms that hold, e.g. 'On(a, table)'.")
    goals: dict[str, list[str]] = Field(
        description="Named goals (e.g. easy, medium, hard), each a conjunction of atoms."
    )
    scene: dict[str, Any] = Field(
        default_factory=dict, description="Optional hints for simulators (free-form)."
    )

    @field_validator("version")
    @classmethod
    def _known_version(cls, v: int) -> int:
        if v != FORMAT_VERSION:
            raise ValueError(f"unknown format version {v}; this cabto reads version {FORMAT_VERSION}")
        return v


#: A negated goal atom: "not P(x)" or "not(P(x))" (any case and spacing).
_NOT_RE = re.compile(r"not(?:\s*\((.*)\)|\s+(\S.*))\s*\Z", re.I | re.S)

def taskset_json_schema() -> dict[str, Any]:
    return TaskSetFile.model_json_schema()


def _pydantic_error(e: ValidationError, file: str, lines: dict[Path_, int], prefix: Path_ = ()) -> InputError:
    err = e.errors()[0]
    loc = prefix + tuple(err["loc"])
    # `objects.a.ObjectSpec.type`: drop the union-branch names pydantic inserts.
    clean = tuple(p for p in loc if p not in ("ObjectSpec", "GeometrySpec", "str"))
    msg = err["msg"]
    if err["type"] == "missing":
        msg = "required field is missing"
    elif err["type"] == "extra_forbidden":
        msg = "unknown field"
    elif "input" in err and err["type"] in ("dict_type", "list_type", "string_type", "int_type", "model_type"):
        msg = f"{msg}, got {type(err['input']).__name__} {str(err['input'])[:40]!r}"
    return InputError(msg, file=file, line=line_of(lines, clean), field=dotted(clean) or None)


def parse_taskset(text: str, file: str = "<string>") -> TaskSet:
    """Parse and validate task-set YAML text; every error names file, line and field."""
    data, lines = load_yaml(text, file)
    if not isinstance(data, dict):
        raise InputError(f"expected a mapping of task-set fields, got {type(data).__name__}", file=file, line=1)
    try:
        spec = TaskSetFile.model_validate(data)
    except ValidationError as e:
        raise _pydantic_error(e, file, lines) from None
    return _to_core(spec, file, lines)


def _to_core(spec: TaskSetFile, file: str, lines: dict[Path_, int]) -> TaskSet:
    def fail(msg: str, path: Path_) -> InputError:
        return InputError(msg, file=file, line=line_of(lines, path), field=dotted(path))

    def at(path: Path_, fn: Callable[..., _T]) -> _T:
        try:
            return fn()
        except InputError:
            raise
        except CabtoError as e:
            raise fail(e.message, path) from None

    for t, parent in spec.types.items():
        if t == ROOT_TYPE:
            raise fail(f"{ROOT_TYPE!r} is the implicit root type and is not declared", ("types", t))
        if parent != ROOT_TYPE and parent not in spec.types:
            raise fail(f"parent type {parent!r} of {t!r} is not declared", ("types", t))
    types = at(("types",), lambda: TypeHierarchy.from_mapping(spec.types))

    objects: list[Object] = []
    kinds: dict[str, str] = {}  # declared kinds: kept with the scene hints (scene: kinds:)
    geometry: dict[str, dict[str, Any]] = {}  # declared size, colour, position (scene: geometry:)
    for name, o in spec.objects.items():
        if not valid_name(str(name)):
            raise fail(f"object name {shown(str(name))} is not a valid name ({NAME_RULE})", ("objects", name))
        o = ObjectSpec(type=o) if isinstance(o, str) else o
        if o.type not in types:
            raise fail(f"object {name!r} has undeclared type {o.type!r}", ("objects", name))
        other = twin(str(name), [x.name for x in objects])
        if other is not None:
            raise fail(f"object name {name!r} and object {other!r} would be one name in PDDL (which does not tell "
                       "case apart, and writes a keyword with a '_')", ("objects", name))
        objects.append(Object(str(name), o.type, o.description))
        if o.kind is not None:
            kinds[str(name)] = o.kind.value
        g = {k: v for k, v in (("size", o.size), ("colour", o.colour), ("position", o.position)) if v is not None}
        if g:
            geometry[str(name)] = g

    preds: list[Predicate] = []
    roles: dict[str, Any] = {}  # declared roles: kept with the scene hints (scene: roles:)
    for name, p in spec.predicates.items():
        if not valid_name(str(name)):
            raise fail(f"predicate name {shown(str(name))} is not a valid name ({NAME_RULE})", ("predicates", name))
        # PDDL does not tell case apart, and its writer makes one name of `or` and `or_`: a name
        # names one object or predicate.
        other = twin(str(name), [o.name for o in objects] + [p.name for p in preds])
        if other is not None:
            raise fail(f"predicate name {name!r} and {other!r} would be one name in PDDL (which does not tell "
                       "case apart, and writes a keyword with a '_'): a name names one object or predicate",
                       ("predicates", name))
        for i, t in enumerate(p.args):
            if t not in types:
                raise fail(f"predicate {name!r}: argument type {t!r} is not declared", ("predicates", name, "args", i))
        params = tuple(Parameter(n, t) for n, t in zip(default_param_names(len(p.args)), p.args))
        preds.append(Predicate(str(name), params, p.meaning))
        if p.role is not None:
            try:
                parse_role(p.role, len(p.args))
            except ValueError as e:
                raise fail(str(e), ("predicates", name, "role")) from None
            roles[str(name)] = p.role

    vocab = at(("objects",), lambda: at(("predicates",), lambda: Vocabulary(types, tuple(preds), tuple(objects))))

    negatives: dict[str, frozenset[Atom]] = {}  # goal -> the atoms it asks not to hold ("not Open(door)")

    def atoms(texts: list[str], path: Path_, where: str, negated: set[Atom] | None = None) -> frozenset[Atom]:
        out: set[Atom] = set()
        for i, t in enumerate(texts):
            text = t.strip() if isinstance(t, str) else t
            # "not P(x)" or "not(P(x))", any spacing; only goals may say it
            m = _NOT_RE.match(text) if isinstance(text, str) else None
            if m and negated is None:
                raise fail(f"{text!r}: 'not' is allowed only in goals; the initial state lists what holds "
                           "(leave out what does not)", path + (i,))
            negative = m is not None
            body = (m.group(1) or m.group(2)).strip() if m else t
            a = at(path + (i,), lambda body=body: parse_atom(body))
            if not a.is_ground:
                raise fail(f"atom {a}: parameters ('?x') are not allowed here", path + (i,))
            at(path + (i,), lambda a=a: vocab.check_atom(a, where))
            # mypy cannot see it: a negative atom gets here only where negated is a set (see the raise above)
            (negated.add(a) if negative else out.add(a))  # type: ignore[union-attr]
        return frozenset(out)

    init = atoms(spec.init, ("init",), "init")
    goals = []
    if not spec.goals:
        raise fail("at least one goal is required", ("goals",))
    seen_goals: list[str] = []
    for gname, texts in spec.goals.items():
        other = twin(str(gname), list(seen_goals))  # each goal is a file: problems/<goal>.pddl, bt/<goal>.xml
        if other is not None:
            raise fail(f"goal name {gname!r} and goal {other!r} would be one file name on many file systems (which "
                       "do not tell case apart) or in PDDL", ("goals", gname))
        seen_goals.append(str(gname))
        if not valid_name(str(gname)):
            raise fail(f"goal name {shown(str(gname))} is not a valid name ({NAME_RULE})", ("goals", gname))
        if not texts:
            raise fail(f"goal {gname!r} is empty", ("goals", gname))
        negated: set[Atom] = set()
        goals.append((str(gname), atoms(texts, ("goals", gname), f"goal {gname!r}", negated)))
        if negated:
            negatives[str(gname)] = frozenset(negated)
    scene = dict(spec.scene)
    names = {o.name for o in objects}
    for name, g in (scene.get("geometry") or {}).items():  # given as a scene hint directly
        path = ("scene", "geometry", name)
        if str(name) not in names:
            raise fail(f"geometry of {name!r}, which is not an object of the task set", path)
        try:
            GeometrySpec.model_validate(g)
        except ValidationError as e:
            raise _pydantic_error(e, file, lines, path) from None
    for name, value in (scene.get("size_classes") or {}).items():  # a size class (tiny, small, large)
        path = ("scene", "size_classes", name)
        if str(name) not in names:
            raise fail(f"size class of {name!r}, which is not an object of the task set", path)
        if value not in ("tiny", "small", "large"):
            raise fail(f"size class {value!r}: one of tiny, small, large", path)
    pred_names = {p.name: p.arity for p in preds}
    for name, value in (scene.get("roles") or {}).items():  # given as a scene hint directly
        path = ("scene", "roles", name)
        if str(name) not in pred_names:
            raise fail(f"role of {name!r}, which is not a predicate of the task set", path)
        try:
            parse_role(value, pred_names[str(name)])
        except ValueError as e:
            raise fail(str(e), path) from None
    if roles:
        scene["roles"] = {**(scene.get("roles") or {}), **roles}
    if kinds:
        scene["kinds"] = {**(scene.get("kinds") or {}), **kinds}
    if geometry:
        scene["geometry"] = {**(scene.get("geometry") or {}), **geometry}
    ts = TaskSet(
        spec.name, types, tuple(preds), tuple(objects), init, tuple(goals),
        spec.platform, spec.description, scene,
    )
    if negatives:  # each a goal of its own: a predicate not_P, observed as the negation of P's role
        from cabto.scene.robot_state import negations_as_goals

        ts = at(("goals",), lambda: negations_as_goals(ts, negatives))
    if not valid_name(str(spec.name)):
        raise fail(f"task set name {shown(str(spec.name))} is not a valid name ({NAME_RULE})", ("name",))
    at(("name",), ts.validate)
    return ts


def load_taskset(path: str | Path) -> TaskSet:
    file = str(path)
    return parse_taskset(read_text(path, "task-set file"), file)


def dump_taskset(ts: TaskSet) -> str:
    """Task-set YAML text that :func:`parse_taskset` reads back to an equal TaskSet."""
    data: dict[str, Any] = {"version": FORMAT_VERSION, "name": ts.name}
    if ts.description:
        data["description"] = ts.description
    data["platform"] = ts.platform.value
    if ts.types.parents:
        data["types"] = dict(ts.types.parents)
    data["objects"] = {
        o.name: ({"type": o.type, "description": o.description} if o.description else o.type)
        for o in ts.objects
    }
    data["predicates"] = {
        p.name: ({"args": list(p.types), "meaning": p.meaning} if p.meaning else {"args": list(p.types)})
        for p in ts.predicates
    }
    data["init"] = format_atoms(ts.init)
    data["goals"] = {n: format_atoms(g) for n, g in ts.goals}
    if ts.scene:
        data["scene"] = ts.scene_dict()
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=100)


def save_taskset(ts: TaskSet, path: str | Path) -> Path:
    return write_atomic(path, dump_taskset(ts))


# -- built-in task sets --------------------------------------------------------

def _data_dir(kind: str) -> Path:
    """Where the built-in ``tasksets/`` or ``domains/`` live.

    In a wheel they are packaged under ``cabto/data/``; in a source checkout
    (editable install) they are the repository's top-level folders.
    """
    here = Path(__file__).resolve().parent.parent
    packaged = here / "data" / kind
    if packaged.is_dir():
        return packaged
    return here.parent.parent / kind


def builtin_taskset_dir() -> Path:
    return _data_dir("tasksets")


def builtin_domain_dir() -> Path:
    return _data_dir("domains")


def builtin_taskset_names() -> list[str]:
    d = builtin_taskset_dir()
    return sorted(p.stem for p in d.glob("*.yaml")) if d.is_dir() else []


def resolve_taskset_path(spec: str) -> Path:
    """TASKSET on the command line: a path, or the name of a built-in task set."""
    p = Path(spec)
    if p.exists() or p.suffix in (".yaml", ".yml") or "/" in spec:
        return p
    builtin = builtin_taskset_dir() / f"{spec}.yaml"
    if builtin.is_file():
        return builtin
    names = ", ".join(builtin_taskset_names())
    raise InputError(f"no such file, and no built-in task set {spec!r} (built-in: {names})")


def reference_domain_path(taskset_name: str) -> Path | None:
    p = builtin_domain_dir() / f"{taskset_name}.pddl"
    return p if p.is_file() else None
