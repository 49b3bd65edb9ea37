"""Figures (matplotlib, Agg backend: no display needed)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def plot_strategy_fronts(fronts, path, title=""):
    """Propellant [kg] against duration [d] for each strategy front; writes a PNG."""
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    for fr in fronts:
        if fr.legs.n == 0:
            continue
        order = np.argsort(fr.duration_days)
        ax.plot(fr.duration_days[order], fr.propellant[order], "o-", ms=3, lw=1, label=fr.strategy)
    ax.set_xscale("log")
    ax.set_xlabel("transfer duration [d] (log scale)")
    ax.set_ylabel("propellant [kg]")
    ax.set_title(title, fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path
