"""Fast Downward, run so that two runs at once cannot read each other's tasks.

The Fast Downward driver writes its translator output (``output.sas``) to the working directory,
and unified-planning's engine runs it there: two planner calls at once from one folder (two
``cabto`` commands, a test suite beside a bench) race on that file, and one of them reads the other's
task and returns a plan in another domain's action names. This engine is up-fast-downward's with the
intermediate file in the temporary directory unified-planning makes for each call (where the
domain, problem and plan files already are); cabto registers it under the same name. Written by
hand because the engine has no option for the driver's ``--sas-file``.
"""

from __future__ import annotations

import os

from up_fast_downward import FastDownwardPDDLPlanner


class IsolatedFastDownward(FastDownwardPDDLPlanner):  # type: ignore[misc]  # up-fast-downward has no type information
    def _base_cmd(self, plan_filename: str) -> list[str]:
        cmd: list[str] = super()._base_cmd(plan_filename)
        # [python, fast-downward.py, driver options..., domain, problem, ...]: a driver option
        return cmd[:2] + ["--sas-file", os.path.join(os.path.dirname(plan_filename), "output.sas")] + cmd[2:]
