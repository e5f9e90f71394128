//! Road profiles and the road input y_g(t) they give at a vehicle speed.
//!
//! The thesis' case (Section 4.2.2) is a sinusoid of wavelength L_r and
//! amplitude Y passed at speed V: y_g = Y·sin(ω_e t) with ω_e = 2πV/L_r
//! (eq 3.34). A single raised-cosine bump, a step (kerb) and an ISO 8608
//! random road ([`super::iso8608`]) are the other profiles. Heights are in m,
//! up positive; the vehicle starts at x = 0 at t = 0.

use super::iso8608::Iso8608Road;

/// A road's height as a function of the distance travelled.
#[derive(Debug, Clone)]
pub enum RoadProfile {
    /// y = Y·sin(2πx/L_r), thesis Section 4.2.2.
    Sine {
        /// Wavelength L_r, m.
        wavelength_m: f64,
        /// Amplitude Y, m.
        amplitude_m: f64,
    },
    /// A raised-cosine bump: y = h/2·(1 − cos(2π(x − x₀)/L)) on x₀ ≤ x ≤ x₀ + L,
    /// zero elsewhere (continuous height and slope).
    Bump {
        /// Bump length L along the road, m.
        length_m: f64,
        /// Bump height h, m.
        height_m: f64,
        /// Where the bump starts, x₀, m.
        start_m: f64,
    },
    /// A kerb: y = h for x ≥ x₀, zero before.
    Step {
        /// Step height h, m.
        height_m: f64,
        /// Where the step is, x₀, m.
        start_m: f64,
    },
    /// A random road of an ISO 8608 class.
    Random(Iso8608Road),
}

impl RoadProfile {
    /// The road height at distance `x_m`, m.
    pub fn height_m(&self, x_m: f64) -> f64 {
        match self {
            RoadProfile::Sine {
                wavelength_m,
                amplitude_m,
            } => amplitude_m * (std::f64::consts::TAU * x_m / wavelength_m).sin(),
            RoadProfile::Bump {
                length_m,
                height_m,
                start_m,
            } => {
                let s = (x_m - start_m) / length_m;
                if (0.0..=1.0).contains(&s) {
                    0.5 * height_m * (1.0 - (std::f64::consts::TAU * s).cos())
                } else {
                    0.0
                }
            }
            RoadProfile::Step { height_m, start_m } => {
                if x_m >= *start_m {
                    *height_m
                } else {
                    0.0
                }
            }
            RoadProfile::Random(road) => road.height_m(x_m),
        }
    }

    /// Checks that the profile's parameters are finite and lengths positive;
    /// the error names the offending parameter.
    pub fn validate(&self) -> Result<(), RoadError> {
        let finite = |name: &'static str, value: f64| {
            if value.is_finite() {
                Ok(())
            } else {
                Err(RoadError::NotFinite { name, value })
            }
        };
        let positive = |name: &'static str, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(RoadError::NotPositive { name, value })
            }
        };
        match self {
            RoadProfile::Sine {
                wavelength_m,
                amplitude_m,
            } => {
                positive("wavelength_m", *wavelength_m)?;
                finite("amplitude_m", *amplitude_m)
            }
            RoadProfile::Bump {
                length_m,
                height_m,
                start_m,
            } => {
                positive("length_m", *length_m)?;
                finite("height_m", *height_m)?;
                finite("start_m", *start_m)
            }
            RoadProfile::Step { height_m, start_m } => {
                finite("height_m", *height_m)?;
                finite("start_m", *start_m)
            }
            RoadProfile::Random(_) => Ok(()),
        }
    }
}

/// A road profile driven over at constant speed.
#[derive(Debug, Clone)]
pub struct RoadInput {
    /// The road.
    pub profile: RoadProfile,
    /// Vehicle speed V, m/s.
    pub speed_m_s: f64,
}

impl RoadInput {
    /// A road input from a speed in km/h.
    pub fn from_kmh(profile: RoadProfile, speed_kmh: f64) -> RoadInput {
        RoadInput {
            profile,
            speed_m_s: speed_kmh / 3.6,
        }
    }

    /// The road height under the tire at time `t_s`, y_g(t) = y(V·t), m.
    pub fn height_at(&self, t_s: f64) -> f64 {
        self.profile.height_m(self.speed_m_s * t_s)
    }

