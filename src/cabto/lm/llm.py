"""The litellm backend: any language model litellm reaches proposes models, samples policies, refines.

``--lm openai/gpt-4o`` (or ``anthropic/...``, ``ollama/...``, any litellm model
string; ``--lm-base-url`` for an OpenAI-compatible server) selects it. Keys come
from the environment only (litellm reads ``OPENAI_API_KEY`` and friends); an
``api_key`` option is refused, and no key reaches a log, a report, a cache key
or the sandbox.

The three jobs of the paper:

* *model proposal* (Eq. 2-3): the task set and the skill catalogue go out
  (prompt ``propose``); on feedback the planning contexts of the failing
  goals follow in the same conversation (``planning_feedback``). Every reply
  is the complete revised model set (``complete_proposals``).
* *policy sampling* (Eq. 4): for a skill whose policies are programs (the
  keypoint type) the model writes the program (``policy_program``; it is
  screened by the sandbox before use); for a parameterised skill, after a
  failed attempt, it chooses hyperparameters from the execution contexts
  (``policy_params``).
* *cross-level refinement* (Eq. 5): the model, the execution contexts (with
  before/after images for a vision model) and the planning contexts
  (``refine``).

Replies are JSON validated by pydantic models and then against the task
set's vocabulary and the skills; a reply that does not parse, names an
unknown predicate, skill or type, or has the wrong arity is answered with the
errors (``invalid_reply``) up to ``max_repairs`` times and counted, never a
crash. Prompts are template files in ``cabto/lm/prompts`` with a version in
their name; the version is part of every cache key.

A disk cache (diskcache) keyed on the canonical request — model, messages,
reply schema, temperature, seed, prompt version; never a key — makes a rerun
make no network call; ``cache_only`` fails fast instead of calling out.
Rate limits, timeouts and connection errors are retried with exponential
backoff. Tokens and cost (litellm's local cost map) go into the report.

``transcript=FILE`` replays recorded replies (one JSON value per line: the
reply text, or ``{"error": "rate_limit" | "timeout" | "connection" | "auth"}``)
through litellm's own ``mock_response``, so the whole code path runs offline;
``record=FILE`` writes such a transcript from a live run.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import string
import time
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from cabto.core.actions import ActionSchema
from cabto.core.atoms import parse_atom
from cabto.core.system import PolicyRef
from cabto.core.types import Parameter
from cabto.errors import CabtoError
from cabto.plugins.interfaces import (LMBackend, PolicyRequest, ProposalRequest, RefinementRequest, Skill,
                                      Usage)

PROMPT_VERSION = "v1"
PROMPTS = Path(__file__).with_name("prompts")


def litellm():
    """litellm, imported on first use, with its cost map read from the package (never downloaded)."""
    os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
    import litellm as _litellm

    _litellm.suppress_debug_info = True
    return _litellm


@lru_cache(maxsize=None)
def _template(name: str) -> string.Template:
    return string.Template((PROMPTS / f"{name}.{PROMPT_VERSION}.md").read_text(encoding="utf-8"))


def prompt(template: str, **values: Any) -> str:
    """The prompt template ``template`` (of :data:`PROMPT_VERSION`) with ``values`` filled in."""
    return _template(template).substitute({k: str(v) for k, v in values.items()})


# -- replies --------------------------------------------------------------------------------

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


# -- the backend --------------------------------------------------------------------------------

_RETRIABLE = ("RateLimitError", "Timeout", "APIConnectionError", "ServiceUnavailableError",
              "InternalServerError", "APIError")
_SECRET_ENV = re.compile(r"(KEY|TOKEN|SECRET|PASSWORD)", re.I)


def scrub(text: str) -> str:
    """``text`` with the value of every secret-looking environment variable masked."""
    for k, v in os.environ.items():
        if v and len(v) >= 8 and _SECRET_ENV.search(k):
            text = text.replace(v, "***")
    return re.sub(r"\b(sk-[A-Za-z0-9_\-]{6})[A-Za-z0-9_\-]+", r"\1***", text)


class LiteLLMBackend(LMBackend):
    """Model proposal, policy sampling and refinement by any LM litellm can call."""

    complete_proposals = True

    def __init__(self, model: str, base_url: str | None = None, temperature: float = 0.0, seed: int = 0,
                 cache: str | None = None, cache_only: bool = False, retries: int = 4, backoff: float = 1.0,
                 timeout: float = 120.0, max_repairs: int = 2, max_tokens: int = 4096,
                 transcript: str | None = None, record: str | None = None, vision: bool | None = None,
                 policies: str = "auto", **unknown: Any):
        if "api_key" in unknown or "key" in unknown:
            raise CabtoError("API keys come from the environment only (e.g. OPENAI_API_KEY), never from "
                             "options", field="--lm-option")
        if unknown:
            raise CabtoError(f"unknown option(s) for the litellm backend: {', '.join(sorted(unknown))}",
                             field="--lm-option")
        if not isinstance(model, str) or not model.strip():
            raise CabtoError("the litellm backend needs a model, e.g. --lm openai/gpt-4o", field="--lm")
        self.model, self.base_url = model, base_url
        self.temperature, self.seed = float(temperature), int(seed)
        self.cache_only = _flag(cache_only)
        self.retries, self.backoff, self.timeout = int(retries), float(backoff), float(timeout)
        self.max_repairs, self.max_tokens = int(max_repairs), int(max_tokens)
        self.policies = policies
        self._cache_dir = None if cache in ("off", "none", "") else (
            cache or os.environ.get("CABTO_LM_CACHE") or str(Path.home() / ".cache" / "cabto" / "lm"))
        self._cache = None
        self._transcript = _read_transcript(transcript) if transcript else None
        self._record = Path(record) if record else None
        self._vision = vision if vision is None else _flag(vision)
        self._usage = Usage()
        self._stats = {"cache_hits": 0, "invalid_replies": 0, "retries": 0, "repairs": 0}
        self.invalid: list[dict] = []
        self._dialog: list[dict] | None = None
        self.last_messages: list[dict] = []

    # -- capabilities ---------------------------------------------------------------

    @property
    def wants_images(self) -> bool:
        """Whether execution contexts should carry before/after images (a vision model)."""
        if self._vision is None:
            try:
                self._vision = bool(litellm().supports_vision(self.model))
            except Exception:  # an unknown model: no images
                self._vision = False
        return self._vision

    def usage(self) -> Usage:
        return Usage(**self._usage.__dict__)

    def stats(self) -> dict:
        return {"backend": "litellm", "model": self.model, "prompt_version": PROMPT_VERSION, **self._stats,
                "invalid": self.invalid[-10:]}

    # -- the three jobs --------------------------------------------------------------

    def propose_models(self, request: ProposalRequest) -> list[ActionSchema]:
        skills = {s.name: s for s in request.skills}
        if self._dialog is None or not request.feedback:
            self._dialog = [{"role": "system", "content": prompt("system")},
                            {"role": "user", "content": prompt("propose", **_taskset_values(request.taskset, skills))}]
        else:
            ctxs = "\n\n".join(f"### goal {g}\n{c.to_text()}" for g, c in request.feedback.items())
            self._dialog.append({"role": "user", "content": prompt("planning_feedback", contexts=ctxs)})

        models, self._dialog = self._ask(self._dialog, lambda text: parse_proposal(text, request.taskset, skills),
                                         "proposal")
        return models or []

    def sample_policy(self, request: PolicyRequest) -> PolicyRef | None:
        skill = request.skill
        if self.policies == "off":
            return None
        model = json.dumps(request.model.to_dict(), indent=1)
        contexts = "\n\n".join(c.to_text(max_starts=2) for c in request.feedback[-2:]) or "none yet"
        if "program" in skill.capabilities:
            from cabto.policies.keypoint import API_DOC, TEMPLATES, program_for

            names = [p.name.lstrip("?") for p in skill.parameters]
            example = program_for(skill, dict(skill.defaults())) if skill.name in TEMPLATES else "(none)"
            messages = [{"role": "system", "content": prompt("system")},
                        {"role": "user", "content": self._with_images(prompt(
                            "policy_program", action=request.model.name, model=model, skill_intent=skill.intent,
                            parameters=", ".join(names) or "none", api=API_DOC, example=example,
                            contexts=contexts), request.feedback)}]

            program, _ = self._ask(messages, lambda text: parse_program(text, skill), "policy program")
            return None if program is None else PolicyRef(request.policy_type, skill.name, (("program", program),))
        if not request.feedback or not skill.hyperparameters:
            return None  # the first attempt runs the skill's tuned defaults
        messages = [{"role": "system", "content": prompt("system")},
                    {"role": "user", "content": self._with_images(prompt(
                        "policy_params", action=request.model.name, skill=skill.name, model=model,
                        skill_intent=skill.intent, contexts=contexts,
                        hyperparameters="\n".join(f"- {h.name}: {h.default} [{h.low}, {h.high}] {h.doc}"
                                                  for h in skill.hyperparameters)), request.feedback)}]

        params, _ = self._ask(messages, lambda text: parse_params(text, skill), "policy parameters")
        return None if params is None else PolicyRef(request.policy_type, skill.name, params)

    def refine_model(self, request: RefinementRequest) -> ActionSchema | None:
        m = request.model
        current = m.to_dict()
        current["skill"] = request.skill.name if request.skill else ""
        others = "\n".join(f"- {o.signature()}: pre {', '.join(map(str, sorted(o.pre)))}; add "
                           f"{', '.join(map(str, sorted(o.add)))}; del {', '.join(map(str, sorted(o.delete)))}"
                           for o in request.models if o.name != m.name) or "none"
        execution = "\n\n".join(c.to_text(max_starts=3) for c in request.execution[-2:]) or "none"
        planning = "\n\n".join(f"### goal {g}\n{c.to_text()}" for g, c in list(request.planning.items())[:3]
                               if c is not None) or "none"
        text = prompt("refine", action=m.name, model=json.dumps(current, indent=1), others=others,
                      execution=execution, planning=planning)
        messages = [{"role": "system", "content": prompt("system")},
                    {"role": "user", "content": self._with_images(text, request.execution)}]

        refined, _ = self._ask(messages, lambda text: parse_refinement(text, request.taskset, request.skill),
                               "refinement")
        return refined

    def _with_images(self, text: str, contexts) -> Any:
        """The message content: ``text``, and for a vision model the before/after images of the first
        failing start of the latest execution context."""
        images = _images(list(contexts)[-1:]) if self.wants_images and contexts else []
        return [{"type": "text", "text": text}] + images if images else text

    # -- conversation, cache, retries -------------------------------------------------------

    def _ask(self, messages: list[dict], parse: Callable[[str], Any], what: str) -> tuple[Any, list[dict]]:
        """Ask until the reply parses (at most ``max_repairs`` corrections); the parsed value (or what was
        usable of the last reply, or ``None``) and the conversation with the accepted reply."""
        msgs = list(messages)
        partial = None
        for attempt in range(self.max_repairs + 1):
            self.last_messages = msgs  # what went out last (for tests and debugging; never a key)
            content = self._complete(msgs, what)
            try:
                value = parse(content)
                return value, msgs + [{"role": "assistant", "content": content}]
            except ReplyError as e:
                self._stats["invalid_replies"] += 1
                self.invalid.append({"job": what, "errors": e.errors[:5]})
                partial = e.partial
                msgs = msgs + [{"role": "assistant", "content": content},
                               {"role": "user", "content": prompt("invalid_reply",
                                                                  errors="\n".join(f"- {x}" for x in e.errors[:10]))}]
                if attempt < self.max_repairs:
                    self._stats["repairs"] += 1
        # The last reply did not parse: keep what was usable, and the conversation without the failed turns.
        return partial, list(messages) + ([{"role": "assistant", "content": _as_reply(partial)}]
                                          if partial else [])

    def _key(self, messages: list[dict], what: str) -> str:
        body = {"model": self.model, "messages": messages, "schema": what, "temperature": self.temperature,
                "seed": self.seed, "max_tokens": self.max_tokens, "prompts": PROMPT_VERSION}
        return hashlib.sha256(json.dumps(body, sort_keys=True, ensure_ascii=False).encode()).hexdigest()

    def cache(self):
        if self._cache is None and self._cache_dir:
            import diskcache

            self._cache = diskcache.Cache(self._cache_dir)
        return self._cache

    def _complete(self, messages: list[dict], what: str) -> str:
        key = self._key(messages, what)
        cache = self.cache()
        if cache is not None:
            hit = cache.get(key)
            if hit is not None:
                self._stats["cache_hits"] += 1
                return hit["content"]
        if self.cache_only:
            raise CabtoError(f"no cached reply for this {what} request to {self.model} "
                             f"(cache {self._cache_dir}); run once without --lm-cache-only", field="--lm-cache-only")
        lm = litellm()
        kwargs: dict[str, Any] = {"model": self.model, "messages": messages, "temperature": self.temperature,
                                  "seed": self.seed, "max_tokens": self.max_tokens, "timeout": self.timeout,
                                  "drop_params": True, "response_format": {"type": "json_object"}}
        if self.base_url:
            kwargs["api_base"] = self.base_url
        for attempt in range(self.retries + 1):
            if self._transcript is not None:
                kwargs["mock_response"] = self._next_mock(lm)
            try:
                resp = lm.completion(**kwargs)
                break
            except Exception as e:  # litellm maps every provider's errors to its own classes
                kind = type(e).__name__
                if kind == "AuthenticationError":
                    raise CabtoError(f"{self.model}: authentication failed; set the provider's API key in the "
                                     "environment (e.g. OPENAI_API_KEY, ANTHROPIC_API_KEY)", field="--lm") from None
                if not isinstance(e, tuple(getattr(lm, k) for k in _RETRIABLE if hasattr(lm, k))):
                    raise CabtoError(f"{self.model}: {kind}: {scrub(str(e))[:300]}", field="--lm") from None
                if attempt == self.retries:
                    raise CabtoError(f"{self.model}: {kind} after {attempt + 1} attempts: "
                                     f"{scrub(str(e))[:300]}", field="--lm") from None
                self._stats["retries"] += 1
                time.sleep(self.backoff * 2 ** attempt)
        content = resp.choices[0].message.content or ""
        u = getattr(resp, "usage", None)
        pt, ct = int(getattr(u, "prompt_tokens", 0) or 0), int(getattr(u, "completion_tokens", 0) or 0)
        try:
            cost = float(lm.completion_cost(completion_response=resp) or 0.0)
        except Exception:  # a model without a price in the local cost map
            cost = 0.0
        self._usage.calls += 1
        self._usage.prompt_tokens += pt
        self._usage.completion_tokens += ct
        self._usage.cost_usd += cost
        if cache is not None:
            cache.set(key, {"content": content, "prompt_tokens": pt, "completion_tokens": ct})
        if self._record is not None:
            with self._record.open("a", encoding="utf-8") as f:
                f.write(json.dumps(content) + "\n")
        return content

    def _next_mock(self, lm) -> Any:
        if not self._transcript:
            raise CabtoError("the recorded transcript has no reply left for this request", field="transcript")
        entry = self._transcript.pop(0)
        if isinstance(entry, dict) and "error" in entry:
            kind = entry["error"]
            args = {"message": f"recorded {kind}", "model": self.model, "llm_provider": "openai"}
            if kind == "rate_limit":
                return lm.RateLimitError(**args)
            if kind == "timeout":
                return lm.Timeout(**args)
            if kind == "connection":
                return lm.APIConnectionError(**args)
            if kind == "auth":
                return lm.AuthenticationError(**args)
            raise CabtoError(f"transcript: unknown error kind {kind!r} (rate_limit, timeout, connection, auth)")
        if isinstance(entry, dict) and "content" in entry:
            entry = entry["content"]
        return entry if isinstance(entry, str) else json.dumps(entry)


def _flag(v: Any) -> bool:
    if isinstance(v, str):
        return v.strip().lower() in ("1", "true", "yes", "on")
    return bool(v)


def _read_transcript(path: str) -> list:
    from cabto.io.files import read_text

    out = []
    for i, line in enumerate(read_text(path, "LM transcript").splitlines(), 1):
        if not line.strip():
            continue
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError as e:
            raise CabtoError(f"line {i}: not JSON ({e.msg})", file=path) from None
    return out


def _as_reply(models) -> str:
    if isinstance(models, list):
        return json.dumps({"actions": [m.to_dict() for m in models]})
    return json.dumps(models.to_dict()) if isinstance(models, ActionSchema) else ""


def _images(contexts) -> list[dict]:
    out = []
    for c in contexts:
        for o in [o for o in c.outcomes if not o.consistent][:1]:
            for png in (o.before_png, o.after_png):
                if png:
                    out.append({"type": "image_url", "image_url": {"url": f"data:image/png;base64,{png}"}})
    return out


def _taskset_values(ts, skills: dict[str, Skill]) -> dict[str, str]:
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
