"""SymPy derivations of the paper's formulas: the source of every generated kernel.

Read in this order: symbols -> closures -> cooling_rates -> temperature_ratio ->
first_sonine -> (collision_integrals -> second_sonine) -> thermal_diffusion_factor.
``tools/regenerate.py`` turns the expressions into ``generated/``; ``limits`` holds the
symbolic checks run in CI. Nothing in the ``granseg`` package imports this at run time.
"""
