"""What each skill's exploration runs did, per skill: said when a run learns nothing for it."""

from __future__ import annotations


class SkillTally:
    """Per skill: runs, runs that found a start, runs that changed nothing the task set names, and
    the predicates its runs changed (all, and those they made true)."""

    def __init__(self) -> None:
        self.by_skill: dict[str, dict] = {}

    def record(self, skill: str, before, after) -> None:
        t = self.by_skill.setdefault(skill, {"runs": 0, "started": 0, "unchanged": 0, "changed": set(), "added": set()})
        t["runs"] += 1
        if before is not None and after is not None:
            t["started"] += 1
            t["unchanged"] += before == after
            t["changed"].update(a.predicate for a in before ^ after)
            t["added"].update(a.predicate for a in after - before)

    def as_dict(self) -> dict[str, dict]:
        return {n: {**t, "changed": sorted(t["changed"]), "added": sorted(t["added"])}
                for n, t in sorted(self.by_skill.items())}
