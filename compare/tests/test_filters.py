# SPDX-License-Identifier: BSD-3-Clause
"""The zero-phase low-pass filter on synthetic series: no phase shift, pass band, stop band, non-uniform sampling."""
import numpy as np
import pytest

import filters


def middle(t, y, lo=0.25, hi=0.75):
    """The samples away from both ends (the padding's influence has died out there)."""
    keep = (t > lo) & (t < hi)
    return t[keep], y[keep]


def test_gaussian_pulse_keeps_its_peak_time():
    t = np.arange(0.0, 1.0, 1e-4)
    t0 = 0.2731   # off-centre and between samples: a phase lag or a padding artefact would move it
    tf, yf = filters.lowpass(t, 1000.0 * np.exp(-((t - t0) / 0.003) ** 2))
    assert abs(tf[np.argmax(yf)] - t0) <= (tf[1] - tf[0])
    assert yf.max() < 1000.0   # a 3 ms pulse holds content above 100 Hz: it is lowered, not moved


def test_10_hz_sine_passes_within_one_percent():
    t = np.arange(0.0, 1.0, 2e-5)
    tf, yf = filters.lowpass(t, np.sin(2 * np.pi * 10 * t))
    tm, ym = middle(tf, yf)
    assert np.max(np.abs(ym - np.sin(2 * np.pi * 10 * tm))) < 0.01


def test_500_hz_sine_attenuated_at_least_by_the_butterworth_gain():
    t = np.arange(0.0, 1.0, 2e-5)
    tf, yf = filters.lowpass(t, np.sin(2 * np.pi * 500 * t))
    bound = 1.0 / (1.0 + (500.0 / filters.CUTOFF_HZ) ** (2 * filters.ORDER))
    assert np.max(np.abs(middle(tf, yf)[1])) <= 1.01 * bound
    assert filters.gain(500.0) == pytest.approx(bound)


def test_non_uniform_sampling_and_coarse_series():
    rng = np.random.default_rng(7)
    t = np.cumsum(rng.uniform(1e-5, 5e-5, 40000))   # like SPH: every step, dt 1e-5..5e-5 s
    y = np.sin(2 * np.pi * 10 * t) + 0.5 * np.sin(2 * np.pi * 500 * t + 1.0)
    tf, yf = filters.lowpass(t, y)
    assert np.diff(tf) == pytest.approx(np.full(tf.size - 1, np.median(np.diff(t))))
    tm, ym = middle(tf, yf, t[0] + 0.2, t[-1] - 0.2)
    assert np.max(np.abs(ym - np.sin(2 * np.pi * 10 * tm))) < 0.01
    # a VOF-like series sampled every 0.5 ms is filtered at 0.1 ms steps
    tc = np.arange(0.0, 0.5, 5e-4)
    tu = filters.lowpass(tc, np.sin(tc))[0]
    assert np.diff(tu) == pytest.approx(np.full(tu.size - 1, filters.MAX_STEP_S)) and tu[-1] > tc[-1] - filters.MAX_STEP_S


def test_nan_counts_as_dry_zero():
    t = np.arange(0.0, 1.0, 1e-4)
    y = np.where(t < 0.5, np.nan, 1.0)
    tf, yf = filters.lowpass(t, y)
    assert np.all(np.isfinite(yf))
    assert abs(yf[tf < 0.4]).max() < 1e-3 and yf[tf > 0.6] == pytest.approx(1.0, abs=1e-3)


@pytest.mark.parametrize("bad", [99.9, 50, float("nan")])
def test_cutoff_below_100_hz_is_refused(bad):
    with pytest.raises(ValueError, match="at least 100 Hz"):
        filters.check_cutoff(bad)
    assert filters.check_cutoff(250) == 250.0


def test_amplitude_spectrum_finds_the_ringing():
    t = np.arange(0.0, 1.0, 2e-5)
    f, a = filters.amplitude_spectrum(t, 100.0 + 3.0 * np.sin(2 * np.pi * 400 * t))
    k = int(np.argmax(a))
    assert f[k] == pytest.approx(400.0, abs=1.0) and a[k] == pytest.approx(3.0, rel=0.02)
