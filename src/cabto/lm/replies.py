"""What a language model's replies must be: JSON of one shape per job, checked against the task set.

Each job (proposal, policy parameters, policy program, refinement) has a pydantic model of its
reply; a reply that does not parse as JSON, lacks the job's required key, names an unknown
predicate, skill or type, or has the wrong arity raises :class:`ReplyError` with every problem
found, which the backend sends back to the model (``invalid_reply``). The parsers are plain
functions, so they can be tested on replies alone.
"""

from __future__ import annotations

import json
import re
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from cabto.core.actions import ActionSchema
from cabto.core.atoms import parse_atom
from cabto.core.types import Parameter
from cabto.errors import CabtoError
from cabto.plugins.interfaces import Skill


class ParameterReply(BaseModel):
    model_config = ConfigDict(extra="ignore")
    name: str
    type: str


class ActionReply(BaseModel):
    model_config = ConfigDict(extra="ignore", populate_by_name=True)
    name: str
    skill: str
    parameters: list[ParameterReply] = Field(default_factory=list)
    call: list[str] | None = None
    pre: list[str] = Field(default_factory=list)
    add: list[str] = Field(default_factory=list)
    delete: list[str] = Field(default_factory=list, alias="del")


class ProposalReply(BaseModel):
    actions: list[ActionReply]


class ParamsReply(BaseModel):
    params: dict[str, float]
    why: str = ""


class ProgramReply(BaseModel):
    program: str
    why: str = ""


class RefinementReply(BaseModel):
    # Required, though it may be null: a reply without it (a proposal's {"actions": [...]}, say) is of
    # the wrong shape and is answered as invalid, never read as "no refinement".
    action: ActionReply | None
    why: str = ""


class ReplyError(Exception):
    """A reply that cannot be used; ``errors`` go back to the model, ``partial`` is what was usable."""

    def __init__(self, errors: list[str], partial: Any = None):
        super().__init__("; ".join(errors))
        self.errors = errors
        self.partial = partial


def extract_json(text: str) -> Any:
    """The JSON object in a reply (code fences and text around it tolerated)."""
    if not isinstance(text, str) or not text.strip():
        raise ReplyError(["the reply is empty; expected a JSON object"])
    body = text.strip()
    fence = re.search(r"```(?:json)?\s*(.*?)```", body, re.S)
    if fence:
        body = fence.group(1).strip()
    start, end = body.find("{"), body.rfind("}")
    if start < 0:
        raise ReplyError(["the reply contains no JSON object"])
    try:
        return json.loads(body[start:end + 1] if end > start else body[start:])
    except json.JSONDecodeError as e:
        raise ReplyError([f"the reply is not valid JSON: {e.msg} at line {e.lineno} column {e.colno}"]) from None


def validated(model: type[BaseModel], text: str) -> BaseModel:
    data = extract_json(text)
    try:
        return model.model_validate(data)
    except ValidationError as e:
        errors = []
        for err in e.errors()[:6]:
            if err["type"] == "missing" and len(err["loc"]) == 1:  # a reply of another job's shape
                keys = ", ".join(repr(k) for k in data) if isinstance(data, dict) else "none"
                errors.append(f"the reply has no {err['loc'][0]!r}, which this answer requires (its keys: {keys})")
                continue
            where = ".".join(str(x) for x in err["loc"]) or "the reply"
            errors.append(f"{where}: {err['msg']}")
        raise ReplyError(errors) from None


