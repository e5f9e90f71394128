//! The closed-form steady state of the rigid 2-DOF quarter car (thesis eqs
//! 3.30–3.33 with Rayleigh damping C = a₁M + a₂K), derived by hand: the
//! independent source the frequency response and the time integrators are
//! checked against.

use nalgebra::Complex;

/// Thesis Table 4.4 and Section 4.2 (the embedded scene's values).
pub const MC_KG: f64 = 750.0;
pub const MT_KG: f64 = 50.0;
pub const K_N_M: f64 = 340e3;
pub const KT_N_M: f64 = 235e3;
pub const A1_PER_S: f64 = 3.236;
pub const A2_S: f64 = 0.0045;
/// The road of Section 4.2.2.
pub const WAVELENGTH_M: f64 = 6.0;
pub const AMPLITUDE_M: f64 = 0.02;

/// The 2-DOF quarter car of eqs 3.30–3.33 by hand. The spring sits at the
/// middle of the lower arm, so it sees (v₃ − v₁)/2 and acts on the body and
/// the wheel with k/4. With z = K − ω²M + iω(a₁M + a₂K) and the road force
/// k_t·Y on the wheel, Cramer's rule gives
/// X_body = −z₁₂ k_t / det z, X_wheel = z₁₁ k_t / det z.
/// Returns (body, wheel, body acceleration, deflection, tire force) per metre.
pub fn closed_form(omega: f64) -> [Complex<f64>; 5] {
    let k4 = K_N_M / 4.0;
    let i = Complex::new(0.0, 1.0);
    let z11 = k4 - omega * omega * MC_KG + i * omega * (A1_PER_S * MC_KG + A2_S * k4);
    let z12 = Complex::new(-k4, 0.0) + i * omega * (-A2_S * k4);
    let z22 =
        k4 + KT_N_M - omega * omega * MT_KG + i * omega * (A1_PER_S * MT_KG + A2_S * (k4 + KT_N_M));
    let det = z11 * z22 - z12 * z12;
    let body = -z12 * KT_N_M / det;
    let wheel = z11 * KT_N_M / det;
    [
        body,
        wheel,
        -body * omega * omega,
        (wheel - body) * 0.5,
        (Complex::new(1.0, 0.0) - wheel) * KT_N_M,
    ]
}
