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
import time
from pathlib import Path
from typing import Any
from collections.abc import Callable

from cabto.core.actions import ActionSchema
from cabto.core.system import PolicyRef
from cabto.errors import CabtoError
from cabto.lm.prompting import PROMPT_VERSION, image_parts, prompt, reading_values, taskset_values
from cabto.lm.replies import (
    ReplyError,
    parse_params,
    parse_program,
    parse_proposal,
    parse_reading,
    parse_refinement,
)
from cabto.scene.reading.second import ReadingProposal
from cabto.plugins.interfaces import (
    LMBackend,
    PolicyRequest,
    ProposalRequest,
    ReadingRequest,
    RefinementRequest,
    Usage,
)


def litellm():
    """litellm, imported on first use, with its cost map read from the package (never downloaded)."""
    os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
    import litellm as _litellm

    _litellm.suppress_debug_info = True
    return _litellm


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
                 policies: str = "auto", reading: str = "on", **unknown: Any):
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
        if str(reading).strip().lower() not in ("on", "off", "true", "false", "1", "0", "yes", "no"):
            raise CabtoError(f"reading={reading!r}: on (the model reads the task set beside the offline reader) "
                             "or off", field="--lm-option")
        self.reading = _flag(reading)
        self._reading_dialog: list[dict] | None = None
        self._pending: tuple[str, dict] | None = None  # the last reply fetched, cached once it parses
        self._cache_dir = None if cache in ("off", "none", "") else (
            cache or os.environ.get("CABTO_LM_CACHE") or str(Path.home() / ".cache" / "cabto" / "lm"))
        self._cache = None
        self._transcript = _read_transcript(transcript) if transcript else None
        self._record = Path(record) if record else None
        self._vision = vision if vision is None else _flag(vision)
        self._usage = Usage()
        self._stats = {"cache_hits": 0, "invalid_replies": 0, "unusable_replies": 0, "unusable_optional": 0,
                       "retries": 0, "repairs": 0}
        self.invalid: list[dict] = []
        self.unusable: list[dict] = []  # requests whose every reply, repairs included, was invalid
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
                "invalid": self.invalid[-10:], "unusable": self.unusable[-10:]}

    # -- the three jobs --------------------------------------------------------------

    def propose_models(self, request: ProposalRequest) -> list[ActionSchema]:
        skills = {s.name: s for s in request.skills}
        if self._dialog is None or not request.feedback:
            self._dialog = [{"role": "system", "content": prompt("system")},
                            {"role": "user", "content": prompt("propose", **taskset_values(request.taskset, skills))}]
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

    def read_taskset(self, request: ReadingRequest):
        """The model's reading of the task set (each object's kind and size class, each predicate's
        role, argument order and polarity, with reasons), validated against the JSON Schema of the
        reading and the task set (prompt ``read_taskset``; repairs as for every job). Asked again
        with the contradictions the structure found (``reading_feedback``), in the same conversation.
        None with ``reading=off``, or when no reply, repairs included, had a usable entry."""
        if not self.reading:
            return None
        ts = request.taskset
        if request.contradictions and self._reading_dialog:
            self._reading_dialog.append({"role": "user", "content": prompt(
                "reading_feedback", contradictions="\n".join(f"- {c}" for c in request.contradictions))})
        else:
            self._reading_dialog = [{"role": "system", "content": prompt("system")},
                                    {"role": "user", "content": prompt("read_taskset", **reading_values(ts))}]
        seen: list = []  # the sound entries of every reply so far: a repair that sends only part adds to them

        def parse(text: str):
            try:
                return parse_reading(text, ts, self.model)
            except ReplyError as e:
                if e.partial is not None:
                    seen.append(e.partial)
                if seen:
                    e.partial = ReadingProposal(
                        {k: v for p in seen for k, v in p.objects.items()},
                        {k: v for p in seen for k, v in p.predicates.items()}, self.model, seen[-1].errors)
                raise

        proposal, self._reading_dialog = self._ask(self._reading_dialog, parse, "scene reading", optional=True)
        if proposal is None:  # no reply had a sound entry: say so, and read offline
            errors = self.unusable[-1]["errors"] if self.unusable else ["no usable reply"]
            return ReadingProposal({}, {}, self.model, tuple(errors))
        return proposal

    def _with_images(self, text: str, contexts) -> Any:
        """The message content: ``text``, and for a vision model the before/after images of the first
        failing start of the latest execution context."""
        images = image_parts(list(contexts)[-1:]) if self.wants_images and contexts else []
        return [{"type": "text", "text": text}] + images if images else text

    # -- conversation, cache, retries -------------------------------------------------------

    def _ask(self, messages: list[dict], parse: Callable[[str], Any], what: str,
             optional: bool = False) -> tuple[Any, list[dict]]:
        """Ask until the reply parses (at most ``max_repairs`` corrections); the parsed value (or what was
        usable of the last reply, or ``None``) and the conversation with the accepted reply."""
        msgs = list(messages)
        partial = None
        first = self._key(msgs, what)
        for attempt in range(self.max_repairs + 1):
            self.last_messages = msgs  # what went out last (for tests and debugging; never a key)
            content = self._complete(msgs, what)
            try:
                value = parse(content)
                # Only a reply that parsed is cached, and under the first request's key too, so a
                # rerun (--lm-cache-only, --resume) gets the answer the repairs ended with at once.
                self._remember(also=first if attempt else None)
                # The conversation goes on without the failed turns: the same whether the answer
                # came after repairs or from the cache.
                return value, list(messages) + [{"role": "assistant", "content": content}]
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
        # The request itself went unanswered: counted apart, so the report can say so (a reply of the
        # wrong shape is never read as an empty answer).
        # An optional job left unusable (the scene reading: the offline one is used, and the reading
        # reports it) is counted apart: the run does not fall short for it.
        self._stats["unusable_optional" if optional else "unusable_replies"] += 1
        self.unusable.append({"job": what, "replies": self.max_repairs + 1, "errors": self.invalid[-1]["errors"]})
        return partial, list(messages) + ([{"role": "assistant", "content": _as_reply(partial)}]
                                          if partial else [])

    def _remember(self, also: str | None = None) -> None:
        """Cache the last reply fetched (not one answered from the cache), now that it parsed; ``also``
        under that key (the request the repairs began with)."""
        pending, self._pending = self._pending, None
        cache = self.cache()
        if pending is not None and cache is not None:
            cache.set(*pending)
            if also is not None:
                cache.set(also, pending[1])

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
        self._pending = None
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
        # Retries are this loop's, not litellm's: litellm's synchronous ``num_retries`` retries every
        # APIError (a bad request or a refused key too) at once, without backoff, and resets the
        # module-wide ``litellm.num_retries``; the OpenAI client's own retries (``max_retries``, 2 by
        # default) would hide attempts from the count and the report. So both are off, and only
        # rate limits, timeouts, connection and server errors are retried here, with exponential
        # backoff. The timeout is litellm's (``timeout``), which does the same job.
        kwargs: dict[str, Any] = {"model": self.model, "messages": messages, "temperature": self.temperature,
                                  "seed": self.seed, "max_tokens": self.max_tokens, "timeout": self.timeout,
                                  "max_retries": 0, "num_retries": 0,
                                  "drop_params": True, "response_format": {"type": "json_object"}}
        if self.base_url:
            kwargs["api_base"] = self.base_url
        cut_off = 0
        for attempt in range(self.retries + 1):
            if self._transcript is not None:
                kwargs["mock_response"] = self._next_mock(lm)
            try:
                resp = lm.completion(**kwargs)
                # A reply with no choices or no content is a failed exchange, retried like a transport
                # error; one cut off at max_tokens is asked once more, then parsed as it is (the
                # parser keeps its whole part and asks for the rest).
                empty = _empty_reply(resp)
                if empty:
                    raise _Unanswered(empty)
                if _finish(resp) == "length" and cut_off < 1 and attempt < self.retries:
                    cut_off += 1
                    raise _Unanswered(f"the reply was cut off at max_tokens={self.max_tokens}")
                break
            except _Unanswered as e:
                self._stats["retries"] += 1
                if attempt == self.retries:
                    raise CabtoError(self._failure("EmptyReply", str(e), attempt + 1), field="--lm") from None
                time.sleep(self.backoff * 2 ** attempt)
            except Exception as e:  # litellm maps every provider's errors to its own classes
                kind = type(e).__name__
                if kind == "AuthenticationError":
                    raise CabtoError(f"{self.model}: authentication failed; set the provider's API key in the "
                                     "environment (e.g. OPENAI_API_KEY, ANTHROPIC_API_KEY)", field="--lm") from None
                if not isinstance(e, tuple(getattr(lm, k) for k in _RETRIABLE if hasattr(lm, k))):
                    raise CabtoError(self._failure(kind, str(e)), field="--lm") from None
                if attempt == self.retries:
                    raise CabtoError(self._failure(kind, str(e), attempt + 1), field="--lm") from None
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
        self._pending = (key, {"content": content, "prompt_tokens": pt, "completion_tokens": ct})
        if self._record is not None:
            with self._record.open("a", encoding="utf-8") as f:
                f.write(json.dumps(content) + "\n")
        return content

    def _failure(self, kind: str, detail: str, attempts: int | None = None) -> str:
        """One line saying why the model could not be asked (no key in it)."""
        who = self.model + (f" at {self.base_url}" if self.base_url else "")
        tries = "" if attempts is None else f" after {attempts} attempt{'s' if attempts != 1 else ''}"
        if kind == "Timeout":
            return (f"{who} did not answer within {self.timeout:g} s{tries}; a slow server needs a longer "
                    "limit: --lm-option timeout=SECONDS")
        if kind == "EmptyReply":
            return f"{who}: {detail}{tries}; check the server and the model's limits (--lm-option max_tokens=N)"
        if "Expecting value" in detail or "JSONDecodeError" in detail:
            return f"{who}: the server's reply is not a chat completion (its body is not JSON){tries}"
        return f"{who}: {kind}{tries}: {scrub(detail)[:300]}"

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


class _Unanswered(Exception):
    """A completion that came back without a usable reply (no choices, no content, cut off)."""


def _empty_reply(resp) -> str | None:
    """Why a completion holds no reply (None when it holds one)."""
    choices = getattr(resp, "choices", None)
    if not choices:
        return "the reply has no choices"
    message = getattr(choices[0], "message", None)
    if message is None or not (getattr(message, "content", None) or "").strip():
        return "the reply has no content" + (f" (finish reason {_finish(resp)})" if _finish(resp) else "")
    return None


def _finish(resp) -> str | None:
    try:
        return resp.choices[0].finish_reason
    except (AttributeError, IndexError):
        return None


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
