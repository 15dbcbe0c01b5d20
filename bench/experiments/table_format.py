"""Formatting shared by the experiment summaries (summarize.py, sweep_summary.py)."""
import statistics


def ms(values, fmt="{:.2f}"):
    """Mean ± sample std of the non-None values ("–" when none; the value alone when one)."""
    values = [v for v in values if v is not None]
    if not values:
        return "–"
    if len(values) == 1:
        return fmt.format(values[0])
    return (fmt + " ± " + fmt).format(statistics.mean(values), statistics.stdev(values))
