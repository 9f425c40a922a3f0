"""The result of a sweep: per-member results, collected in member order whatever order the
chunks finish in, as one labelled ``xarray.Dataset``."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.dofs import DOFS, UNITS

if TYPE_CHECKING:
    import xarray as xr

    from spardyn.sweeps.journal import Journal
    from spardyn.sweeps.plan import _Plan

WINDOW_STATS = ("mean", "std", "max", "min", "significant", "tz", "upcrossings", "mpm")
"""The statistics of every response over the output window (docs/model.md, "Window statistics")."""

STATS = (*WINDOW_STATS, "amplitude", "record_max", "record_min", "record_peak")
"""The statistics of each degree of freedom, as the core names them."""

STATISTICS_TABLES = ("fairlead_tension_statistics", "anchor_tension_statistics", "wave_elevation_statistics")
"""The core's tables of the lines' (``{stat: (members, lines)}``) and the elevation's
(``{stat: (members,)}``) window statistics."""

NUMERIC_VARIABLES = (
    *(f"{dof}_{stat}" for dof in DOFS for stat in STATS),
    "tension_max",
    "tension_min",
    *(f"{end}_tension_{stat}" for end in ("fairlead", "anchor") for stat in WINDOW_STATS),
    *(f"wave_elevation_{stat}" for stat in (*WINDOW_STATS, "hs", "tp")),
    "mean_iterations",
)
"""The numbers of each member in every sweep's dataset: what a spec may name (``[reduce]``
``variables``) before the sweep runs."""

_STAT_NAMES = {
    "max": "maximum over the output window",
    "min": "minimum over the output window",
    "mean": "mean over the output window",
    "std": "standard deviation over the output window",
    "significant": "significant value (4 standard deviations) over the output window",
    "tz": "mean zero-up-crossing period over the output window",
    "upcrossings": "up-crossings of the mean over the output window",
    "mpm": "most probable maximum over the output window (Rayleigh, DNV-RP-C205)",
    "amplitude": "steady-state amplitude (half the peak-to-peak over the output window)",
    "record_max": "maximum over the record",
    "record_min": "minimum over the record",
    "record_peak": "signed value of largest magnitude over the record",
    "hs": "significant wave height (4 standard deviations) over the output window",
    "tp": "spectral peak period (Welch) over the output window",
}


_WAVE_STANDARD_NAMES = {
    "hs": "sea_surface_wave_significant_height",
    "tp": "sea_surface_wave_period_at_variance_spectral_density_maximum",
    "tz": "sea_surface_wave_zero_upcrossing_period",
}
"""The CF standard names of the elevation's statistics that have one."""


def _unit(stat: str, unit: str) -> str:
    """The unit of ``stat`` of a response in ``unit``."""
    return {"tz": "s", "tp": "s", "upcrossings": "1"}.get(stat, unit)


def _strings(values: Any) -> np.ndarray:
    # Object arrays: a fixed-width one would be as wide as the longest message for every member.
    return np.array([str(value) for value in values], dtype=object)


