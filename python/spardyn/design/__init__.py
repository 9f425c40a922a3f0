"""Design answers from sweeps: short-term extremes over seeds, line utilisation, fatigue and
global sensitivity (docs/design.md).

- :mod:`~spardyn.design.extremes`: Gumbel fits of per-seed maxima, the most probable maximum
  and a fractile; :func:`reduce_over` a sweep's seed dimension.
- :mod:`~spardyn.design.utilisation`: the ULS check of DNV-OS-E301 against the minimum
  breaking load.
- :mod:`~spardyn.design.cycle_counting` and :mod:`~spardyn.design.fatigue`: rainflow counting
  (ASTM E1049-85), T-N curves, Miner's sum, damage-equivalent loads, design-life damage from a
  scatter diagram.
- :mod:`~spardyn.design.parameter_distributions` and :mod:`~spardyn.design.sensitivity`: Sobol
  and Morris studies with SALib, run as one sweep.
"""

from spardyn.design.cycle_counting import rainflow_cycles
from spardyn.design.extremes import GumbelFit, ReduceSpec, fit_gumbel, gumbel_extremes, reduce_over, reduce_spec
from spardyn.design.fatigue import (
    TN_CURVES,
    FatigueSpec,
    TNCurve,
    chain_area,
    damage_equivalent_load,
    design_life_damage,
    fatigue_spec,
    miner_damage,
    scatter_members,
    tension_damage,
    tn_curve,
)
from spardyn.design.sensitivity import (
    SensitivitySpec,
    analyse,
    load_sensitivity_spec,
    run_sensitivity,
    sensitivity_spec,
)
from spardyn.design.utilisation import CONSEQUENCE_CLASSES, PartialFactors, UlsCheck, line_utilisation, uls_check

__all__ = [
    "CONSEQUENCE_CLASSES",
    "TN_CURVES",
    "FatigueSpec",
    "GumbelFit",
    "PartialFactors",
    "ReduceSpec",
    "SensitivitySpec",
    "TNCurve",
    "UlsCheck",
    "analyse",
    "chain_area",
    "damage_equivalent_load",
    "design_life_damage",
    "fatigue_spec",
    "fit_gumbel",
    "gumbel_extremes",
    "line_utilisation",
    "load_sensitivity_spec",
    "miner_damage",
    "rainflow_cycles",
    "reduce_over",
    "reduce_spec",
    "run_sensitivity",
    "scatter_members",
    "sensitivity_spec",
    "tension_damage",
    "tn_curve",
    "uls_check",
]
