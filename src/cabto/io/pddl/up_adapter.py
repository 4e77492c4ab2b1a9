"""The one place cabto works around unified-planning's PDDL reader and writer.

unified-planning reads and writes PDDL for cabto (see :mod:`cabto.io.pddl`), but a few things
it lacks are patched here, each with the reason:

- its reader keys a predicate's parameters by name, so ``(in ?obj ?obj)`` (logistics) would
  become unary: repeated names are renamed first (:func:`dedupe_predicate_params`);
- a domain may name objects that only its problem declares (IPC tyreworld): the reader's
  "unknown name" error is answered by declaring that object a constant and reading again
  (:func:`parse_up_with_problem_objects`);
- its writer renames every parameter file-wide (``?x`` and ``?x_0``), lower-cases action names
  and writes ``object`` as ``object_``; the writer subclass here keeps PDDL's scoping, the
  author's case and PDDL's root type. It overrides UP's private ``_get_mangled_name`` and calls
  its private ``_get_pddl_name``: UP has no public hook for naming;
- its writer names a domain ``<problem>-domain`` and a problem ``<problem>-problem``
  (:func:`rename_header`, :func:`strip_suffix`), and lists ``object`` as a subtype of itself;
- it has no public call to declare a type nothing uses yet (:func:`declare_user_type`);
- its error messages are rephrased for people, with their line (:func:`parse_error`).

Everything else goes through UP's public API.
"""

from __future__ import annotations

import re
import warnings
from typing import TYPE_CHECKING, Any

from cabto.core import ROOT_TYPE, Domain
from cabto.errors import CabtoError, InputError
from cabto.io.names import KEYWORDS, pddl_name

if TYPE_CHECKING:  # pragma: no cover  (unified-planning has no type information: these are Any to mypy)
    import unified_planning.model as upm
    from unified_planning.environment import Environment
    from unified_planning.io import PDDLWriter

COMMENT_RE = re.compile(r";[^\n]*")
LINE_RE = re.compile(r"line:?\s*(\d+)", re.I)


def up_env() -> Environment:
    """The unified-planning environment, imported on first use, banner silenced."""
    import unified_planning.shortcuts  # noqa: F401  (registers the engines)
    from unified_planning.environment import get_environment

    env = get_environment()
    env.credits_stream = None  # UP prints an engine banner to stdout otherwise
    if "fast-downward" in env.factory.engines and not getattr(env, "_cabto_isolated_fd", False):
        env.factory._add_engine("fast-downward", "cabto.io.pddl.fd_engine", "IsolatedFastDownward")
        env._cabto_isolated_fd = True  # (see fd_engine: the translator's output.sas per call)
    # PDDL keeps actions and predicates in separate namespaces (tyreworld has
    # both an action and a predicate `open`); UP warns about it, needlessly.
    env.error_used_name = False
    warnings.filterwarnings("ignore", message=r"Name .* already defined", category=UserWarning)
    return env


UP_MESSAGES = [
    # UP's reader messages, rephrased for people; the line goes in front.
    (re.compile(r"^\w+Error\((['\"])(.*)\1\)$", re.S), r"\2"),
    (re.compile(r"^In FluentExp, fluent: (\S+) has arity (\d+) but (\d+) parameters were passed\.?"),
     r"predicate \1 takes \2 argument(s), got \3"),
    (re.compile(r"^Not able to handle: (.*?) (?:found at|, from|from) line.*", re.S | re.I),
     r"cannot read \1: undeclared predicate or unsupported expression"),
    (re.compile(r"^Found invalid expression: ([^\s.]+)\..*", re.S),
     r"unknown name '\1' (not a declared object, constant or parameter)"),
    (re.compile(r"^Undefined (?:parameter|variable)'s type: ([^\s.]+)\..*", re.S), r"undeclared type '\1'"),
    (re.compile(r"^Missing goal section in problem file\.?", re.S), r"the problem has no (:goal ...) section"),
    (re.compile(r"^Undefined name found: ([^\s.]+)\..*", re.S), r"unknown name '\1'"),
    (re.compile(r"^Name (\S+) already defined!.*", re.S), r"name '\1' is defined twice"),
    (re.compile(r"^The expression '(.*)' is not well-formed", re.S), r"\1: an argument has the wrong type"),
]


def parse_error(e: BaseException, file: str) -> InputError:
    """Turn whatever UP's reader raised into one located, one-line InputError."""
    line = getattr(e, "lineno", None)
    msg = str(e).strip() or type(e).__name__
    if line is None:
        m = LINE_RE.search(msg)
        if m:
            line = int(m.group(1))
    first = msg.splitlines()[0] if msg else msg
    if type(e).__name__ in ("ParseException", "ParseSyntaxException"):
        first = f"PDDL syntax error: {getattr(e, 'msg', first)}"
    elif isinstance(e, RecursionError):
        first = "nesting is too deep"
    elif isinstance(e, KeyError):
        first = f"undeclared name {msg}"
    else:
        for pattern, repl in UP_MESSAGES:
            first = pattern.sub(repl, first)
        first = re.sub(r"\s*\.?\s*(Error )?[Ff]rom line:.*$", "", first)
    return InputError(first, file=file, line=line)


