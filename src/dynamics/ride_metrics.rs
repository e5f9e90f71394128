//! What engineers read off a ride run: road holding as the RMS
//! of the dynamic tyre load over the static wheel load, the time and
//! duration of lift-off, suspension deflection RMS and maximum against the
//! travel to the stops, and body acceleration RMS and vibration dose value
//! VDV = (∫ a⁴ dt)^¼ (ISO 2631-1:1997, eq 8; here of the unweighted body
//! acceleration, m/s^1.75). Sums use the rectangle rule over the output
//! samples, so RMS = √(Σx²/N).

use super::channels::ChannelSample;
use super::observer::{Observer, Sample};
use crate::model::QuarterCarOutputs;
use std::ops::ControlFlow;

/// Running sums over a run.
#[derive(Debug, Clone)]
pub struct RideMetrics {
    outputs: QuarterCarOutputs,
    /// Static wheel load F₀, N.
    pub static_load_n: f64,
    /// Output step, s.
    step_s: f64,
    samples: u64,
    tire_sq: f64,
    travel_sq: f64,
    travel_max: f64,
    travel_min: f64,
    accel_sq: f64,
    accel_4: f64,
    /// First time the total tyre force reached zero or below, s (sample-based).
    pub first_unloaded_s: Option<f64>,
    /// Time spent with no (or negative) total tyre force, s (sample-based).
    pub unloaded_s: f64,
}

/// The figures of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RideSummary {
    /// RMS dynamic tire load over the static wheel load g·uᵀMu (the same ratio as the sweep's `comfort.….tire_load_rms_ratio`).
    pub tire_load_rms_ratio: f64,
    /// RMS of the suspension deflection channel, m.
    pub deflection_rms_m: f64,
    /// Largest compression, m (≥ 0 unless it never compressed).
    pub deflection_max_bump_m: f64,
    /// Largest extension, m, as a positive number.
    pub deflection_max_rebound_m: f64,
    /// Body acceleration RMS, m/s².
    pub body_accel_rms_m_s2: f64,
    /// Vibration dose value of the body acceleration, m/s^1.75.
    pub body_vdv_m_s175: f64,
}

impl RideMetrics {
    /// Sums for a model with these outputs, static wheel load `static_load_n`
    /// and output step `step_s`.
    pub fn new(outputs: &QuarterCarOutputs, static_load_n: f64, step_s: f64) -> RideMetrics {
        RideMetrics {
            outputs: outputs.clone(),
            static_load_n,
            step_s,
            samples: 0,
            tire_sq: 0.0,
            travel_sq: 0.0,
            travel_max: f64::NEG_INFINITY,
            travel_min: f64::INFINITY,
            accel_sq: 0.0,
            accel_4: 0.0,
            first_unloaded_s: None,
            unloaded_s: 0.0,
        }
    }

    /// The figures so far.
    pub fn summary(&self) -> RideSummary {
        let n = self.samples.max(1) as f64;
        RideSummary {
            tire_load_rms_ratio: (self.tire_sq / n).sqrt() / self.static_load_n,
            deflection_rms_m: (self.travel_sq / n).sqrt(),
            deflection_max_bump_m: self.travel_max,
            deflection_max_rebound_m: -self.travel_min,
            body_accel_rms_m_s2: (self.accel_sq / n).sqrt(),
            body_vdv_m_s175: (self.accel_4 * self.step_s).powf(0.25),
        }
    }
}

impl Observer for RideMetrics {
    fn observe(&mut self, s: &Sample) -> ControlFlow<()> {
        let c = ChannelSample::new(&self.outputs, s);
        self.samples += 1;
        self.tire_sq += c.tire_force_n.powi(2);
        let d = c.suspension_deflection_m;
        self.travel_sq += d * d;
        self.travel_max = self.travel_max.max(d);
        self.travel_min = self.travel_min.min(d);
        let a = c.body_acceleration_m_s2;
        self.accel_sq += a * a;
        self.accel_4 += a.powi(4);
        if self.static_load_n + c.tire_force_n <= 1e-9 * self.static_load_n {
            self.first_unloaded_s.get_or_insert(c.time_s);
            self.unloaded_s += self.step_s;
        }
        ControlFlow::Continue(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::reference_models::thesis_rigid_2dof;
    use nalgebra::DVector;

    #[test]
    fn rms_and_vdv_of_a_sampled_sine() {
        // body acceleration A·sin(ωt) sampled over whole periods:
        // RMS = A/√2, ∫a⁴ = 3A⁴T/8 (closed forms; sums of sin² and sin⁴ over
        // whole periods of N > 4 samples are exactly N/2 and 3N/8)
        let m = thesis_rigid_2dof();
        let outputs = m.outputs.clone().unwrap();
        let (amp, w, h, t_end) = (2.0, std::f64::consts::TAU, 1e-3, 2.0);
        let mut r = RideMetrics::new(&outputs, 7848.0, h);
        let steps = (t_end / h).round() as usize;
        let zero = DVector::zeros(2);
        for k in 0..steps {
            let t = k as f64 * h;
            let qdd = DVector::from_vec(vec![amp * (w * t).sin(), 0.0]);
            let _ = r.observe(&Sample {
                t_s: t,
                road_m: 0.0,
                q: &zero,
                qd: &zero,
                qdd: &qdd,
            });
        }
        let s = r.summary();
        assert!((s.body_accel_rms_m_s2 - amp / 2f64.sqrt()).abs() < 1e-9);
        let vdv = (3.0 * amp.powi(4) * t_end / 8.0).powf(0.25);
        assert!(
            (s.body_vdv_m_s175 - vdv).abs() < 1e-9,
            "{} vs {vdv}",
            s.body_vdv_m_s175
        );
        assert_eq!(s.tire_load_rms_ratio, 0.0);
        assert!(r.first_unloaded_s.is_none());
    }
}
