"""fossen: vehicle dynamics analysis from YAML vehicle files."""

__all__ = ["__version__"]

__version__ = "0.1.0"
