"""What is the slow tail of the window maxima of g(r) (Figs. 12-14)?  Finite size or not?

The Fig. 12 curves (p = 0.008, rho = 0.1666, 20000 steps, 10000 sampled, g(r) every 10th sampled
step) at L = 1000 and L = 4000, q = 0, 0.1, 0.3, 0.5, 100 seeds, r up to 300.  Writes
docs/studies/xi_tail_windows.csv (window maxima of the seed mean, their SE, per L and q) and
docs/studies/xi_tail_seeds.csv (per seed: the mean window maximum over the tail windows and the
seed's mean velocity), then prints the summary quoted in docs/figures.md ("The tail of g(r)").

    .venv/bin/python docs/studies/xi_tail.py        # about 2 core-minutes
"""

from pathlib import Path

import numpy as np
import pandas as pd

from nsos import Params
from nsos.analysis import fits as analysis
from nsos.runs.simulation import simulate_batch

HERE = Path(__file__).parent
QS = (0.0, 0.1, 0.3, 0.5)
RMAX = 300
TAIL = (90, 300)  # r range of the "tail" windows


def main():
    win, seeds_rows = [], []
    for L in (1000, 4000):
        for q in QS:
            res = simulate_batch(Params(L, 0.1666, 5, 0.008, q, 20000, 10000, rmax=RMAX), range(100), g_every=10)
            G = np.array([r.g for r in res])
            m, se, _ = analysis.mean_se(G)
            r, amp = analysis.window_maxima(m, 6)
            _, low = analysis.window_maxima(-m, 6)  # the window minima: is the tail still periodic?
            for ri, a, lo in zip(r, amp, -low):
                win.append({"L": L, "q": q, "r": int(ri), "amp": a, "amp_se": se[ri], "window_min": lo})
            tail = (r >= TAIL[0]) & (r <= TAIL[1])
            for s, res_s in enumerate(res):
                rs, a_s = analysis.window_maxima(G[s], 6)
                seeds_rows.append({"L": L, "q": q, "seed": s, "tail_amp": float(a_s[tail].mean()),
                                   "mean_velocity": res_s.mean_velocity})
            print(f"L={L} q={q}: mean window max over r in {TAIL}: {amp[tail].mean():.2e}", flush=True)
    w = pd.DataFrame(win)
    s = pd.DataFrame(seeds_rows)
    w.to_csv(HERE / "xi_tail_windows.csv", index=False)
    s.to_csv(HERE / "xi_tail_seeds.csv", index=False)
    summarize(w, s)


def summarize(w, s):
    for q in QS:
        a = {L: w[(w.q == q) & (w.L == L) & w.r.between(*TAIL)] for L in (1000, 4000)}
        t1, t4 = a[1000].amp.mean(), a[4000].amp.mean()
        osc1 = (a[1000].amp - a[1000].window_min).mean()
        osc4 = (a[4000].amp - a[4000].window_min).mean()
        ss = s[(s.q == q) & (s.L == 1000)]
        c = np.corrcoef(ss.tail_amp, ss.mean_velocity)[0, 1]
        top = np.sort(ss.tail_amp.to_numpy())[::-1]
        share = top[:10].sum() / top.sum() if top.sum() > 0 else np.nan
        print(f"q={q}: mean window max over r in {TAIL}: L=1000 {t1:.2e}, L=4000 {t4:.2e}; "
              f"max - min within a window: L=1000 {osc1:.1e}, L=4000 {osc4:.1e}; "
              f"corr(tail, v) over seeds at L=1000: {c:+.2f}; top-10 seeds' share {share:.2f}")


if __name__ == "__main__":
    main()
