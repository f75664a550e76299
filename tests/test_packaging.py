"""What `pip install .` (not editable) ships: every subpackage of granseg/ and every data
file the run time reads. An explicit package list silently drops a new subpackage from a
wheel while an editable install still finds it, so the list is checked against the tree."""
import tomllib
from pathlib import Path

from conftest import ROOT


def _setuptools() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]


def test_every_subpackage_is_listed():
    listed = set(_setuptools()["packages"])
    on_disk = {".".join(p.parent.relative_to(ROOT).parts)
               for p in (ROOT / "granseg").rglob("__init__.py") if "__pycache__" not in p.parts}
    assert on_disk - listed == set(), "subpackages missing from pyproject's packages"
    assert "granseg._generated" in listed


def test_every_data_file_is_covered_by_package_data():
    patterns = _setuptools()["package-data"]["granseg"]
    pkg = ROOT / "granseg"
    data = [p for p in pkg.rglob("*") if p.is_file() and p.suffix not in (".py", ".pyc")
            and "__pycache__" not in p.parts]
    assert data, "no data files found"
    missed = [str(p.relative_to(pkg)) for p in data
              if not any(p.relative_to(pkg).match(pat) for pat in patterns)]
    assert missed == []
