"""The distribution of a study parameter: :mod:`spardyn.parameter_distributions`, shared with
random sweeps, under its first name."""

from spardyn.parameter_distributions import BOUNDED, DISTRIBUTIONS, parameter_distribution

__all__ = ["BOUNDED", "DISTRIBUTIONS", "parameter_distribution"]
