"""spardyn: moored offshore spar platforms in waves."""

from spardyn._native import __version__

__all__ = ["__version__"]
