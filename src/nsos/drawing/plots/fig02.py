"""Fig. 2: space-time diagram; digits = velocity after moving, '*' = empty; overtakers boxed
green (succeeded) or red (failed).  Time runs downward."""

import matplotlib.pyplot as plt
from matplotlib.patches import Rectangle


def plot(data, spec):
    d = data["table"]
    L = int(d["L"].iloc[0])
    ts = sorted(d["t"].unique())
    fig, ax = plt.subplots(figsize=(0.22 * L + 1, 0.22 * len(ts) + 1))
    occ = {(int(r.t), int(r.x)): r for r in d.itertuples()}
    for t in ts:
        for x in range(L):
            r = occ.get((t, x))
            y = -t
            if r is None:
                ax.text(x, y, "*", ha="center", va="center", fontsize=7, color="0.45")
                continue
            ax.text(x, y, str(r.v), ha="center", va="center", fontsize=8, family="monospace")
            if r.overtaker:
                ax.add_patch(Rectangle((x - 0.45, y - 0.45), 0.9, 0.9, fill=False, lw=1.1,
                                       color="tab:green" if r.success else "tab:red"))
    ax.set_xlim(-1, L)
    ax.set_ylim(-ts[-1] - 1, -ts[0] + 1)
    ax.set_xlabel("site (vehicles move to the right)")
    ax.set_ylabel(r"time $t$ (downward)")
    ax.set_yticks([-t for t in ts[::5]], [str(t) for t in ts[::5]])
    ax.grid(False)
    s = d.iloc[0]
    ax.set_title(f"L={L}, p={s.p:g}, q={s.q:g}, vmax={int(s.vmax)}, rho={s.rho:g} (seed {int(s.seed)}, after "
                 f"{int(s.discard)} steps); green: overtook, red: failed", fontsize="small", loc="left")
    return fig
