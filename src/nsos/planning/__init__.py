"""Curves and the job layout, what a job costs, nsos bench.

Nothing is imported here: a module is imported by its name (``nsos.planning.<module>``), so that
importing one does not import its siblings (``nsos.planning`` is one layer of pyproject.toml's
import-linter contract)."""
