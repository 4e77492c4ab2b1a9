"""Prompts: versioned template files in ``cabto/lm/prompts`` and the values that fill them."""

from __future__ import annotations

import string
from functools import cache
from pathlib import Path
from typing import Any

from cabto.plugins.interfaces import Skill

PROMPT_VERSION = "v1"
PROMPTS = Path(__file__).with_name("prompts")


@cache
def _template(name: str) -> string.Template:
    return string.Template((PROMPTS / f"{name}.{PROMPT_VERSION}.md").read_text(encoding="utf-8"))


def prompt(template: str, **values: Any) -> str:
    """The prompt template ``template`` (of :data:`PROMPT_VERSION`) with ``values`` filled in."""
    return _template(template).substitute({k: str(v) for k, v in values.items()})


def image_parts(contexts) -> list[dict]:
    out = []
    for c in contexts:
        for o in [o for o in c.outcomes if not o.consistent][:1]:
            for png in (o.before_png, o.after_png):
                if png:
                    out.append({"type": "image_url", "image_url": {"url": f"data:image/png;base64,{png}"}})
    return out


def taskset_values(ts, skills: dict[str, Skill]) -> dict[str, str]:
    def param(p):
        return f"{p.name} - {p.type}"

    return {
        "name": ts.name, "description": ts.description or "", "platform": ts.platform.value,
        "types": "\n".join(f"- {t}: {ts.types.parent(t)}" for t in ts.types.names if ts.types.parent(t)) or "none",
        "objects": "\n".join(f"- {o.name} ({o.type})" + (f": {o.description}" if o.description else "")
                             for o in ts.objects),
        "predicates": "\n".join(f"- {p.name}({', '.join(t for t in p.types)})"
                                + (f": {p.meaning}" if p.meaning else "") for p in ts.predicates),
        "init": ", ".join(map(str, sorted(ts.init))),
        "goals": "\n".join(f"- {n}: {' & '.join(map(str, sorted(g)))}" for n, g in ts.goals),
        "skills": "\n".join(f"- {s.name}({', '.join(param(p) for p in s.parameters)}): {s.intent}"
                            for s in skills.values()),
    }


def reading_values(ts) -> dict[str, str]:
    """The values of the ``read_taskset`` prompt: the task set without skills, the kinds and roles
    a reading may give, and the reply's JSON Schema."""
    import json

    from cabto.lm.replies import reading_schema
    from cabto.scene.reading.second import KIND_DOCS, ROLE_DOCS

    values = taskset_values(ts, {})
    del values["skills"]
    arms = {"single-arm": "one robot arm", "dual-arm": "two robot arms", "mobile": "one arm on a mobile base"}
    values["arms"] = arms.get(ts.platform.value, ts.platform.value)
    values["kinds"] = "\n".join(f"- {k.value}: {doc}" for k, doc in KIND_DOCS.items())
    values["roles"] = "\n".join(f"- {r}" for r in ROLE_DOCS)
    values["schema"] = json.dumps(reading_schema(), indent=1)
    return values
