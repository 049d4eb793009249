"""The follow-up study (``snakemake -j2 followup``, ``nsos followup``; docs/followup/): does overtaking
make synchronized flow (Su et al., arXiv:1608.07948)?  Loop detectors on the ring and the open road,
the criterion of the detector literature with its controls, the open road calibrated on the exact
TASEP currents and its (alpha, beta) phase diagram.

  study.py   the simulations, one part at a time, as tidy tables (config ``followup``)
  report.py  the verdicts (the main report's four kinds) and followup.md / followup.json
  plots.py   the figures
  pipeline/render.py  report, JSON and figures from the tables
"""
