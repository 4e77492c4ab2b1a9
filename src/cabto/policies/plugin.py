"""Registers the policy types (scripted skills, keypoint programs, VLA), as any plugin would.

Keypoint and VLA are ``opt-in``: ``cabto ground`` uses them when ``--policy`` names them, not by default
(the scripted skills are the default policy type).
"""

from __future__ import annotations

from types import SimpleNamespace

from cabto.plugins.registry import Registration, hookimpl


def _scripted(**options):
    from cabto.policies.scripted import ScriptedPolicyType

    return ScriptedPolicyType(**options)


def _keypoint(**options):
    from cabto.policies.keypoint import KeypointPolicyType

    return KeypointPolicyType(**options)


def _vla(**options):
    from cabto.policies.vla import VLAPolicyType

    return VLAPolicyType(**options)


@hookimpl(trylast=True)
def _policy_types() -> list[Registration]:
    return [
        Registration("policy", "keypoint", _keypoint,
                     "programs against a keypoint perception and motion API, run in a sandbox (LM-written "
                     "or from templates)", frozenset({"physics", "program", "opt-in"})),
        Registration("policy", "vla", _vla,
                     "end-to-end vision-language-action model (observation -> action chunk); no weights "
                     "bundled", frozenset({"physics", "vision", "opt-in"})),
    ]


@hookimpl(trylast=True)
def _scripted_types() -> list[Registration]:
    return [Registration("policy", "scripted", _scripted,
                         "scripted pick / place / stack / put-in skills with tunable hyperparameters",
                         frozenset({"physics"}))]


policies = SimpleNamespace(cabto_policy_types=_policy_types)
scripted = SimpleNamespace(cabto_policy_types=_scripted_types)
