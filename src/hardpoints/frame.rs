//! Frames and length units of hardpoint files, and their conversion to the
//! scene's: ISO 8855 (x forward, y left, z up; ISO 8855:2011 §2.10, the
//! vehicle axis system) in metres. A source frame differs from ISO 8855 by
//! the sense of each axis: Adams/Car's global frame has x rearward, y right,
//! z up (a half turn about z); CAD and OptimumK-style tables vary, so the
//! user says (`--frame x-rearward,y-right,z-up`). Units: m, mm, cm, in, ft
//! (1 in = 25.4 mm exactly, 1 ft = 12 in).

/// The sense of one source axis against ISO 8855's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sense {
    /// Along ISO 8855's axis (x forward, y left, z up).
    Same,
    /// Against it (x rearward, y right, z down).
    Flipped,
}

impl Sense {
    /// +1 or −1.
    pub fn sign(self) -> f64 {
        match self {
            Sense::Same => 1.0,
            Sense::Flipped => -1.0,
        }
    }
}

/// A source frame: the sense of its x, y and z against ISO 8855's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Frame {
    /// x forward (`Same`) or rearward.
    pub x: Sense,
    /// y left (`Same`) or right.
    pub y: Sense,
    /// z up (`Same`) or down.
    pub z: Sense,
}

impl Frame {
    /// ISO 8855: x forward, y left, z up.
    pub const ISO: Frame = Frame {
        x: Sense::Same,
        y: Sense::Same,
        z: Sense::Same,
    };
    /// Adams/Car's global frame: x rearward, y right, z up.
    pub const ADAMS: Frame = Frame {
        x: Sense::Flipped,
        y: Sense::Flipped,
        z: Sense::Same,
    };

    /// Parses `x-rearward,y-right[,z-up]`: each axis once, in any order;
    /// an axis left out is ISO 8855's (x-forward, y-left, z-up).
    pub fn parse(text: &str) -> Result<Frame, String> {
        let mut f = Frame::ISO;
        let mut seen = [false; 3];
        for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let (axis, sense) = match part.to_ascii_lowercase().as_str() {
                "x-forward" => (0, Sense::Same),
                "x-rearward" | "x-backward" => (0, Sense::Flipped),
                "y-left" => (1, Sense::Same),
                "y-right" => (1, Sense::Flipped),
                "z-up" => (2, Sense::Same),
                "z-down" => (2, Sense::Flipped),
                _ => {
                    return Err(format!(
                        "`{part}` is not an axis: say each of x-forward|x-rearward, y-left|y-right, z-up|z-down, e.g. --frame x-rearward,y-right,z-up"
                    ));
                }
            };
            if seen[axis] {
                return Err(format!(
                    "`{part}`: the {} axis is given twice",
                    ["x", "y", "z"][axis]
                ));
            }
            seen[axis] = true;
            match axis {
                0 => f.x = sense,
                1 => f.y = sense,
                _ => f.z = sense,
            }
        }
        if !seen.iter().any(|s| *s) {
            return Err("empty: say e.g. --frame x-rearward,y-right,z-up".into());
        }
        Ok(f)
    }

    /// `x-rearward,y-right,z-up`.
    pub fn name(&self) -> String {
        format!(
            "{},{},{}",
            if self.x == Sense::Same {
                "x-forward"
            } else {
                "x-rearward"
            },
            if self.y == Sense::Same {
                "y-left"
            } else {
                "y-right"
            },
            if self.z == Sense::Same {
                "z-up"
            } else {
                "z-down"
            }
        )
    }

    /// A point of this frame in `units` as ISO 8855 metres.
    pub fn to_iso(&self, p: [f64; 3], units: Units) -> [f64; 3] {
        [
            self.x.sign() * units.to_metres(p[0]),
            self.y.sign() * units.to_metres(p[1]),
            self.z.sign() * units.to_metres(p[2]),
        ]
    }

    /// An ISO 8855 point in metres as this frame's in `units`.
    pub fn from_iso(&self, p: [f64; 3], units: Units) -> [f64; 3] {
        [
            self.x.sign() * units.from_metres(p[0]),
            self.y.sign() * units.from_metres(p[1]),
            self.z.sign() * units.from_metres(p[2]),
        ]
    }
}

/// A length unit of a source file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Units {
    /// Metres.
    M,
    /// Millimetres.
    Mm,
    /// Centimetres.
    Cm,
    /// Inches (25.4 mm).
    In,
    /// Feet (304.8 mm).
    Ft,
}

impl Units {
    /// Parses `m`, `mm`, `cm`, `in`, `ft` and Adams' spellings
    /// (`meter`, `millimeter`, `inch`, `foot`, plurals, `-re`).
    pub fn parse(text: &str) -> Result<Units, String> {
        let t = text.trim().trim_matches(['\'', '"']).to_ascii_lowercase();
        Ok(match t.as_str() {
            "m" | "meter" | "meters" | "metre" | "metres" => Units::M,
            "mm" | "millimeter" | "millimeters" | "millimetre" | "millimetres" => Units::Mm,
            "cm" | "centimeter" | "centimeters" | "centimetre" | "centimetres" => Units::Cm,
            "in" | "inch" | "inches" => Units::In,
            "ft" | "foot" | "feet" => Units::Ft,
            _ => {
                return Err(format!(
                    "`{}` is not a length unit: expected m, mm, cm, in or ft",
                    text.trim().trim_matches(['\'', '"'])
                ));
            }
        })
    }

