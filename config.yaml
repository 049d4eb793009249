# nsos workflow configuration: the paper at its own fidelity (the default).
# Every key is described (with its default) in workflow/schemas/config.schema.yaml.
# Values marked "chosen" are not given by the paper; docs/figures.md lists them all.

# --- paper-wide settings (section 3) ---
L: 1000            # ring length
vmax: 5            # maximum velocity
steps: 20000       # time steps per run
discard: 10000     # the last steps - discard = 10000 steps are sampled
seeds: 100         # random initial configurations per point

# --- execution (chosen) ---
seeds_per_job: 128  # seeds of one curve simulated by one job = SoA lanes, whole 512-bit vectors (docs/performance.md); results do not
plan_cores: 2      # cores the job layout is planned for (longer jobs are split; profiles/slurm: 64); results do not
min_job_s: 30      # no split leaves jobs shorter than this (predicted seconds) on average; results do not
threads: 1         # threads per simulation job (numba's thread count; -j2 then runs two jobs at once)

# --- the reading of rule 2(II) (docs/model.md) ---
rule: headway      # for `all`; `snakemake -j2 variants` runs the others
variants: {names: [gap, ns-failure, twolane, vdr], figures: [3, 5, 12, 14],
           twolane: {seeds: 6, figures: [3, 4, 5, 6, 7, 8], compare: 7},   # seeds chosen: the two-lane kernel is the slowest
           vdr: {p0: 0.75, figures: [3, 4, 5, 6, 7, 8, 11, 12, 13, 14]}}   # chosen: Figs. 9-10 are the relaxation at p = 0 and 0.05, whose claims are about the NS model; with p0 > 0 no run stops early

# --- the follow-up study (chosen; `snakemake -j2 followup`, docs/followup/; every key in the schema) ---
followup:
  vmax: 5
  seeds: 96          # per density of the ring's detector runs (docs/model.md: what 64 left undecided)
  interval: 60       # one-minute aggregates (1 step = 1 s)
  ring: {L: 1000, steps: 21000, discard: 1000, sites: [0, 250, 500, 750], p: [0.1, 0.25], q: [0.0, 0.25, 0.5, 1.0],
         grid: ["0.01:0.60:0.01"], series: {p: 0.25, q: [0.0, 0.5]}}
  controls: {free: 0.1, jam: 0.5}
  open: {L: 1000, steps: 25000, discard: 5000, seeds: 64, sites: [250, 500, 750], p: [0.25], q: [0.0, 0.25, 0.5, 1.0],
         points: [[0.1, 1.0], [0.3, 1.0], [1.0, 0.3], [1.0, 1.0]]}
  phase: {L: 400, steps: 8000, discard: 3000, seeds: 3, p: 0.25, q: [0.0, 0.25, 0.5, 1.0],
          alpha: ["0.05:1.0:0.05"], beta: ["0.05:1.0:0.05"]}
  calibration: {L: 400, L_extrapolate: [100, 200, 400], steps: 20000, discard: 5000, seeds: 8, p: 0.25,
                q: [0.0, 0.5], rules: [headway, ns-failure], points: [[0.1, 0.6], [0.3, 0.4], [0.6, 0.1], [0.45, 0.2], [0.8, 0.9]]}
  criterion: {cc_max: 0.3, stopped_max: 0.05, sigmas: 4, tau_max: 30}

# --- the slow-to-start study (chosen; `snakemake -j2 vdr`, docs/vdr/; every key in the schema) ---
vdr:
  L: [1000, 2000, 4000, 8000]   # rings of the windows (the first: the lifetimes' ring too)
  seeds: [64, 32, 16, 16]       # per ring of L (the flow's σ falls with the ring: fewer seeds on the larger)
  nsos_L: [1000, 4000]          # the rings NSOS runs on (its verdicts: on the last)
  vmax: 5
  p: 0.015625        # Barlovic et al.'s 1/64
  p0: [0.75, 0.5]    # Barlovic et al.'s 0.75, and one more
  q: [0.1, 0.25, 0.5, 1.0]
  readings: [headway, gap, ns-failure]
  grid: ["0.02:0.25:0.005"]   # an edge is known to one step; every window but q = 1's ends below 0.16
  steps: 20000
  discard: 10000
  sigmas: 3
  min_gap: 0.05
  bootstrap: 200
  lifetime: {grid: ["0.06:0.20:0.01"], steps: 20000, seeds: 32, every: 10}
  outflow: {N: 400, seeds: 512, detector: 100, skip: 10}   # a jam's outflow by a detector (nsos outflow)

