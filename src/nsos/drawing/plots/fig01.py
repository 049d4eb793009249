"""Fig. 1: the mechanism sketch (drawn, no data): (a) NS, (b) NSOS follow, (c) NSOS overtake."""

import matplotlib.pyplot as plt
from matplotlib.patches import FancyArrowPatch, Rectangle

CELLS = 14


def road(ax):
    for i in range(CELLS):
        ax.add_patch(Rectangle((i, 0), 1, 1, fill=False, lw=0.6, color="0.5"))
    ax.set_xlim(-0.5, CELLS + 0.5)
    ax.set_ylim(-1.3, 2.2)
    ax.axis("off")


def car(ax, x, color, ghost=False):
    ax.add_patch(Rectangle((x + 0.12, 0.15), 0.76, 0.7, color=color, alpha=0.35 if ghost else 1.0, lw=0))


def span(ax, a, b, y, text):
    ax.add_patch(FancyArrowPatch((a, y), (b, y), arrowstyle="<->", mutation_scale=8, lw=0.8))
    ax.text((a + b) / 2, y + 0.15, text, ha="center", va="bottom")


def plot(data, spec):
    fig, axes = plt.subplots(3, 1, figsize=(7, 4.2))
    red, blue = 2, 6
    blue_new = 9
    titles = ["(a) NS: the red vehicle moves at most within $d_1$, the empty cells in front of it",
              "(b) NSOS, overtaker that fails: it follows up to the cell behind the blue vehicle's new cell ($d_2$)",
              "(c) NSOS, overtaker that succeeds: it can move further than $d_3$ and lands in front of the blue one"]
    for k, ax in enumerate(axes):
        road(ax)
        car(ax, red, "tab:red")
        car(ax, blue, "tab:blue")
        ax.set_title(titles[k], loc="left", fontsize="small")
        if k == 0:
            span(ax, red + 1, blue, 1.35, "$d_1$")
            target = blue - 1
        else:
            car(ax, blue_new, "tab:blue", ghost=True)
            ax.annotate("", (blue_new + 0.5, -0.25), (blue + 0.5, -0.25),
                        arrowprops=dict(arrowstyle="->", color="tab:blue", lw=0.8))
            if k == 1:
                span(ax, red + 1, blue_new, 1.35, "$d_2$")
                target = blue_new - 1
            else:
                span(ax, red + 1, blue_new + 1, 1.35, "$d_3$")
                target = blue_new + 1
        car(ax, target, "tab:red", ghost=True)
        ax.annotate("", (target + 0.5, -0.8), (red + 0.5, -0.8), arrowprops=dict(arrowstyle="->", color="tab:red", lw=0.8))
    fig.text(0.01, 0.005, "solid: time t; pale: time t+1.  Drawn from the rules of docs/model.md.", fontsize="x-small")
    return fig
