//! The ISO 2631-1:1997 frequency weighting W_k (vertical whole-body
//! vibration, seated, standing, recumbent), the weighted RMS acceleration
//! a_w (clause 6.1, eq 1) and the comfort reactions of Annex C (C.2.3).
//!
//! W_k is built from its published transfer function (ISO 2631-1 Annex A,
//! Table A.2; the same parameters appear in ISO 8041 Table 3.1), with p = iω:
//!
//! ```text
//! band limiting:  H_h = p² / (p² + pω₁/Q₁ + ω₁²)                            f₁ = 0.4 Hz, Q₁ = 1/√2
//!                 H_l = 1 / (1 + p/(Q₂ω₂) + p²/ω₂²)                          f₂ = 100 Hz, Q₂ = 1/√2
//! a–v transition: H_t = (1 + p/ω₃) / (1 + p/(Q₄ω₄) + p²/ω₄²)                 f₃ = f₄ = 12.5 Hz, Q₄ = 0.63
//! upward step:    H_s = (1 + p/(Q₅ω₅) + p²/ω₅²) / (1 + p/(Q₆ω₆) + p²/ω₆²) · ω₅²/ω₆²
//!                                                      f₅ = 2.37 Hz, Q₅ = 0.91, f₆ = 3.35 Hz, Q₆ = 0.91
//! W_k = K · H_h H_l H_t H_s,   K = 1
//! ```
//!
//! For time signals each section is turned into a digital biquad by the
//! bilinear transform, pre-warped at the section's pole frequency so that the
//! digital section matches the analogue one exactly there.

use std::f64::consts::PI;

use nalgebra::Complex;

use super::AnalysisError;

/// Parameters of an ISO 2631-1 Annex A frequency weighting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightingParameters {
    /// High-pass band-limiting corner f₁, Hz.
    pub f1_hz: f64,
    /// High-pass quality factor Q₁.
    pub q1: f64,
    /// Low-pass band-limiting corner f₂, Hz.
    pub f2_hz: f64,
    /// Low-pass quality factor Q₂.
    pub q2: f64,
    /// Acceleration–velocity transition zero f₃, Hz.
    pub f3_hz: f64,
    /// Acceleration–velocity transition pole f₄, Hz.
    pub f4_hz: f64,
    /// Acceleration–velocity transition quality factor Q₄.
    pub q4: f64,
    /// Upward step zero f₅, Hz.
    pub f5_hz: f64,
    /// Upward step zero quality factor Q₅.
    pub q5: f64,
    /// Upward step pole f₆, Hz.
    pub f6_hz: f64,
    /// Upward step pole quality factor Q₆.
    pub q6: f64,
    /// Overall gain K.
    pub gain: f64,
}

/// W_k, ISO 2631-1:1997 Table A.2 (ISO 8041 Table 3.1).
pub const WK: WeightingParameters = WeightingParameters {
    f1_hz: 0.4,
    q1: std::f64::consts::FRAC_1_SQRT_2,
    f2_hz: 100.0,
    q2: std::f64::consts::FRAC_1_SQRT_2,
    f3_hz: 12.5,
    f4_hz: 12.5,
    q4: 0.63,
    f5_hz: 2.37,
    q5: 0.91,
    f6_hz: 3.35,
    q6: 0.91,
    gain: 1.0,
};

/// A rational section (b₀ + b₁s + b₂s²) / (a₀ + a₁s + a₂s²), ascending powers.
#[derive(Debug, Clone, Copy, PartialEq)]
struct AnalogSection {
    b: [f64; 3],
    a: [f64; 3],
}

impl AnalogSection {
    fn at(&self, s: Complex<f64>) -> Complex<f64> {
        let poly = |c: &[f64; 3]| Complex::new(c[0], 0.0) + s * c[1] + s * s * c[2];
        poly(&self.b) / poly(&self.a)
    }

    /// Pole natural frequency √(a₀/a₂), rad/s.
    fn pole_rad_s(&self) -> f64 {
        (self.a[0] / self.a[2]).sqrt()
    }
}

