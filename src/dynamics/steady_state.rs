//! Steady-state amplitude and peaks of a sinusoidal run (JSON
//! `steady_state_amplitude` and `peak`; thesis Section 4.2.2 reads the
//! amplitudes off Figures 4.1–4.4).
//!
//! At a known excitation ω_e (eq 3.34) each channel is fitted by least
//! squares with v(t) ≈ a·cos ω_e t + b·sin ω_e t + c over the last whole
//! periods of the run; the amplitude is √(a² + b²). The fit accumulates its
//! 3×3 normal equations as samples arrive, so it needs O(1) memory per
//! channel, whatever the run's length.

use super::channels::{ChannelSample, channel_names};
use super::observer::{Observer, Sample};
use crate::model::QuarterCarOutputs;
use nalgebra::{Matrix3, Vector3};
use std::ops::ControlFlow;

/// A running least-squares fit of a·cos ωt + b·sin ωt + c to the samples
/// with t ≥ `window_start_s`.
#[derive(Debug, Clone)]
pub struct HarmonicFit {
    /// ω, rad/s.
    pub omega_rad_s: f64,
    /// Samples before this time are ignored, s.
    pub window_start_s: f64,
    normal: Matrix3<f64>,
    rhs: Vector3<f64>,
    count: u64,
}

impl HarmonicFit {
    /// An empty fit.
    pub fn new(omega_rad_s: f64, window_start_s: f64) -> HarmonicFit {
        HarmonicFit {
            omega_rad_s,
            window_start_s,
            normal: Matrix3::zeros(),
            rhs: Vector3::zeros(),
            count: 0,
        }
    }

    /// Adds one sample (ignored before the window).
    pub fn add(&mut self, t_s: f64, value: f64) {
        if t_s < self.window_start_s - 1e-12 {
            return;
        }
        let (s, c) = (self.omega_rad_s * (t_s - self.window_start_s)).sin_cos();
        let basis = Vector3::new(c, s, 1.0);
        self.normal += basis * basis.transpose();
        self.rhs += basis * value;
        self.count += 1;
    }

    /// (a, b, c) in the window's time origin; `None` with fewer than 3 samples.
    pub fn coefficients(&self) -> Option<Vector3<f64>> {
        if self.count < 3 {
            return None;
        }
        self.normal.lu().solve(&self.rhs)
    }

    /// The fitted amplitude √(a² + b²).
    pub fn amplitude(&self) -> Option<f64> {
        self.coefficients().map(|x| x[0].hypot(x[1]))
    }
}

/// The start of a window of whole periods 2π/ω that ends at `t_end_s` and is
/// at most `max_window_s` long; `None` if not even one period fits.
pub fn whole_period_window_start(omega_rad_s: f64, t_end_s: f64, max_window_s: f64) -> Option<f64> {
    let period = std::f64::consts::TAU / omega_rad_s;
    let periods = (max_window_s.min(t_end_s) / period + 1e-9).floor();
    (periods >= 1.0).then_some(t_end_s - periods * period)
}

/// Fits every channel's steady-state amplitude and tracks its peak |value|.
#[derive(Debug, Clone)]
pub struct SteadyStateObserver {
    outputs: QuarterCarOutputs,
    /// Channel names, as [`channel_names`] (time first, skipped in the fits).
    pub names: Vec<String>,
    fits: Vec<HarmonicFit>,
    peaks: Vec<f64>,
}

impl SteadyStateObserver {
    /// Fits over the whole periods of ω_e in [`window_start_s`, end of run].
    pub fn new(
        outputs: &QuarterCarOutputs,
        omega_rad_s: f64,
        window_start_s: f64,
    ) -> SteadyStateObserver {
        let names = channel_names(outputs);
        let n = names.len();
        SteadyStateObserver {
            outputs: outputs.clone(),
            names,
            fits: vec![HarmonicFit::new(omega_rad_s, window_start_s); n],
            peaks: vec![0.0; n],
        }
    }

    /// Fitted amplitude of a channel by name (e.g. `body_displacement_m`).
    pub fn amplitude(&self, name: &str) -> Option<f64> {
        self.index(name).and_then(|i| self.fits[i].amplitude())
    }

    /// Largest |value| of a channel over the whole run.
    pub fn peak(&self, name: &str) -> Option<f64> {
        self.index(name).map(|i| self.peaks[i])
    }

    fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name).filter(|&i| i > 0)
    }
}

impl Observer for SteadyStateObserver {
    fn observe(&mut self, sample: &Sample) -> ControlFlow<()> {
        let values = ChannelSample::new(&self.outputs, sample).values();
        for (i, v) in values.iter().enumerate().skip(1) {
            self.fits[i].add(sample.t_s, *v);
            self.peaks[i] = self.peaks[i].max(v.abs());
        }
        ControlFlow::Continue(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_recovers_a_known_sinusoid_with_offset() {
        let w = 23.271;
        let start = whole_period_window_start(w, 10.0, 4.0).unwrap();
        assert!((10.0 - start) <= 4.0 && (10.0 - start) > 4.0 - std::f64::consts::TAU / w);
        let mut fit = HarmonicFit::new(w, start);
        for k in 0..=10_000 {
            let t = k as f64 * 1e-3;
            fit.add(
                t,
                0.0037 * (w * t + 0.4).sin() + 0.001 + if t < 5.0 { (-t).exp() } else { 0.0 },
            );
        }
        assert!((fit.amplitude().unwrap() - 0.0037).abs() < 1e-12);
        assert!((fit.coefficients().unwrap()[2] - 0.001).abs() < 1e-12);
    }
}
