"""A plugin whose policy type raises: the scripted skills, except that ``place`` fails with an exception
(a bug in plugin code, not a PolicyFailure). Registered with ``plugins=["faulty_plugin:plugin"]``, which
every worker imports (tests/ is on the path of spawned processes, and of Ray's through PYTHONPATH)."""

from types import SimpleNamespace

from cabto.plugins import PluginRegistry
from cabto.plugins.interfaces import PolicyType
from cabto.plugins.registry import Registration, hookimpl


class FaultyPolicyType(PolicyType):
    def __init__(self):
        self.inner = PluginRegistry(entry_points=False).create("policy", "scripted")
        self.requires = self.inner.requires

    def skills(self, taskset):
        return self.inner.skills(taskset)

    def sample(self, skill, rng, feedback=()):
        policy = self.inner.sample(skill, rng, feedback)
        return type(policy)("faulty", policy.skill, policy.params)

    def execute(self, sim, policy, args, max_steps):
        if policy.skill == "place":
            raise RuntimeError("the gripper driver is not connected")
        yield from self.inner.execute(sim, type(policy)("scripted", policy.skill, policy.params), args, max_steps)


@hookimpl
def cabto_policy_types():
    return [Registration("policy", "faulty", FaultyPolicyType, "scripted skills whose place raises")]


plugin = SimpleNamespace(cabto_policy_types=cabto_policy_types)