def to_schema(a: ActionReply, ts, skills: dict[str, Skill]) -> ActionSchema:
    """An action of a reply as an action model, checked against the task set and the skills."""
    where = f"action {a.name!r}"
    errors: list[str] = []
    skill = skills.get(a.skill)
    if skill is None:
        raise ReplyError([f"{where}: unknown skill {a.skill!r} (skills: {', '.join(sorted(skills))})"])
    params = []
    for p in a.parameters:
        name = p.name if p.name.startswith("?") else "?" + p.name
        if p.type not in ts.types:
            errors.append(f"{where}: parameter {name}: unknown type {p.type!r} (types: {', '.join(ts.types.names)})")
        params.append(Parameter(name, p.type))
    atoms: dict[str, frozenset] = {}
    for part, texts in (("pre", a.pre), ("add", a.add), ("del", a.delete)):
        out = set()
        for t in texts:
            try:
                out.add(parse_atom(t))
            except CabtoError as e:
                errors.append(f"{where} {part}: {e.message}")
        atoms[part] = frozenset(out)
    if errors:
        raise ReplyError(errors)
    call = a.call
    types = {p.name: p.type for p in params}
    objects = {o.name: o.type for o in ts.objects}
    call_args = call if call is not None else [p.name for p in params]
    if len(call_args) != len(skill.parameters):
        errors.append(f"{where}: skill {skill.name} takes {len(skill.parameters)} argument(s) "
                      f"({', '.join(str(p) for p in skill.parameters)}), the action gives {len(call_args)}"
                      + ("" if call is not None else "; give \"call\" to map them"))
    else:
        for arg, sp in zip(call_args, skill.parameters):
            t = types.get(arg) if arg.startswith("?") else objects.get(arg)
            if t is None:
                errors.append(f"{where}: call argument {arg!r} is neither a parameter nor an object")
            elif not ts.types.is_subtype(t, sp.type):
                errors.append(f"{where}: call argument {arg} is a {t}, skill {skill.name} wants a {sp.type} "
                              f"for {sp.name}")
    desc = f"skill: {skill.name}" + (f"({', '.join(call)})" if call is not None else "")
    schema = ActionSchema(a.name, tuple(params), atoms["pre"], atoms["add"], atoms["del"] - atoms["add"],
                          description=desc)
    try:
        schema.validate(ts.vocabulary)
    except CabtoError as e:
        errors.append(e.message)
    if errors:
        raise ReplyError(errors)
    return schema


# -- the replies of each job ------------------------------------------------------------------------

def parse_proposal(text: str, taskset, skills: dict[str, Skill]) -> list[ActionSchema]:
    """The action models of a proposal reply (``{"actions": [...]}``); :class:`ReplyError` with every
    problem, and what was usable as ``partial``."""
    reply = validated(ProposalReply, text)
    out, errors, seen = [], [], set()
    for a in reply.actions:
        try:
            s = to_schema(a, taskset, skills)
        except ReplyError as e:
            errors += e.errors
            continue
        if s.name in seen:
            errors.append(f"action {s.name!r} is given twice")
            continue
        seen.add(s.name)
        out.append(s)
    if errors:
        raise ReplyError(errors, out)
    return out


def parse_refinement(text: str, taskset, skill: Skill | None) -> ActionSchema | None:
    """The refined model of a refinement reply (``{"action": {...}}``), or ``None`` when the model says
    explicitly that it has none (``{"action": null}``)."""
    reply = validated(RefinementReply, text)
    if reply.action is None:
        return None
    a = reply.action
    if skill and a.skill != skill.name:
        raise ReplyError([f"the refined action must keep the skill {skill.name!r}"])
    return to_schema(a, taskset, {skill.name: skill} if skill else {})


def parse_params(text: str, skill: Skill) -> tuple[tuple[str, Any], ...]:
    """The hyperparameters of a policy-parameters reply (``{"params": {...}}``), clipped to their ranges
    and completed with the skill's defaults."""
    reply = validated(ParamsReply, text)
    hyper = {h.name: h for h in skill.hyperparameters}
    unknown = sorted(set(reply.params) - set(hyper))
    if unknown:
        raise ReplyError([f"unknown hyperparameter(s) {', '.join(unknown)} (skill {skill.name} has "
                          f"{', '.join(hyper)})"])
    values = dict(skill.defaults())
    for k, v in reply.params.items():
        h = hyper[k]
        lo = h.low if h.low is not None else v
        hi = h.high if h.high is not None else v
        values[k] = round(min(hi, max(lo, float(v))), 4)
    return tuple(values.items())


