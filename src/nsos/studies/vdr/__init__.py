"""The slow-to-start study (``snakemake -j2 vdr``; docs/vdr/): the metastable high-flow branch and
the hysteresis of velocity-dependent randomization (Barlovic et al. 1998), and what NSOS's overtaking
does to them.

  study.py   the simulations, one part at a time, as tidy tables (config ``vdr``)
  report.py  the windows of metastability, the lifetimes, the verdicts; vdr.md / vdr.json
  plots.py   the figures
"""
