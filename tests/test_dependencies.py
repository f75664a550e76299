"""Every third-party package that granseg imports is a declared dependency.

A package that only arrives through another one (contourpy through matplotlib) can vanish
with that package's next release; so each top-level import under granseg/ must map to a
distribution named in pyproject.toml (runtime dependencies, or the optional `cluster` extra
for the Dask scheduler).
"""
import ast
import re
import sys
import tomllib
from importlib.metadata import packages_distributions
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _imported_top_levels() -> set[str]:
    names = set()
    for path in (ROOT / "granseg").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names.update(a.name.split(".")[0] for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names.add(node.module.split(".")[0])
    return names - set(sys.stdlib_module_names) - {"granseg"}


def _declared() -> set[str]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = list(project["dependencies"]) + list(project["optional-dependencies"]["cluster"])
    names = set()
    for r in reqs:  # "dask[distributed]>=2024.1" declares dask and its extra distributed
        m = re.match(r"([A-Za-z0-9_.-]+)(?:\[([^]]*)\])?", r)
        names.add(m.group(1))
        names.update(x.strip() for x in (m.group(2) or "").split(",") if x.strip())
    return {n.lower().replace("_", "-") for n in names}


def test_imports_are_declared():
    dist_of = packages_distributions()
    declared = _declared()
    missing = {}
    for name in sorted(_imported_top_levels()):
        dists = {d.lower().replace("_", "-") for d in dist_of.get(name, [name])}
        if not dists & declared:
            missing[name] = sorted(dists)
    assert not missing, f"imported but not declared in pyproject.toml: {missing}"
