"""The package version (one place; ``nsos.__version__`` and the provenance record read it)."""

__version__ = "0.14.0"
