//! `[vehicle] class`: the kind of car, which sets the ranges of the
//! ride-frequency and wheel-hop sanity warnings ([`super::sanity`]). The
//! ranges are wide bands around the values the references quote for each
//! kind (scenes/README.md cites them): a frequency outside its band is more
//! likely a slip than a design.

/// The kinds of car.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum VehicleClass {
    /// Road cars: ride about 1–1.5 Hz, wheel hop 10–15 Hz (Gillespie, ch. 5).
    #[default]
    Passenger,
    /// Race cars: ride 2–5 Hz (stiff springs, aerodynamic platform control;
    /// Milliken, Race Car Vehicle Dynamics, ch. 16).
    Race,
    /// Off-road vehicles: soft, long-travel suspension, heavy wheels.
    OffRoad,
}

/// The scene words, in the order they are listed.
pub const NAMES: [&str; 3] = ["passenger", "race", "off_road"];

impl VehicleClass {
    /// From the scene word.
    pub fn parse(word: &str) -> Option<VehicleClass> {
        match word {
            "passenger" => Some(VehicleClass::Passenger),
            "race" => Some(VehicleClass::Race),
            "off_road" => Some(VehicleClass::OffRoad),
            _ => None,
        }
    }

    /// The scene word.
    pub fn as_str(self) -> &'static str {
        match self {
            VehicleClass::Passenger => "passenger",
            VehicleClass::Race => "race",
            VehicleClass::OffRoad => "off_road",
        }
    }

    /// The ride (body-mode) frequencies that pass without a warning, Hz.
    pub fn ride_hz(self) -> (f64, f64) {
        match self {
            VehicleClass::Passenger => (0.5, 3.0),
            VehicleClass::Race => (2.0, 5.0),
            VehicleClass::OffRoad => (0.5, 2.0),
        }
    }

    /// The wheel-hop frequencies that pass without a warning, Hz.
    pub fn wheel_hop_hz(self) -> (f64, f64) {
        match self {
            VehicleClass::Passenger => (5.0, 25.0),
            VehicleClass::Race => (8.0, 35.0),
            VehicleClass::OffRoad => (3.0, 15.0),
        }
    }
}
