"""The bench report as Markdown (tables in the paper's layout) and as one self-contained HTML file
(the same tables, each goal's BT drawn as an SVG diagram, before/after images of every action's
consistency check, and the deployment frames, all inline)."""

from __future__ import annotations

import base64
import html
from typing import Any

from cabto.bt.nodes import Action, Condition, Node, Sequence
from cabto.evaluation.compare import differences


def _pct(x) -> str:
    return "–" if x is None else f"{100 * x:.0f}%"


def _num(x, nd: int = 1) -> str:
    return "–" if x is None else f"{x:.{nd}f}"


def tables(report: dict) -> list[tuple[str, list[str], list[list[str]]]]:
    """(title, header, rows) of every table, shared by the Markdown and HTML renderings."""
    out = []
    ts = report["tasksets"]
    rows = []
    for name, e in ts.items():
        p = e.get("proposal") or {}
        nf, f = p.get("no_feedback", {}), p.get("feedback", {})
        rows.append([name, _pct(nf.get("asr")), _pct(nf.get("csr")), _num(nf.get("fc")), _pct(f.get("asr")),
                     _pct(f.get("csr")), _num(f.get("fc")), _num(f.get("acts")), _num(f.get("conds")),
                     _num(f.get("steps"))])
    out.append(("Table 1: high-level proposal (without / with planning-context feedback)",
                ["task set", "ASR w/o", "CSR w/o", "FC w/o", "ASR", "CSR", "FC", "Acts", "Conds", "Steps"], rows))
    rows = [[name, r["action"], r["policy_type"], _pct(r["no_context_rate"]), _pct(r["with_context_rate"]),
             str(r["trials"])] for name, e in ts.items() for r in e.get("policies") or []]
    if rows:
        out.append(("Table 2: policy sampling (consistent without execution context / within three "
                    "context-guided attempts)", ["task set", "action", "policy type", "no context",
                                                 "with context", "trials"], rows))
    rows = [[name, r["defect"], r["action"], r["injected"], r["outcome"], "yes" if r["restored"] else "no",
             str(r["cycles"])]
            for name, e in ts.items() for r in e.get("refinement") or []]
    if rows:
        out.append(("Table 3: cross-level refinement of injected defects",
                    ["task set", "defect", "action", "injected", "outcome", "restored", "cycles"], rows))
    s = report.get("summary", {}).get("refinement")
    if s:
        out.append(("Table 3 summary (over effective defects: those the first check caught)",
                    ["defect", "injected", "effective", "missed", "repaired", "restored", "cycles"],
                    [[k, str(v["injected"]), str(v["effective"]), str(v["missed"]), _pct(v["repaired"]),
                      _pct(v["restored"]), _num(v["cycles"])] for k, v in s.items()]))
    rows = []
    for name, e in ts.items():
        d = e.get("domains")
        if not d:
            continue
        for a, m in d["actions"].items():
            rows.append([name, a, m["matches"] or "–", f"{m['pre_precision']:.2f} / {m['pre_recall']:.2f}",
                         f"{m['eff_precision']:.2f} / {m['eff_recall']:.2f}", differences(m)])
        w = d["walk"]
        rows.append([name, "exploration walks", "", f"P {w['precision']:.2f}", f"R {w['recall']:.2f} F1 {w['f1']:.2f}",
                     ""])
    if rows:
        out.append(("Grounded vs reference domain (precision / recall; what differs: − the reference has it, "
                    "+ only the grounded action)",
                    ["task set", "action", "closest reference", "preconditions", "effects", "differs"], rows))
    rows = []
    for name, e in ts.items():
        dep = e.get("deploy") or []
        for goal in dict.fromkeys(r["goal"] for r in dep):
            u = [r for r in dep if r["goal"] == goal and not r["disturb"]]
            d = [r for r in dep if r["goal"] == goal and r["disturb"]]
            rows.append([name, goal, f"{sum(r['success'] for r in u)}/{len(u)}", f"{sum(r['success'] for r in d)}/{len(d)}",
                         str(sum(r["recoveries"] for r in d)), _num(sum(r["sim_seconds"] for r in u) / max(1, len(u)))])
    if rows:
        out.append(("Deployment (goal reached, undisturbed / with one disturbance)",
                    ["task set", "goal", "undisturbed", "disturbed", "recoveries", "sim s"], rows))
    rows = []
    for name, e in ts.items():
        h = e.get("heldout")
        if not h:
            continue
        rows.append([name, str(h["goals"]), _pct(h["planned"]), _pct(h["reached"]), ""])
        for r in h["rows"]:
            if not (r["planned"] and r["reached"]) or r["deviations"]:
                why = "; ".join(r["deviations"] + r["failures"][:2]) or r["reason"]
                rows.append([name, r["goal"], ", ".join(r["atoms"]), "reached" if r["reached"] else "not reached",
                             why])
    if rows:
        out.append(("Held-out goals (planned by Fast Downward on the exported files, run on the robot; each "
                    "miss and each action that did other than its model said)",
                    ["task set", "goals / goal", "planned / atoms", "reached", "what differed"], rows))
    return out


