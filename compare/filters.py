# SPDX-License-Identifier: BSD-3-Clause
"""The zero-phase low-pass filter applied alike to the pressure and force of every run, SPH and VOF.

A series is interpolated linearly onto uniform times (step: its median sampling step, at most
MAX_STEP_S; SPH samples every time step, 1e-5-5e-5 s, VOF at its own steps), a nan sample counts as
0 (the dry value SPH writes for pressure), both ends are reflect-padded, and its rFFT is multiplied by
|H(f)|^2 = 1 / (1 + (f / fc)^(2 N)): the magnitude response of an order-N Butterworth filter run
forwards and backwards, so the result has no phase shift (a peak stays where it is) and is halved
at fc (-6 dB). numpy only.
"""
import numpy as np

import align

# Default cut-off [Hz]: below the acoustic modes of the weakly compressible SPH surge layer, which
# hold ~93 % of the SPH pressure's fluctuation energy (200-1000 Hz; quarter wave c0 / (4 L) =
# 300-600 Hz for a 1-2 cm layer at c0 = sqrt(200 g H) = 24 m/s in the default scene), and above
# the rise of the VOF impacts (P1 10-90 % in ~30 ms on the stored dam-break sample, rows ~22 ms
# apart; a 2-20 ms linear rise then a 50 ms decay loses 1-3 % of its peak).
CUTOFF_HZ = 100.0
# Issue 11: a lower cut-off starts to smooth the impact itself, not only the ringing.
MIN_CUTOFF_HZ = 100.0
# |H|^2 at 300 Hz = 1.5e-4, at 500 Hz = 2.6e-6; at 10 Hz 1 - 1e-8.
ORDER = 4
MAX_STEP_S = 1e-4     # a coarser series (VOF) is interpolated at this step so that fc << Nyquist
PAD_PERIODS = 20      # reflect padding per end, in periods 1/fc: the filter's response has died out
REASON = ("below the acoustic ringing of the weakly compressible SPH fluid (200-1000 Hz; quarter-wave "
          "modes c0/(4 L) = 300-600 Hz of a 1-2 cm surge layer at c0 = 24 m/s in the default scene), "
          "above the time scale of the VOF impact's rise (tens of ms on the obstacle; a 100 Hz filter's own rise is 4.4 ms)")


def check_cutoff(cutoff_hz):
    """The cut-off as a float; ValueError below MIN_CUTOFF_HZ (or not a finite number)."""
    f = float(cutoff_hz)
    if not np.isfinite(f) or f < MIN_CUTOFF_HZ:
        raise ValueError(f"filter cut-off {cutoff_hz:g} Hz refused: it must be at least {MIN_CUTOFF_HZ:g} Hz "
                         "(a lower cut-off smooths the impact itself, not only the acoustic ringing)")
    return f


def gain(f, cutoff_hz=CUTOFF_HZ, order=ORDER):
    """|H(f)|^2 of the forward-backward Butterworth filter [-]."""
    return 1.0 / (1.0 + (np.abs(np.asarray(f, float)) / cutoff_hz) ** (2 * order))


def describe(cutoff_hz=CUTOFF_HZ, order=ORDER):
    """One sentence for report.md and metrics.json."""
    return (f"zero-phase low-pass, |H(f)|^2 = 1/(1 + (f/fc)^{2 * order}) (order-{order} Butterworth magnitude "
            f"applied forwards and backwards, -6 dB at fc), fc = {cutoff_hz:g} Hz, applied by FFT to the series "
            f"interpolated onto uniform times (its median step, at most {MAX_STEP_S * 1e3:g} ms; nan counted as 0, "
            "the dry value), both ends reflect-padded; the same filter for every run")


def uniform(t, y, max_step=MAX_STEP_S):
    """(t_u, y_u): y linearly interpolated onto uniform times from t[0], step = median step <= max_step.

    nan counts as 0 (a dry pressure sensor; SPH writes 0 there already).
    """
    t = np.asarray(t, float)
    y = np.where(np.isfinite(np.asarray(y, float)), y, 0.0)
    if t.size < 2:
        return t.copy(), y.copy()
    dt = min(align.median_step(t), max_step)
    if not dt > 0:   # repeated time stamps
        dt = max_step
    n = int(np.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    tu = t[0] + dt * np.arange(n)
    return tu, np.interp(tu, t, y)


def lowpass(t, y, cutoff_hz=CUTOFF_HZ, order=ORDER):
    """(t_u, y_f): the filtered series on the uniform times of `uniform` (see the module docstring)."""
    tu, yu = uniform(t, y)
    n = yu.size
    if n < 3:
        return tu, yu
    dt = tu[1] - tu[0]
    pad = min(n - 1, int(np.ceil(PAD_PERIODS / (cutoff_hz * dt))))
    padded = np.pad(yu, pad, mode="reflect")
    f = np.fft.rfftfreq(padded.size, dt)
    yf = np.fft.irfft(np.fft.rfft(padded) * gain(f, cutoff_hz, order), padded.size)
    return tu, yf[pad:pad + n]


def amplitude_spectrum(t, y):
    """(f [Hz], A [unit]): one-sided amplitude spectrum of the whole series, uniformly resampled and
    Hann-windowed (A of a sine that spans the record is its amplitude); f = 0 left out."""
    tu, yu = uniform(t, y)
    if yu.size < 4:
        return np.empty(0), np.empty(0)
    w = np.hanning(yu.size)
    a = 2.0 * np.abs(np.fft.rfft((yu - np.mean(yu)) * w)) / np.sum(w)
    f = np.fft.rfftfreq(yu.size, tu[1] - tu[0])
    return f[1:], a[1:]


def step_rise_time(cutoff_hz=CUTOFF_HZ, order=ORDER):
    """10-90 % rise [s] of the filter's response to a unit step: the shortest rise a filtered series shows."""
    t = np.arange(0.0, 40.0 / cutoff_hz, 0.005 / cutoff_hz)
    _, y = lowpass(t, (t >= t[t.size // 2]).astype(float), cutoff_hz, order)
    return float(t[np.argmax(y >= 0.9)] - t[np.argmax(y >= 0.1)])
