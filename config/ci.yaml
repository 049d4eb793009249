# Reduced configuration for CI: every figure, but small rings, short runs, few seeds, coarse grids.
# Runs end to end in a few minutes on 2 cores:  snakemake -j2 --configfile config/ci.yaml all
L: 200
vmax: 5
steps: 1200
discard: 600
seeds: 8
seeds_per_job: 4
threads: 1
rule: headway
variants: {names: [gap, ns-failure, twolane, vdr], figures: [3, 5, 12, 14], twolane: {seeds: 4, figures: [3, 4, 5, 6, 7, 8], compare: 7},
           vdr: {figures: [3, 5, 12, 14]}}   # its own curves are the slow part of the reduced `variants`
grids:
  fd: ["0.02:0.30:0.04", "0.40:0.90:0.25"]
  near: ["0.10:0.22:0.02"]
  relax: ["0.13:0.21:0.02"]
  relax10: ["0.10:0.30:0.05"]
  corr: ["0.14:0.20:0.02", 0.1666]
  det: [0.15, 0.16666666666666666, 0.18]
figures:
  fig02: {L: 30, rho: 0.5, p: 0.3, q: 0.25, vmax: 5, steps: 30, seed: 1, discard: 200}
  fig03: {p: [0.0, 0.25], q: [0.0, 0.5, 1.0], grid: fd}
  fig04: {vmax: [1, 3, 5], pq: [[0.0, 0.0], [0.25, 0.0], [0.0, 0.25], [0.25, 0.25]], grid: fd}
  fig05: {p: 0.5, q: [0.25, 0.75], grid: fd}
  fig06: {q: 0.5, p: [0.0, 0.25, 0.5], grid: fd}
  fig07: {p: 0.25, q: [0.0, 0.5, 1.0], grid: fd}
  fig08: {p: 0.25, q: 0.25, grid: near}
  fig09: {p: 0.0, q: [0.0], L: [60, 120, 240], relax_factor: 10, T: 300, scaled_grid: {c: 0.09, k: 6},
          seeds: 8,  # explicit: --configfile merges into config.yaml, whose fig09 runs 1000
          paper_grid: {L: [50, 100, 200], grid: relax, seeds: 4}}
  fig10: {p: 0.05, q: [0.0, 0.1], L: [120], relax_factor: 10, T: 300, grid: relax10, seeds: 12}
  fig11: {det_L: 198, det_grid: det, p: 0.008, q: [0.0, 0.1], grid: corr, rho: 0.1666}
  fig12: {p: 0.008, q: [0.0, 0.1, 0.5], grid: corr, rho: 0.1666}
  fig13: {p: 0.008, q: [0.0], grid: corr}
  fig14: {p: 0.008, q: [0.0, 0.5, 1.0], grid: corr}
correlation:
  rmax: 60
  g_every: 5
  noise_sigmas: 3
  min_points: 3
bootstrap: 50
onset_sigmas: 3
onset_fraction: 0.1
followup:   # snakemake -j2 --configfile config/ci.yaml followup: the study's every part, small
  seeds: 3
  ring: {L: 300, steps: 6060, discard: 60, sites: [0, 150], p: [0.25], q: [0.0, 0.5], grid: ["0.04:0.40:0.04"],
         series: {p: 0.25, q: [0.0, 0.5]}}
  open: {L: 300, steps: 6000, discard: 1000, seeds: 3, sites: [100, 200], p: [0.25], q: [0.0, 0.5], points: [[0.3, 1.0], [1.0, 1.0]]}
  phase: {L: 100, steps: 1500, discard: 500, seeds: 2, p: 0.25, q: [0.0, 0.5], alpha: ["0.2:1.0:0.2"], beta: ["0.2:1.0:0.2"]}
  calibration: {L: 100, L_extrapolate: [50, 100], steps: 4000, discard: 1000, seeds: 4, p: 0.25, q: [0.0, 0.5],
                rules: [ns-failure], points: [[0.1, 0.6], [0.6, 0.1], [0.8, 0.9]]}
  criterion: {tau_max: 10}
theory: {max_iter: 500, L_extrapolate: 100}   # snakemake -j2 --configfile config/ci.yaml theory (after all)
vdr:   # snakemake -j2 --configfile config/ci.yaml vdr: every part, small
  L: [200, 400]
  seeds: [4, 4]
  nsos_L: [200]
  p0: [0.75]
  q: [0.5]
  readings: [headway, ns-failure]
  grid: ["0.04:0.24:0.04"]
  steps: 2000
  discard: 1000
  bootstrap: 20
  lifetime: {grid: ["0.1:0.14:0.04"], steps: 1000, seeds: 3, every: 10}
  outflow: {N: 40, seeds: 4, detector: 20, skip: 5}
jams:   # snakemake -j2 --configfile config/ci.yaml jams: every part, small
  q: [0.25]
  readings: [headway, ns-failure]
  outflow: {N: 200, seeds: 4}
  ring: {L: [400, 800], grid: ["0.04:0.14:0.02"], steps: 4000, discard: 2000, seeds: 4}
  lifetimes: {perturbations: 300, distance: 100, tmax: 500, tmin: 20, tmins: [10, 20, 50], controls: {L: 3000, perturbations: 50}}
  noise: {L: 1000, rho: 0.08, steps: 34768, discard: 2000, sites: [0, 500], seeds: 3, band: [0.001, 0.02]}
  spacetime: {steps: 100, cells: 150}