# --- emergent jams at the cruise-control limit (Nagel & Paczuski 1995; `snakemake -j2 jams`, docs/jams/) ---
jams:
  vmax: 5
  p: 0.5
  q: [0.25]                            # NSOS cases, each under every reading below (q = 0 always runs)
  readings: [headway, gap, ns-failure]
  outflow: {N: 1000, seeds: 16, detector: 100, skip: 10}
  ring: {L: [1000, 4000, 16000], grid: ["0.04:0.16:0.01", "0.062:0.078:0.004"], steps: 40000, discard: 20000, seeds: 8}
  lifetimes: {perturbations: 16000, vehicle: 30, distance: 400, tmax: 2000, tmin: 200, tmins: [10, 20, 50, 100, 200, 400],
              controls: {L: 12000, rho: [0.05, 0.1], perturbations: 1000}}
  noise: {L: 4000, rho: 0.08, steps: 282144, discard: 20000, interval: 16, sites: [0, 1000, 2000, 3000], seeds: 8,
          band: [0.0001, 0.01]}                # band: cycles per step
  spacetime: {seed: 0, steps: 400, cells: 400}

# --- the theory beside the simulations (chosen; `snakemake -j2 theory` after `all`, docs/theory/) ---
theory: {n: [1, 2, 3], n_overtaking: [1], tol: 1.0e-10, max_iter: 3000, L_extrapolate: 200}  # L_extrapolate: the second ring (1/L to the infinite one)

# --- density grids (chosen): numbers and "start:stop:step" segments (stop included) ---
grids:
  fd: ["0.01:0.30:0.01", "0.32:0.96:0.04", 0.98]     # fundamental diagrams, S(rho), m(rho)
  near: ["0.05:0.25:0.005"]                        # Fig. 8, around rho_c
  relax: ["0.13:0.21:0.005"]                       # Fig. 9, around rho_c = 1/6
  relax10: ["0.08:0.30:0.01"]                      # Fig. 10
  corr: ["0.14:0.20:0.005", 0.1666]                # Figs. 11-14 (0.1666 is the paper's rho_c)
  det: [0.15, 0.16666666666666666, 0.18]           # Fig. 11(a): rho_c = 1/6 exactly at L = 1002

# --- the figures ---
figures:
  fig02: {L: 30, rho: 0.5, p: 0.3, q: 0.25, vmax: 5, steps: 30, seed: 1, discard: 200}  # discard, seed chosen
  fig03: {p: [0.0, 0.25], q: [0.0, 0.25, 0.5, 0.75, 1.0], grid: fd}                     # q values chosen
  fig04: {vmax: [1, 2, 3, 4, 5], pq: [[0.0, 0.0], [0.25, 0.0], [0.0, 0.25], [0.25, 0.25]], grid: fd}
  fig05: {p: 0.5, q: [0.25, 0.5, 0.75], grid: fd}                                       # q values chosen
  fig06: {q: 0.5, p: [0.0, 0.1, 0.25, 0.5, 0.75], grid: fd}                             # p values chosen
  fig07: {p: 0.25, q: [0.0, 0.25, 0.5, 0.75, 1.0], grid: fd}                            # q values chosen
  fig08: {p: 0.25, q: 0.25, grid: near}
  fig09: {p: 0.0, q: [0.0], L: [1002, 1998, 4998, 9996, 19998], relax_factor: 10, T: 5000,  # L list chosen
          scaled_grid: {c: 0.05, k: 14},                                # rho_c ± j·round(0.05·sqrt(L))/L, chosen
          seeds: 1000,                                                  # chosen: z decided (deterministic runs stop early)
          paper_grid: {L: [1000, 2000, 5000, 10000, 20000], grid: relax, seeds: 100}}  # the old protocol
  fig10: {p: 0.05, q: [0.0, 0.1], L: [1000], relax_factor: 10, T: 5000, grid: relax10, seeds: 2000}  # seeds chosen: claim 10 at 3σ
  fig11: {det_L: 1002, det_grid: det, p: 0.008, q: [0.0, 0.1], grid: corr, rho: 0.1666}  # det_L chosen
  fig12: {p: 0.008, q: [0.0, 0.1, 0.3, 0.5], grid: corr, rho: 0.1666}
  fig13: {p: 0.008, q: [0.0], grid: corr}
  fig14: {p: 0.008, q: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0], grid: corr}  # q grid chosen

# --- analysis (chosen) ---
correlation:
  rmax: 150        # g(r) for r = 0..rmax
  g_every: 10      # accumulate g(r) every 10th sampled step (1000 configurations per run)
  noise_sigmas: 3  # fit the amplitude only where it stands this many standard errors above zero
  min_points: 3    # fewest windows an exponential fit needs
bootstrap: 200     # bootstrap resamples over seeds for the uncertainties of tau, xi and fits
onset_sigmas: 3    # S "exceeds its noise" when it is this many standard errors above 0
onset_fraction: 0.1  # the onset of S: where S first reaches this fraction of its maximum