    /// The excitation frequency ω_e = 2πV/L_r, rad/s, of a sinusoidal road
    /// (thesis eq 3.34); `None` for the other profiles.
    pub fn excitation_rad_s(&self) -> Option<f64> {
        match self.profile {
            RoadProfile::Sine { wavelength_m, .. } => {
                Some(std::f64::consts::TAU * self.speed_m_s / wavelength_m)
            }
            _ => None,
        }
    }

    /// Checks the speed and the profile; the error names the parameter.
    pub fn validate(&self) -> Result<(), RoadError> {
        if !self.speed_m_s.is_finite() || self.speed_m_s < 0.0 {
            return Err(RoadError::Speed {
                speed_m_s: self.speed_m_s,
            });
        }
        self.profile.validate()
    }
}

/// Why a road input cannot be driven over; each names the parameter.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RoadError {
    /// A parameter is NaN or infinite.
    #[error("road {name} = {value} must be finite")]
    NotFinite {
        /// The parameter, e.g. `amplitude_m`.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A length is not positive.
    #[error("road {name} = {value} must be > 0")]
    NotPositive {
        /// The parameter, e.g. `wavelength_m`.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The speed is negative or not finite.
    #[error("road speed_m_s = {speed_m_s} must be finite and ≥ 0")]
    Speed {
        /// The speed, m/s.
        speed_m_s: f64,
    },
}

impl std::fmt::Display for RoadProfile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RoadProfile::Sine {
                wavelength_m,
                amplitude_m,
            } => write!(f, "sine, L_r = {wavelength_m} m, Y = {amplitude_m} m"),
            RoadProfile::Bump {
                length_m,
                height_m,
                start_m,
            } => write!(
                f,
                "bump, {height_m} m high, {length_m} m long, at {start_m} m"
            ),
            RoadProfile::Step { height_m, start_m } => {
                write!(f, "step, {height_m} m high, at {start_m} m")
            }
            RoadProfile::Random(r) => write!(f, "ISO 8608 class {:?}, seed {}", r.class, r.seed),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thesis_excitation_frequencies() {
        // Thesis Section 4.2.2: ω_e = 23.272 and 34.908 rad/s for L_r = 6 m
        // (printed rounded; 2π·(80/3.6)/6 = 23.2711).
        let sine = RoadProfile::Sine {
            wavelength_m: 6.0,
            amplitude_m: 0.02,
        };
        let w80 = RoadInput::from_kmh(sine.clone(), 80.0)
            .excitation_rad_s()
            .unwrap();
        let w120 = RoadInput::from_kmh(sine, 120.0).excitation_rad_s().unwrap();
        assert!((w80 - 23.272).abs() < 2e-3, "{w80}");
        assert!((w120 - 34.908).abs() < 2e-3, "{w120}");
    }

    #[test]
    fn sine_road_is_y_sin_omega_t() {
        let road = RoadInput::from_kmh(
            RoadProfile::Sine {
                wavelength_m: 6.0,
                amplitude_m: 0.02,
            },
            80.0,
        );
        let w = road.excitation_rad_s().unwrap();
        for t in [0.0, 0.013, 0.4, 2.7] {
            assert!((road.height_at(t) - 0.02 * (w * t).sin()).abs() < 1e-15);
        }
    }

    #[test]
    fn bump_and_step_shapes() {
        let bump = RoadProfile::Bump {
            length_m: 0.5,
            height_m: 0.1,
            start_m: 2.0,
        };
        assert_eq!(bump.height_m(1.99), 0.0);
        assert!((bump.height_m(2.25) - 0.1).abs() < 1e-15);
        assert!(bump.height_m(2.0).abs() < 1e-15 && bump.height_m(2.5).abs() < 1e-15);
        assert_eq!(bump.height_m(2.51), 0.0);
        let step = RoadProfile::Step {
            height_m: 0.08,
            start_m: 1.0,
        };
        assert_eq!((step.height_m(0.999), step.height_m(1.0)), (0.0, 0.08));
        assert!(
            RoadProfile::Sine {
                wavelength_m: 0.0,
                amplitude_m: 0.02
            }
            .validate()
            .unwrap_err()
            .to_string()
            .contains("wavelength_m")
        );
    }
}
