"""Gumbel extremes over seeds and the DNV-OS-E301 ULS check (spardyn.design.extremes,
spardyn.design.utilisation), against closed forms and samples of a known Gumbel."""

from __future__ import annotations

import math
import statistics

import numpy as np
import pytest
import scipy.stats
import xarray as xr
from hypothesis import given
from hypothesis import strategies as st

from spardyn.design import fit_gumbel, gumbel_extremes, line_utilisation, reduce_over, uls_check
from spardyn.design.extremes import GumbelFit, ReduceSpec, reduce_spec
from spardyn.design.utilisation import partial_factors
from spardyn.errors import CaseError, InputError

EULER_GAMMA = 0.5772156649015329


def gumbel_sample(location: float, scale: float, size: int, seed: int) -> np.ndarray:
    """Gumbel draws by inverting the CDF of seeded uniforms: x = mu - beta ln(-ln u)."""
    u = np.random.default_rng(seed).random(size)
    return location - scale * np.log(-np.log(u))


def test_fractile_and_mode_are_the_closed_forms() -> None:
    fit = GumbelFit(location=10.0, scale=2.0, count=10)
    assert fit.most_probable_maximum == 10.0
    assert fit.fractile(0.9) == pytest.approx(10.0 - 2.0 * math.log(-math.log(0.9)), rel=1e-15)
    assert fit.fractile(0.9) == pytest.approx(14.50073, abs=1e-5)  # 10 + 2 * 2.250367
    # exp(-1) is the CDF at the mode: the fractile of p = 1/e is the location itself.
    assert fit.fractile(math.exp(-1.0)) == pytest.approx(10.0, abs=1e-12)
    # scipy's own Gumbel: the same quantiles, and its density peaks at the MPM.
    for p in (0.5, 0.9, 0.99):
        assert fit.fractile(p) == pytest.approx(scipy.stats.gumbel_r(10.0, 2.0).ppf(p), rel=1e-14)
    grid = np.linspace(5.0, 15.0, 100001)
    assert grid[np.argmax(scipy.stats.gumbel_r(10.0, 2.0).pdf(grid))] == pytest.approx(
        fit.most_probable_maximum, abs=1e-4
    )


@pytest.mark.parametrize("method", ["mle", "moments"])
def test_fit_recovers_a_known_gumbel(method: str) -> None:
    sample = gumbel_sample(5.0e6, 3.0e5, 20_000, seed=7)  # N, a line's 3-hour maxima
    fit = fit_gumbel(sample, method)
    # Standard errors at n = 20000: about 0.8 % of beta for mu, 0.6 % for beta; 5 sigma allowed.
    assert fit.location == pytest.approx(5.0e6, abs=0.05 * 3.0e5)
    assert fit.scale == pytest.approx(3.0e5, rel=0.04)
    assert fit.fractile(0.9) == pytest.approx(5.0e6 + 3.0e5 * 2.250367, rel=0.01)
    assert fit.count == 20_000


def test_moments_fit_is_the_closed_form() -> None:
    sample = np.array([3.1, 2.7, 4.0, 3.3, 2.9, 3.8, 3.5, 3.0, 2.6, 4.4])
    fit = fit_gumbel(sample, "moments")
    beta = math.sqrt(6.0) * statistics.stdev(sample.tolist()) / math.pi
    assert fit.scale == pytest.approx(beta, rel=1e-14)
    assert fit.location == pytest.approx(sample.mean() - EULER_GAMMA * beta, rel=1e-14)


def test_mle_fit_maximises_the_likelihood() -> None:
    sample = gumbel_sample(2.0, 0.5, 10, seed=3)
    fit = fit_gumbel(sample, "mle")
    best = scipy.stats.gumbel_r.logpdf(sample, fit.location, fit.scale).sum()
    for d_mu, d_beta in ((1e-3, 0), (-1e-3, 0), (0, 1e-3), (0, -1e-3)):
        nearby = scipy.stats.gumbel_r.logpdf(sample, fit.location + d_mu, fit.scale + d_beta).sum()
        assert nearby < best
    # The likelihood equations of the Gumbel MLE: beta = mean(x) - sum(x w) / sum(w), w = exp(-x/beta).
    w = np.exp(-sample / fit.scale)
    assert fit.scale == pytest.approx(sample.mean() - (sample * w).sum() / w.sum(), rel=1e-4)


