"""The ``cabto`` CLI's typer application: the root options, this invocation's plugin registry and
the helpers every command shares. Each command lives in its own module of :mod:`cabto.cli`
(imported at the end of this one, which registers it)."""

from __future__ import annotations

import sys
from pathlib import Path

import typer

from cabto import __version__
from cabto.errors import InputError

app = typer.Typer(
    name="cabto",
    help="Ground behavior-tree systems for robot manipulation (CABTO, AAAI 2026).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)
export_app = typer.Typer(help="Export a task set (and action models) to other formats.", no_args_is_help=True)
import_app = typer.Typer(help="Import other formats into cabto task sets.", no_args_is_help=True)
schema_app = typer.Typer(help="Print the JSON Schema of a cabto file format.", no_args_is_help=True)
app.add_typer(export_app, name="export")
app.add_typer(import_app, name="import")
app.add_typer(schema_app, name="schema")


def err_console():
    from rich.console import Console

    return Console(stderr=True, highlight=False)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"cabto {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Show the version."),
    debug: bool = typer.Option(False, "--debug", help="Show tracebacks for errors."),
    disable_plugin: list[str] | None = typer.Option(
        None, "--disable-plugin", metavar="NAME",
        help="Do not load the plugin NAME (repeatable; also CABTO_DISABLE_PLUGINS=NAME,NAME)."),
) -> None:
    """cabto: complete and consistent BT systems from task sets."""
    global _disabled, _registry
    # Only remembered here: the plugin machinery is imported by the commands that use it, so
    # commands without plugins start without it. Resetting also serves in-process callers.
    _disabled = tuple(disable_plugin or ())
    _registry = None


_disabled: tuple[str, ...] = ()
_registry = None


def registry():
    """This invocation's plugin registry (built on first use), with one warning on stderr for
    each plugin that failed to load."""
    global _registry
    if _registry is None:
        from cabto.plugins.registry import PluginRegistry, disabled_from_env

        _registry = PluginRegistry(disabled=disabled_from_env() + _disabled)
        for problem in _registry.problems:
            print(f"warning: {problem}", file=sys.stderr)
    return _registry


def parse_options(pairs: list[str] | None, flag: str) -> dict:
    """``KEY=VALUE`` pairs (numbers and true/false parsed) into a dict."""
    out: dict = {}
    for item in pairs or ():
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise typer.BadParameter(f"expected KEY=VALUE, got {item!r}", param_hint=flag)
        v: object = value
        for conv in (int, float):
            try:
                v = conv(value)
                break
            except ValueError:
                pass
        if value.lower() in ("true", "false"):
            v = value.lower() == "true"
        out[key.strip()] = v
    return out


def load_taskset_arg(spec: str):
    from cabto.io.taskset import load_taskset, resolve_taskset_path

    return load_taskset(resolve_taskset_path(spec))


def load_domain_for(ts, domain: Path | None):
    """The action models for ``ts``: a PDDL domain file, or the built-in reference domain."""
    from cabto.io.pddl import bind_to_taskset, load_domain
    from cabto.io.taskset import reference_domain_path

    if domain is None:
        domain = reference_domain_path(ts.name)
        if domain is None:
            raise InputError(f"task set {ts.name!r} has no reference domain; give one with --domain")
    return bind_to_taskset(load_domain(domain), ts, file=str(domain))


def lm_choice(reg, lm: str, lm_option, base_url, cache_only) -> tuple[str, dict]:
    """``--lm`` names a registered backend or is a litellm model string (then the litellm backend)."""
    options = parse_options(lm_option, "--lm-option")
    if lm not in reg.names("lm"):
        if "/" not in lm:
            raise InputError(f"no LM backend named {lm!r} (available: {', '.join(reg.names('lm'))}; or a "
                             "litellm model string such as openai/gpt-4o)", field="--lm")
        lm, options = "litellm", {**options, "model": lm}
    if base_url:
        options["base_url"] = base_url
    if cache_only:
        options["cache_only"] = True
    return lm, options


# Registering the commands (each module adds its own to ``app``).
from cabto.cli import files, scene, plan, ground, run, bench, plugins  # noqa: E402,F401,I001  (help lists them in this order)
