"""matplotlib without a display, for the scripts that draw PNGs
(sphVofCompare, collisionMapPlot, sphPlotEnergy, sphVofRender's montage)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, path, dpi, ax=None, **legend):
    """Write a figure to path and close it; with a grid and a legend
    (options legend) on ax if given"""
    if ax is not None:
        ax.grid(alpha=0.3)
        ax.legend(**legend)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
