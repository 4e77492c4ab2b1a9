"""Roles a task set declares (``role:`` of a predicate): their forms, and their validation."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from cabto.core.tasks import TaskSet
from cabto.errors import InputError
from cabto.scene.english import ROLES
from cabto.scene.reading.model import PART_WORDS, PARTS, Confidence, PredicateReading, roles_of_arity


def parse_role(value: Any, arity: int, where: str = "") -> PredicateReading:
    """A declared ``role:`` as a reading: ``on``, ``not open``, ``none``, or ``{on: [support,
    thing]}`` naming what each argument is. Raises ``ValueError`` with what is allowed."""
    allowed = ", ".join(ROLES)
    if value is True:  # YAML 1.1 reads a bare `on` as true
        value = "on"
    if isinstance(value, dict):
        if len(value) != 1:
            raise ValueError(f"a role mapping names one role, e.g. {{on: [thing, support]}}; got {value!r}")
        role, parts = next(iter(value.items()))
        role = "on" if role is True else str(role).strip().lower()
        negated = role.startswith("not ")  # {not on: [thing, support]}
        role = role[4:].strip() if negated else role
        if role not in PARTS:
            raise ValueError(f"only on, in and holding name their arguments; {role!r} is a one-argument role")
        if not isinstance(parts, list) or len(parts) != 2 or arity != 2:
            raise ValueError(f"{role} names what each of the two arguments is, e.g. "
                             f"{{{role}: [{', '.join(PARTS[role])}]}}")
        names = [str(x).lower() for x in parts]
        first, second = PARTS[role]
        said = f"declared ({'not ' if negated else ''}{role}: {parts})"
        if names[0] in PART_WORDS[first] and names[1] in PART_WORDS[second]:
            return PredicateReading("", role, False, negated, Confidence.DECLARED, (said,), None, True, True)
        if names[0] in PART_WORDS[second] and names[1] in PART_WORDS[first]:
            return PredicateReading("", role, True, negated, Confidence.DECLARED, (said,), None, True, True)
        raise ValueError(f"{role}'s arguments are a {first} and a {second}, in either order: "
                         f"[{first}, {second}] or [{second}, {first}]; got {parts}")
    if not isinstance(value, str):
        raise ValueError(f"a role is one of {allowed} or none (optionally 'not ...'), or a mapping such as "
                         f"{{on: [thing, support]}}; got {value!r}")
    text = value.strip().lower()
    negated = text.startswith("not ")
    role = text[4:].strip() if negated else text
    role = {"switched on": "switchedon", "switched off": "switchedoff", "half full": "halffull",
            "hand empty": "handempty", "half-full": "halffull", "hand-empty": "handempty"}.get(role, role)
    if role in ("none", "static", "constant"):
        if negated:
            raise ValueError("'not none' is not a role")
        return PredicateReading("", None, False, False, Confidence.DECLARED, ("declared (role: none): a scene constant",),
                                None, True)
    if role not in ROLES:
        raise ValueError(f"unknown role {value!r}; a role is one of {allowed}, or none for a scene constant "
                         "(optionally 'not ...')")
    fits = roles_of_arity(arity)
    if role not in fits:
        raise ValueError(f"a predicate of {arity} argument(s) cannot be {role}; it can be "
                         f"{', '.join(fits) + ' or ' if fits else ''}none")
    return PredicateReading("", role, False, negated, Confidence.DECLARED, (f"declared (role: {value})",), None, True)


def declared_roles(ts: TaskSet) -> dict[str, PredicateReading]:
    """The roles the task set declares (``role:`` of a predicate, kept in ``scene: roles:``)."""
    raw = ts.scene_dict().get("roles") or {}
    arity = {p.name: p.arity for p in ts.predicates}
    out = {}
    for name, value in raw.items():
        if name not in arity:
            raise InputError(f"scene roles: {name!r} is not a predicate of the task set", field=f"scene.roles.{name}")
        try:
            r = parse_role(value, arity[name])
        except ValueError as e:
            raise InputError(str(e), field=f"predicates.{name}.role") from None
        out[name] = replace(r, name=name)
    return out