    /// Metres per unit.
    pub fn metres_per_unit(self) -> f64 {
        match self {
            Units::M => 1.0,
            Units::Mm => 1e-3,
            Units::Cm => 1e-2,
            Units::In => 0.0254,
            Units::Ft => 0.3048,
        }
    }

    /// A length in this unit in metres (dividing by 1000 for mm, so that
    /// 200 mm is 0.2 m to the last bit).
    pub fn to_metres(self, v: f64) -> f64 {
        match self {
            Units::M => v,
            Units::Mm => v / 1e3,
            Units::Cm => v / 1e2,
            Units::In => v * 0.0254,
            Units::Ft => v * 0.3048,
        }
    }

    /// A length in metres in this unit. Divides by the exact factor where
    /// it is not a power of ten.
    pub fn from_metres(self, v: f64) -> f64 {
        match self {
            Units::M => v,
            Units::Mm => v * 1e3,
            Units::Cm => v * 1e2,
            Units::In => v / 0.0254,
            Units::Ft => v / 0.3048,
        }
    }

    /// The short name: `mm`.
    pub fn name(self) -> &'static str {
        match self {
            Units::M => "m",
            Units::Mm => "mm",
            Units::Cm => "cm",
            Units::In => "in",
            Units::Ft => "ft",
        }
    }

    /// Adams' `[UNITS] LENGTH` spelling.
    pub fn adams_name(self) -> &'static str {
        match self {
            Units::M => "meter",
            Units::Mm => "mm",
            Units::Cm => "cm",
            Units::In => "inch",
            Units::Ft => "foot",
        }
    }

    /// Decimals that keep 1e-10 m.
    pub fn decimals(self) -> usize {
        match self {
            Units::M => 10,
            Units::Mm => 7,
            Units::Cm => 8,
            Units::In | Units::Ft => 10,
        }
    }
}

/// A length given on the command line: a number with an optional unit
/// (`-105`, `-105mm`, `-0.105m`, `-4.1in`); a bare number is in `default`.
/// Returns metres.
pub fn parse_length(text: &str, default: Units) -> Result<f64, String> {
    let t = text.trim();
    let split = t
        .find(|c: char| c.is_ascii_alphabetic() && c != 'e' && c != 'E')
        .unwrap_or(t.len());
    let (num, unit) = t.split_at(split);
    let units = if unit.is_empty() {
        default
    } else {
        Units::parse(unit)?
    };
    let v: f64 = num.trim().parse().map_err(|_| {
        format!("`{t}` is not a length: give a number with an optional unit, e.g. -105mm")
    })?;
    if !v.is_finite() {
        return Err(format!("`{t}` is not a finite length"));
    }
    Ok(units.to_metres(v))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn adams_to_iso_by_hand() {
        // Adams: 200 mm behind the origin, 400 mm to the right, 150 mm up →
        // ISO: x = −0.2 m (behind), y = −0.4 m (right), z = 0.15 m
        let iso = Frame::ADAMS.to_iso([200.0, 400.0, 150.0], Units::Mm);
        assert_eq!(iso, [-0.2, -0.4, 0.15]);
        // a left front pivot of an Adams file: x = −200 (ahead), y = −400 (left)
        assert_eq!(
            Frame::ADAMS.to_iso([-200.0, -400.0, 150.0], Units::Mm),
            [0.2, 0.4, 0.15]
        );
        assert_eq!(
            Frame::ADAMS.from_iso([0.2, 0.4, 0.15], Units::Mm),
            [-200.0, -400.0, 150.0]
        );
        // inches: 10 in = 0.254 m
        let p = Frame::ISO.to_iso([10.0, 0.0, -1.0], Units::In);
        assert!((p[0] - 0.254).abs() < 1e-15 && (p[2] + 0.0254).abs() < 1e-15);
    }

    #[test]
    fn frames_parse_and_name() {
        assert_eq!(Frame::parse("x-rearward,y-right").unwrap(), Frame::ADAMS);
        assert_eq!(Frame::parse("z-up, y-left, x-forward").unwrap(), Frame::ISO);
        assert_eq!(Frame::ADAMS.name(), "x-rearward,y-right,z-up");
        assert!(
            Frame::parse("x-rearward,x-forward")
                .unwrap_err()
                .contains("twice")
        );
        assert!(
            Frame::parse("x-back")
                .unwrap_err()
                .contains("x-forward|x-rearward")
        );
        assert!(Frame::parse("").is_err());
    }

    #[test]
    fn units_and_lengths_parse() {
        assert_eq!(Units::parse("'millimeter'").unwrap(), Units::Mm);
        assert_eq!(Units::parse("inch").unwrap(), Units::In);
        assert!(
            Units::parse("furlong")
                .unwrap_err()
                .contains("not a length unit")
        );
        assert_eq!(parse_length("-105", Units::Mm).unwrap(), -0.105);
        assert_eq!(parse_length("-105mm", Units::M).unwrap(), -0.105);
        assert_eq!(parse_length("0.3 m", Units::Mm).unwrap(), 0.3);
        assert_eq!(parse_length("1e2mm", Units::M).unwrap(), 0.1);
        assert!(parse_length("low", Units::M).is_err());
    }

    #[test]
    fn conversion_there_and_back_is_the_identity() {
        for u in [Units::M, Units::Mm, Units::Cm, Units::In, Units::Ft] {
            let p = [0.123456789, -0.75, 0.3160000001];
            let back = Frame::ADAMS.to_iso(Frame::ADAMS.from_iso(p, u), u);
            for i in 0..3 {
                assert!((back[i] - p[i]).abs() < 1e-15, "{u:?}");
            }
        }
    }
}
