"""The wire mesh's own tests (calibration/net/in.tensile, in.punch): the numbers of a
force-stroke curve, as mesh product data give them.

Definitions (a mesh's curve is not linear: its rhombi close, then its wires stretch):
  peak force          the largest force of the curve (N), and the stroke at which it is reached
  free stroke         the stroke at which the force first reaches LOAD_FRACTION of the peak:
                      how far the mesh deforms almost without resistance (its mechanism)
  stiffness           the slope of a straight line fitted to the curve's first rise from LOW to
                      HIGH of the peak force (N/m): a mesh whose wires break one by one loads
                      again and again, and its first rise is the intact mesh's
  per metre           the tensile test's peak force over the strip's width (N/m), the way mesh
                      product data give a mesh's tensile strength
"""
import math

import numpy as np
import pandas as pd

LOAD_FRACTION = 0.05
LOW, HIGH = 0.2, 0.8
COLUMNS = ("stroke_m", "force_N", "broken_bonds")


def read_curve(path):
    """A test's curve (tensile.csv or punch.csv) as a DataFrame sorted by stroke; ValueError
    naming the file when it is empty or not such a curve."""
    frame = pd.read_csv(path)
    missing = set(COLUMNS) - set(frame.columns)
    if missing:
        raise ValueError(f"{path}: not a net test curve (missing {sorted(missing)})")
    if frame.empty:
        raise ValueError(f"{path}: no rows")
    return frame.sort_values("stroke_m").reset_index(drop=True)


def curve_numbers(stroke, force, low=LOW, high=HIGH, load_fraction=LOAD_FRACTION):
    """{"peak_N", "stroke_at_peak_m", "free_stroke_m", "stiffness_N_per_m"} of one curve
    (arrays of equal length, stroke rising). The stiffness is NaN when fewer than two points
    lie between low and high of the peak before it."""
    stroke = np.asarray(stroke, dtype=float)
    force = np.asarray(force, dtype=float)
    if stroke.size == 0 or stroke.size != force.size:
        raise ValueError("curve_numbers needs strokes and forces of one non-zero length")
    top = int(np.argmax(force))
    peak = float(force[top])
    rising = np.arange(top + 1)
    loaded = rising[force[rising] >= load_fraction * peak]
    free = float(stroke[loaded[0]]) if peak > 0 and loaded.size else math.nan
    stiffness = math.nan
    band = np.array([], dtype=int)
    above_low = rising[force[rising] >= low * peak]
    if above_low.size:
        start = above_low[0]
        above_high = rising[(rising >= start) & (force[rising] >= high * peak)]
        band = np.arange(start, above_high[0] + 1)
    if peak > 0 and band.size >= 2 and np.ptp(stroke[band]) > 0:
        stiffness = float(np.polyfit(stroke[band], force[band], 1)[0])
    return {"peak_N": peak, "stroke_at_peak_m": float(stroke[top]), "free_stroke_m": free,
            "stiffness_N_per_m": stiffness}


def test_row(frame, net, test, width_m=None):
    """One row of the net tests' table: the net, the test, its curve's numbers, the bonds
    broken by the end, and for a tensile test the peak per metre of width."""
    row = {"net": net, "test": test}
    row.update(curve_numbers(frame["stroke_m"], frame["force_N"]))
    row["broken_bonds_end"] = int(frame["broken_bonds"].iloc[-1])
    row["stroke_end_m"] = float(frame["stroke_m"].iloc[-1])
    row["peak_per_m_N_per_m"] = row["peak_N"] / width_m if width_m else math.nan
    return row
