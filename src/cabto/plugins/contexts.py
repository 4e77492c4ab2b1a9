"""The execution context (the paper's Eq. 4): what one consistency check of an action observed.

A data type of the plugin contract: simulators' checks produce it, LM backends and policy types
read it (as feedback for refinement and policy sampling), the grounding loop stores it.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from pydantic import BaseModel, Field

from cabto.core.actions import ActionSchema
from cabto.core.atoms import Atom


def atom_names(atoms: Iterable[Atom]) -> list[str]:
    return [str(a) for a in sorted(atoms)]


class StartOutcome(BaseModel):
    """One run of the policy from one sampled start."""

    args: list[str]
    start: list[str] = Field(description="the observed state before the policy ran")
    final: list[str] = Field(description="the observed state after it")
    missing_adds: list[str] = Field(default_factory=list, description="add effects that did not come true")
    remaining_deletes: list[str] = Field(default_factory=list, description="delete effects still true")
    unexpected: list[str] = Field(default_factory=list,
                                  description="changes the model does not mention (+atom appeared, -atom vanished)")
    error: str | None = Field(None, description="why the policy stopped, if it failed")
    steps: int = 0
    consistent: bool = False
    before_png: str | None = Field(None, description="base64 PNG before the run (when images were asked for)")
    after_png: str | None = None


class ExecutionContext(BaseModel):
    """The outcome of checking one action (model + policy) from several starts."""

    action: str
    model: dict[Any, Any]  # (as bare dict: pydantic checks no key or value types)
    policy: dict[Any, Any]
    n_starts: int
    consistent_starts: int = 0
    unrealizable: list[str] = Field(default_factory=list,
                                    description="bindings whose preconditions no sampled state could satisfy")
    outcomes: list[StartOutcome] = Field(default_factory=list)
    time_s: float = 0.0
    failure: str | None = Field(None, description="why the check itself could not run (a worker that "
                                                  "crashed or hung on every retry, or plugin code that raised)")
    error: str | None = Field(None, description="the exception plugin code raised, as 'Type: message'")
    error_where: str | None = Field(None, description="where it was raised: 'file:line in function'")
    unverified: list[str] = Field(default_factory=list,
                                  description="effects of the model the simulator cannot observe ('add P(?x)', "
                                              "'del P(?x)'): no start can confirm or refute them")

    @property
    def rate(self) -> float:
        runs = len(self.outcomes)
        return self.consistent_starts / runs if runs else 0.0

    @property
    def consistent(self) -> bool:
        return bool(self.outcomes) and self.consistent_starts == len(self.outcomes)

    def to_text(self, max_starts: int = 3) -> str:
        """A compact rendering for LM prompts."""
        lines = [f"action {self.action}: consistent in {self.consistent_starts}/{len(self.outcomes)} starts"]
        for o in [o for o in self.outcomes if not o.consistent][:max_starts]:
            lines.append(f"- {self.action}({', '.join(o.args)}):")
            if o.error:
                lines.append(f"  error: {o.error}")
            for label, atoms in (("expected but not observed", o.missing_adds),
                                 ("should have become false but still hold", o.remaining_deletes),
                                 ("changed without the model saying so", o.unexpected)):
                if atoms:
                    lines.append(f"  {label}: {', '.join(atoms)}")
        if self.failure:
            lines.append(f"the check could not run: {self.failure}")
        if self.unverified:
            lines.append(f"not observable, so not verified: {', '.join(self.unverified)}")
        if self.unrealizable:
            lines.append(f"no start satisfies the preconditions for: {'; '.join(self.unrealizable[:3])}")
        return "\n".join(lines)


def model_dict(model: ActionSchema) -> dict[str, Any]:
    return {"name": model.name, "parameters": [str(p) for p in model.parameters],
            "pre": atom_names(model.pre), "add": atom_names(model.add), "del": atom_names(model.delete),
            "neg_pre": atom_names(model.neg_pre)}
