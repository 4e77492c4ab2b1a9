"""YAML loading that remembers where each value came from.

PyYAML's safe loader gives no positions for constructed values and silently
keeps the last of two duplicate keys; task-set errors must name a line and a
duplicate object must be an error, so we walk the composed node tree ourselves.
"""

from __future__ import annotations

from typing import Any

import yaml

from cabto.errors import InputError

Path_ = tuple[Any, ...]

#: The most values a document may expand to. Aliases let a few lines stand for exponentially many
#: values (the "billion laughs": nine anchors of nine aliases each are 9^9 items), so the expanded
#: size is bounded, not the text's. A task set of a dozen objects is a few hundred values.
MAX_VALUES = 100_000

#: The tags a value may have: the ones plain YAML resolves by itself. Anything else (``!!python/...``,
#: ``!custom``, ``!!binary``) is refused rather than constructed or ignored.
PLAIN_TAGS = frozenset(f"tag:yaml.org,2002:{t}" for t in
                       ("str", "int", "float", "bool", "null", "seq", "map", "timestamp"))


def load_yaml(text: str, file: str) -> tuple[Any, dict[Path_, int]]:
    """Parse one YAML document; return the data and a map from key paths to lines."""
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        line = mark.line + 1 if mark is not None else None
        if e.problem and "another document" in e.problem:
            raise InputError("a file holds one YAML document; found the start of a second ('---')",
                             file=file, line=line) from None
        raise InputError(f"YAML syntax error: {e.problem or e}", file=file, line=line) from None
    except yaml.YAMLError as e:
        raise InputError(f"YAML error: {e}", file=file) from None
    except RecursionError:
        raise InputError("nesting is too deep", file=file) from None
    if node is None:
        raise InputError("file holds no YAML document", file=file)
    lines: dict[Path_, int] = {}
    constructor = yaml.constructor.SafeConstructor()
    budget = [MAX_VALUES]
    try:
        data = _construct(node, (), lines, file, constructor, budget)
    except RecursionError:
        raise InputError("nesting is too deep", file=file) from None
    return data, lines


def _construct(node: yaml.Node, path: Path_, lines: dict[Path_, int], file: str,
               constructor: yaml.constructor.SafeConstructor, budget: list[int]) -> Any:
    budget[0] -= 1
    if budget[0] < 0:
        raise InputError(f"the document expands to more than {MAX_VALUES} values (YAML aliases that "
                         "repeat anchors?); a task set is far smaller", file=file,
                         line=node.start_mark.line + 1)
    lines[path] = node.start_mark.line + 1
    if node.tag not in PLAIN_TAGS:
        tag = node.tag.replace("tag:yaml.org,2002:", "!!")
        raise InputError(f"the YAML tag {tag!r} is not allowed: files hold plain values (strings, numbers, "
                         "lists, mappings)", file=file, line=node.start_mark.line + 1,
                         field=_dotted(path) or None)
    if isinstance(node, yaml.MappingNode):
        out: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                raise InputError("YAML merge keys ('<<') are not supported", file=file,
                                 line=key_node.start_mark.line + 1)
            # Keys are names here; YAML 1.1 would read `On:` or `No:` as booleans.
            if not isinstance(key_node, yaml.ScalarNode):
                raise InputError("a mapping key must be a plain name", file=file,
                                 line=key_node.start_mark.line + 1)
            key = key_node.value
            if key in out:
                raise InputError(f"duplicate key {key!r}", file=file, line=key_node.start_mark.line + 1,
                                 field=_dotted(path) or None)
            out[key] = _construct(value_node, path + (key,), lines, file, constructor, budget)
            lines[path + (key,)] = key_node.start_mark.line + 1
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_construct(v, path + (i,), lines, file, constructor, budget) for i, v in enumerate(node.value)]
    if path and path[-1] == "role" or len(path) >= 2 and path[-2] == "role" or len(path) >= 2 and path[-2] == "roles":
        # a role is a word: YAML 1.1 would read `role: on` as true and `off` as false
        if node.tag == "tag:yaml.org,2002:bool" and isinstance(node, yaml.ScalarNode) and node.style is None:
            return node.value
    try:
        return constructor.construct_object(node)
    except yaml.YAMLError as e:
        raise InputError(f"bad value: {e}", file=file, line=node.start_mark.line + 1) from None


def _dotted(path: Path_) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def line_of(lines: dict[Path_, int], path: Path_) -> int | None:
    """The line of ``path``, or of its closest ancestor that has one."""
    path = tuple(path)
    while path:
        if path in lines:
            return lines[path]
        path = path[:-1]
    return lines.get(())


dotted = _dotted