def parse_program(text: str, skill: Skill) -> str:
    """The program of a policy-program reply (``{"program": "..."}``), screened by the sandbox."""
    from cabto.policies.sandbox import ProgramRejected, screen

    reply = validated(ProgramReply, text)
    names = [p.name.lstrip("?") for p in skill.parameters]
    try:
        screen(reply.program, variables=set(names) | {"args", "arm"})
    except ProgramRejected as e:
        raise ReplyError([f"the program is refused by the sandbox: {e.reason}"]) from None
    return reply.program


# -- the scene reading -------------------------------------------------------------------------------

def _reading_models():
    """The pydantic models of a scene-reading reply, built from the reading's own types (kinds,
    roles, size classes), so that the JSON Schema the prompt shows is the one replies are held to."""
    from typing import Literal

    from cabto.scene.english import ROLES
    from cabto.scene.kind import Kind
    from cabto.scene.reading.second import SIZE_CLASSES

    kinds = Literal[tuple(k.value for k in Kind)]  # type: ignore[valid-type]
    roles = Literal[tuple(ROLES) + ("none",)]  # type: ignore[valid-type]
    sizes = Literal[SIZE_CLASSES]  # type: ignore[valid-type]

    class ObjectReply(BaseModel):
        model_config = ConfigDict(extra="forbid")
        kind: kinds = Field(description="What the object is physically.")
        size: sizes | None = Field(None, description="Its size class, or null for the usual size of its kind.")
        reason: str = Field("", description="One line: why.")

    class PredicateReply(BaseModel):
        model_config = ConfigDict(extra="forbid")
        role: roles = Field(description="The physical relation or state it names, or none (a fact that never "
                                         "changes, e.g. what can go where).")
        arguments: list[str] | None = Field(
            None, description="For on, in and holding of two arguments: what each argument is, in order, "
            "e.g. [thing, support], [support, thing], [thing, container], [arm, thing], [thing, arm].")
        negated: bool = Field(False, description="True when it holds exactly when the role does not "
                                                  "(\"not on\", \"lid shut\" read as not open).")
        reason: str = Field("", description="One line: why.")

    class ReadingReply(BaseModel):
        model_config = ConfigDict(extra="forbid")
        objects: dict[str, ObjectReply]
        predicates: dict[str, PredicateReply]

    return ObjectReply, PredicateReply, ReadingReply


def reading_schema() -> dict:
    """The JSON Schema of a scene-reading reply."""
    return _reading_models()[2].model_json_schema()


