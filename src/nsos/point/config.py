"""The workflow's configuration read as the workflow reads it: the files merged in order, as
Snakemake merges ``--configfile`` into the Snakefile's ``configfile:``, then validated against the
schema ``config.schema.yaml`` (beside this file) with every missing key set to its default.

The Snakefile calls :func:`validate` on its config and ``nsos estimate`` / ``nsos calibrate`` call
:func:`load`, so both see the same effective config.  Cross-key checks that need the figure
registry are ``nsos.pipeline.workflow.check_config``'s.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from .extensions import EXTENSIONS
from .fields import INT_RANGES
from .readings import DEFAULT, READINGS
from .variants import VARIANTS

SCHEMA_FILE = Path(__file__).with_name("config.schema.yaml")
#: the Snakefile's own ``configfile:``, which a workflow ``--configfile`` merges into
BASE_CONFIG = "config.yaml"


class ConfigError(ValueError):
    """A config that the schema or a cross-key check rules out; the message names the key."""


def schema() -> dict:
    """The schema, with the types and ranges of the point's integer fields (nsos.point.fields.INT_RANGES)
    for the keys of the same names, the readings of rule 2(II) (nsos.point.readings) as the enums of ``rule``,
    the follow-up study's readings, the variants (nsos.point.variants) as the enum of ``variants.names``,
    and the extension parameters a variant takes from its section (nsos.point.extensions): they are
    listed in one place only."""
    s = yaml.safe_load(SCHEMA_FILE.read_text())
    for name, (lo, hi) in INT_RANGES.items():  # a point's integer fields: their type and range are nsos.point.fields'
        key = s["properties"][name]
        key.update(type="integer", minimum=max(key.get("minimum", lo), lo))
        if hi is not None:
            key["maximum"] = hi
    s["properties"]["rule"]["enum"] = list(READINGS)
    v = s["properties"]["variants"]["properties"]
    v["names"]["items"]["enum"] = [r for r in VARIANTS if r != DEFAULT]
    # a variant's configured extension parameters (nsos.point.variants.Variant.configured) are keys of its
    # section, with the schema of their declaration (nsos.point.extensions) and the variant's default
    for var in VARIANTS.values():
        if var.configured and var.name not in v:
            v[var.name] = _variant_section(var)
        for name, default in var.configured.items():
            v[var.name]["properties"][name] = {**EXTENSIONS[name].schema(), "default": default}
    f = s["properties"]["followup"]["properties"]
    f["rule"]["enum"] = list(READINGS)
    f["calibration"]["properties"]["rules"]["items"]["enum"] = list(READINGS)
    return s


def _variant_section(var) -> dict:
    """The config section of a variant that sets extension parameters: its seeds and figures (as
    the two-lane road's), and (added by :func:`schema`) its parameters."""
    return {"type": "object", "description": f"the variant {var.name}: {var.doc}", "default": {},
            "additionalProperties": False, "properties": {
                "seeds": {"type": "integer", "minimum": 2, "description": "seeds per density of its own curves "
                          "(default: the figure's)"},
                "figures": {"type": "array", "items": {"type": "integer", "minimum": 3, "maximum": 14}, "minItems": 1,
                            "uniqueItems": True, "description": "the figures whose curves it simulates and whose claims it "
                            "evaluates (default: every figure)"}}}


def _validator():
    from jsonschema import Draft202012Validator, validators

    def set_defaults(validator, properties, instance, sch):
        # what snakemake.utils.validate(set_default=True) does: a missing key takes its default,
        # then validation descends into it (so nested defaults are filled too)
        if isinstance(instance, dict):
            for key, sub in properties.items():
                if "default" in sub and key not in instance:
                    instance[key] = sub["default"]
        yield from Draft202012Validator.VALIDATORS["properties"](validator, properties, instance, sch)

    return validators.extend(Draft202012Validator, {"properties": set_defaults})(schema())


def validate(config: dict) -> dict:
    """Validate ``config`` in place, setting every missing key to its schema default; ConfigError
    names the first offending key.  Returns ``config``."""
    errors = sorted(_validator().iter_errors(config), key=lambda e: list(e.absolute_path))
    if errors:
        e = errors[0]
        key = ".".join(str(k) for k in e.absolute_path) or "(top level)"
        raise ConfigError(f"config key '{key}' is invalid: {e.message}")
    return config


def config_files(configfile: str, base: str | None = None) -> list[str]:
    """The files the workflow reads with ``--configfile configfile``, in merge order: the
    Snakefile's own config.yaml (``base``; None: BASE_CONFIG where it exists, "": none), then it."""
    if base is None:
        base = BASE_CONFIG if Path(BASE_CONFIG).is_file() else ""
    if base and Path(base).resolve() != Path(configfile).resolve():
        return [base, configfile]
    return [configfile]


def merged(files: list[str]) -> dict:
    """``files`` merged in order as snakemake merges ``--configfile`` into its config, dict into
    dict, so a key a later file leaves out keeps the earlier file's value."""
    cfg: dict = {}
    for name in files:
        try:
            with open(name) as fh:
                new = yaml.safe_load(fh) or {}
        except OSError as e:
            raise ConfigError(f"configfile={name!r} is invalid: {e.strerror}") from None
        except yaml.YAMLError as e:
            raise ConfigError(f"configfile={name!r} is invalid: not YAML ({e})") from None
        if not isinstance(new, dict):
            raise ConfigError(f"configfile={name!r} is invalid: a mapping of keys is needed, got {type(new).__name__}")
        _merge(cfg, new)
    return cfg


def _merge(into: dict, new: dict) -> None:
    """snakemake's update_config: nested dicts merge key by key, anything else is replaced."""
    for k, v in new.items():
        if isinstance(v, dict) and isinstance(into.get(k), dict):
            _merge(into[k], v)
        else:
            into[k] = v


def canonical(value):
    """``value`` with every mapping's keys sorted, recursively: Snakemake compares a job's params
    with the last run's including the order of a dict's keys, so a config section passed as a
    param must not depend on the order in which its file lists the keys."""
    if isinstance(value, dict):
        return {k: canonical(value[k]) for k in sorted(value)}
    if isinstance(value, (list, tuple)):
        return type(value)(canonical(v) for v in value)
    return value


def load(configfile: str, base: str | None = None, overrides: dict | None = None) -> dict:
    """The effective config of ``snakemake --configfile configfile [--config overrides]``."""
    cfg = merged(config_files(configfile, base))
    _merge(cfg, overrides or {})
    return validate(cfg)
