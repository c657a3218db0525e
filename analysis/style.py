"""One look for every figure."""
import matplotlib.pyplot as plt

RC = {"figure.dpi": 110, "font.size": 9, "axes.grid": True, "grid.alpha": 0.3,
      "legend.frameon": False, "savefig.bbox": "tight"}


def apply():
    plt.rcParams.update(RC)
    return plt