def bench_report_md(report: dict) -> str:
    lines = ["# cabto bench", "", f"LM backend: {report['settings']['lm']}; trials: {report['settings']['trials']}; "
             f"seed: {report['settings']['seed']}; {report.get('time_s', 0):.0f} s", ""]
    for title, header, rows in tables(report):
        lines += [f"## {title}", "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        lines += ["| " + " | ".join(c.replace("|", "\\|") for c in r) + " |" for r in rows]
        lines.append("")
    return "\n".join(lines)


# -- BT diagrams ---------------------------------------------------------------------------------

def _label(n: Node) -> tuple[str, str]:
    if isinstance(n, Condition):
        text = " ∧ ".join(sorted(map(str, n.atoms))) or "true"
        return text, "cond"
    if isinstance(n, Action):
        return str(n.action), "act"
    return ("→" if isinstance(n, Sequence) else "?"), ("seq" if isinstance(n, Sequence) else "fb")


def bt_svg(tree: Node, max_label: int = 42) -> str:
    """An SVG drawing of a BT: composites as small boxes (→ sequence, ? fallback), conditions as
    rounded boxes, actions as boxes, edges parent to child; the full label is in each node's title."""
    placed: list[tuple[float, float, float, str, str, str]] = []  # x, y, w, text, kind, full
    edges: list[tuple[float, float, float, float]] = []
    gap, level = 14.0, 64.0
    cursor = [0.0]

    def width(text: str) -> float:
        return min(len(text), max_label) * 6.6 + 18

    def layout(n: Node, depth: int) -> float:
        full, kind = _label(n)
        text = full if len(full) <= max_label else full[: max_label - 1] + "…"
        w = 26.0 if kind in ("seq", "fb") else width(text)
        kids = getattr(n, "children", ()) if kind in ("seq", "fb") else ()
        if kids:
            xs = [layout(c, depth + 1) for c in kids]
            x = (xs[0] + xs[-1]) / 2
            for cx in xs:
                edges.append((x, depth * level + 28, cx, (depth + 1) * level + 6))
        else:
            x = cursor[0] + w / 2
            cursor[0] += w + gap
        placed.append((x, depth * level + 6, w, text, kind, full))
        return x

    layout(tree, 0)
    width_total = max(cursor[0], 60)
    height = max(y for _, y, *_ in placed) + 40
    parts = [f'<svg class="bt" xmlns="http://www.w3.org/2000/svg" width="{width_total:.0f}" '
             f'height="{height:.0f}" viewBox="0 0 {width_total:.0f} {height:.0f}">']
    for x1, y1, x2, y2 in edges:
        parts.append(f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" stroke="#888"/>')
    style = {"cond": ("#e6f4ea", "#2e7d32", 10), "act": ("#e3eefc", "#1565c0", 2),
             "seq": ("#fff3e0", "#ef6c00", 2), "fb": ("#fce4ec", "#ad1457", 2)}
    for x, y, w, text, kind, full in placed:
        fill, stroke, rx = style[kind]
        parts.append(f'<g class="node {kind}"><title>{html.escape(full)}</title>'
                     f'<rect x="{x - w / 2:.1f}" y="{y:.1f}" width="{w:.1f}" height="22" rx="{rx}" '
                     f'fill="{fill}" stroke="{stroke}"/>'
                     f'<text x="{x:.1f}" y="{y + 15:.1f}" text-anchor="middle" font-size="11" '
                     f'font-family="monospace">{html.escape(text)}</text></g>')
    parts.append("</svg>")
    return "".join(parts)


# -- HTML -----------------------------------------------------------------------------------------

_CSS = """body{font-family:system-ui,sans-serif;margin:2em;max-width:1400px;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #ccc;padding:3px 8px;font-size:13px}
th{background:#f3f3f3}.figs{display:flex;flex-wrap:wrap;gap:12px}.fig{font-size:12px;text-align:center}
.fig img{display:block;border:1px solid #ddd}.btwrap{overflow-x:auto;border:1px solid #eee;padding:6px;margin-bottom:1em}
.bad{color:#b71c1c}"""

_SCRIPT = """window.addEventListener('load',function(){var n=0;document.querySelectorAll('img').forEach(
function(i){if(i.complete&&i.naturalWidth>0){i.setAttribute('data-loaded','1');n++;}});
document.body.setAttribute('data-images-loaded',String(n));
document.body.setAttribute('data-diagrams',String(document.querySelectorAll('svg.bt').length));});"""


def _img(png: bytes | str | None, alt: str, width: int = 240) -> str:
    if not png:
        return ""
    b64 = png if isinstance(png, str) else base64.b64encode(png).decode()
    return f'<img alt="{html.escape(alt)}" width="{width}" src="data:image/png;base64,{b64}">'


def report_html(report: dict, media: dict[str, dict[str, Any]]) -> str:
    e = html.escape
    body = [f"<h1>cabto bench</h1><p>LM backend <b>{e(str(report['settings']['lm']))}</b>, "
            f"{report['settings']['trials']} trial(s), seed {report['settings']['seed']}, "
            f"{report.get('time_s', 0):.0f} s.</p>"]
    for title, header, rows in tables(report):
        body.append(f"<h2>{e(title)}</h2><table><tr>" + "".join(f"<th>{e(h)}</th>" for h in header) + "</tr>")
        body += ["<tr>" + "".join(f"<td>{e(c)}</td>" for c in r) + "</tr>" for r in rows]
        body.append("</table>")
    for name, m in media.items():
        body.append(f'<h2 id="ts-{e(name)}">Task set {e(name)}</h2>')
        for goal, tree in (m.get("trees") or {}).items():
            body.append(f'<h3>BT of goal {e(goal)}</h3><div class="btwrap" data-goal="{e(goal)}">{bt_svg(tree)}</div>')
        checks = m.get("checks") or {}
        if checks:
            body.append("<h3>Consistency checks (one start each: before / after)</h3><div class='figs'>")
            for action, c in checks.items():
                label = f"{action}({', '.join(c['args'])})" + ("" if c["consistent"] else " – inconsistent")
                body.append(f"<div class='fig{'' if c['consistent'] else ' bad'}'>{_img(c['before'], 'before ' + action, 200)}"
                            f"{_img(c['after'], 'after ' + action, 200)}{e(label)}</div>")
            body.append("</div>")
        for goal, frames in (m.get("frames") or {}).items():
            body.append(f"<h3>Deployment of goal {e(goal)}</h3><div class='figs'>")
            for label, png in frames.items():
                body.append(f"<div class='fig'>{_img(png, label, 200)}{e(label)}</div>")
            body.append("</div>")
    return ("<!DOCTYPE html><html><head><meta charset='utf-8'><title>cabto bench</title>"
            f"<style>{_CSS}</style><script>{_SCRIPT}</script></head><body>" + "\n".join(body) + "</body></html>\n")
