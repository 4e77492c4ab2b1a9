"""``cabto plugins``: every installed plugin, its registrations and problems."""

from __future__ import annotations

import json
import sys

import typer

from cabto.cli.app import app, registry


@app.command("plugins")
def plugins_cmd(
    kind: str | None = typer.Option(None, "--kind", help="Only this kind: lm, policy, simulator, planner, exporter."),
    as_json: bool = typer.Option(False, "--json", help="Print JSON instead of a table."),
) -> None:
    """List every registration of every plugin: kind, name, description, provider.

    Plugins that failed to load are reported on stderr, one line each, naming
    the plugin and its distribution; the rest are listed.
    """
    from cabto.plugins.registry import DEFAULTS, HOOKS

    if kind is not None and kind not in HOOKS:
        raise typer.BadParameter(f"unknown kind {kind!r}; expected {', '.join(HOOKS)}", param_hint="--kind")
    reg = registry()
    for name in reg.unknown_disabled:
        print(f"warning: --disable-plugin {name}: no plugin has this name "
              f"(plugins: {', '.join(sorted(reg.plugins))})", file=sys.stderr)
    rows = []
    for e in reg.entries(kind):
        rows.append({
            "kind": e.kind, "name": e.name, "description": e.registration.description,
            "provider": str(e.provider), "plugin": e.provider.plugin,
            "capabilities": sorted(e.registration.capabilities),
            "default": DEFAULTS.get(e.kind) == e.name,
            "shadows": [f"{p.plugin} ({p})" for p in e.shadowed],
        })
    if as_json:
        typer.echo(json.dumps({"registrations": rows, "problems": [str(p) for p in reg.problems],
                               "disabled": list(reg.disabled)}, indent=2))
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(box=None, pad_edge=False, show_edge=False)
    for col in ("kind", "name", "description", "provider"):
        table.add_column(col, overflow="fold")
    for r in rows:
        name = r["name"] + (" *" if r["default"] else "")
        desc = r["description"]
        if r["capabilities"]:
            desc += f" [{', '.join(r['capabilities'])}]"
        if r["shadows"]:
            desc += f" (replaces {', '.join(r['shadows'])})"
        table.add_row(r["kind"], name, desc, f"{r['provider']} ({r['plugin']})")
    console = Console(width=None if sys.stdout.isatty() else 160, highlight=False, markup=False)
    console.print(table)
    console.print("* the default of its kind")
