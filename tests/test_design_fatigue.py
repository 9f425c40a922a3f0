"""Rainflow counting, T-N damage, damage-equivalent loads and scatter-diagram life
(spardyn.design.cycle_counting, spardyn.design.fatigue)."""

from __future__ import annotations

import math
from collections import Counter

import numpy as np
import pytest
import rainflow
from hypothesis import given
from hypothesis import strategies as st

from spardyn.design import (
    TN_CURVES,
    chain_area,
    damage_equivalent_load,
    design_life_damage,
    miner_damage,
    rainflow_cycles,
    scatter_members,
    tension_damage,
    tn_curve,
)
from spardyn.design.cycle_counting import turning_points
from spardyn.design.fatigue import SECONDS_PER_YEAR, fatigue_spec
from spardyn.errors import CaseError, InputError

# ASTM E1049-85 (2011), Fig. 6 and its table of 5.4.4 (rainflow counting): the load history
# -2, 1, -3, 5, -1, 3, -4, 4, -2 counts as
ASTM_SERIES = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0]
ASTM_TABLE = {3.0: 0.5, 4.0: 1.5, 6.0: 0.5, 8.0: 1.0, 9.0: 0.5}  # range (units): cycles


def test_astm_e1049_worked_example() -> None:
    ranges, _, counts = rainflow_cycles(np.array(ASTM_SERIES))
    table: Counter[float] = Counter()
    for value, count in zip(ranges, counts, strict=True):
        table[float(value)] += float(count)
    assert dict(table) == ASTM_TABLE
    assert counts.sum() == 4.0


def test_sine_counts_one_cycle_per_period_at_twice_the_amplitude() -> None:
    amplitude, mean, periods = 4.0e5, 2.5e6, 30  # N
    t = np.linspace(0.0, periods, periods * 40 + 1)  # 40 samples a period: the peaks sampled
    tension = mean - amplitude * np.cos(2.0 * np.pi * t)
    ranges, means, counts = rainflow_cycles(tension)
    assert counts.sum() == pytest.approx(periods, abs=1e-12)
    assert ranges == pytest.approx(np.full(ranges.size, 2.0 * amplitude), rel=1e-12)
    assert means == pytest.approx(np.full(means.size, mean), rel=1e-12)
    for m in (3.0, 4.0, 4.8, 7.3):
        assert damage_equivalent_load(ranges, counts, m, periods) == pytest.approx(2.0 * amplitude, rel=1e-12)


@given(st.lists(st.integers(-5, 5).map(float), min_size=0, max_size=60))
def test_turning_points_are_rainflows_reversals(series: list[float]) -> None:
    expected = [value for _, value in rainflow.reversals(series)]
    assert turning_points(np.array(series)).tolist() == expected


def test_miner_sum_of_constant_amplitude_loading() -> None:
    # 100 mm studless chain: A = 2 pi (100 mm)^2 / 4 = 15707.96 mm^2. A 1 MN range is
    # s = 1e6 N / 15707.96 mm^2 = 63.662 MPa, n_c = 6e10 / 63.662^3 = 232,548 cycles.
    area = chain_area(0.1)
    assert area == pytest.approx(0.0157079633, rel=1e-8)
    curve = tn_curve("studless_chain")
    n_c = 6.0e10 / (1.0e6 / 15707.963) ** 3
    assert n_c == pytest.approx(232_548, rel=1e-5)
    assert miner_damage([1.0e6], [1000.0], area, curve) == pytest.approx(1000.0 / n_c, rel=1e-7)
    assert miner_damage(np.full(10, 1.0e6), np.full(10, 100.0), area, curve) == pytest.approx(1000.0 / n_c, rel=1e-7)
    # Twice the range: 2^3 times the damage on a slope-3 curve.
    assert miner_damage([2.0e6], [1000.0], area, curve) == pytest.approx(8000.0 / n_c, rel=1e-7)


