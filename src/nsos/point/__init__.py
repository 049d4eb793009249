"""The point and what every layer reads: parameters, extension parameters, readings, models and variants, grids, the config and its schema, paths, the paper's numbers, numba's vector width, source hashes, provenance, atomic writes.

Nothing is imported here: a module is imported by its name (``nsos.point.<module>``), so that
importing one does not import its siblings (``nsos.point`` is one layer of pyproject.toml's
import-linter contract)."""
