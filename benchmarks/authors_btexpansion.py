"""The BT Expansion authors' random problems and their algorithm, as their published code runs them.

A re-implementation (written here, not copied) of what ``scripts/benchmark.py`` and
``src/bt_expansion/algorithm.py`` (``BTExpAlgorithm.run_algorithm_selTree``) of
Caiyishuai/BTExpansion-demo do, operation for operation, so that the baseline costs what theirs
costs:

* problems: ``n`` integer literals; a random start (each literal with probability 1/2); a walk of
  ``n`` actions, each generated from the current state (a literal that holds becomes a
  precondition with probability 1/2, then a delete with probability 1/2; otherwise it is added
  with probability 1/2, else deleted with probability 1/2), the goal being the last new state of
  the walk; then ``n`` more actions generated from states the walks visited, jumping to a random
  visited state after each;
* the algorithm: an explicit tree of leaf and control nodes with parent pointers; after every
  expansion the whole tree is ticked from the start (the stopping test) and its size is counted
  breadth-first; the condition to expand is the first node, in creation order, whose condition is
  not in the list of expanded conditions; an action is a candidate when it adds or requires
  (without deleting) an atom of the condition and deletes none of it; pruning scans the expanded
  conditions; the expanded leaf is deep-copied into its new fallback (with its parent pointers,
  which copies the tree above it); the search stops when the chosen condition (other than the
  goal) holds in the start.
"""

from __future__ import annotations

import copy
import random
from collections import deque


class AuthorsAction:
    def __init__(self, name: str):
        self.name, self.pre, self.add, self.del_set = name, set(), set(), set()

    @classmethod
    def from_state(cls, name: str, state: set, n: int, rng: random.Random) -> AuthorsAction:
        a = cls(name)
        for i in range(n):
            if i in state and rng.random() > 0.5:
                a.pre.add(i)
                if rng.random() > 0.5:
                    a.del_set.add(i)
                continue
            if rng.random() > 0.5:
                a.add.add(i)
                continue
            if rng.random() > 0.5:
                a.del_set.add(i)
        return a


def _after(state: set, a: AuthorsAction) -> set:
    return (state | a.add) - a.del_set


def _walk(prefix: str, state: set, n: int, rng: random.Random, states: list, actions: list, jump: bool) -> None:
    """``n`` actions generated along a walk from ``state`` (new states recorded); with ``jump``, the
    walk moves to a random recorded state after each action (the authors' second loop)."""
    for k in range(n):
        a = AuthorsAction.from_state(f"{prefix}{k}", state, n, rng)
        actions.append(a)
        state = _after(state, a)
        if state not in states:
            states.append(state)
        if jump:
            state = rng.sample(states, 1)[0]


def authors_problem(n: int, rng: random.Random) -> tuple[set, set, list[AuthorsAction]]:
    """(start, goal, actions) as the authors' benchmark draws them (depth = iterations = n)."""
    start = {i for i in range(n) if rng.random() > 0.5}
    states: list[set] = [start]
    actions: list[AuthorsAction] = []
    _walk("a", start, n, rng, states, actions, jump=False)
    goal = states[-1]
    _walk("b", start, n, rng, states, actions, jump=True)
    return start, goal, actions


class _Leaf:
    def __init__(self, kind: str, content):
        self.kind, self.content, self.parent, self.parent_index = kind, content, None, 0

    def tick(self, state):
        if self.kind == "cond":
            return ("success" if self.content <= state else "failure"), self.content
        return ("running" if self.content.pre <= state else "failure"), self.content


class _Control:
    def __init__(self, kind: str):
        self.kind, self.children, self.parent, self.parent_index = kind, [], None, 0

    def add_child(self, subtrees):
        for t in subtrees:
            self.children.append(t)
            t.parent, t.parent_index = self, len(self.children) - 1

    def tick(self, state):
        if self.kind == "?":
            for c in self.children:
                v, o = c.tick(state)
                if v in ("success", "running"):
                    return v, o
            return "failure", "?fails"
        if self.kind == ">":
            for c in self.children:
                v, o = c.tick(state)
                if v in ("failure", "running"):
                    return v, o
            return "success", ">success"
        return self.children[0].tick(state)  # the root holder ('cond')


def _tree_size(bt: _Control) -> int:
    first = bt.children[0]
    if isinstance(first, _Leaf):
        return 0
    queue, count = deque([first]), 0
    while queue:
        node = queue.popleft()
        count += 1
        for c in node.children:
            if isinstance(c, _Leaf):
                count += 1
            else:
                queue.append(c)
    return count


def authors_bt_expansion(start: set, goal: set, actions: list[AuthorsAction]) -> bool:
    """Whether the authors' algorithm finds a BT (``False``: every condition expanded)."""
    bt = _Control("cond")
    g = _Leaf("cond", goal)
    bt.add_child([g])
    nodes, expanded = [g], []
    val, _ = bt.tick(start)
    while val not in ("success", "running"):
        c_node = next((x for x in nodes if x.content not in expanded), None)
        if c_node is None:
            return False
        subtree = _Control("?")
        subtree.add_child([copy.deepcopy(c_node)])
        c = c_node.content
        if c != goal and c <= start:
            return True
        for a in actions:
            if c & ((a.pre | a.add) - a.del_set) and (c - a.del_set) == c:
                cp = (a.pre | c) - a.add
                if any(j <= cp for j in expanded):
                    continue
                seq = _Control(">")
                leaf = _Leaf("cond", cp)
                seq.add_child([leaf, _Leaf("act", a)])
                subtree.add_child([seq])
                nodes.append(leaf)
        c_node.parent.children[0] = subtree
        expanded.append(c)
        val, _ = bt.tick(start)
        _tree_size(bt)
    return True