def test_tension_damage_of_a_sine() -> None:
    area, curve, periods = chain_area(0.12), TN_CURVES["stud_chain"], 50
    t = np.linspace(0.0, periods, periods * 20 + 1)
    tension = 3.0e6 - 5.0e5 * np.cos(2.0 * np.pi * t)
    stress = 1.0e6 / (area * 1e6)  # MPa of the 1 MN range
    assert tension_damage(tension, area, curve) == pytest.approx(periods * stress**3 / 1.2e11, rel=1e-10)


def test_presets_and_given_curves() -> None:
    assert {name: (c.a_d, c.m) for name, c in TN_CURVES.items()} == {
        "stud_chain": (1.2e11, 3.0),
        "studless_chain": (6.0e10, 3.0),
        "stranded_rope": (3.4e14, 4.0),
        "spiral_rope": (1.7e17, 4.8),
    }
    curve = tn_curve(a_d=1e12, m=3.5)
    assert curve.cycles_to_failure(10.0) == pytest.approx(1e12 * 10.0**-3.5)
    with pytest.raises(InputError, match="unknown preset 'chain'"):
        tn_curve("chain")
    with pytest.raises(InputError, match="give a preset or a_d and m, not both"):
        tn_curve("stud_chain", m=3.0)
    with pytest.raises(InputError, match="m: must be a finite number > 0"):
        tn_curve(a_d=1e12, m=0.0)


cycles = st.lists(
    st.tuples(st.one_of(st.just(0.0), st.floats(1e-3, 1e7)), st.sampled_from([0.5, 1.0])), min_size=1, max_size=30
)


@given(cycles, st.floats(1.0, 10.0), st.floats(1e-3, 1e3), st.floats(1.0, 1e8))
def test_del_invariances(pairs: list[tuple[float, float]], m: float, scale: float, reference: float) -> None:
    ranges, counts = (np.array(column) for column in zip(*pairs, strict=True))
    value = damage_equivalent_load(ranges, counts, m, reference)
    # Homogeneous of degree 1 in the ranges.
    assert damage_equivalent_load(scale * ranges, counts, m, reference) == pytest.approx(scale * value, rel=1e-9)
    # The cycles' order does not matter; the same history twice over twice the cycles is the same load.
    order = np.argsort(ranges)[::-1]
    assert damage_equivalent_load(ranges[order], counts[order], m, reference) == pytest.approx(value, rel=1e-9)
    doubled = damage_equivalent_load(np.tile(ranges, 2), np.tile(counts, 2), m, 2.0 * reference)
    assert doubled == pytest.approx(value, rel=1e-9)
    # With N_ref the cycle count, it lies between the smallest and the largest range.
    mean_load = damage_equivalent_load(ranges, counts, m, counts.sum())
    assert ranges.min() * (1 - 1e-9) <= mean_load <= ranges.max() * (1 + 1e-9)
    # N_ref cycles of the DEL do the same Miner damage on any curve of slope m.
    if value > 0.0:
        curve = tn_curve(a_d=1e12, m=m)
        area = 0.01
        same = miner_damage([value], [reference], area, curve)
        assert same == pytest.approx(miner_damage(ranges, counts, area, curve), rel=1e-8)


def test_design_life_damage_from_a_scatter_diagram() -> None:
    rows = [
        {"hs": 2.0, "tp": 8.0, "probability": 0.7},
        {"hs": 5.0, "tp": 11.0, "probability": 0.3},
    ]
    members, probabilities = scatter_members(rows)
    assert members == [
        {"waves.significant_height": 2.0, "waves.peak_period": 8.0},
        {"waves.significant_height": 5.0, "waves.peak_period": 11.0},
    ]
    # Damages 1e-6 and 2e-5 in 3 hours (10800 s); a 20-year life (631,152,000 s):
    # 631152000 * (0.7 * 1e-6 + 0.3 * 2e-5) / 10800 = 0.391548...
    life = 20 * 365.25 * 86400.0
    damage = design_life_damage([1e-6, 2e-5], 10800.0, probabilities, life)
    assert damage == pytest.approx(631152000.0 * 6.7e-6 / 10800.0, rel=1e-12)
    assert damage == pytest.approx(0.3915483, rel=1e-6)
    # A sea state that never occurs may have no damage (a failed member).
    assert design_life_damage([1e-6, math.nan], [10800.0, 3600.0], [1.0, 0.0], life) == pytest.approx(
        life * 1e-6 / 10800.0
    )


