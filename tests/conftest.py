"""Shared test constants (derivations/ and tools/ are importable: pyproject's pythonpath)."""
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
