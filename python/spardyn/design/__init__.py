"""Design answers from sweeps: short-term extremes over seeds, line utilisation, fatigue and
global sensitivity (docs/design.md).

- :mod:`~spardyn.design.extremes`: Gumbel fits of per-seed maxima, the most probable maximum
  and a fractile; :func:`reduce_over` a sweep's seed dimension.
- :mod:`~spardyn.design.utilisation`: the ULS check of DNV-OS-E301 against the minimum
  breaking load.
- :mod:`~spardyn.design.cycle_counting` and :mod:`~spardyn.design.fatigue`: rainflow counting
  (ASTM E1049-85), T-N curves, Miner's sum, damage-equivalent loads, design-life damage from a
  scatter diagram.
- :mod:`~spardyn.design.seeds` and :mod:`~spardyn.design.line_fatigue`: a case run over seeds
  or over a scatter diagram's sea states (:mod:`~spardyn.design.sea_states`), each line's
  tension read in one place (:mod:`~spardyn.design.line_tensions`): extremes, the ULS check of
  every segment, every line's fatigue.
- :mod:`~spardyn.design.sensitivity`: Sobol and Morris studies with SALib, run as one sweep, of
  parameters with ranges or distributions (:mod:`spardyn.parameter_distributions`, shared with
  random sweeps; :mod:`~spardyn.design.parameter_distributions` is its first name); its
  report (JSON, table, figure) and command in :mod:`~spardyn.design.sensitivity_report`.
"""

from spardyn.design.cycle_counting import rainflow_cycles
from spardyn.design.extremes import (
    GumbelFit,
    ReduceSpec,
    extremes_summary,
    extremes_table,
    fit_gumbel,
    gumbel_extremes,
    reduce_over,
    reduce_spec,
)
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
from spardyn.design.line_fatigue import load_fatigue_study, scatter_fatigue
from spardyn.design.seeds import SeedStudy, seed_study, uls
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
    "SeedStudy",
    "SensitivitySpec",
    "TNCurve",
    "UlsCheck",
    "analyse",
    "chain_area",
    "damage_equivalent_load",
    "design_life_damage",
    "extremes_summary",
    "extremes_table",
    "fatigue_spec",
    "fit_gumbel",
    "gumbel_extremes",
    "line_utilisation",
    "load_fatigue_study",
    "load_sensitivity_spec",
    "miner_damage",
    "rainflow_cycles",
    "reduce_over",
    "reduce_spec",
    "run_sensitivity",
    "scatter_fatigue",
    "scatter_members",
    "seed_study",
    "sensitivity_spec",
    "tension_damage",
    "tn_curve",
    "uls",
    "uls_check",
]
