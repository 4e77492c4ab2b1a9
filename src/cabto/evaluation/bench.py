"""``cabto bench``: measure grounding the way the paper does, for any LM backend.

Tables, in the paper's layout:

1. *High-level proposal* (Table 1): per task set, with and without planning-context feedback, over
   K trials (seeds seed … seed+K−1): ASR, CSR and FC, and the Acts, Conds and Steps of the systems.
2. *Policy sampling* (Table 2): per action model of the grounded system, and per policy type that
   offers its skill: the share of trials whose first policy (no execution context) is consistent,
   and the share consistent within up to three more, context-guided attempts.
3. *Cross-level refinement* (Table 3): the paper's defect types injected into the grounded (correct)
   models — a missing precondition, an unverified add effect, a stale delete — and how often
   refinement repairs each (the repaired model is consistent), restores it exactly, and in how many
   cycles. A defect the simulator cannot tell apart from the correct model (the check passes
   anyway) is reported as benign, not counted.
4. *Domains*: each grounded domain against the task set's reference domain (``domains/``): per-action
   precision and recall of preconditions and effects, and the exploration-walk score.
5. *Deployment*: each goal's BT run on the robot (``cabto run``), undisturbed and disturbed, per trial.

Every run directory is journaled, so ``--resume`` continues an interrupted bench; with the same seed
a rerun reproduces the figures. The report: ``report.json``, ``report.md``, and a self-contained
``report.html`` with each goal's BT drawn, before/after images of every action's consistency check
and the deployment frames.
"""

from __future__ import annotations

import json
import random
import time
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any
from collections.abc import Callable

from cabto.core.actions import ActionSchema
from cabto.core.atoms import Atom
from cabto.errors import CabtoError
from cabto.status import progress_logger

TABLES = ("proposal", "policies", "refinement", "domains", "deploy", "heldout")
DEFECTS = ("missing-precondition", "unverified-add", "stale-delete")


@dataclass
class BenchConfig:
    tasksets: list[str]
    trials: int = 1
    seed: int = 0
    lm: str = "offline"
    lm_options: dict = field(default_factory=dict)
    tables: tuple[str, ...] = TABLES
    policy_types: list[str] | None = None  # Table 2: default every installed type offering the skill
    defects: int = 2  # per defect kind and task set
    attempts: int = 3  # Table 2: context-guided attempts after the first
    n_starts: int = 5
    jobs: int = 1
    executor: str = "auto"
    ray_address: str | None = None
    unit_timeout: float | None = None
    retries: int = 2
    resume: bool = False
    entry_points: bool = True
    images: bool = True
    planner: str = "auto"  # completeness checks (auto or bt-expansion) and deployment (any registered planner)
    plan_time: float = 60.0  # seconds per planner call
    heldout: int = 10  # held-out goals per task set (the heldout table)


def _mean(xs) -> float:
    xs = list(xs)
    return round(sum(xs) / len(xs), 4) if xs else 0.0


