"""The plugin registry: built-ins and installed plugins, discovered through entry points.

A plugin is a module (or any object) with ``@hookimpl`` functions named after
the hooks in :mod:`cabto.plugins.hookspecs`. Installed distributions declare
it in the entry-point group ``cabto``::

    [project.entry-points.cabto]
    example = "cabto_example.plugin"

The registry is built on first use. Each plugin is imported, registered and
asked for its registrations on its own, so one broken plugin (an import
error, a hook that raises, a malformed registration, a class that lacks a
method of its interface) becomes one :class:`PluginProblem` naming the plugin
and its distribution, and every other plugin keeps working. pluggy's own
``load_setuptools_entrypoints`` stops at the first failing entry point and a
hook call stops at the first raising implementation, which is why loading and
calling are done one plugin at a time here.

Plugins are disabled by name, like pytest's ``-p no:NAME``: ``cabto
--disable-plugin NAME`` (repeatable) or ``CABTO_DISABLE_PLUGINS=NAME,NAME``.
Built-in plugins have names too (``cabto plugins`` shows them), so a
third-party replacement can be made the only choice.
"""

from __future__ import annotations

import inspect
import os
import re
from dataclasses import dataclass
from typing import Any
from collections.abc import Callable, Iterable, Sequence

import pluggy

from cabto.errors import CabtoError
from cabto.plugins import hookspecs
from cabto.plugins.interfaces import INTERFACES

PROJECT = "cabto"
ENTRY_POINT_GROUP = "cabto"
DISABLE_ENV = "CABTO_DISABLE_PLUGINS"

#: Extension kinds, in listing order, and the hook that returns each.
HOOKS: dict[str, str] = {
    "lm": "cabto_lm_backends",
    "policy": "cabto_policy_types",
    "simulator": "cabto_simulators",
    "planner": "cabto_planners",
    "exporter": "cabto_exporters",
}
KIND_WORDS = {"lm": "LM backend", "policy": "policy type", "simulator": "simulator",
              "planner": "planner", "exporter": "exporter"}

#: What is chosen when a command is given no name.
DEFAULTS: dict[str, str] = {"lm": "offline", "policy": "scripted", "simulator": "pybullet",
                            "planner": "auto"}

#: Built-in plugins: name -> module. They register through the same hooks as
#: third parties, with ``trylast`` so that an installed plugin takes precedence.
BUILTIN_PLUGINS: dict[str, str] = {
    "cabto.planners": "cabto.plugins.builtin:planners",
    "cabto.exporters": "cabto.plugins.builtin:exporters",
    "cabto.pybullet": "cabto.sim.pybullet.plugin:pybullet",
    "cabto.scripted": "cabto.policies.plugin:scripted",
    "cabto.offline": "cabto.lm.plugin:offline",
    "cabto.litellm": "cabto.lm.plugin:litellm",
    "cabto.policies": "cabto.policies.plugin:policies",
}

_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_.:/-]*$")

hookimpl = pluggy.HookimplMarker(PROJECT)


class PluginError(CabtoError):
    """A plugin is missing, broken, or was asked for something it cannot do."""


@dataclass(frozen=True)
class Registration:
    """One thing a plugin adds: a named factory of one kind.

    ``kind`` is ``lm``, ``policy``, ``simulator``, ``planner`` or
    ``exporter``; ``factory(**options)`` makes the object (a class or a
    function); ``description`` is one line; ``capabilities`` are free-form
    tags such as ``"vision"`` or ``"dual-arm"``.
    """

    kind: str
    name: str
    factory: Callable[..., Any]
    description: str
    capabilities: frozenset[str] = frozenset()

    def __post_init__(self) -> None:
        if self.kind not in HOOKS:
            raise PluginError(f"registration {self.name!r}: kind {self.kind!r} is not one of "
                              f"{', '.join(HOOKS)}")
        if not isinstance(self.name, str) or not _NAME.match(self.name):
            raise PluginError(f"registration name {self.name!r}: expected letters, digits and - _ . : /, "
                              "starting with a letter")
        if not callable(self.factory):
            raise PluginError(f"registration {self.name!r}: factory {self.factory!r} is not callable")
        if not isinstance(self.description, str) or not self.description.strip() or "\n" in self.description:
            raise PluginError(f"registration {self.name!r}: description must be one non-empty line")
        caps = self.capabilities
        if isinstance(caps, str) or not all(isinstance(c, str) for c in caps):
            raise PluginError(f"registration {self.name!r}: capabilities must be a collection of strings")
        object.__setattr__(self, "capabilities", frozenset(caps))


@dataclass(frozen=True)
class Provider:
    """Where a registration came from: a built-in or an installed distribution."""

    plugin: str
    distribution: str | None = None
    version: str | None = None

    @property
    def builtin(self) -> bool:
        return self.distribution is None

    def __str__(self) -> str:
        if self.builtin:
            return "built-in"
        return f"{self.distribution} {self.version}" if self.version else str(self.distribution)

    def describe(self) -> str:
        """'plugin NAME (distribution D V)', for error messages."""
        where = "built-in" if self.builtin else f"distribution {self}"
        return f"plugin {self.plugin!r} ({where})"


