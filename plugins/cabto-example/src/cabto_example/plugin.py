"""The plugin module that the entry point names: one hook per kind it adds."""

from cabto.plugins import Registration, hookimpl

from cabto_example.symbolic import DomainActionPolicyType, PddlOracleBackend, SymbolicSimulator


@hookimpl
def cabto_simulators():
    return [Registration("simulator", "symbolic", SymbolicSimulator,
                         "executes actions by a PDDL domain's semantics (no physics)",
                         capabilities={"symbolic"})]


@hookimpl
def cabto_policy_types():
    return [Registration("policy", "domain-action", DomainActionPolicyType,
                         "one skill per action of a PDDL domain, for the symbolic simulator",
                         capabilities={"symbolic"})]


@hookimpl
def cabto_lm_backends():
    return [Registration("lm", "pddl-oracle", PddlOracleBackend,
                         "proposes the actions of a PDDL domain as the action models")]
