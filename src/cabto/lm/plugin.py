"""Registers the offline model proposer, as any plugin would."""

from __future__ import annotations

from types import SimpleNamespace

from cabto.plugins.registry import Registration, hookimpl


def _offline(**options):
    from cabto.lm.offline import OfflineBackend

    return OfflineBackend(**options)


@hookimpl(trylast=True)
def _lm_backends() -> list[Registration]:
    return [Registration("lm", "offline", _offline,
                         "no network: learns models by running skills in the simulator (SAM-style)",
                         frozenset({"explore"}))]


def _litellm(**options):
    from cabto.lm.llm import LiteLLMBackend

    return LiteLLMBackend(**options)


@hookimpl(trylast=True)
def _litellm_backends() -> list[Registration]:
    return [Registration("lm", "litellm", _litellm,
                         "any model litellm reaches (--lm openai/gpt-4o, anthropic/..., ollama/...); "
                         "keys from the environment", frozenset({"network", "vision"}))]


offline = SimpleNamespace(cabto_lm_backends=_lm_backends)
litellm = SimpleNamespace(cabto_lm_backends=_litellm_backends)
