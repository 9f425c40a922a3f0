"""MoorDyn input files as a case's ``[mooring]`` table (``spardyn import moordyn``).

A MoorDyn input file (v2; v1's naming tolerated) describes a mooring system as line types,
points and lines (docs/moordyn.md). spardyn's lines are quasi-static catenaries from a fairlead
on the platform to an anchor on the seabed, made of segments joined at points that may carry a
mass and a displaced volume. The import follows each chain of MoorDyn lines from a fairlead
(a ``Vessel``/``Coupled`` point, or a point on a coupled body) through free points joining two
lines each to a ``Fixed`` point on the seabed, and writes it as one ``[[mooring.lines]]`` entry:

- ``fairlead = [x, y, z]``: the fairlead point's coordinates (m), relative to the platform's
  reference point (the still-water level on the axis) at the undisplaced pose;
- ``anchor = [x, y]``: the anchor point's horizontal coordinates (m);
- ``segments``: one a MoorDyn line, from the fairlead down: ``length`` = UnstrLen,
  ``diameter`` = Diam, ``axial_stiffness`` = EA and the weight in water
  ``weight_per_length = (MassDen - rho pi Diam^2 / 4) g`` (N/m; Diam is MoorDyn's
  volume-equivalent diameter);
- ``points``: a free point between two segments with a mass M (kg) or a volume V (m^3),
  ``after`` the segment above it.

Segments and points the same on every line are written once, in ``[mooring]``. Whatever the
file holds that a quasi-static catenary cannot carry (line hydrodynamics, internal damping,
bending stiffness, the discretisation, options such as the time step, points and lines off a
fairlead-to-anchor chain, rods and bodies) is listed in a comment block at the top of the
output and returned in :attr:`MoorDynImport.not_carried`, never dropped silently.
"""

from spardyn.moordyn.cli import main
from spardyn.moordyn.environment import DEFAULT_GRAVITY, DEFAULT_WATER_DENSITY
from spardyn.moordyn.sections import MoorDynError
from spardyn.moordyn.translation import MoorDynImport, parse_moordyn, read_moordyn

__all__ = [
    "DEFAULT_GRAVITY",
    "DEFAULT_WATER_DENSITY",
    "MoorDynError",
    "MoorDynImport",
    "main",
    "parse_moordyn",
    "read_moordyn",
]
