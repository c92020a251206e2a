"""postprocess/plot_rolling.py on synthetic data with a known answer: a record that slides,
then decelerates at exactly 5/7 mu_r g, gives that deceleration back and writes a PNG."""

import numpy as np
import pandas as pd
import pytest

from flexnet import plot_rolling as demo



def synthetic(mu_r, t):
    a = demo.predicted_deceleration(mu_r)
    rolling = np.clip(0.7 - a * (t - 0.06), 0.0, None)
    return np.where(t < 0.06, 1.0 - 5.0 * t, rolling)


def test_recovers_known_deceleration(tmp_path):
    t = np.linspace(0.0, 2.0, 401)
    frame = pd.DataFrame({"t": t, "v1": synthetic(0.02, t), "v2": synthetic(0.1, t)})
    summary = demo.summarise(frame, [0.02, 0.1], t_from=0.2)
    assert summary["measured"].tolist() == pytest.approx([0.140142857, 0.700714286], rel=1e-6)
    csv = tmp_path / "rolling.csv"
    frame.to_csv(csv, index=False)
    png = tmp_path / "rolling.png"
    assert demo.main([str(csv), "--mu-r", "0.02", "0.1", "--out", str(png)]) == 0
    assert png.stat().st_size > 10000


def test_too_few_rolling_samples_is_an_error():
    with pytest.raises(ValueError):
        demo.rolling_deceleration([0.0, 0.1], [1.0, 0.9], t_from=0.2)
