"""PDDL interop through unified-planning: read domains/problems, bind them to task sets, write them.

Reading (:mod:`reading`) accepts STRIPS with ``:typing``, domain constants,
``:negative-preconditions`` (when the domain declares it) and ``:action-costs`` with constant
costs; anything else is rejected with a message naming the requirement. Writing
(:mod:`writing`) goes through unified-planning's ``PDDLWriter``; the output parses with UP's
reader and with the ``pddl`` package, and Fast Downward solves it. What cabto patches in UP is
confined to :mod:`up_adapter`. unified-planning is imported lazily (it costs ~0.8 s).
"""

from cabto.io.pddl.binding import bind_to_taskset, taskset_from_pddl
from cabto.io.pddl.reading import (SUPPORTED_REQUIREMENTS, PDDLModel, domain_name_of, domain_name_of_problem,
                                   load_domain, load_pddl, parse_domain, parse_problem, pddl_file_kind,
                                   requirements_of)
from cabto.io.pddl.up_adapter import up_env
from cabto.io.pddl.writing import domain_to_pddl, task_to_pddl, to_up_problem, write_pddl

__all__ = ["SUPPORTED_REQUIREMENTS", "PDDLModel", "bind_to_taskset", "domain_name_of", "domain_name_of_problem",
           "domain_to_pddl", "load_domain", "load_pddl", "parse_domain", "parse_problem", "pddl_file_kind",
           "requirements_of", "task_to_pddl", "taskset_from_pddl", "to_up_problem", "up_env", "write_pddl"]
