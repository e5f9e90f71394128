//! Validation of the `double_wishbone` template: every value checked against
//! its physical constraint, converted to SI, and gathered into
//! [`WishboneScene`]. The first violated constraint is reported.

use super::error::{Checker, SceneError};
use super::raw::{self, RawWishbone};
use super::*;
use crate::dynamics::iso8608::{Iso8608Class, Iso8608Road};

/// Validates a parsed `double_wishbone` scene from `file`.
pub fn wishbone(file: &str, raw: RawWishbone) -> Result<Scene, SceneError> {
    let c = Checker { file: file.into() };
    // a unit slip in the section first: it explains what else looks wrong
    super::validate_section::link_section(&c, "links.section", &raw.links.section)?;
    let vehicle = vehicle(&c, &raw.vehicle)?;
    let speeds_kmh = speeds(&c, "vehicle.speeds_kmh", &raw.vehicle.speeds_kmh)?;
    let corner = super::validate_corner::corner(&c, &raw.hardpoints)?;
    let joints_from_hardpoints = super::validate_corner::joint_levers(&corner.corner);
    let joints = super::validate_corner::joints(
        &c,
        &joints_from_hardpoints,
        raw.joint_geometry.upper_link_angle_deg,
    )?;
    let (quarter_car, rates) = super::validate_corner::quarter_car(&c, &raw.quarter_car, &corner)?;
    let coil = raw.coil_spring.as_ref().map(|s| coil(&c, s)).transpose()?;
    let section = section(&c, "links.section", &raw.links.section)?;
    let elements_per_arm = c.count("links.elements_per_arm", raw.links.elements_per_arm, 1, 64)?;
    let (damping, damper) = super::validate_damping::wishbone(&c, &raw.damping)?;
    let stops = raw
        .stops
        .as_ref()
        .map(|s| super::validate_damping::stops(&c, s))
        .transpose()?;
    let tire_contact =
        super::validate_damping::tire_contact(&c, raw.quarter_car.tire_contact.as_deref())?;
    let link_loads = match raw.link_loads {
        raw::RawLinkLoads::Explicit { upper_n, lower_n } => LinkLoadSource::Explicit(LinkForces {
            upper_n: c.finite("link_loads.upper_n", upper_n)?,
            lower_n: c.finite("link_loads.lower_n", lower_n)?,
        }),
        raw::RawLinkLoads::Vehicle { speed_kmh } => LinkLoadSource::Vehicle {
            speed_kmh: c.within("link_loads.speed_kmh", speed_kmh, 0.0, 400.0)?,
        },
    };
    let road = road(&c, &raw.road)?;
    let simulation = simulation(&c, &raw.simulation)?;
    let view = view(&c, &raw.view)?;
    super::validate_damping::integrator_fits(
        &c,
        simulation.integrator,
        damper.is_some() || stops.is_some() || tire_contact == TireContact::Unilateral,
    )?;
    for (model, values) in &raw.reference.natural_frequencies_rad_s {
        for (i, w) in values.iter().enumerate() {
            c.positive(
                &format!("reference.natural_frequencies_rad_s.{model}[{i}]"),
                *w,
            )?;
        }
    }
    let reference = Reference {
        source: raw.reference.source,
        natural_frequencies_rad_s: raw.reference.natural_frequencies_rad_s,
        inputs_digest: raw.reference.inputs_digest,
        withheld: None,
    };
    let allowed_warnings = allowed(&c, &raw.warnings.allow)?;
    let vehicle_class = match raw.vehicle.class.as_deref() {
        None => super::vehicle_class::VehicleClass::default(),
        Some(word) => super::vehicle_class::VehicleClass::parse(word).ok_or_else(|| {
            c.error(
                "vehicle.class",
                format!(
                    "must be {}, got `{word}`",
                    super::vehicle_class::NAMES
                        .iter()
                        .map(|n| format!("`{n}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )
        })?,
    };
    let spring_rate_key = if raw.quarter_car.wheel_rate_n_per_m.is_some() {
        "quarter_car.wheel_rate_n_per_m"
    } else {
        "quarter_car.spring_rate_n_per_m"
    };
    let mut scene = WishboneScene {
        vehicle,
        speeds_kmh,
        joints,
        joints_from_hardpoints,
        corner: corner.corner,
        kinematics: corner.design,
        rates,
        quarter_car,
        coil,
        section,
        elements_per_arm,
        hardpoints: corner.hardpoints,
        drawing: corner.drawing,
        damping,
        damper,
        stops,
        tire_contact,
        link_loads,
        multibody: None,
        anti_roll_bar: None,
        vehicle_class,
        spring_rate_key,
        road,
        simulation,
        allowed_warnings,
        view,
        reference,
    };
    scene.multibody = super::validate_multibody::multibody(
        &c,
        raw.multibody.as_ref(),
        raw.quarter_car.tire_damping_n_s_per_m,
        &scene,
    )?;
    scene.anti_roll_bar =
        super::validate_anti_roll_bar::anti_roll_bar(&c, raw.anti_roll_bar.as_ref(), &scene)?;
    super::reference_digest::check(&mut scene);
    Ok(Scene {
        file: file.into(),
        title: raw.title.unwrap_or_else(|| "double wishbone".into()),
        kind: SceneKind::DoubleWishbone(Box::new(scene)),
    })
}

/// `[warnings] allow`: names of [`super::sanity::ALLOWABLE`], each once.
pub fn allowed(c: &Checker, names: &[String]) -> Result<Vec<String>, SceneError> {
    let known = super::sanity::ALLOWABLE;
    for (i, n) in names.iter().enumerate() {
        if !known.contains(&n.as_str()) {
            let hint = super::suggest::nearest(n, known.iter().copied())
                .map(|s| format!("did you mean `{s}`? "))
                .unwrap_or_default();
            return Err(c.error(
                &format!("warnings.allow[{i}]"),
                format!(
                    "`{n}` is not a warning that can be allowed: {hint}expected one of {}",
                    known
                        .iter()
                        .map(|k| format!("`{k}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ));
        }
        if names[..i].contains(n) {
            return Err(c.error(
                &format!("warnings.allow[{i}]"),
                format!("`{n}` is given twice"),
            ));
        }
    }
    Ok(names.to_vec())
}

fn vehicle(c: &Checker, v: &raw::RawVehicle) -> Result<Vehicle, SceneError> {
    let k = |name: &str| format!("vehicle.{name}");
    let out = Vehicle {
        mass_kg: c.positive(&k("mass_kg"), v.mass_kg)?,
        gravity_m_s2: c.positive(&k("gravity_m_s2"), v.gravity_m_s2)?,
        width_m: c.positive(&k("width_m"), v.width_m)?,
        track_m: c.positive(&k("track_m"), v.track_m)?,
        height_m: c.positive(&k("height_m"), v.height_m)?,
        cg_height_m: c.positive(&k("cg_height_m"), v.cg_height_m)?,
        wheelbase_m: c.positive(&k("wheelbase_m"), v.wheelbase_m)?,
        cg_to_front_axle_m: c.positive(&k("cg_to_front_axle_m"), v.cg_to_front_axle_m)?,
        cg_to_rear_axle_m: c.positive(&k("cg_to_rear_axle_m"), v.cg_to_rear_axle_m)?,
        friction: c.within(&k("tire_road_friction"), v.tire_road_friction, 0.0, 2.0)?,
        curve_radius_m: c.positive(&k("curve_radius_m"), v.curve_radius_m)?,
        grade_rad: c.angle_deg(&k("downhill_grade_deg"), v.downhill_grade_deg, 45.0)?,
        bank_rad: c.angle_deg(&k("bank_angle_deg"), v.bank_angle_deg, 45.0)?,
        rolling_resistance: c.within(&k("rolling_resistance"), v.rolling_resistance, 0.0, 1.0)?,
        drag_coefficient: c.within(&k("drag_coefficient"), v.drag_coefficient, 0.0, 3.0)?,
        air_density_kg_m3: c.non_negative(&k("air_density_kg_m3"), v.air_density_kg_m3)?,
        frontal_area_fraction: c.within(
            &k("frontal_area_fraction"),
            v.frontal_area_fraction,
            0.0,
            1.0,
        )?,
        braking_deceleration_m_s2: c
            .non_negative(&k("braking_deceleration_m_s2"), v.braking_deceleration_m_s2)?,
    };
    let sum = out.cg_to_front_axle_m + out.cg_to_rear_axle_m;
    if (sum - out.wheelbase_m).abs() > 1e-6 * out.wheelbase_m {
        return Err(c.error(
            &k("wheelbase_m"),
            format!(
                "must equal cg_to_front_axle_m + cg_to_rear_axle_m = {sum} m, got {} m",
                out.wheelbase_m
            ),
        ));
    }
    Ok(out)
}

/// The highest speed any command takes, km/h.
pub const MAX_SPEED_KMH: f64 = 400.0;

/// Speeds in km/h: at least one, each in (0, 400].
pub fn speeds(c: &Checker, key: &str, values: &[f64]) -> Result<Vec<f64>, SceneError> {
    if values.is_empty() {
        return Err(c.error(key, "must list at least one speed"));
    }
    values
        .iter()
        .enumerate()
        .map(|(i, &v)| {
            let key = format!("{key}[{i}]");
            let v = c.finite(&key, v)?;
            if values[..i].contains(&v) {
                Err(c.error(&key, format!("{v} km/h is listed twice")))
            } else if v > 0.0 && v <= MAX_SPEED_KMH {
                Ok(v)
            } else {
                Err(c.error(&key, format!("must lie in (0, {MAX_SPEED_KMH}], got {v}")))
            }
        })
        .collect()
}

fn coil(c: &Checker, s: &raw::RawCoilSpring) -> Result<CoilSpring, SceneError> {
    Ok(CoilSpring {
        wire_diameter_m: c.positive("coil_spring.wire_diameter_m", s.wire_diameter_m)?,
        shear_modulus_pa: c.positive("coil_spring.shear_modulus_pa", s.shear_modulus_pa)?,
        active_coils: c.positive("coil_spring.active_coils", s.active_coils)?,
        coil_radius_m: c.positive("coil_spring.coil_radius_m", s.coil_radius_m)?,
    })
}

/// A member section; all four values > 0, density ≥ 0.
pub fn section(c: &Checker, key: &str, s: &raw::RawSection) -> Result<Section, SceneError> {
    Ok(Section {
        youngs_modulus_pa: c.positive(&format!("{key}.youngs_modulus_pa"), s.youngs_modulus_pa)?,
        area_m2: c.positive(&format!("{key}.area_m2"), s.area_m2)?,
        second_moment_m4: c.positive(&format!("{key}.second_moment_m4"), s.second_moment_m4)?,
        density_kg_m3: c.non_negative(&format!("{key}.density_kg_m3"), s.density_kg_m3)?,
    })
}

/// Rayleigh damping of a frame scene ([`super::validate_damping::rayleigh`]).
pub fn damping(c: &Checker, key: &str, d: &raw::RawDamping) -> Result<DampingSpec, SceneError> {
    super::validate_damping::rayleigh(c, key, d)
}

fn road(c: &Checker, r: &raw::RawRoad) -> Result<RoadProfile, SceneError> {
    Ok(match *r {
        raw::RawRoad::Sine {
            wavelength_m,
            amplitude_m,
        } => RoadProfile::Sine {
            wavelength_m: c.positive("road.wavelength_m", wavelength_m)?,
            amplitude_m: c.within("road.amplitude_m", amplitude_m, 0.0, 1.0)?,
        },
        raw::RawRoad::Bump {
            length_m,
            height_m,
            start_m,
        } => RoadProfile::Bump {
            length_m: c.positive("road.length_m", length_m)?,
            height_m: c.within("road.height_m", height_m, -1.0, 1.0)?,
            start_m: c.non_negative("road.start_m", start_m)?,
        },
        raw::RawRoad::Step { height_m, start_m } => RoadProfile::Step {
            height_m: c.within("road.height_m", height_m, -1.0, 1.0)?,
            start_m: c.non_negative("road.start_m", start_m)?,
        },
        raw::RawRoad::Iso8608 { ref class, seed } => {
            let class = Iso8608Class::from_letter(class).ok_or_else(|| {
                c.error("road.class", format!("must be one of A–H, got `{class}`"))
            })?;
            RoadProfile::Random(Iso8608Road::new(class, seed))
        }
    })
}

/// Simulated time when `simulation.duration_s` is left out (sine and random roads), s.
pub const DEFAULT_DURATION_S: f64 = 5.0;
/// The largest simulated time accepted, s.
pub const MAX_DURATION_S: f64 = 3600.0;
/// The largest output rate accepted, Hz.
pub const MAX_OUTPUT_HZ: f64 = 100_000.0;
/// The largest number of output samples one run may produce.
pub const MAX_OUTPUT_SAMPLES: f64 = 10_000_000.0;

/// Checks duration, output rate and their product.
pub fn time_grid(
    c: &Checker,
    duration_key: &str,
    duration_s: f64,
    rate_key: &str,
    output_hz: f64,
) -> Result<(), SceneError> {
    c.within(duration_key, duration_s, 1e-6, MAX_DURATION_S)?;
    c.within(rate_key, output_hz, 1e-3, MAX_OUTPUT_HZ)?;
    let samples = duration_s * output_hz;
    if samples > MAX_OUTPUT_SAMPLES {
        return Err(c.error(rate_key, format!("{duration_s} s at {output_hz} Hz is {samples:.0} samples, more than {MAX_OUTPUT_SAMPLES:.0}")));
    }
    Ok(())
}

fn simulation(c: &Checker, s: &raw::RawSimulation) -> Result<SimulationSettings, SceneError> {
    time_grid(
        c,
        "simulation.duration_s",
        s.duration_s.unwrap_or(DEFAULT_DURATION_S),
        "simulation.output_hz",
        s.output_hz,
    )?;
    let integrator = IntegratorKind::parse(&s.integrator).ok_or_else(|| {
        c.error(
            "simulation.integrator",
            format!(
                "must be `exact`, `rk45` or `newmark`, got `{}` (or `auto`, which picks one per model)",
                s.integrator
            ),
        )
    })?;
    Ok(SimulationSettings {
        duration_s: s.duration_s.unwrap_or(DEFAULT_DURATION_S),
        duration_auto: s.duration_s.is_none(),
        output_hz: s.output_hz,
        integrator,
        relative_tolerance: c.within(
            "simulation.relative_tolerance",
            s.relative_tolerance,
            1e-14,
            1e-1,
        )?,
        absolute_tolerance: c.within(
            "simulation.absolute_tolerance",
            s.absolute_tolerance,
            1e-20,
            1.0,
        )?,
        max_steps: c.count("simulation.max_steps", s.max_steps, 1, 1_000_000_000)?,
    })
}

/// Viewer settings.
pub fn view(c: &Checker, v: &raw::RawView) -> Result<ViewSettings, SceneError> {
    Ok(ViewSettings {
        magnification: c.within("view.magnification", v.magnification, 0.0, 1.0e6)?,
        mode_cycles: c.within("view.mode_cycles", v.mode_cycles, 0.25, 100.0)?,
        mode_period_s: c.within("view.mode_period_s", v.mode_period_s, 0.05, 60.0)?,
        model_spacing_m: c.within("view.model_spacing_m", v.model_spacing_m, 0.0, 100.0)?,
        frame_hz: c.within("view.frame_hz", v.frame_hz, 1.0, 1000.0)?,
        plot_hz: c.within("view.plot_hz", v.plot_hz, 1.0, 100_000.0)?,
        modes_per_model: c.count("view.modes_per_model", v.modes_per_model, 1, 100)?,
    })
}
