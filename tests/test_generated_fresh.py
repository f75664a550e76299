"""generated/ must be exactly what tools/regenerate.py emits from derivations/ now, and the
package must call it with the argument order the derivations define."""
import inspect
import subprocess
import sys

from conftest import ROOT

from derivations import symbols
from granseg import chain, parameters


def test_generated_digests_are_fresh():
    """Header digests equal the digests of the sources now (seconds)."""
    out = subprocess.run([sys.executable, "-m", "tools.regenerate", "--check-digest"], cwd=ROOT,
                         capture_output=True, text=True)
    assert out.returncode == 0, f"generated/ is stale; run `python -m tools.regenerate`:\n{out.stdout}{out.stderr}"


def test_generated_modules_are_fresh():
    """Full regeneration in memory is byte-identical to generated/ (about 1.5 min on 2 cores:
    the one check that catches a hand edit of generated/ or a printer change, so it runs in
    the default test command, not behind the slow marker)."""
    out = subprocess.run([sys.executable, "-m", "tools.regenerate", "--check"], cwd=ROOT,
                         capture_output=True, text=True)
    assert out.returncode == 0, f"generated/ is stale; run `python -m tools.regenerate`:\n{out.stdout}{out.stderr}"


def test_generated_headers_name_their_sources():
    for path in sorted((ROOT / "generated").glob("kernels_d*.py")):
        head = path.read_text().splitlines()[:8]
        assert head[0].startswith("# GENERATED FILE - DO NOT EDIT")
        assert any(line.startswith("# sources-sha256: ") for line in head)


def test_package_argument_order_is_the_derivations_one():
    # granseg.parameters.PARAMETERS is the run-time twin of derivations.symbols.PARAMETERS
    # (the package may not import SymPy); both must name the generated driver's arguments.
    assert parameters.PARAMETERS == tuple(map(str, symbols.PARAMETERS))
    assert [f.name for f in parameters.Parameters.__dataclass_fields__.values()][1:7] == list(parameters.PARAMETERS)
    for d in parameters.DIMENSIONS:
        mod = chain.kernels(d)
        args = list(inspect.signature(mod.evaluate).parameters)
        for n in mod.ORDERS:
            assert list(inspect.signature(mod.DRIVERS[n].py_func).parameters)[:6] == list(parameters.PARAMETERS)
        assert args[:6] == list(parameters.PARAMETERS)
        for n in mod.ORDERS:
            transport = getattr(mod, f"transport_sonine{n}").py_func
            assert tuple(inspect.signature(transport).parameters) == tuple(map(str, symbols.STATE))
