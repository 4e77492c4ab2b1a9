"""The settings of one grounding run, as one validated object.

``cabto ground`` builds a :class:`GroundingSettings` once from its options; the pipeline reads
everything from it; ``report.json`` holds it (``settings``); and the journal's compatibility
check compares the part of it that can change a result (:meth:`GroundingSettings.fingerprint`),
so that ``--resume`` with another ``--jobs`` or ``--executor`` continues the run, while another
seed, backend or loop setting is refused.
"""

from __future__ import annotations

import re
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from cabto.errors import CabtoError
from cabto.grounding.loop import GroundingConfig
from cabto.grounding.outputs import EXPORTS

_LOOP = GroundingConfig()
#: LM options that say how replies are fetched (from the cache only, or from a recording), not what
#: they are: they may differ between a run and its resumption.
FETCH_OPTIONS = frozenset({"cache_only", "cache", "record", "retries", "backoff", "timeout"})
#: Option names whose values are never written anywhere (they may hold credentials).
_SECRET = re.compile(r"key|token|secret|password|credential", re.I)


class GroundingSettings(BaseModel):
    """Every choice a grounding run makes, beside the task set and the output directory."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    # what proposes, what runs, where
    lm: str = "offline"
    lm_options: dict[str, Any] = Field(default_factory=dict)
    simulator: str = "pybullet"
    simulator_options: dict[str, Any] = Field(default_factory=dict)
    policy_types: tuple[str, ...] | None = Field(None, description="None: every installed type that is not opt-in")
    policy_options: dict[str, dict[str, Any]] = Field(default_factory=dict)
    # the loop (GroundingConfig)
    seed: int = _LOOP.seed
    n_max: int = Field(_LOOP.n_max, ge=1)
    n_starts: int = Field(_LOOP.n_starts, ge=1)
    min_rate: float = Field(_LOOP.min_rate, ge=0.0, le=1.0)
    max_fc: int = Field(_LOOP.max_fc, ge=0)
    max_refinements: int = Field(_LOOP.max_refinements, ge=0)
    max_expanded: int = Field(_LOOP.max_expanded, ge=1)
    plan_time: float = Field(_LOOP.plan_time, gt=0)
    planner: Literal["auto", "bt-expansion"] = _LOOP.planner
    # where simulator work runs (never changes the result)
    jobs: int = Field(1, ge=1)
    executor: Literal["auto", "in-process", "pool", "ray"] = "auto"
    ray_address: str | None = None
    unit_timeout: float | None = Field(None, gt=0)
    retries: int = Field(2, ge=0)
    # outputs, resumption, plugins
    exports: tuple[str, ...] = EXPORTS
    resume: bool = False
    disabled: tuple[str, ...] = ()
    entry_points: bool = True
    plugins: tuple[str, ...] = Field((), description="extra plugins as module:attribute")

    @classmethod
    def make(cls, config: GroundingConfig | None = None, **fields: Any) -> GroundingSettings:
        """Settings from keyword fields (and a loop :class:`GroundingConfig`, whose fields they
        override); a bad value is one clear error naming the field."""
        values = {**(config.as_dict() if config is not None else {}), **fields}
        try:
            return cls(**values)
        except ValidationError as e:
            err = e.errors()[0]
            name = ".".join(str(x) for x in err["loc"]) or "settings"
            raise CabtoError(f"grounding setting {name!r}: {err['msg']} (got {err.get('input')!r})",
                             field=name) from None

    def loop_config(self) -> GroundingConfig:
        """The loop's part of the settings."""
        return GroundingConfig(**{k: getattr(self, k) for k in _LOOP.as_dict()})

    def lm_options_for_backend(self) -> dict[str, Any]:
        """The backend's options; the offline and litellm backends get the run's seed unless told another."""
        options = dict(self.lm_options)
        if self.lm in ("offline", "litellm"):
            options.setdefault("seed", self.seed)
        return options

    def fingerprint(self, policy_types: list[str]) -> dict:
        """What the journal compares on ``--resume``: the settings that can change a result (the
        task set, simulator options and plugins are in the worker's digest beside it)."""
        return {"lm": self.lm, "simulator": self.simulator, "policy_types": list(policy_types), "seed": self.seed,
                **{k: v for k, v in self.loop_config().as_dict().items() if k != "seed"}}

    def report(self, policy_types: list[str]) -> dict:
        """The settings as ``report.json`` shows them: every field, the policy types as resolved,
        and no option value whose name suggests a credential."""
        out = self.model_dump(mode="json")
        out["policy_types"] = list(policy_types)
        for k in ("lm_options", "simulator_options"):
            out[k] = _redacted(out[k])
        out["policy_options"] = {n: _redacted(o) for n, o in out["policy_options"].items()}
        return {**self.fingerprint(policy_types), **out}


def _redacted(options: dict) -> dict:
    return {k: ("<redacted>" if _SECRET.search(k) else v) for k, v in options.items()}