class Bench:
    def __init__(self, cfg: BenchConfig, out: str | Path, progress: Callable[[str, str], None] | None = None):
        self.cfg, self.out = cfg, Path(out)
        self.say = progress or progress_logger("cabto.evaluation")
        self.report: dict[str, Any] = {"settings": {k: v for k, v in cfg.__dict__.items() if k != "resume"},
                                       "tasksets": {}}
        self.media: dict[str, dict] = {}  # per task set: trees, check images, deployment frames

    def _planning(self) -> dict:
        """The grounding loop's planner settings: its completeness check knows auto and bt-expansion;
        another planner (deployment only) leaves the check on auto."""
        planner = self.cfg.planner if self.cfg.planner in ("auto", "bt-expansion") else "auto"
        return {"planner": planner, "plan_time": self.cfg.plan_time}

    # -- Table 1 ---------------------------------------------------------------------------------

    def _ground(self, name: str, path: str, feedback: bool, k: int):
        from cabto.grounding.loop import GroundingConfig
        from cabto.grounding.pipeline import ground_taskset

        c = self.cfg
        config = GroundingConfig(seed=c.seed + k, n_starts=c.n_starts, max_fc=5 if feedback else 0,
                                 **self._planning())
        run_dir = self.out / "runs" / name / ("feedback" if feedback else "no-feedback") / f"trial-{k}"
        return ground_taskset(path, run_dir, lm=c.lm, lm_options=dict(c.lm_options), config=config, jobs=c.jobs,
                              resume=c.resume, entry_points=c.entry_points, executor=c.executor,
                              ray_address=c.ray_address, unit_timeout=c.unit_timeout, retries=c.retries)

    def proposal(self, name: str, path: str) -> dict:
        rows = {}
        self.best = None
        for feedback in (True, False):
            trials = []
            for k in range(self.cfg.trials):
                self.say("proposal", f"{name}: {'with' if feedback else 'without'} feedback, trial {k + 1}")
                run = self._ground(name, path, feedback, k)
                m = run.report["metrics"]
                trials.append({"seed": self.cfg.seed + k, "asr": m["asr"], "csr": m["csr"], "fc": m["fc"],
                               "acts": m["acts"], "conds": m["conds"], "steps": m["steps"],
                               "time_s": run.report["time_s"]["total"], "lm_usage": run.report["lm"]["usage"]})
                if feedback and k == 0:
                    self.best = run
            rows["feedback" if feedback else "no_feedback"] = {
                "asr": _mean(t["asr"] for t in trials), "csr": _mean(t["csr"] for t in trials),
                "fc": _mean(t["fc"] for t in trials), "acts": _mean(t["acts"] for t in trials),
                "conds": _mean(t["conds"] for t in trials), "steps": _mean(t["steps"] for t in trials),
                "trials": trials}
        return rows

    # -- the simulator work of tables 2 and 3 -------------------------------------------------------

    @contextmanager
    def _runner(self, path: str, name: str, pts: dict, label: str):
        """A journaled runner on the configured executor, for one table's simulator work."""
        import cabto
        from cabto.grounding.executor import make_executor
        from cabto.grounding.journal import Journal
        from cabto.grounding.runner import Runner
        from cabto.grounding.work import WorkerSpec

        spec = WorkerSpec(path, "pybullet", (), tuple((n, ()) for n in pts), self.cfg.seed, (), self.cfg.entry_points)
        journal = Journal(self.out / "runs" / name / f"{label}.jsonl",
                          {"cabto": cabto.__version__, "world": spec.digest(), "table": label,
                           "seed": self.cfg.seed, "lm": self.cfg.lm}, resume=self.cfg.resume)
        try:
            with make_executor(spec, self.cfg.jobs, self.cfg.executor, ray_address=self.cfg.ray_address,
                               unit_timeout=self.cfg.unit_timeout, retries=self.cfg.retries) as ex:
                yield Runner(ex, journal)
        finally:
            journal.close()

    def _lm(self, reg):
        options = dict(self.cfg.lm_options)
        if self.cfg.lm in ("offline", "litellm"):
            options.setdefault("seed", self.cfg.seed)
        return reg.create("lm", self.cfg.lm, **options)

    def _policy_types(self, reg, sim_caps) -> dict:
        names = self.cfg.policy_types or reg.names("policy")
        out = {}
        for n in names:
            pt = reg.create("policy", n)
            # By default a type that cannot run here (a VLA type with no model installed) is left out.
            if pt.requires <= sim_caps and (self.cfg.policy_types or getattr(pt, "available", lambda: True)()):
                out[n] = pt
        return out

    def policies(self, name: str, path: str, ts) -> list[dict]:
        """Table 2 on the grounded system of the first feedback trial."""
        from cabto.grounding.loop import derive_seed, model_key, skill_of
        from cabto.grounding.work import CheckUnit
        from cabto.plugins.interfaces import PolicyRequest
        from cabto.plugins.registry import PluginRegistry

        if self.best is None or not self.best.result.system.actions:
            return []
        reg = PluginRegistry(entry_points=self.cfg.entry_points)
        sim_caps = reg.create("simulator", "pybullet").capabilities
        pts = self._policy_types(reg, sim_caps)
        skills = {pt_name: {s.name: s for s in pt.skills(ts)} for pt_name, pt in pts.items()}
        models = [a.model for a in self.best.result.system.actions]
        lm = self._lm(reg)
        with self._runner(path, name, pts, "policies") as runner:
            jobs = []  # (model, policy type, skill, trial)
            for m in models:
                for pt_name, pskills in skills.items():
                    hit = skill_of(m, {k: (pt_name, s) for k, s in pskills.items()})
                    if hit is None:
                        continue
                    for k in range(self.cfg.trials):
                        jobs.append((m, pt_name, hit[1], k))
            history: list[list] = [[] for _ in jobs]
            done = [False] * len(jobs)
            first_ok = [False] * len(jobs)
            for attempt in range(1 + self.cfg.attempts):
                idx = [i for i in range(len(jobs)) if not done[i]]
                if not idx:
                    break
                self.say("policies", f"{name}: attempt {attempt + 1}, {len(idx)} checks")
                units = []
                for i in idx:
                    m, pt_name, skill, k = jobs[i]
                    # The LM backend's policy first (Eq. 4), the policy type's sampler otherwise: as the loop does.
                    pol = lm.sample_policy(PolicyRequest(ts, m, skill, pt_name, tuple(history[i])))
                    if pol is None:
                        rng = random.Random(derive_seed(self.cfg.seed + k, "bench-policy", model_key(m), pt_name,
                                                        attempt))
                        pol = pts[pt_name].sample(skill, rng, tuple(history[i]))
                    units.append(CheckUnit(m, pol, self.cfg.n_starts,
                                           derive_seed(self.cfg.seed + k, "bench-check", model_key(m), pt_name, attempt)))
                for i, ctx in zip(idx, runner.run(units)):
                    ok = bool(ctx.outcomes) and ctx.rate >= 0.8
                    history[i].append(ctx)
                    if ok:
                        done[i] = True
                        first_ok[i] = first_ok[i] or attempt == 0
                    elif not ctx.outcomes:
                        done[i] = True  # no start: more attempts cannot help
        rows: dict[tuple, dict] = {}
        for i, (m, pt_name, skill, _k) in enumerate(jobs):
            r = rows.setdefault((m.name, pt_name), {"action": m.name, "policy_type": pt_name, "skill": skill.name,
                                                    "trials": 0, "first": 0, "within": 0, "attempts": []})
            r["trials"] += 1
            r["first"] += first_ok[i]
            ok_any = any(bool(c.outcomes) and c.rate >= 0.8 for c in history[i])
            r["within"] += ok_any
            r["attempts"].append(len(history[i]))
        out = []
        for r in rows.values():
            n = r.pop("trials")
            out.append({**r, "trials": n, "no_context_rate": round(r.pop("first") / n, 4),
                        "with_context_rate": round(r.pop("within") / n, 4)})
        return out

    # -- Table 3 ------------------------------------------------------------------------------------

    def _defects(self, models: list[ActionSchema], ts, rng: random.Random) -> list[tuple]:
        """(kind, correct model, defective model, what was injected), ``defects`` per kind."""
        out = []
        preds = {p.name: p for p in ts.predicates}
        for kind in DEFECTS:
            cands = []
            for m in models:
                if kind == "missing-precondition":
                    cands += [(m, replace(m, pre=m.pre - {a}), f"pre -{a}") for a in sorted(m.pre)]
                elif kind == "stale-delete":
                    cands += [(m, replace(m, delete=m.delete - {a}), f"del -{a}") for a in sorted(m.delete)]
                else:
                    params = {p.name: p.type for p in m.parameters}
                    for pred in preds.values():
                        for args in _typed_tuples(pred, params, ts):
                            a = Atom(pred.name, args)
                            if a not in m.pre | m.add | m.delete:
                                cands.append((m, replace(m, add=m.add | {a}), f"add +{a}"))
            rng.shuffle(cands)
            for m, bad, what in cands[: self.cfg.defects]:
                out.append((kind, m, replace(bad, description=m.description), what))
        return out

    def refinement(self, name: str, path: str, ts) -> list[dict]:
        from cabto.grounding.loop import Cabto, GroundingConfig, model_key
        from cabto.plugins.registry import PluginRegistry

        if self.best is None or not self.best.result.system.actions:
            return []
        reg = PluginRegistry(entry_points=self.cfg.entry_points)
        system = self.best.result.system
        pts = {a.policy.type for a in system.actions}
        types = {n: reg.create("policy", n) for n in pts}
        models = [a.model for a in system.actions]
        rows = []
        with self._runner(path, name, types, "refinement") as runner:
            for i, (kind, good, bad, what) in enumerate(self._defects(models, ts, random.Random(self.cfg.seed))):
                lm = self._lm(reg)
                loop = Cabto(ts, lm=lm, policy_types=types, runner=runner,
                             config=GroundingConfig(seed=self.cfg.seed + i, n_starts=self.cfg.n_starts,
                                                    **self._planning()))
                self.say("refinement", f"{name}: {kind} {good.name}: {what}")
                res = loop.validate([bad], tuple(m for m in models if m.name != good.name))
                first = [a for a in res.attempts if a.model == bad.name and a.attempt == 1][:1]
                accepted = bool(res.system.actions)
                if accepted and not res.refinements:
                    # The defective model itself passed: at once (the simulator cannot tell it from the
                    # correct one), or at a later attempt from luckier starts (the check missed it).
                    outcome = "benign" if first and first[0].consistent else "missed"
                else:
                    outcome = "repaired" if accepted else "failed"
                plain = model_key(replace(good, distinct=frozenset()))
                restored = any(model_key(replace(a.model, distinct=frozenset())) == plain for a in res.system.actions)
                rows.append({"defect": kind, "action": good.name, "injected": what, "outcome": outcome,
                             "benign": outcome == "benign", "repaired": outcome == "repaired",
                             "restored": restored and outcome == "repaired", "cycles": res.refinement_cycles,
                             "refinements": [r.why for r in res.refinements]})
        return rows

    # -- domains and deployment -------------------------------------------------------------------------

    def domains(self, name: str, ts) -> dict | None:
        from cabto.evaluation.compare import compare_domains
        from cabto.grounding.outputs import exported_domain
        from cabto.io.pddl import bind_to_taskset, load_domain
        from cabto.io.taskset import reference_domain_path

        ref = reference_domain_path(ts.name)
        if self.best is None or ref is None or not Path(ref).exists():
            return None
        reference = bind_to_taskset(load_domain(ref), ts)
        learned = exported_domain(ts, self.best.result.system.schemas)[0]  # what --export pddl writes
        return compare_domains(learned, reference, ts.tasks()[0], seed=self.cfg.seed)

    def deploy(self, name: str, ts) -> list[dict]:
        from cabto.deploy import deploy
        from cabto.plugins.registry import PluginRegistry

        if self.best is None or not self.best.result.complete:
            return []
        reg = PluginRegistry(entry_points=self.cfg.entry_points)
        system = self.best.result.system
        types = {n: reg.create("policy", n) for n in {a.policy.type for a in system.actions}}
        planner = None if self.cfg.planner == "auto" else reg.create("planner", self.cfg.planner)
        sim = reg.create("simulator", "pybullet")
        rows, frames = [], {}
        try:
            for goal in ts.goal_names:
                for disturb in (False, True):
                    for k in range(self.cfg.trials):
                        seed = self.cfg.seed + k
                        self.say("deploy", f"{name}: {goal}, seed {seed}{', disturbed' if disturb else ''}")
                        sim.load(ts, seed=seed)
                        want = self.cfg.images and k == 0 and not disturb
                        r = deploy(ts, system, goal, sim=sim, policy_types=types, seed=seed, disturb=disturb,
                                   frames=want, planner=planner, plan_time=self.cfg.plan_time)
                        if want:
                            frames[goal] = r.images
                        rows.append({"goal": goal, "seed": seed, "disturb": disturb, "success": r.success,
                                     "ticks": r.ticks, "sim_seconds": round(r.sim_seconds, 2),
                                     "actions": len(r.actions), "recoveries": r.recoveries,
                                     "reason": r.reason})
        finally:
            sim.close()
        self.media.setdefault(name, {})["frames"] = frames
        return rows

    def heldout(self, name: str, ts) -> dict | None:
        """Goals the task set does not name, planned on the exported files and run on the robot
        (:mod:`cabto.evaluation.heldout`); drawn by walks in the reference domain where there is one."""
        from cabto.evaluation.heldout import draw_goals, heldout_rows, heldout_summary
        from cabto.io.pddl import bind_to_taskset, load_domain
        from cabto.io.taskset import reference_domain_path
        from cabto.plugins.registry import PluginRegistry

        if self.best is None or not self.best.result.complete or self.cfg.heldout < 1:
            return None
        system = self.best.result.system
        ref = reference_domain_path(ts.name)
        walk = ts.domain(bind_to_taskset(load_domain(ref), ts).schemas) if ref is not None and Path(ref).exists() \
            else ts.domain(system.schemas)
        goals = draw_goals(ts, walk, self.cfg.heldout, seed=self.cfg.seed)
        reg = PluginRegistry(entry_points=self.cfg.entry_points)
        types = {n: reg.create("policy", n) for n in {a.policy.type for a in system.actions}}
        sim = reg.create("simulator", "pybullet")
        try:
            rows = heldout_rows(ts, system, self.out / "runs" / name / "feedback" / "trial-0", goals, sim=sim,
                                policy_types=types, seed=self.cfg.seed, plan_time=self.cfg.plan_time, say=self.say)
        finally:
            sim.close()
        return {**heldout_summary(rows), "drawn_in": "reference domain" if ref is not None else "grounded models",
                "rows": rows}

    def check_images(self, name: str, ts) -> dict:
        """Before/after images of one consistency-check start of every action (for report.html)."""
        from cabto.plugins.registry import PluginRegistry
        from cabto.sim.consistency import check_consistency

        if self.best is None:
            return {}
        reg = PluginRegistry(entry_points=self.cfg.entry_points)
        system = self.best.result.system
        types = {n: reg.create("policy", n) for n in {a.policy.type for a in system.actions}}
        sim = reg.create("simulator", "pybullet")
        sim.load(ts, seed=self.cfg.seed)
        out = {}
        try:
            for a in system.actions:
                sim.fresh(render=True)  # each image as its action's own check would see it
                ctx = check_consistency(a.model, types[a.policy.type], a.policy, sim, ts, n_starts=1, seed=self.cfg.seed,
                            images=True)
                if ctx.outcomes:
                    o = ctx.outcomes[0]
                    out[a.model.name] = {"args": o.args, "before": o.before_png, "after": o.after_png,
                                         "consistent": o.consistent}
        finally:
            sim.close()
        return out

    # -- all of it ---------------------------------------------------------------------------------------

    def run(self) -> dict:
        from cabto.io.taskset import load_taskset, resolve_taskset_path

        t0 = time.perf_counter()
        for name in self.cfg.tasksets:
            path = str(resolve_taskset_path(name))
            ts = load_taskset(path)
            entry: dict[str, Any] = {}
            self.best = None
            entry["proposal"] = self.proposal(ts.name, path)  # the other tables use its grounded system
            if "policies" in self.cfg.tables:
                entry["policies"] = self.policies(ts.name, path, ts)
            if "refinement" in self.cfg.tables:
                entry["refinement"] = self.refinement(ts.name, path, ts)
            if "domains" in self.cfg.tables:
                entry["domains"] = self.domains(ts.name, ts)
            if "deploy" in self.cfg.tables:
                entry["deploy"] = self.deploy(ts.name, ts)
            if "heldout" in self.cfg.tables:
                entry["heldout"] = self.heldout(ts.name, ts)
            media = self.media.setdefault(ts.name, {})
            if self.best is not None:
                media["trees"] = {g: r.tree for g, r in self.best.result.plans.items() if r.tree is not None}
                media["domain"] = ts.domain(self.best.result.system.schemas)
                if self.cfg.images:
                    media["checks"] = self.check_images(ts.name, ts)
            self.report["tasksets"][ts.name] = entry
        self.report["summary"] = summary(self.report)
        self.report["time_s"] = round(time.perf_counter() - t0, 1)
        return self.report