@dataclass(frozen=True)
class Entry:
    """A registration as the registry holds it: who provides it and whom it shadows."""

    registration: Registration
    provider: Provider
    shadowed: tuple[Provider, ...] = ()

    @property
    def kind(self) -> str:
        return self.registration.kind

    @property
    def name(self) -> str:
        return self.registration.name


@dataclass(frozen=True)
class PluginProblem:
    """A plugin that could not be loaded or gave a malformed registration."""

    provider: Provider
    message: str

    def __post_init__(self) -> None:
        object.__setattr__(self, "message", " ".join(self.message.split()))  # one line per problem

    def __str__(self) -> str:
        return f"{self.provider.describe()}: {self.message}"


def disabled_from_env() -> tuple[str, ...]:
    raw = os.environ.get(DISABLE_ENV, "")
    return tuple(n for n in re.split(r"[,\s]+", raw) if n)


def load_target(target: str) -> Any:
    """Import ``module:attribute`` (or a whole module)."""
    import importlib

    module, _, attr = target.partition(":")
    try:
        obj = importlib.import_module(module)
        return getattr(obj, attr) if attr else obj
    except (ImportError, AttributeError) as e:
        raise PluginError(f"cannot load plugin {target!r}: {type(e).__name__}: {e}") from None


def _missing_methods(cls_or_obj: Any, kind: str) -> list[str]:
    """The methods of ``kind``'s interface that ``cls_or_obj`` does not implement."""
    iface = INTERFACES[kind]
    required = sorted(iface.__abstractmethods__)
    missing = [m for m in required if inspect.getattr_static(cls_or_obj, m, None) is None]
    if inspect.isclass(cls_or_obj) and issubclass(cls_or_obj, iface):
        missing += sorted(set(getattr(cls_or_obj, "__abstractmethods__", ())) - set(missing))
    return missing


