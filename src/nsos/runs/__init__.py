"""The API and what a run measures: simulate and friends, the open road, loop detectors, observables, the space-time diagram, a jam's outflow.

Nothing is imported here: a module is imported by its name (``nsos.runs.<module>``), so that
importing one does not import its siblings (``nsos.runs`` is one layer of pyproject.toml's
import-linter contract)."""
