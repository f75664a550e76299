"""The simulator's shape: small modules, no import circle, wings that do not import each
other, and a package face that keeps its names (docs/DSMC.md, "Module layout")."""
import ast
from pathlib import Path

import granseg.dsmc

ROOT = Path(granseg.dsmc.__file__).parent
#: The size a module of one job stays below (lines).
MAX_LINES = 400


def _modules() -> dict[str, Path]:
    out = {}
    for p in ROOT.rglob("*.py"):
        parts = p.relative_to(ROOT).with_suffix("").parts
        name = ".".join(("granseg", "dsmc") + parts)
        out[name.removesuffix(".__init__")] = p
    return out


def _imports(name: str, path: Path, known: set[str]) -> set[str]:
    """The granseg.dsmc modules `name` imports anywhere (relative or absolute)."""
    pkg = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    deps = set()
    for node in ast.walk(ast.parse(path.read_text())):  # lazy imports count too
        if isinstance(node, ast.ImportFrom):
            base = pkg.split(".")[:len(pkg.split(".")) - node.level + 1] if node.level else []
            mod = ".".join(base + ([node.module] if node.module else [])) if node.level \
                else node.module or ""
            for a in node.names:
                deps.add(f"{mod}.{a.name}" if f"{mod}.{a.name}" in known else mod)
        elif isinstance(node, ast.Import):
            deps.update(a.name for a in node.names)
    return {d for d in deps if d in known and d != name}


def test_every_module_is_small():
    sizes = {n: len(p.read_text().splitlines()) for n, p in _modules().items()}
    assert max(sizes.values()) <= MAX_LINES, {n: s for n, s in sizes.items() if s > MAX_LINES}


def test_no_import_circle_and_wings_apart():
    mods = _modules()
    graph = {n: _imports(n, p, set(mods)) - {"granseg.dsmc"} for n, p in mods.items()}
    state: dict[str, int] = {}

    def visit(n: str, path: list[str]) -> None:
        state[n] = 1
        for d in graph[n]:
            assert state.get(d) != 1, "import circle: " + " -> ".join(path + [d])
            if d not in state:
                visit(d, path + [d])
        state[n] = 2

    for n in graph:
        if n not in state:
            visit(n, [n])
    for a, b in (("homogeneous", "slab"), ("slab", "homogeneous")):
        for n, deps in graph.items():
            if n.startswith(f"granseg.dsmc.{a}"):
                assert not any(d.startswith(f"granseg.dsmc.{b}") for d in deps), (n, deps)


def test_package_face():
    for name in ("simulate", "run_campaign", "load_scene", "Scene", "Result", "SlabResult",
                 "builtin_names", "reanalyse"):
        assert name in granseg.dsmc.__all__ and hasattr(granseg.dsmc, name)
    assert issubclass(granseg.dsmc.SlabResult, granseg.dsmc.results.RunResult)
    assert issubclass(granseg.dsmc.Result, granseg.dsmc.results.RunResult)