@given(
    location=st.floats(-1e3, 1e3),
    scale=st.floats(0.01, 100.0),
    shift=st.floats(-1e3, 1e3),
    factor=st.floats(0.1, 10.0),
    seed=st.integers(0, 2**16),
)
def test_moments_fit_is_affine_equivariant(
    location: float, scale: float, shift: float, factor: float, seed: int
) -> None:
    sample = gumbel_sample(location, scale, 12, seed)
    fit = fit_gumbel(sample, "moments")
    moved = fit_gumbel(factor * sample + shift, "moments")
    assert moved.scale == pytest.approx(factor * fit.scale, rel=1e-9)
    assert moved.location == pytest.approx(
        factor * fit.location + shift, rel=1e-9, abs=1e-9 * (abs(shift) + scale * factor)
    )


def test_too_few_seeds_and_bad_input_are_named() -> None:
    with pytest.raises(InputError, match="at least 3 seeds, got 2"):
        fit_gumbel([1.0, 2.0, math.nan])
    with pytest.raises(InputError, match="maxima: must be finite"):
        fit_gumbel([1.0, 2.0, math.inf, 3.0])
    with pytest.raises(InputError, match="method: must be one of mle, moments"):
        fit_gumbel([1.0, 2.0, 3.0], "lsq")
    with pytest.raises(InputError, match="fractile: must be a probability"):
        GumbelFit(0.0, 1.0, 3).fractile(1.0)
    assert fit_gumbel([2.0, 2.0, 2.0]) == GumbelFit(2.0, 0.0, 3)


def test_minima_are_fitted_as_negated_maxima() -> None:
    sample = gumbel_sample(4.0, 1.0, 50, seed=11)
    minima = gumbel_extremes(-sample, kind="min", method="moments")
    maxima = gumbel_extremes(sample, kind="max", method="moments")
    assert minima["mpm"] == pytest.approx(-maxima["mpm"], rel=1e-14)
    assert minima["fractile"] == pytest.approx(-maxima["fractile"], rel=1e-14)


def seed_sweep() -> xr.Dataset:
    """A dataset laid out as spardyn.sweep's for a grid over waves.height and waves.seed."""
    heights, seeds = [3.0, 7.0], list(range(1, 11))
    surge = np.stack([gumbel_sample(h, 0.1 * h, len(seeds), seed=int(h)) for h in heights])
    tension = np.stack([surge * 1e5 + 2.5e6, surge * 5e4 + 2.5e6], axis=-1)
    status = np.full(surge.shape, "ok", dtype=object)
    surge[1, 4] = math.nan  # a failed member
    tension[1, 4] = math.nan
    status[1, 4] = "failed"
    dims = ("waves.height", "waves.seed")
    return xr.Dataset(
        {
            "surge_max": (dims, surge, {"units": "m"}),
            "surge_min": (dims, -surge, {"units": "m"}),
            "surge_mean": (dims, surge / 2),
            "tension_max": ((*dims, "line"), tension, {"units": "N"}),
            "status": (dims, status),
        },
        coords={"waves.height": heights, "waves.seed": seeds, "line": [0, 1]},
    )


def test_reduce_over_a_seed_dimension() -> None:
    dataset = seed_sweep()
    reduced = reduce_over(dataset, "waves.seed", fractile=0.9, method="mle")
    assert set(reduced.data_vars) == {
        f"{name}_{output}"
        for name in ("surge_max", "surge_min", "tension_max")
        for output in ("mpm", "fractile", "gumbel_location", "gumbel_scale", "seeds")
    }
    assert reduced["tension_max_mpm"].dims == ("waves.height", "line")
    assert reduced["surge_max_seeds"].values.tolist() == [10, 9]  # the failed member left out
    row = dataset["surge_max"].sel({"waves.height": 7.0}).values
    fit = fit_gumbel(row)  # NaN dropped
    assert float(reduced["surge_max_mpm"].sel({"waves.height": 7.0})) == fit.location
    assert float(reduced["surge_max_fractile"].sel({"waves.height": 7.0})) == pytest.approx(fit.fractile(0.9))
    assert reduced["surge_max_mpm"].attrs["units"] == "m"
    assert reduced.attrs["reduced_over"] == "waves.seed"
    # The 90 % fractile of the maximum lies above its mode, of the minimum below.
    assert (reduced["surge_max_fractile"] > reduced["surge_max_mpm"]).all()
    assert (reduced["surge_min_fractile"] < reduced["surge_min_mpm"]).all()