def dedupe_predicate_params(text: str) -> str:
    """Rename repeated variables in ``:predicates`` declarations.

    ``(in ?obj ?obj)`` is legal PDDL (logistics uses it) and the names mean
    nothing there, but UP's reader keys parameters by name and would make the
    predicate unary. Renaming keeps offsets and line numbers of the rest intact.
    """
    blank = COMMENT_RE.sub(lambda m: " " * len(m.group(0)), text)
    m = re.search(r"\(\s*:predicates\b", blank, re.I)
    if not m:
        return text
    depth, end = 0, len(blank)
    for i in range(m.start(), len(blank)):
        if blank[i] == "(":
            depth += 1
        elif blank[i] == ")":
            depth -= 1
            if depth == 0:
                end = i
                break
    out, last = [], m.end()
    out.append(text[:last])
    for decl in re.finditer(r"\(([^()]*)\)", blank[m.end():end]):
        seen: dict[str, int] = {}
        start = m.end() + decl.start(1)
        out.append(text[last:start])
        pieces = re.split(r"(\s+)", text[start:m.end() + decl.end(1)])
        for j, tok in enumerate(pieces):
            if tok.startswith("?"):
                key = tok.lower()
                if key in seen:
                    seen[key] += 1
                    pieces[j] = f"{tok}_{seen[key]}"
                else:
                    seen[key] = 1
        out.append("".join(pieces))
        last = m.end() + decl.end(1)
    out.append(text[last:])
    return "".join(out)


def parse_up(domain_text: str, problem_text: str | None, file: str) -> upm.Problem:
    from unified_planning.io import PDDLReader

    up_env()
    try:
        return PDDLReader().parse_problem_string(dedupe_predicate_params(domain_text), problem_text)
    except CabtoError:
        raise
    except RecursionError as e:
        raise parse_error(e, file) from None
    except Exception as e:  # UP raises SyntaxError, UPException, pyparsing errors, KeyError...
        raise parse_error(e, file) from None


INVALID_NAME_RE = re.compile(r"unknown name '([A-Za-z][\w\-]*)'")


def problem_objects(problem_text: str) -> dict[str, str]:
    """Object name → type from a problem's ``:objects`` (for the tyreworld fallback)."""
    blank = COMMENT_RE.sub("", problem_text)
    m = re.search(r"\(\s*:objects\b([^()]*)\)", blank, re.I)
    if not m:
        return {}
    out: dict[str, str] = {}
    pending: list[str] = []
    toks = m.group(1).split()
    i = 0
    while i < len(toks):
        if toks[i] == "-" and i + 1 < len(toks):
            for n in pending:
                out[n.lower()] = toks[i + 1].lower()
            pending = []
            i += 2
            continue
        pending.append(toks[i])
        i += 1
    for n in pending:
        out[n.lower()] = ROOT_TYPE
    return out


def drop_redeclared(problem_text: str, constants: set[str]) -> str:
    """Remove domain constants that a problem declares again as objects.

    Only the tyreworld fallback needs this: there the "constants" are objects
    that the problem declares. Newlines are kept so line numbers stay right.
    """
    if not constants:
        return problem_text
    m = re.search(r"\(\s*:objects\b([^()]*)\)", problem_text, re.I)
    if not m:
        return problem_text
    objs = problem_objects(problem_text)
    if not any(c in objs for c in constants):
        return problem_text
    groups: dict[str, list[str]] = {}
    for n, t in objs.items():
        if n not in constants:
            groups.setdefault(t, []).append(n)
    body = " ".join(f"{' '.join(ns)} - {t}" if t != ROOT_TYPE else " ".join(ns) for t, ns in groups.items())
    body += "\n" * m.group(1).count("\n")
    return problem_text[: m.start(1)] + " " + body + problem_text[m.end(1):]


def declare_constant(domain_text: str, name: str, type_: str) -> str:
    """Insert ``(:constants name - type)`` before ``(:predicates``, on the same line."""
    m = re.search(r"\(\s*:predicates\b", domain_text, re.I)
    if not m:
        return domain_text
    decl = f"(:constants {name} - {type_}) " if type_ != ROOT_TYPE else f"(:constants {name}) "
    # merge with an existing :constants block rather than adding a second one
    c = re.search(r"\(\s*:constants\b", domain_text, re.I)
    if c:
        return domain_text[: c.end()] + f" {name} - {type_} " + domain_text[c.end():]
    return domain_text[: m.start()] + decl + domain_text[m.start():]


