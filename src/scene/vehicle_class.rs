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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::sanity::{RIDE_FREQUENCY, WHEEL_HOP_FREQUENCY, named_warnings};

    fn names(set: &[&str]) -> Vec<&'static str> {
        let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
        let scene = crate::scene::load_embedded_thesis(&set).unwrap();
        named_warnings(&scene).into_iter().map(|(n, _)| n).collect()
    }

    /// The thesis car: ride 1.452 Hz, hop 12.8 Hz (sanity.rs). Each class's
    /// band decides, and only the frequency warnings move with the class.
    #[test]
    fn each_class_judges_the_frequencies_by_its_own_band() {
        assert!(names(&[]).is_empty());
        assert_eq!(names(&["vehicle.class=\"race\""]), vec![RIDE_FREQUENCY]);
        assert!(names(&["vehicle.class=\"off_road\""]).is_empty());
        // a 2.5 Hz ride: ride rate (2π·2.5)²·750 = 185 kN/m in series with the
        // 235 kN/m tyre, a wheel rate of 870 kN/m, the coil 4× that (MR 0.5)
        let stiff = "quarter_car.spring_rate_n_per_m=3.48e6";
        assert!(!names(&[stiff, "vehicle.class=\"race\""]).contains(&RIDE_FREQUENCY));
        assert!(names(&[stiff, "vehicle.class=\"off_road\""]).contains(&RIDE_FREQUENCY));
        assert!(!names(&[stiff]).contains(&RIDE_FREQUENCY));
        // a 7.5 Hz wheel hop (k_t / 10: √((85 + 23.5) kN/m / 49.5 kg)/2π): too low
        // for a race car, within a road car's and an off-roader's band
        let soft = "quarter_car.tire_rate_n_per_m=23500";
        let ride_too = |class: &str| names(&[soft, class]);
        assert!(ride_too("vehicle.class=\"race\"").contains(&WHEEL_HOP_FREQUENCY));
        assert!(!ride_too("vehicle.class=\"passenger\"").contains(&WHEEL_HOP_FREQUENCY));
        assert!(!ride_too("vehicle.class=\"off_road\"").contains(&WHEEL_HOP_FREQUENCY));
    }

    #[test]
    fn the_bands_are_ordered_and_the_words_round_trip() {
        for word in NAMES {
            let c = VehicleClass::parse(word).unwrap();
            assert_eq!(c.as_str(), word);
            for (lo, hi) in [c.ride_hz(), c.wheel_hop_hz()] {
                assert!(0.0 < lo && lo < hi);
            }
            assert!(c.ride_hz().1 < c.wheel_hop_hz().0 + 10.0);
        }
        assert_eq!(VehicleClass::parse("truck"), None);
    }
}
