"""Registers the keypoint-program and VLA policy types, as any plugin would.

Both are ``opt-in``: ``cabto ground`` uses them when ``--policy`` names them, not by default
(the scripted skills are the default policy type).
"""

from __future__ import annotations

from types import SimpleNamespace

from cabto.plugins.registry import Registration, hookimpl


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


policies = SimpleNamespace(cabto_policy_types=_policy_types)
