//! The quarter-car output quantities (thesis Figures 4.1–4.12) as one type:
//! each [`Channel`] knows its key, its SI unit and its title, so that the
//! time response's CSV columns and JSON keys, the frequency response's
//! channels, the speed map's columns and the viewer's plots name a quantity
//! the same way. Suspension deflection (compression positive) is the one
//! name of the spring/damper's relative travel.

/// One output quantity of a quarter-car model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Channel {
    /// Road input y_g, m.
    Road,
    /// Body (sprung mass) vertical displacement, m, up positive.
    BodyDisplacement,
    /// Body vertical velocity, m/s.
    BodyVelocity,
    /// Body vertical acceleration, m/s².
    BodyAcceleration,
    /// Wheel (unsprung mass) vertical displacement, m, up positive.
    WheelDisplacement,
    /// Suspension deflection, m, compression positive.
    SuspensionDeflection,
    /// Dynamic tire force k_t·(y_g − q_wheel), N, compression positive.
    TireForce,
}

impl Channel {
    /// The time response's channels after `time_s`, in CSV column order.
    pub const TIME_RESPONSE: [Channel; 7] = [
        Channel::Road,
        Channel::BodyDisplacement,
        Channel::BodyVelocity,
        Channel::BodyAcceleration,
        Channel::WheelDisplacement,
        Channel::SuspensionDeflection,
        Channel::TireForce,
    ];

    /// The channels of the frequency response and the speed map, in order.
    pub const FREQUENCY_RESPONSE: [Channel; 5] = [
        Channel::BodyDisplacement,
        Channel::WheelDisplacement,
        Channel::BodyAcceleration,
        Channel::SuspensionDeflection,
        Channel::TireForce,
    ];

    /// The channels of the `simulate` summary (amplitudes, peaks, steady
    /// state), in JSON order.
    pub const SUMMARY: [Channel; 6] = [
        Channel::BodyDisplacement,
        Channel::BodyVelocity,
        Channel::BodyAcceleration,
        Channel::WheelDisplacement,
        Channel::SuspensionDeflection,
        Channel::TireForce,
    ];

    /// The quantity's key without unit: `body_displacement` (frequency
    /// response channels, viewer paths).
    pub const fn key(self) -> &'static str {
        match self {
            Channel::Road => "road",
            Channel::BodyDisplacement => "body_displacement",
            Channel::BodyVelocity => "body_velocity",
            Channel::BodyAcceleration => "body_acceleration",
            Channel::WheelDisplacement => "wheel_displacement",
            Channel::SuspensionDeflection => "suspension_deflection",
            Channel::TireForce => "tire_force",
        }
    }

    /// The key with its unit: `body_displacement_m` (time response CSV
    /// columns, `simulate` and `speed-map` JSON keys).
    pub const fn column(self) -> &'static str {
        match self {
            Channel::Road => "road_m",
            Channel::BodyDisplacement => "body_displacement_m",
            Channel::BodyVelocity => "body_velocity_m_s",
            Channel::BodyAcceleration => "body_acceleration_m_s2",
            Channel::WheelDisplacement => "wheel_displacement_m",
            Channel::SuspensionDeflection => "suspension_deflection_m",
            Channel::TireForce => "tire_force_n",
        }
    }

    /// The SI unit: `m`, `m/s`, `m/s²`, `N`.
    pub const fn unit(self) -> &'static str {
        match self {
            Channel::Road
            | Channel::BodyDisplacement
            | Channel::WheelDisplacement
            | Channel::SuspensionDeflection => "m",
            Channel::BodyVelocity => "m/s",
            Channel::BodyAcceleration => "m/s²",
            Channel::TireForce => "N",
        }
    }

    /// The unit per metre of road amplitude (frequency response): `m/m`,
    /// `(m/s²)/m`, `N/m`.
    pub const fn unit_per_road_m(self) -> &'static str {
        match self {
            Channel::Road
            | Channel::BodyDisplacement
            | Channel::WheelDisplacement
            | Channel::SuspensionDeflection => "m/m",
            Channel::BodyVelocity => "(m/s)/m",
            Channel::BodyAcceleration => "(m/s²)/m",
            Channel::TireForce => "N/m",
        }
    }

    /// The title in words: `Body displacement`, `Dynamic tire force`.
    pub const fn title(self) -> &'static str {
        match self {
            Channel::Road => "Road",
            Channel::BodyDisplacement => "Body displacement",
            Channel::BodyVelocity => "Body velocity",
            Channel::BodyAcceleration => "Body acceleration",
            Channel::WheelDisplacement => "Wheel displacement",
            Channel::SuspensionDeflection => "Suspension deflection",
            Channel::TireForce => "Dynamic tire force",
        }
    }

    /// The sign convention where it is not "up positive": `compression +`.
    pub const fn sign(self) -> Option<&'static str> {
        match self {
            Channel::SuspensionDeflection | Channel::TireForce => Some("compression +"),
            _ => None,
        }
    }

    /// The channel whose [`column`](Channel::column) is `name`.
    pub fn from_column(name: &str) -> Option<Channel> {
        Channel::TIME_RESPONSE
            .into_iter()
            .find(|c| c.column() == name)
    }
}

impl std::fmt::Display for Channel {
    /// Writes the [`column`](Channel::column).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.column())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every column is the key followed by the unit in ASCII, and every
    /// key, column and title is distinct.
    #[test]
    fn columns_are_keys_with_units_and_all_names_distinct() {
        for c in Channel::TIME_RESPONSE {
            let suffix = match c.unit() {
                "m" => "_m",
                "m/s" => "_m_s",
                "m/s²" => "_m_s2",
                "N" => "_n",
                u => panic!("unit {u}"),
            };
            assert_eq!(c.column(), format!("{}{suffix}", c.key()));
            assert_eq!(Channel::from_column(c.column()), Some(c));
        }
        for f in [Channel::key, Channel::column, Channel::title] {
            let mut names: Vec<_> = Channel::TIME_RESPONSE.into_iter().map(f).collect();
            names.sort();
            names.dedup();
            assert_eq!(names.len(), Channel::TIME_RESPONSE.len());
        }
    }
}
