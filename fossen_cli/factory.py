"""Model factory: vehicle file → model, whatever the kind."""

from __future__ import annotations

from pathlib import Path

from fossen_cli.models import kind_module
from fossen_cli.models.base import Model
from fossen_cli.vehicles import Vehicle, load_vehicle

__all__ = ["build_model", "load_model"]


def build_model(vehicle: Vehicle) -> Model:
    """Build the model of a checked vehicle file."""
    model = kind_module(vehicle.kind).build(vehicle)
    model.parameters.setdefault("vehicle", vehicle)
    return model


def load_model(name: str | Path) -> Model:
    """Load, validate and build in one call (``name`` as for :func:`load_vehicle`)."""
    return build_model(load_vehicle(name))