fn analog_sections(p: &WeightingParameters) -> [AnalogSection; 4] {
    let w = |f: f64| 2.0 * PI * f;
    let (w1, w2, w3, w4, w5, w6) = (
        w(p.f1_hz),
        w(p.f2_hz),
        w(p.f3_hz),
        w(p.f4_hz),
        w(p.f5_hz),
        w(p.f6_hz),
    );
    let step = (w5 / w6).powi(2) * p.gain;
    [
        AnalogSection {
            b: [0.0, 0.0, 1.0],
            a: [w1 * w1, w1 / p.q1, 1.0],
        },
        AnalogSection {
            b: [1.0, 0.0, 0.0],
            a: [1.0, 1.0 / (p.q2 * w2), 1.0 / (w2 * w2)],
        },
        AnalogSection {
            b: [1.0, 1.0 / w3, 0.0],
            a: [1.0, 1.0 / (p.q4 * w4), 1.0 / (w4 * w4)],
        },
        AnalogSection {
            b: [step, step / (p.q5 * w5), step / (w5 * w5)],
            a: [1.0, 1.0 / (p.q6 * w6), 1.0 / (w6 * w6)],
        },
    ]
}

/// The complex weighting W(i2πf) of `params` at `frequency_hz`.
pub fn weighting_response(params: &WeightingParameters, frequency_hz: f64) -> Complex<f64> {
    let s = Complex::new(0.0, 2.0 * PI * frequency_hz);
    analog_sections(params)
        .iter()
        .map(|sec| sec.at(s))
        .product()
}

/// |W_k(f)|, the W_k weighting factor at `frequency_hz`.
pub fn wk_gain(frequency_hz: f64) -> f64 {
    weighting_response(&WK, frequency_hz).norm()
}

/// One digital biquad, transposed direct form II.
#[derive(Debug, Clone, Copy, PartialEq)]
struct DigitalBiquad {
    b: [f64; 3],
    a: [f64; 2],
    state: [f64; 2],
}

impl DigitalBiquad {
    /// Bilinear transform s = c (1 − z⁻¹)/(1 + z⁻¹), c = ω_p / tan(ω_p T/2).
    fn bilinear(section: &AnalogSection, sample_rate_hz: f64) -> Self {
        let wp = section.pole_rad_s();
        let c = wp / (wp / (2.0 * sample_rate_hz)).tan();
        let z = |q: &[f64; 3]| {
            [
                q[0] + q[1] * c + q[2] * c * c,
                2.0 * q[0] - 2.0 * q[2] * c * c,
                q[0] - q[1] * c + q[2] * c * c,
            ]
        };
        let (b, a) = (z(&section.b), z(&section.a));
        DigitalBiquad {
            b: [b[0] / a[0], b[1] / a[0], b[2] / a[0]],
            a: [a[1] / a[0], a[2] / a[0]],
            state: [0.0; 2],
        }
    }

    fn step(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.state[0];
        self.state[0] = self.b[1] * x - self.a[0] * y + self.state[1];
        self.state[1] = self.b[2] * x - self.a[1] * y;
        y
    }
}

/// A time-domain frequency-weighting filter (four bilinear biquads).
#[derive(Debug, Clone, PartialEq)]
pub struct WeightingFilter {
    sections: [DigitalBiquad; 4],
}

impl WeightingFilter {
    /// The filter of `params` for signals sampled at `sample_rate_hz`, which
    /// must exceed twice the low-pass corner f₂ (every pole below Nyquist).
    pub fn new(params: &WeightingParameters, sample_rate_hz: f64) -> Result<Self, AnalysisError> {
        if !(sample_rate_hz > 2.0 * params.f2_hz) {
            return Err(AnalysisError::InvalidParameter {
                name: "sample_rate_hz",
                constraint: "sample_rate_hz > 2 f₂ (200 Hz for W_k)",
                value: sample_rate_hz,
            });
        }
        Ok(WeightingFilter {
            sections: analog_sections(params).map(|s| DigitalBiquad::bilinear(&s, sample_rate_hz)),
        })
    }

    /// The W_k filter at `sample_rate_hz`.
    pub fn wk(sample_rate_hz: f64) -> Result<Self, AnalysisError> {
        Self::new(&WK, sample_rate_hz)
    }

    /// Filters one sample.
    pub fn step(&mut self, x: f64) -> f64 {
        self.sections.iter_mut().fold(x, |v, s| s.step(v))
    }

    /// Filters a whole signal, continuing from the current state.
    pub fn filter(&mut self, signal: &[f64]) -> Vec<f64> {
        signal.iter().map(|&x| self.step(x)).collect()
    }
}

/// Root mean square of `signal` (ISO 2631-1 eq 1 for a sampled signal).
pub fn rms(signal: &[f64]) -> f64 {
    if signal.is_empty() {
        return 0.0;
    }
    (signal.iter().map(|x| x * x).sum::<f64>() / signal.len() as f64).sqrt()
}

