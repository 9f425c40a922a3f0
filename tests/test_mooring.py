"""The mooring solver through the public API: initial configuration, force-excursion, errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spardyn import _native, load_case
from spardyn.errors import CatenaryError, InputError

W_LINE = 293.2  # N/m, Table 1
W_CLUMP = 25000.0  # N/m, Table 1


def curve(case_name="paper-A", excursions=(0.0,), overrides=()):
    case = load_case(case_name, overrides)
    return _native.mooring_curve(case.native(), np.asarray(excursions, dtype=float))


def test_initial_configuration_is_the_papers_section_6():
    initial = curve()["initial"]
    # V0 = H0 tan(30 deg), the paper's step 1.
    assert initial["vertical_force_N"] == pytest.approx(2.5e6 * math.tan(math.radians(30.0)), rel=1e-12)
    # The fairlead force carries the hanging weight: V0 = w_line S_c + w_clump S_h (zero slope at touchdown).
    hanging = initial["hanging_length_m"]
    assert W_LINE * hanging["mooring_line"] + W_CLUMP * hanging["clump"] == pytest.approx(
        initial["vertical_force_N"], rel=1e-9
    )
    # Touchdown in the clump, with 35.3 m of it hanging: the inextensible closed form of section 6
    # (Y_c + Y_h = h_f) gives 35.3 m; the elastic line hangs within 0.5 m of it.
    assert initial["touchdown_segment"] == "clump"
    assert 34.5 < hanging["clump"] < 36.0
    assert initial["anchor_radius_m"] == pytest.approx(20.26 + initial["span_m"], rel=1e-12)


def test_zero_excursion_reproduces_the_initial_state():
    out = curve(excursions=[0.0])
    assert out["horizontal_force_N"][0] == pytest.approx(2.5e6, rel=1e-9)
    assert out["vertical_force_N"][0] == pytest.approx(out["initial"]["vertical_force_N"], rel=1e-9)


@settings(max_examples=25, deadline=None)
@given(st.lists(st.integers(-5500, 5500), min_size=2, max_size=12, unique=True))
def test_horizontal_force_grows_with_excursion(centimetres):
    # Excursions at least 1 cm apart, so H differs by far more than the solver's round-off.
    out = curve(excursions=np.sort(np.array(centimetres)) / 100.0)
    H = out["horizontal_force_N"]
    assert np.all(np.diff(H) > 0.0)
    # The analytic slope dH/dx is positive and matches the chord between neighbours in sign.
    assert np.all(out["horizontal_stiffness_N_per_m"] > 0.0)


def test_analytic_slopes_match_central_differences():
    h = 1e-3
    for x in (-40.0, -5.0, 0.0, 7.5, 30.0, 55.0):
        out = curve(excursions=[x - h, x, x + h])
        H, V = out["horizontal_force_N"], out["vertical_force_N"]
        assert out["horizontal_stiffness_N_per_m"][1] == pytest.approx((H[2] - H[0]) / (2 * h), rel=1e-5)
        assert out["vertical_stiffness_N_per_m"][1] == pytest.approx((V[2] - V[0]) / (2 * h), rel=1e-5)


def test_every_regime_of_the_paper_line_is_reached_in_order():
    out = curve(excursions=np.linspace(-60.0, 60.0, 121))
    regimes = list(dict.fromkeys(out["regime"]))
    assert regimes[-2:] == ["touchdown in anchor_line", "fully suspended"]
    assert "touchdown in clump" in regimes


def test_lower_pretension_line_is_stiffer_far_out():
    # The paper (section 11): "the horizontal force becomes higher, after the response goes beyond
    # 12 m, for 2000 kN than for 2500 kN". Ours crosses between +10 and +11 m.
    xs = np.array([5.0, 10.0, 12.0, 30.0, 60.0])
    a, b = curve("paper-A", xs), curve("paper-B", xs)
    higher = b["horizontal_force_N"] > a["horizontal_force_N"]
    assert list(higher) == [False, False, True, True, True]


def test_overstretched_line_is_a_catenary_error_with_numbers():
    # 100 m needs 2.03 % mean strain in the mooring line, past the default 2 % limit.
    with pytest.raises(CatenaryError, match="overstretched"):
        curve(excursions=[100.0])
    # A tighter strain limit moves the end of the curve inward.
    with pytest.raises(CatenaryError):
        curve(excursions=[40.0], overrides=["mooring.maximum_strain=0.005"])


def test_bad_numbers_reaching_the_core_are_input_errors():
    # Past the case validation, straight to the core: an error naming the field and the value.
    case = load_case("paper-A").native()
    with pytest.raises(InputError, match=r"excursions = NaN: must be finite"):
        _native.mooring_curve(case, np.array([np.nan]))
    case["mooring"]["segments"][1]["weight_per_length"] = -1.0
    with pytest.raises(
        InputError, match=r"mooring\.segments\[1\]\.weight_per_length: must be > 0 \(got -1\)"
    ):
        _native.mooring_curve(case, np.array([0.0]))
    with pytest.raises(InputError, match=r"unknown field `not`"):
        _native.mooring_curve({"not": "a case"}, np.array([0.0]))


def test_profile_spans_from_anchor_to_fairlead():
    case = load_case("paper-A").native()
    initial = curve()["initial"]
    span, height = initial["span_m"], initial["fairlead_height_m"]
    for excursion in (0.0, 10.0, -20.0):
        x, z = _native.line_profile(case, excursion, 20)
        # From the anchor (the origin, exactly) to the fairlead at (span + excursion, height): the
        # line solver closes to 1e-12 of span + height + length (6e-9 m); measured 2e-11 m.
        assert (x[0], z[0]) == (0.0, 0.0), excursion
        assert x[-1] == pytest.approx(span + excursion, abs=1e-8), excursion
        assert z[-1] == pytest.approx(height, abs=1e-8), excursion
        # Rising all the way: grounded (z = 0) up to the touchdown, then slope V(s)/H > 0.
        assert np.all(np.diff(x) > 0.0) and np.all(np.diff(z) >= 0.0), excursion
    # At rest the anchor line (the first 20 points) lies on the seabed, stretched by the
    # constant tension H0: L (1 + H0 / EA), EA = youngs_modulus x effective_area.
    mooring = case["mooring"]
    anchor_line = mooring["segments"][2]
    stiffness = mooring["youngs_modulus"] * anchor_line["effective_area"]
    x, z = _native.line_profile(case, 0.0, 20)
    assert np.all(z[:20] == 0.0)
    stretched = anchor_line["length"] * (1.0 + mooring["initial_horizontal_force"] / stiffness)
    assert x[19] == pytest.approx(stretched, rel=1e-12)