def parse_reading(text: str, taskset, source: str = "the LM"):
    """A scene-reading reply as a :class:`~cabto.scene.reading.second.ReadingProposal`, checked
    against the task set: every object and predicate read once, each entry of the schema's shape,
    each role one a predicate of that many arguments can have, the argument order named for a
    relation. A reply cut off mid-JSON keeps its complete entries (``partial``)."""
    from cabto.scene.kind import Kind
    from cabto.scene.reading.model import PART_WORDS, PARTS, roles_of_arity
    from cabto.scene.reading.second import ObjectProposal, PredicateProposal, ReadingProposal

    ObjectReply, PredicateReply, _ = _reading_models()
    errors: list[str] = []
    try:
        data = extract_json(text)
    except ReplyError as e:
        data = salvage_json(text, depth=2)  # whole entries of "objects" and "predicates" only
        if not isinstance(data, dict):
            raise
        errors.append(f"{e.errors[0]}: the reply looks cut off; send the whole JSON object again")
        data.setdefault("objects", {})
        data.setdefault("predicates", {})
    if not isinstance(data, dict) or not isinstance(data.get("objects"), dict) or not isinstance(
            data.get("predicates"), dict):
        keys = ", ".join(repr(k) for k in data) if isinstance(data, dict) else "none"
        raise ReplyError([f"the reply needs the keys 'objects' and 'predicates', each a JSON object keyed by "
                          f"name (its keys: {keys})"])
    extra = set(data) - {"objects", "predicates"}
    if extra:
        errors.append(f"the reply has keys the form does not: {', '.join(sorted(map(str, extra)))}")
    names = {o.name for o in taskset.objects}
    arity = {p.name: p.arity for p in taskset.predicates}
    objects: dict[str, ObjectProposal] = {}
    preds: dict[str, PredicateProposal] = {}

    def entry(model, section: str, name: str, value):
        try:
            return model.model_validate(value)
        except ValidationError as e:
            for err in e.errors()[:3]:
                where = ".".join(str(x) for x in (section, name, *err["loc"]))
                errors.append(f"{where}: {err['msg']}")
            return None

    for name, value in data["objects"].items():
        if name not in names:
            errors.append(f"objects.{name}: not an object of the task set")
            continue
        r = entry(ObjectReply, "objects", name, value)
        if r is not None:
            objects[name] = ObjectProposal(Kind(r.kind), r.size, r.reason.strip())
    for name, value in data["predicates"].items():
        if name not in arity:
            errors.append(f"predicates.{name}: not a predicate of the task set")
            continue
        r = entry(PredicateReply, "predicates", name, value)
        if r is None:
            continue
        if r.role == "none":
            preds[name] = PredicateProposal(None, False, False, r.reason.strip())
            continue
        fits = roles_of_arity(arity[name])
        if r.role not in fits:
            errors.append(f"predicates.{name}.role: a predicate of {arity[name]} argument(s) cannot be {r.role}; "
                          f"it can be {', '.join(fits) + ' or ' if fits else ''}none")
            continue
        first = False
        if r.role in PARTS and arity[name] == 2:
            parts = [str(x).strip().lower() for x in (r.arguments or [])]
            a, b = PARTS[r.role]
            if len(parts) == 2 and parts[0] in PART_WORDS[a] and parts[1] in PART_WORDS[b]:
                first = False
            elif len(parts) == 2 and parts[0] in PART_WORDS[b] and parts[1] in PART_WORDS[a]:
                first = True
            else:
                errors.append(f"predicates.{name}.arguments: {r.role} of two arguments names what each is, "
                              f"[{a}, {b}] or [{b}, {a}]; got {r.arguments}")
                continue
        preds[name] = PredicateProposal(r.role, first, r.negated, r.reason.strip())
    missing_o = sorted(names - set(data["objects"]))
    missing_p = sorted(set(arity) - set(data["predicates"]))
    if missing_o:
        errors.append(f"objects: every object is read; missing {', '.join(missing_o)}")
    if missing_p:
        errors.append(f"predicates: every predicate is read; missing {', '.join(missing_p)}")
    if errors:
        partial = ReadingProposal(objects, preds, source, tuple(errors)) if objects or preds else None
        raise ReplyError(errors, partial=partial)
    return ReadingProposal(objects, preds, source)


def salvage_json(text: str, depth: int | None = None) -> Any:
    """The complete part of a JSON object cut off mid-way (a reply that ran out of tokens), closed
    at the last point where every value before it was whole and (with ``depth``) that lies at most
    ``depth`` containers deep, so that no entry is kept half written; None when there is none.

    Hand-written: JSON repair libraries also guess at quotes and values, which would put words in
    the model's mouth; this only drops what was cut."""
    if not isinstance(text, str):
        return None
    start = text.find("{")
    if start < 0:
        return None
    body = text[start:]
    stack: list[str] = []
    cuts: list[tuple[int, str]] = []  # (end of a whole prefix, the closers it needs)
    in_str = esc = False
    for i, ch in enumerate(body):
        if in_str:
            if esc:
                esc = False
            elif ch == "\\":
                esc = True
            elif ch == '"':
                in_str = False
            continue
        if ch == '"':
            in_str = True
        elif ch in "{[":
            stack.append("}" if ch == "{" else "]")
        elif ch in "}]":
            if not stack:
                break
            stack.pop()
            if depth is None or len(stack) <= depth:
                cuts.append((i + 1, "".join(reversed(stack))))
            if not stack:
                break
        elif ch == "," and (depth is None or len(stack) <= depth):
            cuts.append((i, "".join(reversed(stack))))
    for end, closers in reversed(cuts[-200:]):
        try:
            return json.loads(body[:end] + closers)
        except json.JSONDecodeError:
            continue
    return None
