//! Steady-state amplitude and peaks of a sinusoidal run (JSON
//! `steady_state_amplitude` and `peak`; thesis Section 4.2.2 reads the
//! amplitudes off Figures 4.1–4.4).
//!
//! At a known excitation ω_e (eq 3.34) each channel is fitted by least
//! squares with v(t) ≈ a·cos ω_e t + b·sin ω_e t + c over the last whole
//! periods of the run; the amplitude is √(a² + b²). The fit accumulates its
//! 3×3 normal equations as samples arrive, so it needs O(1) memory per
//! channel, whatever the run's length.

use super::channel::Channel;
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

/// Whether a sinusoidal run has settled: each channel is fitted separately
/// over the last whole period of ω_e before the run's end and over the
/// period before it; a steady state gives both the same amplitude, a decaying
/// start-up transient does not.
#[derive(Debug, Clone)]
pub struct SettlingCheck {
    outputs: QuarterCarOutputs,
    /// Channel names, as [`channel_names`] (time first).
    pub names: Vec<String>,
    /// Start of the next-to-last period, s.
    previous_start_s: f64,
    /// Start of the last period, s.
    last_start_s: f64,
    previous: Vec<HarmonicFit>,
    last: Vec<HarmonicFit>,
}

/// The steady state counts as settled when the last two periods' amplitudes
/// agree to this relative difference.
pub const SETTLED_RELATIVE: f64 = 1e-4;

impl SettlingCheck {
    /// A check of the two whole periods of ω_e that end at `t_end_s`; `None`
    /// if two periods do not fit into the run.
    pub fn new(outputs: &QuarterCarOutputs, omega_rad_s: f64, t_end_s: f64) -> Option<Self> {
        let period = std::f64::consts::TAU / omega_rad_s;
        let previous_start_s = t_end_s - 2.0 * period;
        // (written so that a NaN ω gives `None` too)
        if previous_start_s.is_nan() || previous_start_s < -1e-9 {
            return None;
        }
        let last_start_s = t_end_s - period;
        let names = channel_names(outputs);
        let n = names.len();
        Some(SettlingCheck {
            outputs: outputs.clone(),
            names,
            previous_start_s,
            last_start_s,
            previous: vec![HarmonicFit::new(omega_rad_s, previous_start_s); n],
            last: vec![HarmonicFit::new(omega_rad_s, last_start_s); n],
        })
    }

    /// |A_last − A_previous| / A_last of `channel` (0 when both are 0).
    pub fn relative_change(&self, channel: Channel) -> Option<f64> {
        let i = self.names.iter().position(|n| n == channel.column())?;
        let (a, b) = (self.last[i].amplitude()?, self.previous[i].amplitude()?);
        Some(if a == 0.0 && b == 0.0 {
            0.0
        } else {
            (a - b).abs() / a.abs().max(b.abs())
        })
    }
}

impl Observer for SettlingCheck {
    fn observe(&mut self, sample: &Sample) -> ControlFlow<()> {
        let t = sample.t_s;
        if t < self.previous_start_s - 1e-12 {
            return ControlFlow::Continue(());
        }
        let fits = if t < self.last_start_s - 1e-12 {
            &mut self.previous
        } else {
            &mut self.last
        };
        let values = ChannelSample::new(&self.outputs, sample).values();
        for (fit, v) in fits.iter_mut().zip(&values).skip(1) {
            fit.add(t, *v);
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

    /// A pure sinusoid has settled (the two periods agree to rounding); the
    /// same with a decaying term e^(−σt) does not. Over one period the decay
    /// looks like a ramp, which leaks into the sine coefficient by about
    /// 1/π of its drop, so the change between the periods is a fraction
    /// (about 0.2 here) of one period's decay relative to the amplitude.
    #[test]
    fn settling_check_tells_a_transient_from_a_steady_state() {
        use crate::dynamics::reference_models::thesis_rigid_2dof;
        use nalgebra::DVector;
        let outputs = thesis_rigid_2dof().outputs.unwrap();
        let (w, sigma, amp, end) = (23.271, 1.8, 0.0037, 5.0);
        let run = |transient: f64| {
            let mut check = SettlingCheck::new(&outputs, w, end).unwrap();
            for k in 0..=5000 {
                let t = k as f64 * 1e-3;
                let body = amp * (w * t + 0.4).sin() + transient * (-sigma * t).exp();
                let q = DVector::from_vec(vec![body, 0.0]);
                let zero = DVector::zeros(2);
                let _ = check.observe(&Sample {
                    t_s: t,
                    road_m: 0.0,
                    q: &q,
                    qd: &zero,
                    qdd: &zero,
                });
            }
            check.relative_change(Channel::BodyDisplacement).unwrap()
        };
        assert!(run(0.0) < 1e-12);
        let change = run(0.1);
        let period = std::f64::consts::TAU / w;
        // The fit sees the decaying term partly as a constant; its leak into
        // the amplitude is a fraction of the decay over the period.
        let decay = 0.1 * (-sigma * (end - period)).exp() * (1.0 - (-sigma * period).exp());
        eprintln!(
            "change {change:.3e}, one period's decay {:.3e}",
            decay / amp
        );
        assert!(
            change > 1e-2 * decay / amp && change < decay / amp,
            "{change}"
        );
        assert!(change > SETTLED_RELATIVE);
    }
}
