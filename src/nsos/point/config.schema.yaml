$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  Configuration of the nsos workflow (config.yaml = the paper's fidelity, config/ci.yaml = reduced).
  Values the paper does not state are marked "chosen" in config.yaml and listed in docs/figures.md.
type: object
additionalProperties: false
definitions:
  prob: {type: number, minimum: 0, maximum: 1}
  probs: {type: array, items: {$ref: "#/definitions/prob"}, minItems: 1}
  gridname: {type: string, pattern: "^[A-Za-z0-9]+$"}
  seeds: {type: integer, minimum: 2, description: "seeds of this figure's curves (overrides the global 'seeds'; a curve shared with another figure runs the larger count)"}
  grid:
    type: array
    minItems: 1
    items:
      oneOf:
        - {type: number, exclusiveMinimum: 0, maximum: 1}
        - {type: string, pattern: "^[0-9.]+:[0-9.]+:[0-9.]+$"}
properties:
  # L, vmax, steps, discard: type and range from nsos.point.fields.INT_RANGES (nsos.point.config.schema); a minimum here is the workflow's own, stricter one
  L: {minimum: 10, default: 1000, description: "ring length (cells) of the stationary runs (at most nsos.point.params.L_MAX)"}
  vmax: {default: 5, description: "maximum velocity (at most nsos.point.params.VMAX_MAX)"}
  steps: {minimum: 2, default: 20000, description: "time steps per stationary run"}
  discard: {default: 10000, description: "unsampled first steps (< steps)"}
  seeds: {type: integer, minimum: 2, default: 100, description: "random initial configurations per point"}
  seeds_per_job: {type: integer, minimum: 1, default: 128, description: "seeds of one curve run by one simulation job, advanced together as SoA lanes (the kernel speed depends on it, docs/performance.md); the results do not depend on it"}
  rule: {type: string, default: headway, description: "reading of rule 2(II)'s failure branch for `all` (docs/model.md); one of nsos.point.readings.READINGS, which nsos.point.config adds to this schema as the enum"}
  variants:
    type: object
    description: "the `variants` target: the claims under the other readings of rule 2(II) and on the two-lane road"
    default: {names: [gap, ns-failure, twolane], figures: [3, 5, 12, 14], twolane: {seeds: 6, figures: [3, 4, 5, 6, 7, 8], compare: 7}}
    additionalProperties: false
    required: [names, figures]
    properties:
      names: {type: array, items: {type: string}, minItems: 1, uniqueItems: true, default: [gap, ns-failure, twolane], description: "the variants simulated beside the main run (nsos.point.variants.VARIANTS, which nsos.point.config adds to this schema as the enum): readings of rule 2(II) other than the default, and twolane, the two-lane road"}
      figures: {type: array, items: {type: integer, minimum: 3, maximum: 14}, minItems: 1, uniqueItems: true, default: [3, 5, 12, 14], description: "figures drawn per variant (paper_figures/variants/<variant>/), where the variant simulates them"}
      twolane:
        type: object
        description: "the two-lane road's share of the variants (docs/model.md, \"The two-lane road\")"
        default: {seeds: 6, figures: [3, 4, 5, 6, 7, 8], compare: 7}
        additionalProperties: false
        properties:
          compare: {type: integer, minimum: 3, maximum: 8, default: 7, description: "the figure whose stationary tables (NSOS and the two-lane road) give the comparison figure and the regimes table of variants.md; one of its figures"}
          seeds: {type: integer, minimum: 2, default: 6, description: "seeds per density of its q > 0 curves (its kernel is the slowest; a q = 0 curve is the NS model and keeps the main run's seeds)"}
          figures: {type: array, items: {type: integer, minimum: 3, maximum: 8}, minItems: 1, uniqueItems: true, default: [3, 4, 5, 6, 7, 8], description: "the figures whose curves it simulates (their claims are computed for it; g(r) and the relaxation runs of Figs. 9-14 are not)"}
  followup:
    type: object
    description: "the `followup` target (not part of `all`): synchronized flow tested with loop detectors on the ring and the open road, the open road calibrated on the exact TASEP currents, and its (alpha, beta) phase diagram (docs/model.md, section Synchronized flow; docs/followup/)"
    default: {}
    additionalProperties: false
    properties:
      vmax: {type: integer, minimum: 1, default: 5, description: "maximum velocity of the ring, open-road and phase-diagram runs"}
      rule: {type: string, default: headway, description: "the reading of rule 2(II) of the NSOS runs (nsos.point.readings.READINGS)"}
      seeds: {type: integer, minimum: 2, default: 96, description: "seeds per density of the ring's detector runs (one structure-of-arrays group per density; docs/model.md says why 96)"}
      interval: {type: integer, minimum: 1, default: 60, description: "detector aggregation interval in steps (60: one minute at 1 step = 1 s)"}
      ring:
        type: object
        description: "detectors on the ring: a density sweep per (p, q)"
        default: {}
        additionalProperties: false
        properties:
          L: {type: integer, minimum: 10, default: 1000, description: "ring length"}
          steps: {type: integer, minimum: 2, default: 21000, description: "steps per run"}
          discard: {type: integer, minimum: 0, default: 1000, description: "unsampled first steps"}
          sites: {type: array, items: {type: integer, minimum: 0}, minItems: 1, uniqueItems: true, default: [0, 250, 500, 750], description: "detector cells (each detector's series is correlated on its own, then averaged)"}
          p: {type: array, items: {$ref: "#/definitions/prob"}, minItems: 1, default: [0.1, 0.25], description: "braking probabilities swept"}
          q: {type: array, items: {$ref: "#/definitions/prob"}, minItems: 1, default: [0.0, 0.25, 0.5, 1.0], description: "overtaking probabilities swept (q = 0: the NS model, the control)"}
          grid: {$ref: "#/definitions/grid", default: ["0.01:0.60:0.01"], description: "densities of the sweep"}
          series:
            type: object
            description: "the curves whose one-minute series (seed 0, first detector) and autocorrelations are kept for the figures"
            default: {p: 0.25, q: [0.0, 0.5]}
            additionalProperties: false
            properties:
              p: {$ref: "#/definitions/prob", default: 0.25, description: "their braking probability"}
              q: {type: array, items: {$ref: "#/definitions/prob"}, default: [0.0, 0.5], description: "their q values"}
      controls:
        type: object
        description: "the known answers of the criterion: p = q = 0 rings in deterministic free flow and in a deterministic jam"
        default: {free: 0.1, jam: 0.5}
        additionalProperties: false
        properties:
          free: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.1, description: "free-flow density (below 1/(vmax+1): every vehicle at vmax, cc = +1)"}
          jam: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.5, description: "jammed density (above 1/(vmax+1): J = 1 - rho locally, cc near -1)"}
      open:
        type: object
        description: "detectors on the open road at chosen (alpha, beta)"
        default: {}
        additionalProperties: false
        properties:
          L: {type: integer, minimum: 10, default: 1000, description: "road length"}
          steps: {type: integer, minimum: 2, default: 25000, description: "steps per run (from the empty road)"}
          discard: {type: integer, minimum: 0, default: 5000, description: "unsampled first steps"}
          seeds: {type: integer, minimum: 2, default: 64, description: "seeds per point (the open road runs one replica at a time)"}
          sites: {type: array, items: {type: integer, minimum: 1}, minItems: 1, uniqueItems: true, default: [250, 500, 750], description: "detector cells (1 .. L-1)"}
          p: {type: array, items: {$ref: "#/definitions/prob"}, minItems: 1, default: [0.25], description: "braking probabilities"}
          q: {type: array, items: {$ref: "#/definitions/prob"}, minItems: 1, default: [0.0, 0.25, 0.5, 1.0], description: "overtaking probabilities (q = 0: NS)"}
          points: {type: array, items: {type: array, items: {$ref: "#/definitions/prob"}, minItems: 2, maxItems: 2}, minItems: 1, default: [[0.1, 1.0], [0.3, 1.0], [1.0, 0.3], [1.0, 1.0]], description: "(alpha, beta) points"}
      phase:
        type: object
        description: "the open road's (alpha, beta) phase diagram"
        default: {}
        additionalProperties: false
        properties:
          L: {type: integer, minimum: 10, default: 400, description: "road length"}
          steps: {type: integer, minimum: 2, default: 8000, description: "steps per run"}
          discard: {type: integer, minimum: 0, default: 3000, description: "unsampled first steps"}
          seeds: {type: integer, minimum: 2, default: 3, description: "seeds per grid point"}
          p: {$ref: "#/definitions/prob", default: 0.25, description: "braking probability"}
          q: {type: array, items: {$ref: "#/definitions/prob"}, minItems: 1, default: [0.0, 0.25, 0.5, 1.0], description: "overtaking probabilities"}
          alpha: {$ref: "#/definitions/grid", default: ["0.05:1.0:0.05"], description: "entry probabilities"}
          beta: {$ref: "#/definitions/grid", default: ["0.05:1.0:0.05"], description: "exit probabilities"}
      calibration:
        type: object
        description: "the open road at vmax = 1 against the exact parallel-update TASEP currents"
        default: {}
        additionalProperties: false
        properties:
          L: {type: integer, minimum: 10, default: 400, description: "road length of the low- and high-density points"}
          L_extrapolate: {type: array, items: {type: integer, minimum: 10}, minItems: 2, default: [100, 200, 400], description: "lengths of the maximal-current points, extrapolated as J_inf + c/L"}
          steps: {type: integer, minimum: 2, default: 20000, description: "steps per run"}
          discard: {type: integer, minimum: 0, default: 5000, description: "unsampled first steps"}
          seeds: {type: integer, minimum: 2, default: 8, description: "seeds per point"}
          p: {$ref: "#/definitions/prob", default: 0.25, description: "braking probability (hop probability 1 - p)"}
          q: {type: array, items: {$ref: "#/definitions/prob"}, minItems: 1, default: [0.0, 0.5], description: "overtaking probabilities"}
          rules: {type: array, items: {type: string}, minItems: 1, default: [headway, ns-failure], description: "readings of rule 2(II) calibrated"}
          points: {type: array, items: {type: array, items: {$ref: "#/definitions/prob"}, minItems: 2, maxItems: 2}, minItems: 1, default: [[0.1, 0.6], [0.3, 0.4], [0.6, 0.1], [0.45, 0.2], [0.8, 0.9]], description: "(alpha, beta): low density, low density, high density, high density, maximal current"}
      criterion:
        type: object
        description: "the synchronized-flow criterion (nsos.analysis.synchronized; docs/model.md)"
        default: {cc_max: 0.3, stopped_max: 0.05, sigmas: 4, tau_max: 30}
        additionalProperties: false
        properties:
          cc_max: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.3, description: "|cc_{J,rho}(0)| below this: flow and density decoupled"}
          stopped_max: {type: number, minimum: 0, maximum: 1, default: 0.05, description: "share of the steps with a standing vehicle on the detector above which the state is jammed (stop-and-go)"}
          sigmas: {type: number, exclusiveMinimum: 0, default: 4, description: "a point is decided when its bounds are cleared by this many standard errors over seeds"}
          tau_max: {type: integer, minimum: 1, default: 30, description: "largest lag of the autocorrelations (intervals)"}
  theory:
    type: object
    description: "the `theory` target (not part of `all`; it reads all's tables of Figs. 3 and 4): the n-cluster approximation of NS and NSOS at the densities of every curve of Figs. 3 and 4, against the simulated flow (docs/theory.md)"
    default: {}
    additionalProperties: false
    properties:
      n: {type: array, items: {type: integer, minimum: 1}, minItems: 1, uniqueItems: true, default: [1, 2, 3], description: "cluster sizes of the NS map (q = 0 curves; n = 1: the site-oriented mean field); a size the approximation does not take at a curve's vmax (nsos.studies.theory.cluster.MAX_STATES) is skipped there"}
      n_overtaking: {type: array, items: {type: integer, minimum: 1}, minItems: 1, uniqueItems: true, default: [1], description: "cluster sizes of the NSOS map (q > 0 curves, under the main run's reading; n = 2 costs 4 s per density at vmax = 5 where it converges, docs/theory.md)"}
      tol: {type: number, exclusiveMinimum: 0, default: 1.0e-10, description: "convergence: the estimated distance of the cluster probabilities from the fixed point (docs/theory.md)"}
      max_iter: {type: integer, minimum: 1, default: 3000, description: "maps at most per density; a density left unconverged (p = 0 near rho_c) is drawn hollow and left out of the comparison"}
      L_extrapolate: {type: integer, minimum: 10, default: 200, description: "a second ring, below the main run's L: each curve of Figs. 3 and 4 is simulated on it with the main run's seeds and steps, and the flow of the infinite ring is extrapolated in 1/L from the two (every density times it an integer; docs/theory.md, \"The infinite ring\")"}
  vdr:
    type: object
    description: "the `vdr` target (not part of `all`): slow-to-start (velocity-dependent randomization, Barlovic et al. 1998) — the hysteresis loop from the homogeneous and the jammed start, its window of metastability and the lifetime of the homogeneous state, under NS and under NSOS (docs/vdr.md)"
    default: {}
    additionalProperties: false
    properties:
      L: {type: array, items: {type: integer, minimum: 10}, minItems: 1, default: [1000, 2000, 4000, 8000], description: "ring lengths of the windows, increasing (the first: the lifetimes' ring too); the verdicts are decided on the largest, the others show what a finite ring does"}
      seeds: {type: array, items: {type: integer, minimum: 2}, minItems: 1, default: [64, 32, 16, 16], description: "seeds per point of the loops on each ring of L (a seed's two starts share its random numbers)"}
      nsos_L: {type: array, items: {type: integer}, minItems: 1, default: [1000, 4000], description: "the rings of L that NSOS runs on (NS and the control run on every ring); the overtaking verdicts are decided on the largest"}
      vmax: {type: integer, minimum: 1, default: 5, description: "maximum velocity"}
      p: {$ref: "#/definitions/prob", default: 0.015625, description: "braking probability of a moving vehicle (Barlovic et al.'s 1/64)"}
      p0: {$ref: "#/definitions/probs", default: [0.75, 0.5], description: "braking probabilities of a standing vehicle, each a hysteresis loop (the first: Barlovic et al.'s 0.75; the control p = 0 runs at it)"}
      q: {$ref: "#/definitions/probs", default: [0.1, 0.25, 0.5, 1.0], description: "the overtaking probabilities of the NSOS loops (q = 0, the NS model, always runs)"}
      readings: {type: array, items: {type: string}, minItems: 1, uniqueItems: true, default: [headway, gap, ns-failure], description: "the readings of rule 2(II) of the NSOS loops (nsos.point.readings.READINGS), simulated together on the same random numbers"}
      grid: {$ref: "#/definitions/grid", default: ["0.02:0.25:0.005"], description: "densities of the loops (equally spaced: the window's width is its points times the spacing, its edges are known to one spacing)"}
      steps: {type: integer, minimum: 2, default: 20000, description: "steps per run"}
      discard: {type: integer, minimum: 0, default: 10000, description: "unsampled first steps (< steps): both branches are averaged over the same later steps"}
      sigmas: {type: number, exclusiveMinimum: 0, default: 3, description: "a density is metastable where the homogeneous start's flow exceeds the jammed start's by more than this many standard errors"}
      min_gap: {type: number, minimum: 0, default: 0.05, description: "and by more than this fraction of the homogeneous start's flow (a second branch, not a slow relaxation of the headways; docs/vdr.md)"}
      bootstrap: {type: integer, minimum: 10, default: 200, description: "bootstrap resamples over seeds for the σ of the window's edges and width"}
      lifetime:
        type: object
        description: "the time to the first jam (the mean speed below vmax - 1) from the homogeneous start, per seed, at the first reading"
        default: {}
        additionalProperties: false
        properties:
          grid: {$ref: "#/definitions/grid", default: ["0.06:0.20:0.01"], description: "densities"}
          steps: {type: integer, minimum: 2, default: 20000, description: "steps per run (a seed that never breaks down counts as longer than this)"}
          seeds: {type: integer, minimum: 2, default: 32, description: "seeds per density"}
          every: {type: integer, minimum: 1, default: 10, description: "the mean speed is looked at every this many steps (the time's resolution)"}
      outflow:
        type: object
        description: "a jam's outflow by a detector (nsos.runs.outflow; docs/model.md, \"The outflow of a jam\"): per case of the study, a compact jam released into an empty road"
        default: {}
        additionalProperties: false
        properties:
          N: {type: integer, minimum: 2, default: 400, description: "vehicles in the jam"}
          seeds: {type: integer, minimum: 2, default: 512, description: "seeds per case (a case costs about a second per 64 seeds)"}
          detector: {type: integer, minimum: 1, default: 100, description: "cells between the jam's front vehicle and the detector"}
          skip: {type: integer, minimum: 0, default: 10, description: "vehicles left out at each end of the jam (the front's start into the empty road, the jam's end)"}
  jams:
    type: object
    description: "the `jams` target (not part of `all`): emergent jams at the cruise-control limit (Nagel & Paczuski 1995) — a jam's outflow against the closed ring's maximal flow, the lifetimes of the jams a perturbation of the outflow creates, the lamellar and the jammed regime, 1/f noise — and whether overtaking keeps them (docs/jams.md)"
    default: {}
    additionalProperties: false
    properties:
      vmax: {type: integer, minimum: 1, default: 5, description: "maximum velocity"}
      p: {$ref: "#/definitions/prob", default: 0.5, description: "braking probability of a vehicle below vmax (one at vmax cruises: cruise control)"}
      q: {$ref: "#/definitions/probs", default: [0.25], description: "the overtaking probabilities of the NSOS cases (q = 0, NS under cruise control, always runs)"}
      readings: {type: array, items: {type: string}, minItems: 1, uniqueItems: true, default: [headway, gap, ns-failure], description: "the readings of rule 2(II) of the NSOS cases (nsos.point.readings.READINGS)"}
      outflow:
        type: object
        description: "a compact jam released into an empty road, its outflow counted by a detector downstream (the method of nsos.runs.outflow), per case and for NS without cruise control"
        default: {}
        additionalProperties: false
        properties:
          N: {type: integer, minimum: 4, default: 1000, description: "vehicles in the jam"}
          seeds: {type: integer, minimum: 2, default: 16, description: "seeds per case"}
          detector: {type: integer, minimum: 1, default: 100, description: "cells between the jam's front vehicle and the detector"}
          skip: {type: integer, minimum: 0, default: 10, description: "vehicles left out at each end of the jam"}
      ring:
        type: object
        description: "the closed ring's flow from the random start over a density grid, per ring length and case (J1's maximal flow, J3's regimes)"
        default: {}
        additionalProperties: false
        properties:
          L: {type: array, items: {type: integer, minimum: 10}, minItems: 1, default: [1000, 4000, 16000], description: "ring lengths, increasing; J1 and J3 are decided on the largest, the others show how the boundary moves with L"}
          grid: {$ref: "#/definitions/grid", default: ["0.04:0.16:0.01", "0.062:0.078:0.004"], description: "densities (the second segment resolves the transition)"}
          steps: {type: integer, minimum: 2, default: 40000, description: "steps per run"}
          discard: {type: integer, minimum: 0, default: 20000, description: "unsampled first steps (< steps)"}
          seeds: {type: integer, minimum: 2, default: 8, description: "seeds per density"}
      lifetimes:
        type: object
        description: "the perturbation experiment (docs/jams.md): a vehicle of a jam's outflow stopped far downstream, the lifetime of the emergent jam it creates"
        default: {}
        additionalProperties: false
        properties:
          perturbations: {type: integer, minimum: 10, default: 16000, description: "perturbations (one run each, its own seed) per case"}
          vehicle: {type: integer, minimum: 1, default: 30, description: "the perturbed vehicle's place behind the jam's front vehicle"}
          distance: {type: integer, minimum: 1, default: 400, description: "cells beyond the jam's front at which it is stopped (once it cruises)"}
          tmax: {type: integer, minimum: 10, default: 2000, description: "steps an emergent jam is followed (longer lives are censored) and the upper end of the fit"}
          tmin: {type: integer, minimum: 1, default: 200, description: "the lower end of the fit of the exponent (docs/jams.md: 20 t_0, t_0 = vmax / (1 - p) the time a stopped vehicle alone needs to cruise again)"}
          tmins: {type: array, items: {type: integer, minimum: 1}, minItems: 1, default: [10, 20, 50, 100, 200, 400], description: "the lower ends the report scans (how the exponent moves with the choice)"}
          controls:
            type: object
            description: "homogeneous cruising rings perturbed the same way, below and above the critical density"
            default: {}
            additionalProperties: false
            properties:
              L: {type: integer, minimum: 10, default: 12000, description: "ring length"}
              rho: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1}, minItems: 1, default: [0.05, 0.1], description: "densities"}
              perturbations: {type: integer, minimum: 10, default: 1000, description: "perturbations per density"}
      noise:
        type: object
        description: "the power spectrum of the density at a detector on the closed ring (J4), per case"
        default: {}
        additionalProperties: false
        properties:
          L: {type: integer, minimum: 10, default: 4000, description: "ring length"}
          rho: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.08, description: "density (the closed ring's jammed side, next to the transition)"}
          steps: {type: integer, minimum: 2, default: 282144, description: "steps per run"}
          discard: {type: integer, minimum: 0, default: 20000, description: "unsampled first steps (< steps)"}
          interval: {type: integer, minimum: 1, default: 16, description: "steps per detector interval (the series' time unit)"}
          sites: {type: array, items: {type: integer, minimum: 0}, minItems: 1, default: [0, 1000, 2000, 3000], description: "detector cells"}
          seeds: {type: integer, minimum: 2, default: 8, description: "seeds"}
          band: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2, default: [0.0001, 0.01], description: "the fitted band of frequencies, cycles per step"}
      spacetime:
        type: object
        description: "the figure of one emergent jam (NS under cruise control)"
        default: {}
        additionalProperties: false
        properties:
          seed: {type: integer, minimum: 0, default: 0, description: "the first seed tried (the first whose jam lives half the steps shown is drawn)"}
          steps: {type: integer, minimum: 20, default: 400, description: "steps shown (10 before the perturbation)"}
          cells: {type: integer, minimum: 10, default: 400, description: "cells shown behind the perturbed vehicle"}
  plan_cores: {type: integer, minimum: 1, default: 2, description: "cores the job layout is planned for: a curve whose one job would run longer than the predicted total work / plan_cores is split into runs of densities (then seeds), so that the critical path shrinks with the cores (nsos estimate --cores K); the results do not depend on it"}
  min_job_s: {type: number, minimum: 0, default: 30, description: "no layout splits a curve into jobs shorter than this on average (seconds predicted by nsos.planning.costmodel): a shorter job spends about as long starting (interpreter, imports, numba cache; seconds more on a cluster) as it saves; the results do not depend on it"}
  threads: {type: integer, minimum: 1, default: 1, description: "threads of a simulation job: numba's thread count (snakemake threads:)"}
  grids:
    type: object
    description: "named density grids: lists of numbers and 'start:stop:step' segments (stop included)"
    default: {}
    additionalProperties: {$ref: "#/definitions/grid"}
  figures:
    type: object
    description: "parameters of each figure (see docs/figures.md)"
    default: {}
    additionalProperties: false
    required: [fig02, fig03, fig04, fig05, fig06, fig07, fig08, fig09, fig10, fig11, fig12, fig13, fig14]
    properties:
      fig02:
        type: object
        description: "space-time diagram: a small ring shown after discard steps"
        default: {L: 30, rho: 0.5, p: 0.3, q: 0.25, vmax: 5, steps: 30, seed: 1, discard: 200}
        additionalProperties: false
        required: [L, rho, p, q, vmax, steps, seed, discard]
        properties:
          L: {type: integer, minimum: 3, maximum: 200, default: 30, description: "ring length"}
          rho: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.5, description: "density"}
          p: {$ref: "#/definitions/prob", default: 0.3, description: "braking probability"}
          q: {$ref: "#/definitions/prob", default: 0.25, description: "overtaking probability"}
          vmax: {type: integer, minimum: 1, maximum: 9, default: 5, description: "maximum velocity (one digit)"}
          steps: {type: integer, minimum: 1, default: 30, description: "rows shown"}
          seed: {type: integer, minimum: 0, default: 1, description: "seed of the run"}
          discard: {type: integer, minimum: 0, default: 200, description: "steps run before the first row shown"}
      fig03:
        type: object
        description: "fundamental diagram f(rho) for several q, one panel per p"
        default: {p: [0.0, 0.25], q: [0.0, 0.25, 0.5, 0.75, 1.0], grid: fd}
        additionalProperties: false
        required: [p, q, grid]
        properties:
          seeds: {$ref: "#/definitions/seeds"}
          p: {$ref: "#/definitions/probs", default: [0.0, 0.25], description: "one panel per p"}
          q: {$ref: "#/definitions/probs", default: [0.0, 0.25, 0.5, 0.75, 1.0], description: "curves"}
          grid: {$ref: "#/definitions/gridname", default: fd, description: "density grid"}
      fig04:
        type: object
        description: "f(rho) for several vmax, one panel per (p, q)"
        default: {vmax: [1, 2, 3, 4, 5], pq: [[0.0, 0.0], [0.25, 0.0], [0.0, 0.25], [0.25, 0.25]], grid: fd}
        additionalProperties: false
        required: [vmax, pq, grid]
        properties:
          seeds: {$ref: "#/definitions/seeds"}
          vmax: {type: array, items: {type: integer, minimum: 1, maximum: 1000}, minItems: 1, default: [1, 2, 3, 4, 5], description: "curves"}
          pq: {type: array, items: {type: array, items: {$ref: "#/definitions/prob"}, minItems: 2, maxItems: 2}, minItems: 1, default: [[0.0, 0.0], [0.25, 0.0], [0.0, 0.25], [0.25, 0.25]], description: "(p, q) of each panel"}
          grid: {$ref: "#/definitions/gridname", default: fd, description: "density grid"}
      fig05:
        type: object
        description: "S(rho) at fixed p for several q"
        default: {p: 0.5, q: [0.25, 0.5, 0.75], grid: fd}
        additionalProperties: false
        required: [p, q, grid]
        properties:
          seeds: {$ref: "#/definitions/seeds"}
          p: {$ref: "#/definitions/prob", default: 0.5, description: "braking probability"}
          q: {$ref: "#/definitions/probs", default: [0.25, 0.5, 0.75], description: "curves"}
          grid: {$ref: "#/definitions/gridname", default: fd, description: "density grid"}
      fig06:
        type: object
        description: "S(rho) at fixed q for several p"
        default: {q: 0.5, p: [0.0, 0.1, 0.25, 0.5, 0.75], grid: fd}
        additionalProperties: false
        required: [p, q, grid]
        properties:
          seeds: {$ref: "#/definitions/seeds"}
          q: {$ref: "#/definitions/prob", default: 0.5, description: "overtaking probability"}
          p: {$ref: "#/definitions/probs", default: [0.0, 0.1, 0.25, 0.5, 0.75], description: "curves"}
          grid: {$ref: "#/definitions/gridname", default: fd, description: "density grid"}
      fig07:
        type: object
        description: "order parameter m(rho) at fixed p for several q"
        default: {p: 0.25, q: [0.0, 0.25, 0.5, 0.75, 1.0], grid: fd}
        additionalProperties: false
        required: [p, q, grid]
        properties:
          seeds: {$ref: "#/definitions/seeds"}
          p: {$ref: "#/definitions/prob", default: 0.25, description: "braking probability"}
          q: {$ref: "#/definitions/probs", default: [0.0, 0.25, 0.5, 0.75, 1.0], description: "curves"}
          grid: {$ref: "#/definitions/gridname", default: fd, description: "density grid"}
      fig08:
        type: object
        description: "m and S together near the critical density"
        default: {p: 0.25, q: 0.25, grid: near}
        additionalProperties: false
        required: [p, q, grid]
        properties:
          seeds: {$ref: "#/definitions/seeds"}
          p: {$ref: "#/definitions/prob", default: 0.25, description: "braking probability"}
          q: {$ref: "#/definitions/prob", default: 0.25, description: "overtaking probability"}
          grid: {$ref: "#/definitions/gridname", default: near, description: "density grid"}
      fig09:
        type: object
        description: "deterministic relaxation time tau(rho) at rho_c: rings L divisible by vmax+1 on grids scaled with L, and the paper's apparent protocol for comparison"
        default: {p: 0.0, q: [0.0], L: [1002, 1998, 4998, 9996, 19998], relax_factor: 10, T: 5000, scaled_grid: {c: 0.05, k: 14}, seeds: 1000, paper_grid: {L: [1000, 2000, 5000, 10000, 20000], grid: relax, seeds: 100}}
        additionalProperties: false
        required: [p, q, L, relax_factor, T, scaled_grid, paper_grid]
        properties:
          seeds: {$ref: "#/definitions/seeds"}
          p: {$ref: "#/definitions/prob", default: 0.0, description: "braking probability"}
          q: {$ref: "#/definitions/probs", default: [0.0], description: "overtaking probabilities (curves)"}
          L: {type: array, items: {type: integer, minimum: 12, maximum: 2000000}, minItems: 2, default: [1002, 1998, 4998, 9996, 19998], description: "ring lengths, multiples of vmax+1"}
          relax_factor: {type: integer, minimum: 1, default: 10, description: "transient length in units of L"}
          T: {type: integer, minimum: 1, default: 5000, description: "stationary steps for v_inf"}
          scaled_grid:
            type: object
            description: "densities N/L, N = L/(vmax+1) + j round(c sqrt(L)), j = -k..k: uniform steps of whole vehicles (nsos.point.grids.critical_grid)"
            default: {c: 0.05, k: 14}
            additionalProperties: false
            required: [c, k]
            properties:
              c: {type: number, exclusiveMinimum: 0, default: 0.05, description: "grid step times sqrt(L), rounded to whole vehicles"}
              k: {type: integer, minimum: 2, default: 14, description: "grid points on either side of rho_c"}
          paper_grid:
            type: object
            description: "the paper's apparent protocol: its ring lengths on one fixed grid (parabola vertex, FWHM)"
            default: {L: [1000, 2000, 5000, 10000, 20000], grid: relax, seeds: 100}
            additionalProperties: false
            required: [L, grid, seeds]
            properties:
              L: {type: array, items: {type: integer, minimum: 10, maximum: 2000000}, minItems: 2, default: [1000, 2000, 5000, 10000, 20000], description: "ring lengths"}
              grid: {$ref: "#/definitions/gridname", default: relax, description: "density grid"}
              seeds: {type: integer, minimum: 2, default: 100, description: "seeds per point"}
      fig10:
        type: object
        description: "relaxation time tau(rho): runs of relax_factor*L steps for v(t), then T steps for v_inf"
        default: {p: 0.05, q: [0.0, 0.1], L: [1000], relax_factor: 10, T: 5000, grid: relax10, seeds: 2000}
        additionalProperties: false
        required: [p, q, L, relax_factor, T, grid]
        properties:
          seeds: {$ref: "#/definitions/seeds"}
          p: {$ref: "#/definitions/prob", default: 0.05, description: "braking probability"}
          q: {$ref: "#/definitions/probs", default: [0.0, 0.1], description: "overtaking probabilities (curves)"}
          L: {type: array, items: {type: integer, minimum: 10, maximum: 2000000}, minItems: 1, default: [1000], description: "ring lengths"}
          relax_factor: {type: integer, minimum: 1, default: 10, description: "transient length in units of L"}
          T: {type: integer, minimum: 1, default: 5000, description: "stationary steps for v_inf"}
          grid: {$ref: "#/definitions/gridname", default: relax10, description: "density grid"}
      fig11:
        type: object
        description: "g(r): (a) p = q = 0 on a ring with rho_c*L integer, (b)/(c) p and the listed q"
        default: {det_L: 1002, det_grid: det, p: 0.008, q: [0.0, 0.1], grid: corr, rho: 0.1666}
        additionalProperties: false
        required: [det_L, det_grid, p, q, grid, rho]
        properties:
          seeds: {$ref: "#/definitions/seeds"}
          det_L: {type: integer, minimum: 10, default: 1002, description: "ring length of panel (a)"}
          det_grid: {$ref: "#/definitions/gridname", default: det, description: "densities of panel (a)"}
          p: {$ref: "#/definitions/prob", default: 0.008, description: "braking probability of (b), (c)"}
          q: {$ref: "#/definitions/probs", default: [0.0, 0.1], description: "q of panels (b), (c)"}
          grid: {$ref: "#/definitions/gridname", default: corr, description: "density grid"}
          rho: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.1666, description: "density shown in (b), (c)"}
      fig12:
        type: object
        description: "window maxima of g(r) vs r with exponential fits at one density"
        default: {p: 0.008, q: [0.0, 0.1, 0.3, 0.5], grid: corr, rho: 0.1666}
        additionalProperties: false
        required: [p, q, grid, rho]
        properties:
          seeds: {$ref: "#/definitions/seeds"}
          p: {$ref: "#/definitions/prob", default: 0.008, description: "braking probability"}
          q: {$ref: "#/definitions/probs", default: [0.0, 0.1, 0.3, 0.5], description: "curves"}
          grid: {$ref: "#/definitions/gridname", default: corr, description: "density grid (must contain rho)"}
          rho: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.1666, description: "density"}
      fig13: &corrq
        type: object
        description: "correlation length xi(rho) (fig13) / its maximum over rho vs q (fig14)"
        default: {p: 0.008, q: [0.0], grid: corr}
        additionalProperties: false
        required: [p, q, grid]
        properties:
          seeds: {$ref: "#/definitions/seeds"}
          p: {$ref: "#/definitions/prob", default: 0.008, description: "braking probability"}
          q: {$ref: "#/definitions/probs", default: [0.0], description: "overtaking probabilities"}
          grid: {$ref: "#/definitions/gridname", default: corr, description: "density grid"}
      fig14: *corrq
  correlation:
    type: object
    description: "g(r) accumulation and the correlation-length fit"
    default: {rmax: 150, g_every: 10, noise_sigmas: 3, min_points: 3}
    additionalProperties: false
    required: [rmax, g_every, noise_sigmas, min_points]
    properties:
      rmax: {type: integer, minimum: 6, default: 150, description: "largest r of g(r)"}
      g_every: {type: integer, minimum: 1, default: 10, description: "accumulate g(r) every g_every-th sampled step"}
      noise_sigmas: {type: number, exclusiveMinimum: 0, default: 3, description: "fit windows whose maximum exceeds this many SEs"}
      min_points: {type: integer, minimum: 2, default: 3, description: "fewest windows of an exponential fit"}
  onset_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.1, description: "the onset of S (claims 5-7) is where S first reaches this fraction of its maximum"}
  bootstrap: {type: integer, minimum: 10, default: 200, description: "bootstrap resamples over seeds"}
  onset_sigmas: {type: number, exclusiveMinimum: 0, default: 3, description: "S counts as non-zero above this many SEs"}
required: [L, vmax, steps, discard, seeds, seeds_per_job, threads, rule, variants, grids, figures, correlation, bootstrap, onset_sigmas, onset_fraction]