def _typed_tuples(pred, params: dict[str, str], ts) -> list[tuple[str, ...]]:
    """Argument tuples for ``pred`` from the action's parameters, respecting types (for injected adds)."""
    import itertools

    pools = []
    for t in pred.types:
        pools.append([n for n, pt in params.items() if ts.types.is_subtype(pt, t)]
                     + sorted(o.name for o in ts.objects if ts.types.is_subtype(o.type, t)))
    return [tuple(c) for c in itertools.product(*pools) if len(set(c)) == len(c)][:40]


def summary(report: dict) -> dict:
    """Figures over all task sets: Table 1 means, Table 2/3 rates, deployment success."""
    out: dict[str, Any] = {}
    props = [e["proposal"] for e in report["tasksets"].values() if e.get("proposal")]
    for key in ("feedback", "no_feedback"):
        rows = [p[key] for p in props if key in p]
        if rows:
            out[key] = {m: _mean(r[m] for r in rows) for m in ("asr", "csr", "fc", "acts", "conds", "steps")}
    pol = [r for e in report["tasksets"].values() for r in e.get("policies") or []]
    if pol:
        out["policies"] = {}
        for pt in sorted({r["policy_type"] for r in pol}):
            rows = [r for r in pol if r["policy_type"] == pt]
            out["policies"][pt] = {"no_context": _mean(r["no_context_rate"] for r in rows),
                                   "with_context": _mean(r["with_context_rate"] for r in rows),
                                   "actions": len(rows)}
    ref = [r for e in report["tasksets"].values() for r in e.get("refinement") or []]
    if ref:
        out["refinement"] = {}
        for kind in DEFECTS:
            rows = [r for r in ref if r["defect"] == kind and not r["benign"]]
            out["refinement"][kind] = {"injected": len([r for r in ref if r["defect"] == kind]),
                                       "effective": len(rows),
                                       "missed": len([r for r in rows if r["outcome"] == "missed"]),
                                       "repaired": _mean(r["repaired"] for r in rows),
                                       "restored": _mean(r["restored"] for r in rows),
                                       "cycles": _mean(r["cycles"] for r in rows if r["repaired"])}
    dep = [r for e in report["tasksets"].values() for r in e.get("deploy") or []]
    if dep:
        out["deploy"] = {"undisturbed": _mean(r["success"] for r in dep if not r["disturb"]),
                         "disturbed": _mean(r["success"] for r in dep if r["disturb"])}
    held = [e["heldout"] for e in report["tasksets"].values() if e.get("heldout")]
    if held:
        out["heldout"] = {"planned": _mean(h["planned"] for h in held), "reached": _mean(h["reached"] for h in held),
                          "goals": sum(h["goals"] for h in held)}
    dom = [e["domains"] for e in report["tasksets"].values() if e.get("domains")]
    if dom:
        out["domains"] = {"walk_f1": _mean(d["walk"]["f1"] for d in dom)}
    return out


