"""What ``cabto ground`` writes: PDDL, BTs, the BT system, and the report.

Every file goes through :func:`~cabto.io.files.write_atomic` (a temporary file
and a rename), so a crash never leaves a half-written file, and the report is
written last: a run directory with a ``report.json`` is complete.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import Any

from cabto.bt.export import to_btcpp_xml, to_dot
from cabto.bt.nodes import execute
from cabto.core.actions import ActionSchema
from cabto.grounding.loop import GroundingResult
from cabto.io.files import write_atomic
from cabto.io.system_file import system_to_json
from cabto.planning.coverage import coverage
from cabto.planning.instantiate import instantiate

EXPORTS = ("pddl", "bt")


def metrics(res: GroundingResult) -> dict:
    goals = {}
    steps = []
    domain = res.taskset.domain([a.model for a in res.system.actions]) if res.system.actions else None
    for g, r in res.plans.items():
        entry: dict[str, Any] = {"solvable": r.solved, "status": r.status.value, "expanded": r.expanded,
                                 "method": getattr(r, "method", "bt-expansion")}
        if r.tree is not None:
            run = execute(r.tree, res.taskset.init)
            entry["plan"] = [a.name for a in run.actions]
            steps.append(len(run.actions))
            if domain is not None:  # the share of reachable states from which this BT reaches the goal
                entry["coverage"] = coverage(r.tree, instantiate(domain, res.taskset.task(g), distinct=True),
                                             samples=150)
        else:
            entry["unsupported"] = r.context.unsupported
        goals[g] = entry
    return {"asr": round(res.asr, 4), "csr": 1.0 if res.complete else 0.0, "fc": res.fc,
            "refinement_cycles": res.refinement_cycles, "acts": len(res.system.actions),
            "conds": len(res.system.conditions),
            "steps": round(sum(steps) / len(steps), 2) if steps else 0.0,
            "goals": goals}


def fell_short(rep: dict) -> list[str]:
    """Why a grounding run fell short of a complete, verified system (empty: it did not)."""
    m = rep["metrics"]
    out = [f"goal {g} is not solvable with the grounded models ({e['status']})" if e["status"] != "limit reached"
           else f"goal {g}: planning reached its limit before finding a BT or a proof that there is none "
                "(raise --plan-time, or see planning_context)"
           for g, e in m["goals"].items() if not e["solvable"]]
    stats = (rep.get("lm") or {}).get("stats") or {}
    if stats.get("unusable_replies"):
        jobs = sorted({u["job"] for u in stats.get("unusable", [])})
        out.append(f"the LM's replies to {stats['unusable_replies']} request(s) stayed unusable after every repair "
                   f"({', '.join(jobs)}; see lm.stats.unusable)")
    if m.get("units_not_run"):
        out.append(f"{m['units_not_run']} unit(s) of work could not run: plugin code raised, or a worker "
                   "kept crashing (see errors)")
    if out or not rep["actions"]:
        out += unlearned_skills(rep, stats)
    return out


def unlearned_skills(rep: dict, stats: dict) -> list[str]:
    """For each skill the exploration ran that no learned action uses: what its runs changed, and so
    what the task set lacks to say it (a run that learns nothing says why)."""
    learned = {a["skill"] for a in rep["actions"]}
    out = []
    for skill, t in (stats.get("skills") or {}).items():
        if skill in learned or not t.get("runs"):
            continue
        if not t["started"]:
            out.append(f"skill {skill} ran {t['runs']} time(s) but never found a start it could run from")
        elif t["unchanged"] == t["started"] or not t.get("added", True):
            did = "changed nothing the task set can name" if t["unchanged"] == t["started"] else \
                f"only ended {', '.join(t['changed'])}, and nothing the task set names said where the thing went"
            hand = " (what the hand holds, that it is empty: declare a predicate with role: holding and one with " \
                   "role: handempty, or import with cabto's own)" if skill in ("pick", "place", "stack", "put_in") else ""
            out.append(f"skill {skill} ran {t['started']} time(s) and {did}: no predicate says what it does{hand}")
        else:
            out.append(f"skill {skill} ran {t['started']} time(s), changing {', '.join(t['changed'])}, but no model "
                       "of it held in every start it was checked from (see attempts and refinements)")
    return out


def report_dict(res: GroundingResult, *, settings: dict, runner: dict, lm_usage: dict, lm_stats: dict,
                errors: list[dict] = (), reading: dict | None = None) -> dict:
    per_action = []
    for a in res.system.actions:
        tried = [t for t in res.attempts if t.model == a.model.name]
        ctx = res.checks.get(a.model.name)
        per_action.append({"action": a.model.name, "skill": a.policy.skill, "policy_type": a.policy.type,
                           "consistency": a.consistency, "attempts": len(tried),
                           "consistent_starts": ctx.consistent_starts if ctx else None,
                           "starts": len(ctx.outcomes) if ctx else None,
                           "unverified": list(ctx.unverified) if ctx else []})
    m = metrics(res)
    m["unverified_effects"] = sum(len(a["unverified"]) for a in per_action)
    m["unverified_actions"] = sum(bool(a["unverified"]) for a in per_action)
    m["units_not_run"] = sum(e["count"] for e in errors)
    rep = {
        "taskset": res.taskset.name,
        "settings": settings,
        "metrics": m,
        "actions": per_action,
        "errors": list(errors),
        "unrun": [{"model": k, "why": v} for k, v in sorted(res.unrun.items())],
        "attempts": [{"model": t.model, "attempt": t.attempt, "skill": t.policy.skill,
                      "params": dict(t.policy.params), "rate": round(t.rate, 4), "consistent": t.consistent}
                     for t in res.attempts],
        "refinements": [r.__dict__ for r in res.refinements],
        "rejected": res.rejected,
        "proposals": res.proposals,
        "exhausted": res.exhausted,
        "lm": {"usage": lm_usage, **({"stats": lm_stats} if lm_stats else {})},
        "simulator": runner,
        "time_s": res.phase_s,
    }
    if reading is not None:  # a second reader (an LM) read the task set: who decided what
        rep["reading"] = reading
    rep["vocabulary_notes"] = vocabulary_notes(res.taskset)
    rep["fell_short"] = fell_short(rep)
    if rep["fell_short"]:  # what the scene alone can explain (places no model can tell apart)
        from cabto.scene import classify, scene_warnings

        rep["fell_short"] += [f"the scene: {w}" for w in scene_warnings(res.taskset, classify(res.taskset))]
    return rep


def reading_md(reading: dict | None) -> list[str]:
    """The report's section on a second reader: what it decided, where the readers disagree and the
    line that settles each, and what the atoms contradicted."""
    if not reading:
        return []
    rows = reading["rows"]
    taken = [r for r in rows if r["used"] == "lm"]
    apart = [r for r in rows if r["lines"]]
    lines = ["", "## Reading", "", f"{reading['reader']} read the task set beside the offline reader: "
             f"{len(taken)} of {len(rows)} items taken from it, {len(apart)} where the two disagree."]
    if apart:
        lines += ["", "| item | offline | " + reading["reader"] + " | used | why |", "|---|---|---|---|---|"]
        lines += [f"| {r['field']} | {r['offline']} ({r['offline_confidence']}) | {r['lm']} | {r['used']} | "
                  f"{r['why']} |" for r in apart]
        lines += ["", "To settle an item either way, add one of these lines to the task set:", ""]
        lines += [f"- `{x}`" for r in apart for x in r["lines"]]
    if reading.get("contradictions"):
        lines += ["", "What the atoms contradicted (the offline reading was kept for those items):", ""]
        lines += [f"- {c}" for c in reading["contradictions"]]
    if reading.get("notes"):
        lines += ["", "Notes:", ""] + [f"- {n}" for n in reading["notes"]]
    lines += ["", f"Every item's two readings, and why one was used: report.json, `reading.rows` "
              f"({len(rows) - len(apart)} where both agree)."]
    return lines


def report_md(rep: dict) -> str:
    m = rep["metrics"]
    s = rep["settings"]
    lines = [f"# Grounding report: {rep['taskset']}", "",
             f"LM backend `{s.get('lm')}`, simulator `{s.get('simulator')}`, seed {s.get('seed')}.", "",
             "| ASR | CSR | FC | refinement cycles | Acts | Conds | Steps |", "|---|---|---|---|---|---|---|",
             f"| {m['asr']:.1%} | {m['csr']:.0%} | {m['fc']} | {m['refinement_cycles']} | {m['acts']} | "
             f"{m['conds']} | {m['steps']} |", "", "## Goals", "", "| goal | solvable | planning | coverage | plan |",
             "|---|---|---|---|---|"]
    for g, e in m["goals"].items():
        plan = ", ".join(e.get("plan", [])) or "unsupported: " + ", ".join(e.get("unsupported", []))
        cov = e.get("coverage")
        share = f"{cov['share']:.0%} of {cov['states']}{' sampled' if cov['sampled'] else ''} states" if cov else "-"
        lines.append(f"| {g} | {'yes' if e['solvable'] else 'no'} | {e['status']} ({e.get('method', '')}), "
                     f"{e['expanded']} expanded | {share} | {plan} |")
    if rep.get("fell_short"):
        lines += ["", "**The run fell short:**", ""] + [f"- {w}" for w in rep["fell_short"]]
    if rep.get("vocabulary_notes"):
        lines += [""] + [f"Note: {n}." for n in rep["vocabulary_notes"]]
    lines += reading_md(rep.get("reading"))
    lines += ["", "## Actions", "", "| action | skill | consistency | attempts | not verified (unobservable) |",
              "|---|---|---|---|---|"]
    for a in rep["actions"]:
        lines.append(f"| {a['action']} | {a['policy_type']}/{a['skill']} | {a['consistent_starts']}/{a['starts']} "
                     f"({a['consistency']:.0%}) | {a['attempts']} | {', '.join(a.get('unverified', [])) or '-'} |")
    if m.get("unverified_effects"):
        lines += ["", f"{m['unverified_effects']} effect(s) of {m['unverified_actions']} action(s) are on "
                  "predicates the simulator cannot observe: their consistency is not verified."]
    if rep.get("errors"):
        lines += ["", "## Errors", "", "These units of work could not run (plugin code raised, or the worker "
                  "running them kept crashing):", "",
                  "| actions | unit | policy type | error | where | units |", "|---|---|---|---|---|---|"]
        for e in rep["errors"]:
            acts = ", ".join(e["actions"]) + (", ..." if e["count"] > len(e["actions"]) else "")
            lines.append(f"| {acts} | {e['unit']} | {e['policy_type']} | {e['error']} | {e['where'] or '-'} "
                         f"| {e['count']} |")
    if rep.get("dropped"):
        lines += ["", "## Not exported to PDDL", ""] + [f"- {d['model']}: {d['why']}" for d in rep["dropped"]]
    if rep.get("static_preconditions_dropped"):
        lines += ["", "## Static preconditions not exported", "",
                  "True in the initial state, changed by no action, and implied wherever the action's other "
                  "preconditions can hold (the action applies in the same reachable states without them):", ""]
        lines += [f"- {d['model']}: {', '.join(d['atoms'])}" for d in rep["static_preconditions_dropped"]]
    if rep.get("unrun"):
        lines += ["", "## Checks that could not run", ""] + [f"- {u['model']}: {u['why']}" for u in rep["unrun"]]
    starts = rep["simulator"].get("unrealized_starts") or {}
    if starts.get("without_start"):
        lines += ["", "## Starts the simulator could not realise", "",
                  f"{starts['without_start']} of {starts['probes']} exploration probes found no start: the "
                  "simulator could not put the scene in a state with the atoms they asked for, so they "
                  "taught nothing.", "", "| reason | probes |", "|---|---|"]
        lines += [f"| {r['reason']} | {r['count']} |" for r in starts["reasons"]]
        if starts["atoms"]:
            lines += ["", "| atom it could not realise | probes |", "|---|---|"]
            lines += [f"| {a['atom']} | {a['count']} |" for a in starts["atoms"]]
    lines += ["", "## Refinements", ""]
    for r in rep["refinements"]:
        lines.append(f"- {r['model']}: {r['why']}")
        lines += [f"  > {e}" for e in r.get("evidence", "").splitlines()[:4]]
    if not rep["refinements"]:
        lines.append("none")
    if rep["rejected"]:
        lines += ["", "## Rejected proposals", ""] + [f"- {r['model']}: {r['why']}" for r in rep["rejected"]]
    u, sim, t = rep["lm"]["usage"], rep["simulator"], rep["time_s"]
    lines += ["", "## Cost", "",
              f"- LM: {u['calls']} calls, {u['prompt_tokens']} prompt + {u['completion_tokens']} completion "
              f"tokens, ${u['cost_usd']:.4f}" + _lm_extra(rep["lm"].get("stats") or {}),
              f"- simulator: {sim['policy_executions']} policy executions ({sim['probes_run']} probes and "
              f"{sim['checks_run']} checks run, {sim['replayed_from_journal']} replayed from the journal) on "
              f"{sim['executor']} with {sim['workers']} worker(s)",
              "- wall time: " + ", ".join(f"{k} {v:.1f} s" for k, v in t.items()), ""]
    return "\n".join(lines)


def _lm_extra(stats: dict) -> str:
    parts = [f"{stats[k]} {k.replace('_', ' ')}" for k in ("cache_hits", "invalid_replies", "unusable_replies", "retries")
             if k in stats]
    return f" ({', '.join(parts)})" if parts else ""


def vacuous_actions(domain, tasks) -> dict[str, str]:
    """The actions whose preconditions hold in no state reachable from any task's initial state, even
    with deletes ignored (so in no reachable state at all): a planner given other goals could use
    them, the robot never can. Name -> why. Not exported to PDDL (the report lists them)."""
    used: set[str] = set()
    for task in _distinct_inits(tasks):
        used |= {a.schema for a in instantiate(domain, task, distinct=True).actions}
    return {s.name: "its preconditions hold in no state reachable from the initial state "
                    "(not even with deletes ignored)" for s in domain.schemas if s.name not in used}


def _distinct_inits(tasks) -> list:
    """One task per initial state (grounding does not depend on the goal)."""
    return list({frozenset(t.init): t for t in tasks}.values())


def _instances(domain, tasks) -> list[frozenset]:
    return [frozenset((a.schema, a.args) for a in instantiate(domain, t, distinct=True).actions) for t in tasks]


def static_preconditions(domain, tasks) -> tuple[tuple, dict[str, list[str]]]:
    """The schemas with the static atoms that say nothing dropped from their preconditions, and what
    was dropped (name -> atoms).

    A precondition atom is *static* when no action adds or deletes its predicate, so it holds exactly
    where the initial state says. It is dropped when dropping it leaves every task's relaxed-reachable
    ground actions exactly as they were: then it holds wherever the action's other preconditions can
    hold, and the action applies in the same reachable states with or without it (a nullary fact of
    the initial state such as ``BigBoxNeedTwoFrankaHoldTogether()``, or ``CanGrasp(?r, ?x)`` where the
    other preconditions already pin ?x to the arm's bottle). A static atom that does restrict the
    bindings (the consistency evidence needed it) stays."""
    from dataclasses import replace

    fluent = {a.predicate for s in domain.schemas for a in s.add | s.delete}
    tasks = _distinct_inits(tasks)
    base = _instances(domain, tasks)
    schemas = list(domain.schemas)
    dropped: dict[str, list[str]] = {}
    for i in range(len(schemas)):
        for atom in sorted(schemas[i].pre):
            if atom.predicate in fluent:
                continue
            trial = list(schemas)
            trial[i] = replace(schemas[i], pre=schemas[i].pre - {atom})
            if _instances(replace(domain, schemas=tuple(trial)), tasks) == base:
                schemas = trial
                dropped.setdefault(schemas[i].name, []).append(str(atom))
    return tuple(schemas), dropped


def exported_domain(ts, schemas) -> tuple[Any, dict[str, str], dict[str, list[str]]]:
    """The domain ``--export pddl`` writes for the grounded ``schemas``: vacuous actions left out and
    static atoms that say nothing dropped from the preconditions (both equivalent on every state
    reachable from the task set's initial state), and an action that this made the same as another
    but for its name left out (the loop admits no twins; dropping statics can make them). Also
    returns what was dropped and why."""
    domain = ts.domain(tuple(schemas))
    vacuous = vacuous_actions(domain, ts.tasks())
    kept = ts.domain(tuple(s for s in schemas if s.name not in vacuous))
    simpler, statics = static_preconditions(kept, ts.tasks())
    first: dict[ActionSchema, str] = {}  # the model but for its name -> its first name
    for s in sorted(simpler, key=lambda s: s.name):
        first.setdefault(replace(s, name=""), s.name)
    vacuous |= {s.name: f"the same model as {first[replace(s, name='')]}" for s in simpler
                if first[replace(s, name="")] != s.name}
    return ts.domain(tuple(s for s in simpler if s.name not in vacuous)), vacuous, statics


def restatements_in_force(ts) -> dict[str, str]:
    """The predicates an import left unobserved as restatements (each -> the one it restates) whose
    declared role is still none (a user who deleted the declaration observes it again)."""
    roles = ts.scene_dict().get("roles") or {}
    raw = ts.scene_dict().get("unobserved_restatements") or {}
    if not isinstance(raw, dict):  # a hand-written list of names
        raw = {str(n): "a predicate the atoms use" for n in raw}
    return {str(n): str(m) for n, m in raw.items() if str(roles.get(n, "")).strip().lower() == "none"}


def vocabulary_notes(ts) -> list[str]:
    """What cabto added to the task set's own vocabulary, said in the exported domain and the report:
    predicates for the robot's hand, and types inferred from how the atoms use each object."""
    from cabto.scene.robot_state import added_predicates

    notes = []
    added = added_predicates(ts)
    if added:
        notes.append(f"added by cabto: {', '.join(added)} (the task set named no predicate for what the hand "
                     "holds; they are observed like any other, and the problems' initial states say the hands "
                     "are empty)")
    from cabto.io.pddl.binding import SYNONYMS
    from cabto.scene.robot_state import SPLIT

    for robot, arms in (ts.scene_dict().get(SPLIT) or {}).items():
        notes.append(f"added by cabto: {' and '.join(arms)}, the two arms of {robot} on the dual-arm platform (what "
                     f"the problems say of {robot} holds of each)")
    synonyms = ts.scene_dict().get(SYNONYMS) or {}
    if synonyms:
        notes.append("the initial state says " + ", ".join(f"{q} wherever it says {' or '.join(ps)}"
                                                            for q, ps in synonyms.items())
                     + ": read as the same relation, both are observed wherever one holds")
    stated = ts.scene_dict().get("stated_empty_hands") or []
    if stated:
        notes.append(f"the initial state says the hands are empty ({', '.join(stated)}): the problems listed no atom "
                     "of it, and no hand holds anything at the start")
    negations = ts.scene_dict().get("negation_predicates") or []
    if negations:
        notes.append(f"added by cabto: {', '.join(negations)}, each the negation of the predicate it names, for the "
                     "goals that ask that something not hold")
    restated = restatements_in_force(ts)
    if restated:
        notes.append("not observed by cabto: " + ", ".join(f"{n} (restates {m})" for n, m in restated.items())
                     + f"; no atom of the problems uses {'it' if len(restated) == 1 else 'them'}, so the import "
                       "declared role: none")
    inferred = ts.scene_dict().get("inferred_types") or []
    if inferred:
        notes.append(f"types inferred by cabto from how the atoms use each object: {', '.join(inferred)} (the "
                     "predicates were untyped)")
    return notes


def write_outputs(res: GroundingResult, out: str | Path, exports=EXPORTS, **report_parts) -> tuple[list[Path], dict]:
    """Write the run directory, the report last; return the files written and the report."""
    from cabto.io.pddl import write_pddl

    out = Path(out)
    ts = res.taskset
    domain = ts.domain(res.system.schemas)
    kept, dropped, statics = exported_domain(ts, res.system.schemas)
    written: list[Path] = []
    if "pddl" in exports:
        written += write_pddl(kept, ts.tasks(), out, vocabulary_notes(ts))
    if "bt" in exports:
        for g, r in res.plans.items():
            if r.tree is not None:
                written.append(write_atomic(out / "bt" / f"{g}.xml", to_btcpp_xml({g: r.tree}, domain)))
                written.append(write_atomic(out / "bt" / f"{g}.dot", to_dot(r.tree, g)))
    written.append(write_atomic(out / "system.json", system_to_json(ts.name, res.system)))
    rep = report_dict(res, **report_parts)
    rep["dropped"] = [{"model": n, "why": why} for n, why in sorted(dropped.items())]
    rep["static_preconditions_dropped"] = [{"model": n, "atoms": a} for n, a in sorted(statics.items())]
    written.append(write_atomic(out / "report.md", report_md(rep)))
    text = json.dumps(rep, indent=2, sort_keys=True) + "\n"
    written.append(write_atomic(out / "report.json", text))
    return written, json.loads(text)  # the report as a reader of report.json sees it

