//! The closed-form steady state of the rigid 2-DOF quarter car (thesis eqs
//! 3.30–3.33 with Rayleigh damping C = a₁M + a₂K), derived by hand in
//! docs/derivations.md ("Steady state of the 2-DOF model under a sine road"):
//! the independent source the frequency response and the time integrators
//! are checked against. Its data (Table 4.4, the a₁, a₂ of Section 4.2, the
//! road of Section 4.2.2) are read from the embedded thesis scene, the one
//! place they are written.

use nalgebra::Complex;
use std::sync::OnceLock;
use wishbone::dynamics::road::RoadProfile;
use wishbone::scene::{SceneKind, load_embedded_thesis};

/// The data the closed form needs, SI.
pub struct Data {
    /// m_c, kg.
    pub mc_kg: f64,
    /// m_t, kg.
    pub mt_kg: f64,
    /// k, N/m.
    pub k_n_m: f64,
    /// k_t, N/m.
    pub kt_n_m: f64,
    /// a₁, 1/s.
    pub a1_per_s: f64,
    /// a₂, s.
    pub a2_s: f64,
    /// L_r, m.
    pub wavelength_m: f64,
    /// Y, m.
    pub amplitude_m: f64,
}

/// The thesis scene's data, read once.
pub fn data() -> &'static Data {
    static DATA: OnceLock<Data> = OnceLock::new();
    DATA.get_or_init(|| {
        let scene = load_embedded_thesis(&[]).unwrap();
        let SceneKind::DoubleWishbone(s) = scene.kind else {
            panic!("the thesis scene is a double wishbone")
        };
        let RoadProfile::Sine {
            wavelength_m,
            amplitude_m,
        } = s.road
        else {
            panic!("the thesis road is a sine")
        };
        let damping = s.damping.explicit.expect("explicit a₁, a₂");
        let qc = s.quarter_car;
        assert!(
            (qc.spring_seat_fraction - 0.5).abs() < 1e-12,
            "the closed form has the seat in the middle, got {}",
            qc.spring_seat_fraction
        );
        Data {
            mc_kg: qc.body_mass_kg,
            mt_kg: qc.wheel_mass_kg,
            k_n_m: qc.spring_rate_n_per_m,
            kt_n_m: qc.tire_rate_n_per_m,
            a1_per_s: damping.a1_per_s,
            a2_s: damping.a2_s,
            wavelength_m,
            amplitude_m,
        }
    })
}

/// ω_e = 2πV/L_r (eq 3.34) of the thesis road at `speed_kmh`, rad/s.
pub fn excitation_rad_s(speed_kmh: f64) -> f64 {
    2.0 * std::f64::consts::PI * (speed_kmh / 3.6) / data().wavelength_m
}

/// The 2-DOF quarter car of eqs 3.30–3.33 by hand. The spring sits at the
/// middle of the lower arm, so it sees (v₃ − v₁)/2 and acts on the body and
/// the wheel with k/4. With z = K − ω²M + iω(a₁M + a₂K) and the road force
/// k_t·Y on the wheel, Cramer's rule gives
/// X_body = −z₁₂ k_t / det z, X_wheel = z₁₁ k_t / det z.
/// Returns (body, wheel, body acceleration, deflection, tire force) per metre.
pub fn closed_form(omega: f64) -> [Complex<f64>; 5] {
    let d = data();
    let (mc, mt, kt, a1, a2) = (d.mc_kg, d.mt_kg, d.kt_n_m, d.a1_per_s, d.a2_s);
    let k4 = d.k_n_m / 4.0;
    let i = Complex::new(0.0, 1.0);
    let z11 = k4 - omega * omega * mc + i * omega * (a1 * mc + a2 * k4);
    let z12 = Complex::new(-k4, 0.0) + i * omega * (-a2 * k4);
    let z22 = k4 + kt - omega * omega * mt + i * omega * (a1 * mt + a2 * (k4 + kt));
    let det = z11 * z22 - z12 * z12;
    let body = -z12 * kt / det;
    let wheel = z11 * kt / det;
    [
        body,
        wheel,
        -body * omega * omega,
        (wheel - body) * 0.5,
        (Complex::new(1.0, 0.0) - wheel) * kt,
    ]
}