/// The W_k-weighted RMS acceleration a_w, m/s², of `acceleration_m_per_s2`
/// sampled at `sample_rate_hz` (ISO 2631-1 clause 6.1). The filter starts at
/// rest; the first `settle_s` seconds of its output (the transient) are left
/// out of the mean.
pub fn weighted_rms_m_per_s2(
    acceleration_m_per_s2: &[f64],
    sample_rate_hz: f64,
    settle_s: f64,
) -> Result<f64, AnalysisError> {
    let weighted = WeightingFilter::wk(sample_rate_hz)?.filter(acceleration_m_per_s2);
    let skip = ((settle_s.max(0.0) * sample_rate_hz).round() as usize).min(weighted.len());
    Ok(rms(&weighted[skip..]))
}

/// The likely reactions to vibration in public transport, ISO 2631-1 Annex C
/// (C.2.3). The bands overlap on purpose.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ComfortBand {
    /// a_w < 0.315 m/s².
    NotUncomfortable,
    /// 0.315–0.63 m/s².
    ALittleUncomfortable,
    /// 0.5–1 m/s².
    FairlyUncomfortable,
    /// 0.8–1.6 m/s².
    Uncomfortable,
    /// 1.25–2.5 m/s².
    VeryUncomfortable,
    /// a_w > 2 m/s².
    ExtremelyUncomfortable,
}

impl ComfortBand {
    /// All bands, least to most uncomfortable.
    pub const ALL: [ComfortBand; 6] = [
        ComfortBand::NotUncomfortable,
        ComfortBand::ALittleUncomfortable,
        ComfortBand::FairlyUncomfortable,
        ComfortBand::Uncomfortable,
        ComfortBand::VeryUncomfortable,
        ComfortBand::ExtremelyUncomfortable,
    ];

    /// The band's a_w range, m/s²: [lower, upper).
    pub fn range_m_per_s2(self) -> (f64, f64) {
        match self {
            ComfortBand::NotUncomfortable => (0.0, 0.315),
            ComfortBand::ALittleUncomfortable => (0.315, 0.63),
            ComfortBand::FairlyUncomfortable => (0.5, 1.0),
            ComfortBand::Uncomfortable => (0.8, 1.6),
            ComfortBand::VeryUncomfortable => (1.25, 2.5),
            ComfortBand::ExtremelyUncomfortable => (2.0, f64::INFINITY),
        }
    }

    /// The standard's wording.
    pub fn label(self) -> &'static str {
        match self {
            ComfortBand::NotUncomfortable => "not uncomfortable",
            ComfortBand::ALittleUncomfortable => "a little uncomfortable",
            ComfortBand::FairlyUncomfortable => "fairly uncomfortable",
            ComfortBand::Uncomfortable => "uncomfortable",
            ComfortBand::VeryUncomfortable => "very uncomfortable",
            ComfortBand::ExtremelyUncomfortable => "extremely uncomfortable",
        }
    }
}