def parse_up_with_problem_objects(text: str, problem_text: str, file: str,
                                  first_error: InputError) -> tuple[upm.Problem, str]:
    """Read a domain that names objects only its problem declares (IPC tyreworld): declare each
    name UP reports unknown as a constant of the problem's type, and read again. Returns
    (UP problem, the patched domain text); re-raises ``first_error`` when that does not help."""
    patched = text
    declared = problem_objects(problem_text)
    for _ in range(len(declared) + 1):
        m = INVALID_NAME_RE.search(str(first_error))
        name = m.group(1).lower() if m else None
        if name is None or name not in declared:
            raise first_error from None
        patched = declare_constant(patched, name, declared[name])
        try:
            return parse_up(patched, None, file), patched
        except InputError as e:
            first_error = e
    raise first_error from None


def strip_suffix(name: str, suffix: str) -> str:
    """``name`` without ``suffix``."""
    # cabto writes through UP's PDDLWriter, which appends "-domain"/"-problem" to
    # names; stripping them on read makes write → read the identity.
    return name[: -len(suffix)] if name.endswith(suffix) and len(name) > len(suffix) else name


def declare_user_type(pb: upm.Problem, user_type: upm.Type) -> None:
    """Declare ``user_type`` in ``pb`` even if nothing uses it yet. UP has no public call for
    this; its own PDDL reader uses this one, and without it such a type would be dropped."""
    pb._add_user_type(user_type)


_WRITER_CLASS: type[PDDLWriter] | None = None


def writer_class() -> type[PDDLWriter]:
    """UP's PDDLWriter, keeping parameter names as the user wrote them.

    UP makes every name in a file unique, so ``?x - rover`` in one predicate and
    ``?x - lander`` in another come out as ``?x`` and ``?x_0``. Parameters are
    scoped to their predicate or action in PDDL, so that renaming is needless
    and breaks the write → read round trip; only parameters are exempted.
    """
    global _WRITER_CLASS
    if _WRITER_CLASS is None:
        from unified_planning.io import PDDLWriter
        from unified_planning.io.pddl_writer import _get_pddl_name
        from unified_planning.model import Action as UPAction, Parameter as UPParameter

        class ScopedParameterWriter(PDDLWriter):  # type: ignore[misc]  # unified-planning has no type information
            def __init__(self, *args: Any, **kwargs: Any) -> None:
                super().__init__(*args, **kwargs)
                # `object` is PDDL's root type: an object, predicate or action of that name is
                # renamed like every other keyword (`object_`), or no PDDL parser reads the file.
                self.pddl_keywords = set(KEYWORDS)

            def _get_mangled_name(self, item: Any) -> Any:  # UP's names (str), from UP's untyped calls
                # Parameters are scoped to their predicate or action, and actions
                # have a namespace of their own (tyreworld's action and predicate
                # are both `open`): neither needs UP's file-wide renaming.
                if isinstance(item, UPParameter):
                    return _get_pddl_name(item, self.pddl_keywords)
                if isinstance(item, UPAction):  # keep the case the author chose
                    name = _get_pddl_name(item, self.pddl_keywords)
                    return item.name if item.name.lower() == name else name
                # UP renames a type called `object` to `object_`; ours is PDDL's root.
                if getattr(item, "name", None) == ROOT_TYPE and getattr(item, "is_user_type", lambda: False)():
                    return ROOT_TYPE
                return super()._get_mangled_name(item)

        _WRITER_CLASS = ScopedParameterWriter
    return _WRITER_CLASS


def writer(pb: upm.Problem, domain: Domain) -> PDDLWriter:
    w = writer_class()(pb, needs_requirements=True)
    if any(p != ROOT_TYPE for _, p in domain.types.parents):
        # UP infers hierarchical typing from the types that objects and
        # parameters use; declared subtypes that nothing uses yet would be
        # written flat, losing their parent.
        w.problem_kind.set_typing("HIERARCHICAL_TYPING")
    return w


def rename_header(text: str, kind: str, name: str, domain_name: str) -> str:
    # UP's writer names the domain "<problem name>-domain" and the problem
    # "<problem name>-problem"; a domain and its problems must agree on the
    # domain's name and each problem keeps its own, so set both names here.
    name, domain_name = pddl_name(name), pddl_name(domain_name)
    text = re.sub(rf"\(define \({kind} [^)\s]+\)", f"(define ({kind} {name})", text, count=1)
    if kind == "problem":
        text = re.sub(r"\(:domain [^)\s]+\)", f"(:domain {domain_name})", text, count=1)
    return text



def drop_object_self_subtype(text: str) -> str:
    """With ``object`` a real type, UP lists it as a subtype of itself."""
    return re.sub(r"(?m)^\s*object - object\n", "", text)
