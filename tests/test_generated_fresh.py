"""generated/ must be exactly what tools/regenerate.py emits from derivations/ now."""
import subprocess
import sys

from conftest import ROOT


def test_generated_modules_are_fresh():
    out = subprocess.run([sys.executable, "-m", "tools.regenerate", "--check"], cwd=ROOT,
                         capture_output=True, text=True)
    assert out.returncode == 0, f"generated/ is stale; run `python -m tools.regenerate`:\n{out.stdout}{out.stderr}"


def test_generated_headers_name_their_sources():
    for path in sorted((ROOT / "generated").glob("kernels_d*.py")):
        head = path.read_text().splitlines()[:8]
        assert head[0].startswith("# GENERATED FILE - DO NOT EDIT")
        assert any(line.startswith("# sources-sha256: ") for line in head)