#: What ``cabto bench`` writes into its folder.
BENCH_FILES = ("report.md", "report.html", "report.json", "runs")


def run_bench(cfg: BenchConfig, out: str | Path, progress=None, *, force: bool = False) -> dict:
    """Run the bench and write report.json, report.md and report.html to ``out`` (checked before
    any work; ``force`` writes beside files cabto did not write)."""
    from cabto.evaluation.report import bench_report_md, report_html
    from cabto.io.files import check_output_dir, staged, write_atomic

    if not cfg.tasksets:
        raise CabtoError("no task sets to bench", field="TASKSET")
    bad = [t for t in cfg.tables if t not in TABLES]
    if bad:
        raise CabtoError(f"unknown table {bad[0]!r}; expected {', '.join(TABLES)}", field="--tables")
    out = check_output_dir(out, force=force or cfg.resume, own=BENCH_FILES)
    bench = Bench(cfg, out, progress)
    report = bench.run()
    text = json.dumps(report, indent=2, sort_keys=True, default=str) + "\n"
    with staged(out, last=("report.json",)) as (stage, _):  # the three reports, or none
        write_atomic(stage / "report.md", bench_report_md(report))
        write_atomic(stage / "report.html", report_html(report, bench.media))
        write_atomic(stage / "report.json", text)
    return json.loads(text)
