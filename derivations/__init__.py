"""SymPy derivations of the paper's formulas: the source of every generated kernel.

Read in this order: symbols -> closures -> cooling_rates -> temperature_ratio ->
first_sonine -> (collision_integrals -> second_sonine) -> thermal_diffusion_factor.
``tools/regenerate.py`` turns the expressions into ``generated/``; the symbolic checks
run in CI live in tests/ (test_limits.py, test_second_sonine_limits.py, ...). Nothing in the ``granseg`` package imports this at run time.
"""
