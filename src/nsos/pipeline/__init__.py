"""The workflow's logic (the paper's DAG, the variants, the studies), cost prediction, rendering figures and the report.

Nothing is imported here: a module is imported by its name (``nsos.pipeline.<module>``), so that
importing one does not import its siblings (``nsos.pipeline`` is one layer of pyproject.toml's
import-linter contract)."""