class PluginRegistry:
    """Every registration of every enabled plugin, with problems kept apart."""

    def __init__(self, disabled: Iterable[str] = (), *, entry_points: bool = True,
                 builtins: bool = True, plugins: Sequence[tuple[str, Any]] = ()):
        self.disabled = tuple(dict.fromkeys(disabled))
        self.problems: list[PluginProblem] = []
        self._pm = pluggy.PluginManager(PROJECT)
        self._pm.add_hookspecs(hookspecs)
        self._providers: dict[str, Provider] = {}
        self._known: set[str] = set()
        for name in self.disabled:
            self._pm.set_blocked(name)
        if builtins:
            for name, target in BUILTIN_PLUGINS.items():
                self._add(name, Provider(name), lambda t=target: load_target(t))
        if entry_points:
            self._load_entry_points()
        for name, obj in plugins:
            self._add(name, Provider(name, "(in-process)"), lambda o=obj: o)
        self._entries = self._collect()

    # -- loading ----------------------------------------------------------------

    def _add(self, name: str, provider: Provider, load: Callable[..., Any]) -> None:
        self._known.add(name)
        if self._pm.is_blocked(name):
            return
        if name in self._providers:
            first = self._providers[name]
            self.problems.append(PluginProblem(provider, f"the plugin name {name!r} is already taken by "
                                                         f"{first.describe()}; this one is ignored"))
            return
        try:
            obj = load()
        except Exception as e:  # a plugin's import may fail in any way
            self.problems.append(PluginProblem(provider, f"failed to import: {type(e).__name__}: {e}"))
            return
        unknown = sorted(a for a in dir(obj) if a.startswith("cabto_") and a not in HOOKS.values()
                         and callable(getattr(obj, a, None)))
        try:
            self._pm.register(obj, name=name)
        except Exception as e:  # pluggy.PluginValidationError, ValueError for a re-registered object
            self.problems.append(PluginProblem(provider, f"cannot be registered: {e}"))
            return
        self._providers[name] = provider
        for a in unknown:
            self.problems.append(PluginProblem(provider, f"defines {a}(), which is not a cabto hook "
                                                         f"(hooks: {', '.join(HOOKS.values())})"))

    def _load_entry_points(self) -> None:
        from importlib.metadata import entry_points

        seen: set[tuple[str, str]] = set()
        eps = sorted(entry_points(group=ENTRY_POINT_GROUP),
                     key=lambda ep: ((ep.dist.name if ep.dist else ""), ep.name))
        for ep in eps:
            if (ep.name, ep.value) in seen:  # the same distribution twice on sys.path
                continue
            seen.add((ep.name, ep.value))
            dist = ep.dist
            provider = Provider(ep.name, dist.name if dist else ep.value, dist.version if dist else None)
            self._add(ep.name, provider, ep.load)

    def _collect(self) -> dict[tuple[str, str], Entry]:
        entries: dict[tuple[str, str], Entry] = {}
        for kind, hook_name in HOOKS.items():
            caller = getattr(self._pm.hook, hook_name)
            # pluggy's call order: tryfirst, then later-registered first, then trylast (built-ins).
            for impl in reversed(caller.get_hookimpls()):
                provider = self._providers[impl.plugin_name]
                try:
                    result = impl.function()
                except Exception as e:  # a plugin's hook may fail in any way
                    self.problems.append(PluginProblem(provider, f"{hook_name}() failed: {type(e).__name__}: {e}"))
                    continue
                for reg in self._checked(result, kind, hook_name, provider):
                    key = (kind, reg.name)
                    if key in entries:
                        old = entries[key]
                        entries[key] = Entry(old.registration, old.provider, old.shadowed + (provider,))
                    else:
                        entries[key] = Entry(reg, provider)
        return entries

    def _checked(self, result: Any, kind: str, hook_name: str, provider: Provider) -> list[Registration]:
        if result is None:
            return []
        if not isinstance(result, (list, tuple)):
            self.problems.append(PluginProblem(
                provider, f"{hook_name}() returned {type(result).__name__}; expected a list of Registration"))
            return []
        out = []
        for item in result:
            if not isinstance(item, Registration):
                self.problems.append(PluginProblem(
                    provider, f"{hook_name}() returned a {type(item).__name__} ({item!r:.60}); "
                              "expected cabto.plugins.Registration"))
                continue
            if item.kind != kind:
                self.problems.append(PluginProblem(
                    provider, f"{hook_name}() returned {item.name!r} of kind {item.kind!r}; "
                              f"this hook registers kind {kind!r}"))
                continue
            if inspect.isclass(item.factory):
                missing = _missing_methods(item.factory, kind)
                if missing:
                    self.problems.append(PluginProblem(
                        provider, f"{KIND_WORDS[kind]} {item.name!r}: class {item.factory.__name__} does not "
                                  f"implement {', '.join(m + '()' for m in missing)} of "
                                  f"{INTERFACES[kind].__name__}"))
                    continue
            out.append(item)
        return out

    # -- queries ------------------------------------------------------------------

    @property
    def plugins(self) -> dict[str, Provider]:
        """Every registered (enabled, importable) plugin by name."""
        return dict(self._providers)

    @property
    def unknown_disabled(self) -> tuple[str, ...]:
        """Names given to disable that no plugin has."""
        return tuple(n for n in self.disabled if n not in self._known)

    def entries(self, kind: str | None = None) -> list[Entry]:
        order = list(HOOKS)
        return sorted((e for e in self._entries.values() if kind is None or e.kind == kind),
                      key=lambda e: (order.index(e.kind), e.name))

    def names(self, kind: str) -> list[str]:
        return [e.name for e in self.entries(kind)]

    def get(self, kind: str, name: str | None = None) -> Entry:
        """The registration of ``kind`` called ``name`` (default: the kind's default)."""
        if kind not in HOOKS:
            raise PluginError(f"unknown plugin kind {kind!r}; expected one of {', '.join(HOOKS)}")
        if name is None:
            name = DEFAULTS.get(kind)
            if name is None:
                raise PluginError(f"no default {KIND_WORDS[kind]}; name one")
        entry = self._entries.get((kind, name))
        if entry is None:
            have = self.names(kind)
            msg = f"no {KIND_WORDS[kind]} named {name!r}"
            msg += f" (available: {', '.join(have)})" if have else f" (no {KIND_WORDS[kind]} is installed)"
            if self.problems:
                msg += "; plugins that failed to load: " + "; ".join(str(p) for p in self.problems)
            disabled = [n for n in self.disabled if n in self._known]
            if disabled:
                msg += f"; disabled plugins: {', '.join(disabled)}"
            raise PluginError(msg)
        return entry

    def create(self, kind: str, name: str | None = None, **options: Any) -> Any:
        """Make the object that registration ``(kind, name)`` provides, checked against its interface."""
        entry = self.get(kind, name)
        reg, where = entry.registration, entry.provider.describe()
        try:
            obj = reg.factory(**options)
        except CabtoError:
            raise
        except TypeError as e:
            raise PluginError(f"{KIND_WORDS[kind]} {reg.name!r} of {where} does not accept these options "
                              f"({', '.join(options) or 'none'}): {e}") from e
        except Exception as e:  # a plugin's factory may fail in any way
            raise PluginError(f"{KIND_WORDS[kind]} {reg.name!r} of {where} could not be created: "
                              f"{type(e).__name__}: {e}") from e
        missing = _missing_methods(obj, kind)
        if missing:
            raise PluginError(f"{KIND_WORDS[kind]} {reg.name!r} of {where} made a {type(obj).__name__}, which "
                              f"lacks {', '.join(m + '()' for m in missing)} of {INTERFACES[kind].__name__}")
        return obj


# -- the process-wide registry for library users ------------------------------------

_registry: PluginRegistry | None = None


def get_registry() -> PluginRegistry:
    """A registry of this process, built on first use (plugins disabled by ``CABTO_DISABLE_PLUGINS``)."""
    global _registry
    if _registry is None:
        _registry = PluginRegistry(disabled=disabled_from_env())
    return _registry
