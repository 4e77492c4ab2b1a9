"""Comparing a grounded domain with a reference domain: because a domain can make every goal solvable
and still be wrong.

* Per action: each ground instance of a learned action is matched with the reference ground action
  closest to it (the most shared effects, then preconditions); precision and recall of its
  preconditions and of its (signed) effects against that match, averaged over the instances.
* Exploration walks (Mahdavi et al., NeurIPS 2024): random walks from the initial state in one
  domain, replayed in the other. A step s → s' is reproduced when some ground action of the other
  domain is applicable in s and leads exactly to s'; a walk scores the share of its steps
  reproduced before the first that is not. Recall is reference walks replayed in the learned
  domain, precision learned walks in the reference; their harmonic mean is the score. Matching by
  states, not action names, lets two domains with different action names be compared.
"""

from __future__ import annotations

import random
from collections import Counter

from cabto.core.actions import GroundAction


def _f1(p: float, r: float) -> float:
    return 2 * p * r / (p + r) if p + r else 0.0


def _pr(learned: frozenset, ref: frozenset) -> tuple[float, float]:
    both = len(learned & ref)
    return (both / len(learned) if learned else 1.0), (both / len(ref) if ref else 1.0)


def _effects(a: GroundAction) -> frozenset:
    return frozenset({("+", x) for x in a.add} | {("-", x) for x in a.delete - a.add})


def _ground(domain, task) -> list[GroundAction]:
    from cabto.planning.instantiate import instantiate

    return list(instantiate(domain, task, distinct=True).actions)


def compare_domains(learned, reference, task, walks: int = 40, length: int = 8, seed: int = 0) -> dict:
    """The comparison of domain ``learned`` with ``reference`` on ``task`` (its objects and init)."""
    la, ra = _ground(learned, task), _ground(reference, task)
    ref_eff = [(_effects(r), r) for r in ra]
    params = {s.name: [p.name for p in s.parameters] for s in learned.schemas}
    per: dict[str, dict] = {}
    for a in la:
        ea = _effects(a)
        best = max(ref_eff, key=lambda er: (len(ea & er[0]) / max(1, len(ea | er[0])),
                                            len(a.pre & er[1].pre) / max(1, len(a.pre | er[1].pre))),
                   default=None)
        entry = per.setdefault(a.schema, {"n": 0, "pre_p": 0.0, "pre_r": 0.0, "eff_p": 0.0, "eff_r": 0.0,
                                          "matches": Counter(), "differs": Counter()})
        entry["n"] += 1
        if best is None:
            continue
        r = best[1]
        names = dict(zip(a.args, params.get(a.schema, ())))
        for kind, atoms in (("pre_missing", {("", x) for x in r.pre - a.pre}),
                            ("pre_extra", {("", x) for x in a.pre - r.pre}),
                            ("eff_missing", best[0] - ea), ("eff_extra", ea - best[0])):
            entry["differs"].update((kind, sign + _lifted(x, names)) for sign, x in atoms)
        pp, pr = _pr(a.pre, r.pre)
        ep, er = _pr(ea, best[0])
        entry["pre_p"] += pp
        entry["pre_r"] += pr
        entry["eff_p"] += ep
        entry["eff_r"] += er
        entry["matches"][r.schema] += 1
    actions = {}
    for name, e in sorted(per.items()):
        n = e["n"]
        actions[name] = {"matches": e["matches"].most_common(1)[0][0] if e["matches"] else None, "instances": n,
                         "pre_precision": round(e["pre_p"] / n, 3), "pre_recall": round(e["pre_r"] / n, 3),
                         "eff_precision": round(e["eff_p"] / n, 3), "eff_recall": round(e["eff_r"] / n, 3),
                         # the atoms (over the learned action's parameters) that differ from the closest
                         # reference action in at least half of the instances
                         "differs": {k: sorted(x for (k2, x), c in e["differs"].items() if k2 == k and 2 * c >= n)
                                     for k in ("pre_missing", "pre_extra", "eff_missing", "eff_extra")}}
    rng = random.Random(seed)
    recall = _walk_score(ra, la, task.init, walks, length, rng)
    precision = _walk_score(la, ra, task.init, walks, length, rng)
    return {"actions": actions, "ground_actions": {"learned": len(la), "reference": len(ra)},
            "walk": {"recall": round(recall, 3), "precision": round(precision, 3),
                     "f1": round(_f1(precision, recall), 3), "walks": walks, "length": length}}


def _lifted(atom, names: dict[str, str]) -> str:
    return f"{atom.predicate}({', '.join(names.get(x, x) for x in atom.args)})"


def differences(entry: dict) -> str:
    """One line: what an action of :func:`compare_domains` lacks and has besides against its closest
    reference action (preconditions; effects signed, + added and - deleted)."""
    d = entry.get("differs") or {}
    parts = []
    for label, pre, eff in (("lacks", "pre_missing", "eff_missing"), ("extra", "pre_extra", "eff_extra")):
        items = ([f"pre {', '.join(d[pre])}"] if d.get(pre) else []) + ([f"eff {', '.join(d[eff])}"] if d.get(eff) else [])
        if items:
            parts.append(f"{label}: {'; '.join(items)}")
    return " | ".join(parts) or "–"


def _walk_score(src: list[GroundAction], dst: list[GroundAction], init, walks: int, length: int,
                rng: random.Random) -> float:
    if not src:
        return 0.0
    scores = []
    for _ in range(walks):
        s, steps = frozenset(init), []
        for _ in range(length):
            options = [a for a in src if a.applicable(s)]
            if not options:
                break
            nxt = rng.choice(options).apply(s)
            steps.append((s, nxt))
            s = nxt
        if not steps:
            continue
        ok = 0
        for before, after in steps:
            if not any(b.applicable(before) and b.apply(before) == after for b in dst):
                break
            ok += 1
        scores.append(ok / len(steps))
    return sum(scores) / len(scores) if scores else 0.0