class _Results:
    """Collects per-member results in member order, whatever order the chunks finish in."""

    def __init__(self, count: int, lines: int, histories: bool) -> None:
        self.count = count
        self.lines = lines
        self.histories = histories
        self.stats = {(dof, stat): np.full(count, np.nan) for dof in DOFS for stat in STATS}
        self.mean_iterations = np.full(count, np.nan)
        self.status = np.full(count, "", dtype=object)
        self.error_kind = np.full(count, "", dtype=object)
        self.message = np.full(count, "", dtype=object)
        self.warning = np.full(count, "", dtype=object)
        self.elevation = {stat: np.full(count, np.nan) for stat in (*WINDOW_STATS, "hs", "tp")}
        # (members, {variable: (members, lines)}): the lines' tensions chunk by chunk.
        self.tension: list[tuple[np.ndarray, dict[str, np.ndarray]]] = []
        self.history: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []  # (members, time, x)
        self.threads: set[int] = set()
        self.instruction_sets: set[str] = set()  # the hot loops' builds the chunks ran
        self.journal: Journal | None = None  # where each chunk's result is kept as it comes in

    def fail(self, member: int, kind: str, message: str) -> None:
        self.status[member] = "failed"
        self.error_kind[member] = kind
        self.message[member] = message

    def add(self, members: np.ndarray, result: Mapping[str, Any]) -> None:
        """The native ensemble's result for ``members`` (indices, in the order they were sent)."""
        self.status[members] = _strings(result["status"])
        self.error_kind[members] = _strings("" if kind is None else kind for kind in result["error_kind"])
        self.message[members] = _strings(result["message"])
        summary = result["summary"]
        for dof in DOFS:
            for stat in STATS:
                self.stats[dof, stat][members] = summary[dof][stat]
        self.mean_iterations[members] = result["mean_iterations"]
        per_line = {key: np.asarray(result[key], dtype=float) for key in ("tension_max", "tension_min")}
        for end in ("fairlead", "anchor"):
            for stat, values in result[f"{end}_tension_statistics"].items():
                per_line[f"{end}_tension_{stat}"] = np.asarray(values, dtype=float)
        self.tension.append((members, per_line))
        for stat, values in result["wave_elevation_statistics"].items():
            self.elevation[stat][members] = values
        if self.histories:
            self.history.append(
                (members, np.asarray(result["time"], dtype=float), np.asarray(result["displacement"], dtype=float))
            )
        self.threads.add(int(result["threads"]))
        self.instruction_sets.add(str(result["instruction_set"]))

    def _tensions(self) -> dict[str, np.ndarray]:
        """Each per-line variable, ``(members, lines)``, NaN where a member has fewer lines."""
        lines = max([self.lines, *(piece["tension_max"].shape[1] for _, piece in self.tension)])
        names = ["tension_max", "tension_min"]
        names += [f"{end}_tension_{stat}" for end in ("fairlead", "anchor") for stat in WINDOW_STATS]
        full = {name: np.full((self.count, lines), np.nan) for name in names}
        for members, piece in self.tension:
            for name, values in piece.items():
                full[name][members, : values.shape[1]] = values
        return full

    def _histories(self) -> tuple[np.ndarray, np.ndarray]:
        steps = max([0, *(times.shape[1] for _, times, _ in self.history)])
        times = np.full((self.count, steps), np.nan)
        displacement = np.full((self.count, steps, 6), np.nan)
        for members, piece_time, piece_x in self.history:
            times[members, : piece_time.shape[1]] = piece_time
            displacement[members, : piece_x.shape[1]] = piece_x
        return times, displacement

    def dataset(self, plan: _Plan, attrs: Mapping[str, Any]) -> xr.Dataset:
        dims, shape = plan.dims, plan.shape

        def shaped(array: np.ndarray) -> np.ndarray:
            return array.reshape(shape + array.shape[1:])

        data: dict[str, Any] = {}
        for (dof, stat), values in self.stats.items():
            unit = UNITS[dof]
            data[f"{dof}_{stat}"] = (
                dims,
                shaped(values),
                {"long_name": f"{dof} {_STAT_NAMES[stat]}", "units": _unit(stat, unit)},
            )
        tensions = self._tensions()
        data["tension_max"] = (
            (*dims, "line"),
            shaped(tensions.pop("tension_max")),
            {"long_name": "maximum fairlead tension over the record", "units": "N"},
        )
        data["tension_min"] = (
            (*dims, "line"),
            shaped(tensions.pop("tension_min")),
            {"long_name": "minimum fairlead tension over the record", "units": "N"},
        )
        for name, values in tensions.items():
            end, _, stat = name.partition("_tension_")
            data[name] = (
                (*dims, "line"),
                shaped(values),
                {"long_name": f"{end} tension {_STAT_NAMES[stat]}", "units": _unit(stat, "N")},
            )
        for stat, values in self.elevation.items():
            attributes = {"long_name": f"wave elevation at the spar, {_STAT_NAMES[stat]}", "units": _unit(stat, "m")}
            if stat in _WAVE_STANDARD_NAMES:
                attributes["standard_name"] = _WAVE_STANDARD_NAMES[stat]
            data[f"wave_elevation_{stat}"] = (dims, shaped(values), attributes)
        data["mean_iterations"] = (
            dims,
            shaped(self.mean_iterations),
            {"long_name": "mean Newmark iterations per time step", "units": "1"},
        )
        data["status"] = (dims, shaped(self.status), {"long_name": 'member status: "ok", "failed" or "cancelled"'})
        data["error_kind"] = (dims, shaped(self.error_kind), {"long_name": "error class of a failed member"})
        data["message"] = (dims, shaped(self.message), {"long_name": "error message of a failed member"})
        data["warning"] = (
            dims,
            shaped(self.warning),
            {"long_name": "physically doubtful input of a member (spardyn.errors.CaseWarning), empty when none"},
        )

        coords: dict[str, Any] = dict(plan.coords)
        coords["line"] = ("line", np.arange(data["tension_max"][1].shape[-1], dtype=np.int64), {"long_name": "mooring line index"})
        if self.histories:
            times, displacement = self._histories()
            data["displacement"] = (
                (*dims, "time", "dof"),
                shaped(displacement),
                {
                    "long_name": "displacement of the centre of gravity from the still-water equilibrium",
                    "comment": "units by DOF in the coordinate dof_unit: m (surge, sway, heave), rad (roll, pitch, yaw)",
                },
            )
            ok = self.status == "ok"
            rows = times[ok] if ok.any() else times[:0]
            if len(rows) and all(np.array_equal(row, rows[0], equal_nan=True) for row in rows):
                coords["time"] = ("time", rows[0].copy(), {"long_name": "time", "units": "s"})
            else:  # members with different time steps or durations: each its own times
                data["member_time"] = ((*dims, "time"), shaped(times), {"long_name": "time", "units": "s"})
            coords["dof"] = ("dof", list(DOFS), {"long_name": "degree of freedom"})
            coords["dof_unit"] = ("dof", [UNITS[dof] for dof in DOFS], {"long_name": "unit of the displacement"})
        from spardyn.netcdf import describe_parameter, provenance

        for name in plan.parameters:  # CF attributes of the swept case keys (units, standard_name)
            dims_of, values = coords[name]
            coords[name] = (dims_of, values, describe_parameter(name))
        import xarray as xr

        title = f"spardyn sweep of {attrs.get('base_case', '')}"
        return xr.Dataset(data, coords=coords, attrs={"title": title, **provenance(title), **attrs})
