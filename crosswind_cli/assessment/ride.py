"""Ride comfort of a run at the driver's seat (thesis 4.6.2, 4.7.3; ISO 2631-1:1997).

The evaluation window is a distance window along the road (the thesis drives 2376 m,
discards the first 1000 m and evaluates the last 1376 m). The seat accelerations are the
kinematic accelerations of the seat point in body axes, rotational contributions included
(``vehicle.kernel``); a_wy uses Wd, a_wz uses Wk, a_v = sqrt(k_y^2 a_wy^2 + k_z^2 a_wz^2)
(4.55). A comfort result carries the one-third-octave band r.m.s. values and the amplitude
spectra of the seat accelerations and of the steer angle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..comfort import (
    amplitude_spectrum,
    band_rms,
    band_weighted_rms,
    comfort_category,
    total_value,
    weighted_rms,
)
from ..config.models import ComfortConfig


@dataclass(frozen=True, eq=False)
class ComfortResult:
    """Ride comfort of one run (units per field).

    Attributes
    ----------
    a_wy, a_wz : float
        Frequency-weighted r.m.s. seat accelerations, lateral (Wd) and vertical (Wk) [m/s^2].
    a_v : float
        Vibration total value (4.55) [m/s^2].
    category : str
        Comfort reaction of ISO 2631-1:1997 Annex C.2.3 (thesis Table 2.1), or
        "not evaluated: <status>".
    window_time : (float, float)
        First and last sample time of the evaluation window [s].
    window_distance : (float, float)
        Start and end of the evaluation window, distance driven [m].
    band_centres : numpy.ndarray
        Nominal one-third-octave band centres [Hz].
    band_rms_y, band_rms_z : numpy.ndarray
        Band r.m.s. of the lateral and vertical seat accelerations [m/s^2].
    spectrum_f : numpy.ndarray
        Frequencies of the amplitude spectra, up to 20 Hz [Hz].
    spectrum_ay, spectrum_az : numpy.ndarray
        Amplitude spectra of the lateral and vertical seat accelerations [m/s^2].
    spectrum_steer : numpy.ndarray
        Amplitude spectrum of the front road-wheel steer angle [rad].

    References
    ----------
    Thesis 4.6.2 and 4.7.3; ISO 2631-1:1997.
    """

    a_wy: float  # [m/s^2]
    a_wz: float  # [m/s^2]
    a_v: float  # [m/s^2]
    category: str
    window_time: tuple[float, float]  # [s]
    window_distance: tuple[float, float]  # [m]
    band_centres: np.ndarray  # [Hz]
    band_rms_y: np.ndarray  # [m/s^2]
    band_rms_z: np.ndarray  # [m/s^2]
    spectrum_f: np.ndarray  # [Hz]
    spectrum_ay: np.ndarray  # [m/s^2]
    spectrum_az: np.ndarray  # [m/s^2]
    spectrum_steer: np.ndarray  # [rad]

    def metrics(self) -> dict[str, float | str]:
        """The scalar results a point records.

        Returns
        -------
        dict
            a_wy, a_wz, a_v [m/s^2] and comfort_category [-] (units as ``COMFORT_UNITS``).
        """
        return {"a_wy": self.a_wy, "a_wz": self.a_wz, "a_v": self.a_v, "comfort_category": self.category}


COMFORT_UNITS = {"a_wy": "m/s^2", "a_wz": "m/s^2", "a_v": "m/s^2", "comfort_category": "1"}


def assess_comfort(t, distance, seat_ay, seat_az, steer, cfg: ComfortConfig) -> ComfortResult:
    """ISO 2631-1 ride comfort over the distance window of ``cfg``.

    Parameters
    ----------
    t : ndarray
        Time [s], uniformly sampled.
    distance : ndarray
        Distance driven along the road (the cg's X) [m].
    seat_ay, seat_az : ndarray
        Seat accelerations along body y and z [m/s^2].
    steer : ndarray
        Front road-wheel steer angle [rad].
    cfg : ComfortConfig
        Window, k factors and method.

    Returns
    -------
    ComfortResult
        a_wy (Wd) and a_wz (Wk) [m/s^2], by the weighting's transfer function or by
        one-third-octave bands (``cfg.method``), a_v = sqrt(k_y^2 a_wy^2 + k_z^2 a_wz^2)
        [m/s^2] and its comfort category, the band r.m.s. values [m/s^2] and the amplitude
        spectra up to 20 Hz of the seat accelerations [m/s^2] and of the steer angle [rad].

    Raises
    ------
    ValueError
        If the window holds fewer than 16 samples, or the signals are not fit for
        ISO 2631-1 weighting (see `crosswind_cli.comfort`).

    References
    ----------
    Thesis 4.6.2, equation 4.55; 2.5.2; 4.7.3 (the window and the spectra); ISO 2631-1:1997
    (weightings Wk, Wd and Annex C.2.3).
    """
    end = cfg.end_distance if cfg.end_distance is not None else float(distance[-1])
    sel = (distance >= cfg.start_distance) & (distance <= end + 1e-9)
    if sel.sum() < 16:
        raise ValueError(f"the comfort window {cfg.start_distance:g}-{end:g} m holds too few samples")
    fs = 1.0 / float(t[1] - t[0])
    ay = seat_ay[sel]
    az = seat_az[sel]
    if cfg.method == "bands":
        a_wy = band_weighted_rms(ay, fs, "Wd")
        a_wz = band_weighted_rms(az, fs, "Wk")
    else:
        a_wy = weighted_rms(ay, fs, "Wd")
        a_wz = weighted_rms(az, fs, "Wk")
    a_v = total_value(a_wy, a_wz, k_y=cfg.k_y, k_z=cfg.k_z)
    centres, rms_y = band_rms(ay, fs)
    _, rms_z = band_rms(az, fs)
    f, spec_y = amplitude_spectrum(ay, fs)
    _, spec_z = amplitude_spectrum(az, fs)
    _, spec_s = amplitude_spectrum(steer[sel], fs)
    keep = f <= 20.0  # the spectra are stored up to 20 Hz
    ts = t[sel]
    return ComfortResult(
        a_wy=float(a_wy),
        a_wz=float(a_wz),
        a_v=float(a_v),
        category=comfort_category(float(a_v)),
        window_time=(float(ts[0]), float(ts[-1])),
        window_distance=(float(cfg.start_distance), float(end)),
        band_centres=np.asarray(centres),
        band_rms_y=np.asarray(rms_y),
        band_rms_z=np.asarray(rms_z),
        spectrum_f=f[keep],
        spectrum_ay=spec_y[keep],
        spectrum_az=spec_z[keep],
        spectrum_steer=spec_s[keep],
    )


def comfort_not_evaluated(status: str) -> ComfortResult:
    """The comfort of a run that did not keep its lane to the end, or failed: not a ride
    comfort at all (NaN values; the category says why).

    Parameters
    ----------
    status : str
        How the run ended (``assessment.safety.RUN_STATUSES``).

    Returns
    -------
    ComfortResult
        NaN accelerations, empty bands and spectra, category "not evaluated: <status>".
    """
    nan = float("nan")
    empty = np.zeros(0)
    return ComfortResult(
        a_wy=nan, a_wz=nan, a_v=nan, category=f"not evaluated: {status}", window_time=(nan, nan),
        window_distance=(nan, nan), band_centres=empty, band_rms_y=empty, band_rms_z=empty, spectrum_f=empty,
        spectrum_ay=empty, spectrum_az=empty, spectrum_steer=empty,
    )
