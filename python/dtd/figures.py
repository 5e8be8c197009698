"""The figures the scripts write for docs/: matplotlib without a display, PNGs at 90 dpi in
docs/figures/."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import ROOT  # noqa: E402

FIGURES = ROOT / "docs" / "figures"


def save(fig, name):
    """Writes `fig` as docs/figures/`name` and closes it."""
    fig.tight_layout()
    fig.savefig(FIGURES / name, dpi=90)
    plt.close(fig)
