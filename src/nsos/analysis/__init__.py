"""Tables from simulations, estimators and fits, correlations and the synchronized-flow criterion, z-scores, power laws.

Nothing is imported here: a module is imported by its name (``nsos.analysis.<module>``), so that
importing one does not import its siblings (``nsos.analysis`` is one layer of pyproject.toml's
import-linter contract)."""
