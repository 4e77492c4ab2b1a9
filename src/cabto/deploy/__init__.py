"""Deployment (``cabto run``): tick a grounded system's BTs on the robot in simulation (the paper's Figure 4).

``deploy(taskset, system, goal)`` plans the goal's BT with BT Expansion over the grounded models,
builds the scene, and ticks the BT with py_trees (composites with ``memory=False``: reactive). Each
tick observes the world and advances the running action's policy by one step (one chunk the
policy yields). Conditions are read from what the simulator observes, so a change in the world
shows at the next tick and pre-empts the running action cleanly (its policy generator is closed:
a sandboxed program's worker is killed, budgets are restored).

While an action runs, the atoms its model mentions (preconditions, adds, deletes) keep their
values from the action's start until it finishes, so an action is not pre-empted by its own
progress: a pick whose object is grasped but not yet lifted, an opening whose hand is on the
handle (the hand is not empty meanwhile). Any other change is a condition change.

``disturb=True`` perturbs the world once, at a seeded moment between two actions: it undoes the
last action's effect (the robot holds again what it had just put down, an item is back where it
was picked from) or moves an object elsewhere, by resetting the simulator to the changed state.
The reactive BT then recovers; when no branch of the BT covers the state, the goal is replanned
from the observed state (at most ``max_replans`` times). The report counts both.
"""

from cabto.deploy.disturbances import disturb_world
from cabto.deploy.environment import SAME_FAILURES, SimulatedEnvironment
from cabto.deploy.goals import deploy, plan_goal, run_goals
from cabto.deploy.records import Disturbance, GoalRun
from cabto.io.system_file import load_system

__all__ = ["SAME_FAILURES", "Disturbance", "GoalRun", "SimulatedEnvironment", "deploy", "disturb_world", "load_system",
           "plan_goal", "run_goals"]