def test_scatter_diagram_bad_input_names_the_key() -> None:
    with pytest.raises(InputError, match="scatter: the probabilities must sum to 1, they sum to 0.9"):
        scatter_members([{"hs": 2.0, "tp": 8.0, "probability": 0.5}, {"hs": 3.0, "tp": 9.0, "probability": 0.4}])
    with pytest.raises(InputError, match=r"scatter\[1\].probability: must be in \[0, 1\]"):
        design_life_damage([1.0, 1.0], 1.0, [0.5, -0.5], 1.0)
    with pytest.raises(InputError, match=r"scatter\[0\].hs: must be a finite number > 0"):
        scatter_members([{"hs": -1.0, "tp": 8.0, "probability": 1.0}])
    with pytest.raises(InputError, match=r"scatter\[0\]: must be a table of exactly hs, tp and probability"):
        scatter_members([{"hs": 1.0, "probability": 1.0}])
    with pytest.raises(InputError, match=r"scatter\[1\]: no damage \(a failed member\?\)"):
        design_life_damage([1.0, math.nan], 1.0, [0.5, 0.5], 1.0)
    with pytest.raises(InputError, match="series: must be a one-dimensional finite load history"):
        rainflow_cycles(np.array([1.0, math.nan, 2.0]))


def test_fatigue_spec_table_and_evaluation() -> None:
    table = {
        "curve": "studless_chain",
        "diameter": 0.1,
        "design_life": 20,
        "reference_cycles": 100,
        "scatter": [{"hs": 2.0, "tp": 8.0, "probability": 0.75}, {"hs": 5.0, "tp": 11.0, "probability": 0.25}],
    }
    spec = fatigue_spec(table, "spec.toml")
    assert spec.members[1] == {"waves.significant_height": 5.0, "waves.peak_period": 11.0}
    t = np.linspace(0.0, 100.0, 100 * 8 + 1)  # 100 cycles of 1 s in a 100 s record
    small, large = (2.5e6 - a * np.cos(2.0 * np.pi * t) for a in (1.0e5, 5.0e5))
    result = spec.evaluate([small, large], duration=100.0)
    stress = np.array([2.0e5, 1.0e6]) / (chain_area(0.1) * 1e6)
    per_record = 100.0 * stress**3 / 6.0e10
    assert result["damage"] == pytest.approx(per_record, rel=1e-10)
    assert result["del"] == pytest.approx([2.0e5, 1.0e6], rel=1e-10)  # 100 cycles, N_ref = 100
    expected = 20 * SECONDS_PER_YEAR * (0.75 * per_record[0] + 0.25 * per_record[1]) / 100.0
    assert result["life_damage"] == pytest.approx(expected, rel=1e-10)
    assert result["life_years"] == pytest.approx(20.0 / expected, rel=1e-10)
    with pytest.raises(InputError, match=r"fatigue.scatter\[1\]: no damage \(a failed member\?\)"):
        spec.evaluate([small, np.full(5, math.nan)], duration=100.0)
    with pytest.raises(CaseError, match="spec.toml: fatigue.curve: unknown preset 'chain'"):
        fatigue_spec({**table, "curve": "chain"}, "spec.toml")
    with pytest.raises(CaseError, match="spec.toml: fatigue.scatter: the probabilities must sum to 1"):
        fatigue_spec({**table, "scatter": table["scatter"][:1]}, "spec.toml")
    with pytest.raises(CaseError, match="spec.toml: fatigue.area: give the nominal area"):
        fatigue_spec({**table, "area": 0.01}, "spec.toml")
    with pytest.raises(CaseError, match="spec.toml: fatigue.design_life: must be a finite number > 0"):
        fatigue_spec({**table, "design_life": 0}, "spec.toml")
