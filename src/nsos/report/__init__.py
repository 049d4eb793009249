"""The reproduction report: each claim of the paper, the reproduced value with its uncertainty,
and a verdict computed from the tables by the stated criterion (never written by hand).

  verdicts.py     the four kinds of verdict and how a claim's parts decide them
  context.py      what a check reads (:class:`Context`) and returns; a claim and its evaluation as data
  checks.py       the twelve checks, on the shared measures of ``nsos.analysis.fits``
  claims.py       the claims: text, figure, the paper's value, criterion, check
  sensitivity.py  the sensitivity tables the reasons point at
  pipeline/render.py       reproduction.md, claims.json, the README's table and variants.md (from claims.json)

Every claim not reproduced carries a computed reason: the estimator (with its sensitivity table),
the reading of the rules, statistics, or a contradiction with the paper.
"""

from __future__ import annotations

from pathlib import Path

from ..point.io import atomic_path
from .claims import CLAIMS, claims_within
from .context import REPORT_KEYS, Claim, Context, Outcome, Row, report_config
from .render import (claims_document, claims_json, load_claims, markdown, summary_line, update_readme,
                     variants_markdown, verdict_table)
from .sensitivity import sensitivity
from .verdicts import KINDS, NOT, OK, PARTLY, UNRESOLVED, decide, directional, kind_of, verdict

__all__ = ["CLAIMS", "claims_within", "KINDS", "NOT", "OK", "PARTLY", "REPORT_KEYS", "UNRESOLVED", "Claim", "Context", "Outcome",
           "Row", "build", "claims_document", "claims_json", "decide", "directional", "document", "evaluate",
           "kind_of", "load_claims", "markdown", "report_config", "sensitivity", "summary_line",
           "update_readme", "variants_markdown", "verdict", "verdict_table", "write"]


def evaluate(claim: Claim, ctx: Context) -> Row:
    words = ctx.words()
    text, paper_value = claim.text.format(**words), claim.paper.format(**words)
    try:
        out = claim.check(ctx)
    except Exception as e:  # a claim that cannot be evaluated is reported, not hidden
        return Row(claim.number, text, claim.figure, paper_value, "n/a", NOT,
                   f"could not be evaluated: {type(e).__name__}: {e}")
    note = out.note if out.note is not None else claim.criterion.format(**words, **out.detail)
    v = verdict(out.parts, out.seeds)
    reason = out.reason.format(**words) if v != OK else ""
    if v != OK and not reason:
        reason = "not stated by the check"
    return Row(claim.number, text, claim.figure, paper_value, out.value, v, note, reason, out.data)


def build(tables_dir, analysis_dir, config: dict, claims=CLAIMS) -> list[Row]:
    ctx = Context(Path(tables_dir), Path(analysis_dir), config)
    return [evaluate(c, ctx) for c in claims]


def document(tables_dir, analysis_dir, config: dict, record: dict | None = None,
             only: list[int] | None = None) -> tuple[list[Row], str]:
    """The evaluated claims and the whole report (claims, summary, sensitivity tables); ``only``: the
    numbers of the claims to evaluate (a variant that simulates a subset of the figures), which
    leaves out the sensitivity tables (they read the figures of claims 9-12)."""
    if only is None:
        rows = build(tables_dir, analysis_dir, config)
        return rows, markdown(rows, config, record, sensitivity(tables_dir, analysis_dir, config))
    rows = build(tables_dir, analysis_dir, config, [c for c in CLAIMS if c.number in only])
    skipped = [c.number for c in CLAIMS if c.number not in only]
    extra = [f"Claims {', '.join(map(str, skipped))} are not computed for this variant: it does not simulate "
             "their figures (config `variants.twolane.figures`)."] if skipped else []
    return rows, markdown(rows, config, record, extra)


def write(tables_dir, analysis_dir, config: dict, record: dict | None, report_path, claims_path,
          reading: str, only: list[int] | None = None) -> list[Row]:
    """Evaluate the claims (``only``: these numbers) on one variant's tables and write its report
    and claims.json, each atomically."""
    rows, text = document(tables_dir, analysis_dir, config, record, only)
    with atomic_path(report_path) as tmp:
        tmp.write_text(text)
    with atomic_path(claims_path) as tmp:
        tmp.write_text(claims_json(rows, reading, record))
    return rows
