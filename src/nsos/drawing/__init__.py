"""The figure registry, the plot style, one plot module per figure.

Nothing is imported here: a module is imported by its name (``nsos.drawing.<module>``), so that
importing one does not import its siblings (``nsos.drawing`` is one layer of pyproject.toml's
import-linter contract)."""