/// The comfort band(s) a weighted RMS `a_w_m_per_s2` falls in (one or two,
/// since the Annex C bands overlap).
pub fn comfort_bands(a_w_m_per_s2: f64) -> Vec<ComfortBand> {
    ComfortBand::ALL
        .into_iter()
        .filter(|b| {
            let (lo, hi) = b.range_m_per_s2();
            a_w_m_per_s2 >= lo && a_w_m_per_s2 < hi
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ISO 2631-1:1997 Table 3, W_k weighting factors × 1000 at the
    /// one-third-octave bands 0.5–80 Hz: (band number x, nominal frequency,
    /// factor). The 1–80 Hz values agree with independent public copies of the
    /// table; 0.5–0.8 Hz are as recalled and checked only by this test.
    const TABLE_3_WK: [(i32, f64, f64); 23] = [
        (-3, 0.5, 418.0),
        (-2, 0.63, 459.0),
        (-1, 0.8, 477.0),
        (0, 1.0, 482.0),
        (1, 1.25, 484.0),
        (2, 1.6, 494.0),
        (3, 2.0, 531.0),
        (4, 2.5, 631.0),
        (5, 3.15, 804.0),
        (6, 4.0, 967.0),
        (7, 5.0, 1039.0),
        (8, 6.3, 1054.0),
        (9, 8.0, 1036.0),
        (10, 10.0, 988.0),
        (11, 12.5, 902.0),
        (12, 16.0, 768.0),
        (13, 20.0, 636.0),
        (14, 25.0, 513.0),
        (15, 31.5, 405.0),
        (16, 40.0, 314.0),
        (17, 50.0, 246.0),
        (18, 63.0, 186.0),
        (19, 80.0, 132.0),
    ];

    /// Table 3 is reproduced by the transfer function of Table A.2 at the
    /// nominal band frequencies. The factors are printed to three figures and
    /// the Q's to two decimals, so they differ from the function by up to
    /// 0.3 %; we require 0.5 %, far inside the ±1 dB (+12 %/−11 %) that
    /// weighting tolerances are usually stated in (ISO 8041; that standard's
    /// text was not at hand to confirm).
    #[test]
    fn wk_gain_matches_table_3() {
        let mut worst = (0.0f64, 0.0);
        for (_, f_hz, table) in TABLE_3_WK {
            let deviation = (1000.0 * wk_gain(f_hz) / table - 1.0).abs();
            if deviation > worst.0 {
                worst = (deviation, f_hz);
            }
        }
        eprintln!(
            "worst |W_k|/table − 1 = {:.3} % at {} Hz",
            100.0 * worst.0,
            worst.1
        );
        assert!(worst.0 < 5e-3);
    }

    /// The digital filter's steady-state RMS of a pure sine equals
    /// |W_k(f)| · A/√2 (the analogue gain), sampled at 4 kHz. The bilinear
    /// transform warps frequency by ≈ (πf/f_s)²/3 away from each pre-warped
    /// pole, which is the error left at the highest frequencies.
    #[test]
    fn weighted_rms_of_a_sine_is_gain_times_amplitude_over_root_two() {
        let (fs, amplitude) = (4000.0, 1.5);
        let mut worst = 0.0f64;
        for f_hz in [0.5, 1.0, 2.0, 4.0, 6.3, 8.0, 16.0, 31.5, 63.0] {
            // 40 s: 20 s to settle, then an integer number of periods.
            let signal: Vec<f64> = (0..(40.0 * fs) as usize)
                .map(|i| amplitude * (2.0 * PI * f_hz * i as f64 / fs).sin())
                .collect();
            let a_w = weighted_rms_m_per_s2(&signal, fs, 20.0).unwrap();
            let expected = wk_gain(f_hz) * amplitude / 2f64.sqrt();
            worst = worst.max((a_w / expected - 1.0).abs());
        }
        eprintln!("worst time-domain vs analytic: {worst:.2e}");
        assert!(worst < 1e-3);
    }

    /// The digital filter's own frequency response tracks the analogue one
    /// (bilinear transform with pre-warping).
    #[test]
    fn digital_sections_track_the_analogue_sections() {
        let fs = 2000.0;
        let filter = WeightingFilter::wk(fs).unwrap();
        for f_hz in [0.4, 2.37, 3.35, 12.5, 50.0] {
            let z_inv = Complex::from_polar(1.0, -2.0 * PI * f_hz / fs);
            let digital: Complex<f64> = filter
                .sections
                .iter()
                .map(|s| {
                    (s.b[0] + z_inv * s.b[1] + z_inv * z_inv * s.b[2])
                        / (1.0 + z_inv * s.a[0] + z_inv * z_inv * s.a[1])
                })
                .product();
            assert!(
                (digital.norm() / wk_gain(f_hz) - 1.0).abs() < 2e-3,
                "{f_hz} Hz"
            );
        }
        assert!(WeightingFilter::wk(150.0).is_err());
    }

    /// ISO 2631-1 Annex C.2.3 bands, including the overlaps.
    #[test]
    fn comfort_bands_follow_annex_c() {
        use ComfortBand::*;
        assert_eq!(comfort_bands(0.2), vec![NotUncomfortable]);
        assert_eq!(comfort_bands(0.4), vec![ALittleUncomfortable]);
        assert_eq!(
            comfort_bands(0.55),
            vec![ALittleUncomfortable, FairlyUncomfortable]
        );
        assert_eq!(comfort_bands(0.9), vec![FairlyUncomfortable, Uncomfortable]);
        assert_eq!(comfort_bands(1.1), vec![Uncomfortable]);
        assert_eq!(comfort_bands(1.4), vec![Uncomfortable, VeryUncomfortable]);
        assert_eq!(
            comfort_bands(2.2),
            vec![VeryUncomfortable, ExtremelyUncomfortable]
        );
        assert_eq!(comfort_bands(3.0), vec![ExtremelyUncomfortable]);
        // Every a_w falls in at least one band, at most two.
        for i in 0..400 {
            let n = comfort_bands(i as f64 * 0.01).len();
            assert!((1..=2).contains(&n), "{}", i as f64 * 0.01);
        }
        assert_eq!(FairlyUncomfortable.label(), "fairly uncomfortable");
    }
}
