"""The layering of DESIGN.md, checked on the source: who may import whom, and files that stay small."""

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parent.parent / "src" / "cabto"
MODULES = sorted(SRC.rglob("*.py"))


def _imports(path: Path) -> set[str]:
    """Every cabto module ``path`` imports, at module level or inside functions."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return {m for m in out if m == "cabto" or m.startswith("cabto.")}


def _package(path: Path) -> str:
    return ".".join(("cabto",) + path.relative_to(SRC).with_suffix("").parts)


def test_there_are_modules_to_check():
    assert len(MODULES) > 50


# (importer prefix, forbidden prefix, why)
RULES = [
    ("cabto.lm", "cabto.sim", "LM backends see simulators only through the plugin contracts"),
    ("cabto.policies", "cabto.sim.pybullet", "policy types reach the robot only through the robot API"),
    ("cabto.planning", "cabto.sim", "planning knows nothing of simulators"),
    ("cabto.planning", "cabto.lm", "planning knows nothing of language models"),
    ("cabto.scene", "cabto.sim", "the scene is simulator-independent"),
    ("cabto.plugins", "cabto.sim", "the contracts sit below their implementations"),
    ("cabto.plugins", "cabto.grounding", "the contracts sit below the loop"),
    ("cabto.io", "cabto.grounding", "file formats sit below the loop"),
]


@pytest.mark.parametrize("importer, forbidden, why", RULES, ids=[f"{a}-not-{b}" for a, b, _ in RULES])
def test_a_layer_does_not_import_what_sits_above_it(importer, forbidden, why):
    bad = [(_package(p), m) for p in MODULES if _package(p).startswith(importer)
           for m in _imports(p) if m == forbidden or m.startswith(forbidden + ".")]
    assert not bad, f"{why}: {bad}"


def test_core_imports_only_core_and_errors():
    bad = [(_package(p), m) for p in MODULES if _package(p).startswith("cabto.core")
           for m in _imports(p) if not (m.startswith("cabto.core") or m == "cabto.errors")]
    assert not bad, bad


def test_no_module_holds_more_than_600_lines():
    long = {str(p.relative_to(SRC)): n for p in MODULES if (n := len(p.read_text().splitlines())) > 600}
    assert not long, long


def test_no_module_imports_another_modules_private_names():
    bad = []
    for p in MODULES:
        for node in ast.walk(ast.parse(p.read_text(), str(p))):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("cabto"):
                bad += [(_package(p), node.module, a.name) for a in node.names
                        if a.name.startswith("_") and not a.name.startswith("__")]
    assert not bad, bad


def test_readme_names_every_package_and_every_file_it_names_exists():
    """README's "Layout" lists each package of src/cabto, and each path or module it names exists."""
    import re

    readme = (SRC.parent.parent / "README.md").read_text()
    layout = readme.split("## Layout", 1)[1].split("\n## ", 1)[0]
    packages = {p.name for p in SRC.iterdir() if (p / "__init__.py").exists()}
    listed = set(re.findall(r"`src/cabto/(\w+)`", layout))
    assert listed == packages, (sorted(packages - listed), sorted(listed - packages))
    for line in layout.splitlines():
        m = re.match(r"- `src/cabto/(\w+)`", line)
        if not m:
            continue
        root = SRC / m.group(1)
        for name in re.findall(r"`([\w/]+(?:\.py|/))`", line):
            path = name.rstrip("/")
            hits = [p for p in root.rglob(Path(path).name)] + ([root.parent / path] if (root.parent / path).exists() else [])
            assert hits, f"README names {name} under src/cabto/{m.group(1)}, which has no such file"


def test_the_package_ships_its_type_marker():
    from importlib.resources import files

    assert (files("cabto") / "py.typed").is_file()


def test_no_two_public_functions_or_classes_share_a_name():
    """One name per idea: a public function or class is defined in one module (others import it)."""
    where: dict[str, list[str]] = {}
    for p in MODULES:
        for node in ast.parse(p.read_text(), str(p)).body:
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and not node.name.startswith("_"):
                where.setdefault(node.name, []).append(_package(p))
    twice = {n: ms for n, ms in where.items() if len(ms) > 1}
    assert not twice, twice
