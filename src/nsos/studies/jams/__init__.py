"""Emergent jams at the cruise-control limit (Nagel & Paczuski, Phys. Rev. E 51, 2909 (1995)) and
under overtaking: ``snakemake -j2 jams``, docs/jams.md.  The perturbation experiment is in
``emergent``, the parts in ``study``, the verdicts in ``report``, the figures in ``plots``; the
study itself is ``declaration.STUDY``."""
