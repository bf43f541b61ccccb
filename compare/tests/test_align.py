# SPDX-License-Identifier: BSD-3-Clause
"""Alignment on synthetic series with known answers: resampling, common base, fitted shift."""
import numpy as np
import pytest

import align


def test_resample_linear_exact_and_outside_is_nan():
    t = np.array([0.0, 1.0, 2.0])
    y = 3 * t + 1
    out = align.resample(t, y, [0.0, 0.5, 2.0, 2.5, -0.1])
    assert out[:3] == pytest.approx([1.0, 2.5, 7.0])
    assert np.isnan(out[3]) and np.isnan(out[4])


def test_resample_keeps_nan_gaps():
    t = np.arange(5.0)
    y = np.array([0, 1, np.nan, 3, 4.0])
    out = align.resample(t, y, [0.5, 1.5, 2.0, 2.5, 3.0])
    assert out[0] == pytest.approx(0.5)
    assert np.isnan(out[1]) and np.isnan(out[2]) and np.isnan(out[3])
    assert out[4] == pytest.approx(3.0)  # exact hit beside a nan is kept


def test_common_time_base_is_overlap_at_coarser_step():
    ta = np.linspace(0, 1, 1001)        # 1 ms
    tb = np.linspace(0.1, 1.5, 141)     # 10 ms
    t = align.common_time_base(ta, tb)
    assert t[0] == pytest.approx(0.1) and t[-1] == pytest.approx(1.0)
    assert np.diff(t) == pytest.approx(np.full(len(t) - 1, 0.01))


def test_different_sampling_rates_give_same_signal():
    # the same sine sampled every 0.1 ms and every 3 ms: no difference on the common base
    ta = np.arange(0, 1, 1e-4)
    tb = np.arange(0, 1, 3e-3)
    f = lambda t: np.sin(2 * np.pi * 2 * t)  # noqa: E731
    t = align.common_time_base(ta, tb)
    d = align.resample(ta, f(ta), t) - align.resample(tb, f(tb), t)
    assert align.rms(d) < 1e-3


@pytest.mark.parametrize("shift", [0.0, 0.0123, -0.031])
def test_fit_time_shift_recovers_known_shift(shift):
    t_run = np.arange(0, 1, 1e-3)
    x = lambda t: 0.15 + 0.3 * np.tanh(4 * t) ** 2  # noqa: E731  (a monotone front-like curve)
    t_ref = np.linspace(0.2, 0.7, 9)
    y_ref = x(t_ref - shift)            # the reference clock runs `shift` ahead: t_ref = t_run + shift
    s, rms, at_bound = align.fit_time_shift(t_run, x(t_run), t_ref, y_ref, max_shift=0.05)
    assert s == pytest.approx(shift, abs=2e-5)
    assert rms < 1e-6 and not at_bound


def test_fit_time_shift_with_noise_and_bound():
    rng = np.random.default_rng(1)
    t_run = np.arange(0, 1, 1e-3)
    t_ref = np.linspace(0.1, 0.9, 40)
    y_ref = 2 * (t_ref - 0.02) + rng.normal(0, 1e-3, t_ref.size)
    s, rms, _ = align.fit_time_shift(t_run, 2 * t_run, t_ref, y_ref, max_shift=0.1)
    assert s == pytest.approx(0.02, abs=1e-3)
    assert rms == pytest.approx(1e-3, rel=0.4)   # the noise is what remains
    s, _, at_bound = align.fit_time_shift(t_run, 2 * t_run, t_ref, y_ref, max_shift=0.01)
    assert at_bound and s == pytest.approx(0.01, abs=1e-5)