def test_reduce_over_bad_input_names_the_key() -> None:
    dataset = seed_sweep()
    with pytest.raises(InputError, match="reduce.over: 'member' is not a dimension"):
        reduce_over(dataset, "member")
    with pytest.raises(InputError, match="at least 3 seeds, the sweep has 2"):
        reduce_over(dataset.isel({"waves.seed": [0, 1]}))
    with pytest.raises(InputError, match="reduce.variables: no variable 'heave_max'"):
        reduce_over(dataset, variables=["heave_max"])
    with pytest.raises(InputError, match="reduce.variables: 'surge_mean' is not a maximum or minimum"):
        reduce_over(dataset, variables=["surge_mean"])


def test_uls_check_by_hand() -> None:
    # T_mean = 2.5 MN, T_c = 4.0 MN, MBS = 10 MN; class 1: T_d = 1.1 * 2.5 + 1.5 * 1.5 = 5.0 MN.
    check = uls_check(2.5e6, 4.0e6, 1.0e7, consequence_class=1)
    assert check.design_tension == pytest.approx(5.0e6, rel=1e-15)
    assert check.characteristic_strength == pytest.approx(9.5e6, rel=1e-15)
    assert check.utilisation == pytest.approx(5.0 / 9.5, rel=1e-15)
    assert check.passes
    # Class 2: 1.4 * 2.5 + 2.1 * 1.5 = 6.65 MN.
    assert uls_check(2.5e6, 4.0e6, 1.0e7, consequence_class=2).design_tension == pytest.approx(6.65e6, rel=1e-15)
    # Factors given as keys win over the class's.
    assert uls_check(2.5e6, 4.0e6, 1.0e7, gamma_dyn=2.0).design_tension == pytest.approx(5.75e6, rel=1e-15)
    assert partial_factors(None, 1.2, 1.8).gamma_dyn == 1.8


def test_uls_on_labelled_arrays_and_segments() -> None:
    mean = xr.DataArray([2.0e6, 3.0e6], dims="line")
    extreme = xr.DataArray([3.0e6, math.nan], dims="line")
    check = uls_check(mean, extreme, 1.0e7)
    assert isinstance(check.utilisation, xr.DataArray)
    assert check.utilisation.values[0] == pytest.approx((1.1 * 2.0 + 1.5 * 1.0) / 9.5)
    assert math.isnan(check.utilisation.values[1])
    utilisation, governing = line_utilisation(2.5e6, 4.0e6, [1.2e7, 8.0e6, 1.2e7])
    assert governing == 1
    assert utilisation[1] == pytest.approx(5.0e6 / (0.95 * 8.0e6))


def test_uls_bad_input() -> None:
    with pytest.raises(InputError, match="consequence_class: must be 1 or 2"):
        uls_check(1.0, 2.0, 10.0, consequence_class=3)
    with pytest.raises(InputError, match="minimum_breaking_load: must be finite and > 0"):
        uls_check(1.0, 2.0, 0.0)
    with pytest.raises(InputError, match="extreme_tension: below the mean tension"):
        uls_check(3.0, 2.0, 10.0)
    with pytest.raises(InputError, match="gamma_mean: must be a finite number > 0"):
        uls_check(1.0, 2.0, 10.0, gamma_mean=-1.0)


def test_reduce_table_of_a_sweep_spec() -> None:
    spec = reduce_spec({"over": "waves.seed", "fractile": 0.95, "method": "moments"}, "sweep.toml")
    assert spec == ReduceSpec("waves.seed", 0.95, "moments", None)
    reduced = spec.apply(seed_sweep())
    assert reduced.attrs["fractile"] == 0.95 and reduced.attrs["gumbel_method"] == "moments"
    with pytest.raises(CaseError, match="sweep.toml: reduce.fractile: must be a probability"):
        reduce_spec({"fractile": 90}, "sweep.toml")
    with pytest.raises(CaseError, match="sweep.toml: reduce.method: must be one of mle, moments"):
        reduce_spec({"method": "lsq"}, "sweep.toml")
    with pytest.raises(CaseError, match="sweep.toml: reduce.seeds: unknown key"):
        reduce_spec({"seeds": 10}, "sweep.toml")
