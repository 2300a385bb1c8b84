"""Finding a vehicle's numbers by name and changing them (batch scaling and sampling).

A coefficient is named by its key (``Nr``), by a dotted tail of its path when the key
alone is ambiguous (``hydrodynamics.Nr``, ``lateral.N_r``), or by a path with indices
(``A[2][0]``). Only numbers in the kind's own sections count: the header (name, units,
defaults, ...) is never scaled. A changed vehicle is validated again by the same checks
as the file, so a factor that makes the data invalid is reported like a bad file.
"""

from __future__ import annotations

import copy
import re
from collections.abc import Mapping

from fossen_cli.vehicles import HEADER, Vehicle, check_vehicle
from fossen_cli.vehicles.schema import suggest
from fossen_cli.vehicles.yamlsrc import Located, dotted

__all__ = ["find_coefficient", "numeric_paths", "with_factors"]

_TOKEN = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def _parse(name: str) -> tuple | None:
    parts, pos = [], 0
    for m in _TOKEN.finditer(name):
        if m.start() != pos and name[pos:m.start()] != ".":
            return None
        parts.append(m.group(1) if m.group(1) is not None else int(m.group(2)))
        pos = m.end()
    return tuple(parts) if parts and pos == len(name) else None


def numeric_paths(data, path: tuple = ()) -> list[tuple]:
    """Paths of every number (not booleans) in ``data`` outside the common header."""
    out: list[tuple] = []
    if isinstance(data, Mapping):
        for key, value in data.items():
            if not path and key in HEADER:
                continue
            out += numeric_paths(value, path + (key,))
    elif isinstance(data, list):
        for i, value in enumerate(data):
            out += numeric_paths(value, path + (i,))
    elif isinstance(data, (int, float)) and not isinstance(data, bool):
        out.append(path)
    return out


def find_coefficient(vehicle: Vehicle, name: str) -> tuple:
    """The path of the one number ``name`` designates in ``vehicle``'s file.

    Raises
    ------
    ValueError
        With a sentence saying that it is absent (with the nearest name) or ambiguous
        (with the candidate paths).
    """
    parts = _parse(name)
    if parts is None:
        raise ValueError(f"'{name}' is not a coefficient name or path (e.g. Nr, lateral.N_r, A[2][0])")
    paths = numeric_paths(vehicle.src.data)
    hits = [p for p in paths if len(p) >= len(parts) and p[-len(parts):] == parts]
    if not hits:
        keys = sorted({str(p[-1]) for p in paths if isinstance(p[-1], str)})
        raise ValueError(f"no coefficient '{name}' in {vehicle.file}{suggest(str(parts[-1]), keys)}")
    if len(hits) > 1:
        raise ValueError(f"'{name}' is ambiguous in {vehicle.file}: "
                         f"{', '.join(dotted(p) for p in hits)} (write the dotted path)")
    return hits[0]


def with_factors(vehicle: Vehicle, factors: Mapping[tuple, float]) -> Vehicle:
    """A copy of ``vehicle`` with each number at a path multiplied by its factor, re-validated.

    Raises
    ------
    VehicleFileError
        When the changed data is invalid (located at the changed file's line).
    """
    if not factors:
        return vehicle
    data = copy.deepcopy(vehicle.src.data)
    for path, factor in factors.items():
        node = data
        for part in path[:-1]:
            node = node[part]
        node[path[-1]] = node[path[-1]] * float(factor)
    src = Located(vehicle.src.file, data, vehicle.src.lines)
    return check_vehicle(src, vehicle.path)
