"""Axis helpers shared by the chart scripts (imported, not run)."""
import math

from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter


def plain_log_ticks(axis, lo, hi):
    """Log-scale `axis` (ax.xaxis or ax.yaxis) showing data in [lo, hi] labelled with plain
    numbers (1, 2, 5, 10, ... or 1, 10, 100 ... when the data spans more than three decades)
    instead of powers of ten."""
    decades = math.log10(max(hi, lo) / lo) if lo > 0 else 99
    if decades < math.log10(4):  # a narrow range (one n, say) would show no labelled tick
        getattr(axis.axes, "set_%slim" % axis.axis_name)(lo / 2.5, max(hi, lo) * 2.5)
    subs = (1.0,) if decades > 3 else (1.0, 2.0, 5.0)
    axis.set_major_locator(LogLocator(base=10, subs=subs))
    axis.set_major_formatter(FuncFormatter(lambda v, _: "%g" % v))
    axis.set_minor_locator(LogLocator(base=10, subs=[s for s in range(1, 10) if s not in subs]))
    axis.set_minor_formatter(NullFormatter())
