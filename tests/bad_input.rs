//! Bad input: every broken scene, override and flag ends the real binary with
//! exit code 2 and one line `error: FILE: KEY: PROBLEM` (no panic), and
//! writes nothing. The corpus is `tests/bad_scenes/*.toml` (small frame
//! scenes, each with a comment saying what is wrong) plus `--set` and flag
//! cases on `scenes/thesis.toml` and the reference frames.

use crate::util::{repo_root, run_in, scene_path};
use std::path::PathBuf;

/// Which scene a case reads.
#[derive(Debug, Clone, Copy)]
enum Scene {
    /// `tests/bad_scenes/NAME.toml`.
    Bad(&'static str),
    /// `scenes/NAME` (a good scene, broken by the case's flags).
    Good(&'static str),
    /// No scene argument: the embedded thesis scene.
    Embedded,
    /// A path that does not exist.
    Missing,
    /// A directory given as the scene.
    Directory,
}

impl Scene {
    fn path(self) -> Option<PathBuf> {
        match self {
            Scene::Bad(name) => Some(
                repo_root()
                    .join("tests/bad_scenes")
                    .join(format!("{name}.toml")),
            ),
            Scene::Good(name) => Some(scene_path(name)),
            Scene::Embedded => None,
            Scene::Missing => Some(repo_root().join("tests/bad_scenes/no_such_scene.toml")),
            Scene::Directory => Some(repo_root().join("tests/bad_scenes")),
        }
    }

    /// The name the error must give the file.
    fn file_name(self) -> String {
        self.path()
            .map(|p| p.display().to_string())
            .unwrap_or_else(|| "<embedded scenes/thesis.toml>".into())
    }
}

/// One bad input.
struct Case {
    /// The command (`modes`, `loads`, `simulate`, `kinematics`, `optimize`).
    command: &'static str,
    scene: Scene,
    /// Further arguments (`--set k=v`, flags).
    args: &'static [&'static str],
    /// The key path the message must name (`""`: the whole file).
    key: &'static str,
    /// A substring of the violated constraint.
    problem: &'static str,
}

const fn bad(name: &'static str, key: &'static str, problem: &'static str) -> Case {
    Case {
        command: "modes",
        scene: Scene::Bad(name),
        args: &[],
        key,
        problem,
    }
}

const fn thesis(
    command: &'static str,
    args: &'static [&'static str],
    key: &'static str,
    problem: &'static str,
) -> Case {
    Case {
        command,
        scene: Scene::Good("thesis.toml"),
        args,
        key,
        problem,
    }
}

/// A `kinematics` case on `scenes/passenger_car_arb.toml` (the anti-roll bar).
const fn arb(args: &'static [&'static str], key: &'static str, problem: &'static str) -> Case {
    Case {
        command: "kinematics",
        scene: Scene::Good("passenger_car_arb.toml"),
        args,
        key,
        problem,
    }
}

const CASES: &[Case] = &[
    // --- malformed files ------------------------------------------------
    bad("malformed_toml", "", "not valid TOML at line 5"),
    bad(
        "duplicate_key",
        "",
        "not valid TOML at line 8, column 1: duplicate key",
    ),
    bad("unterminated_string", "", "not valid TOML at line 16"),
    bad(
        "not_utf8",
        "",
        "cannot read the scene file: stream did not contain valid UTF-8",
    ),
    bad(
        "empty",
        "template",
        "missing: say `template = \"double_wishbone\"`",
    ),
    bad(
        "unknown_template",
        "template",
        "unknown template `quarter_bike`",
    ),
    bad(
        "template_not_string",
        "template",
        "must be a string, got integer",
    ),
    // --- unknown keys ---------------------------------------------------
    bad(
        "unknown_top_key",
        "model_nmae",
        "unknown field `model_nmae`, expected one of",
    ),
    bad(
        "unknown_nested_key",
        "sections.steel.youngs_modulus",
        "unknown field `youngs_modulus`",
    ),
    bad(
        "unknown_key_in_array",
        "elements.0.hinge",
        "unknown field `hinge`",
    ),
    // --- wrong types ----------------------------------------------------
    bad(
        "wrong_type_string",
        "nodes.0.at_m",
        "invalid type: string \"origin\", expected an array of length 2",
    ),
    bad(
        "wrong_type_length",
        "nodes.1.at_m",
        "invalid length 1, expected an array of length 2",
    ),
    bad(
        "wrong_type_bool",
        "elements.0.hinge_start",
        "expected true or false, got the text \"yes\" (without quotes)",
    ),
    bad(
        "wrong_type_table",
        "sections",
        "invalid type: string \"steel\", expected a map",
    ),
    // --- missing sections and keys --------------------------------------
    bad("missing_sections", "sections", "missing field `sections`"),
    bad(
        "missing_element_key",
        "elements.0.section",
        "missing field `section`",
    ),
    bad(
        "missing_node_position",
        "nodes.1.at_m",
        "missing field `at_m`",
    ),
    bad("no_elements", "elements", "must list at least one element"),
    // --- NaN and infinity -----------------------------------------------
    bad(
        "nan_modulus",
        "sections.steel.youngs_modulus_pa",
        "must be a finite number, got NaN",
    ),
    bad(
        "inf_area",
        "sections.steel.area_m2",
        "must be a finite number, got inf",
    ),
    bad(
        "nan_coordinate",
        "nodes.1.at_m.0",
        "must be a finite number, got NaN",
    ),
    bad(
        "negative_inf_force",
        "elements.0.axial_force_n",
        "must be a finite number, got -inf",
    ),
    bad(
        "huge_modulus",
        "sections",
        "the stiffness matrix has entries that are not finite numbers",
    ),
    // --- values physics forbids -----------------------------------------
    bad(
        "negative_modulus",
        "sections.steel.youngs_modulus_pa",
        "must be > 0, got -210000000000",
    ),
    bad("zero_area", "sections.steel.area_m2", "must be > 0, got 0"),
    bad(
        "zero_second_moment",
        "sections.steel.second_moment_m4",
        "must be > 0, got 0",
    ),
    bad(
        "negative_density",
        "sections.steel.density_kg_m3",
        "must be ≥ 0, got -7830",
    ),
    bad(
        "negative_point_mass",
        "masses.0.mass_kg",
        "must be > 0, got -5",
    ),
    bad(
        "zero_spring",
        "springs.0.stiffness_n_per_m",
        "must be > 0, got 0",
    ),
    bad(
        "zero_divisions",
        "elements.0.divisions",
        "must be a whole number in [1, 200], got 0",
    ),
    bad(
        "half_rayleigh",
        "damping.a2_s",
        "give both a1_per_s and a2_s, or neither",
    ),
    bad(
        "damping_ratio_too_large",
        "damping.ratio",
        "must lie in [0, 0.999], got 1.5",
    ),
    // --- topology ---------------------------------------------------------
    bad(
        "zero_length_element",
        "elements.0.to",
        "the element from `root` to `tip` has zero length",
    ),
    bad(
        "disconnected_node",
        "nodes.2",
        "node `loose` is connected to no element",
    ),
    bad("unknown_node", "elements.0.to", "no node is named `top`"),
    bad(
        "unknown_section",
        "elements.0.section",
        "no section is named `aluminium`",
    ),
    bad(
        "duplicate_node",
        "nodes.1.name",
        "`root` is used by an earlier node",
    ),
    bad(
        "bad_dof_name",
        "supports.0.fix.2",
        "must be `u`, `v` or `rot`, got `theta`",
    ),
    bad(
        "spring_to_dof_without_node",
        "springs.0.to_dof",
        "needs `to_node`",
    ),
    // --- the eigenproblem has no physical answer --------------------------
    bad("mechanism", "supports", "the structure is a mechanism"),
    bad("massless", "masses", "no coordinate carries mass"),
    bad(
        "buckled_column",
        "elements",
        "the axial loads exceed buckling",
    ),
    Case {
        command: "modes",
        scene: Scene::Good("reference/column.toml"),
        args: &["--set", "elements.0.axial_force_n=-62200.0"],
        key: "elements",
        problem: "the axial loads exceed buckling",
    },
    // A tension of E·A or more is no small-strain state; left through, it
    // drowned the bending stiffness in rounding and printed NaN ratios.
    Case {
        command: "modes",
        scene: Scene::Good("reference/cantilever.toml"),
        args: &["--set", "elements.0.axial_force_n=1e30"],
        key: "elements.0.axial_force_n",
        problem: "is not below the section's axial rigidity E·A = 1.260e8 N",
    },
    Case {
        command: "modes",
        scene: Scene::Good("reference/simply_supported.toml"),
        args: &["--set", "elements.0.divisions=1000000"],
        key: "elements.0.divisions",
        problem: "must be a whole number in [1, 200], got 1000000",
    },
    bad(
        "too_many_elements",
        "elements.1.divisions",
        "the frame would have 300 elements in all, more than 200",
    ),
    // --- unreadable files -------------------------------------------------
    Case {
        command: "modes",
        scene: Scene::Missing,
        args: &[],
        key: "",
        problem: "cannot read the scene file: No such file or directory",
    },
    Case {
        command: "loads",
        scene: Scene::Directory,
        args: &[],
        key: "",
        problem: "cannot read the scene file: Is a directory",
    },
    Case {
        command: "loads",
        scene: Scene::Good("reference/cantilever.toml"),
        args: &[],
        key: "template",
        problem: "`loads` needs a `double_wishbone` scene",
    },
    // --- the thesis scene broken by --set: masses, rates, section ---------
    thesis(
        "simulate",
        &["--set", "quarter_car.body_mass_kg=-750"],
        "quarter_car.body_mass_kg",
        "must be > 0, got -750",
    ),
    thesis(
        "simulate",
        &["--set", "quarter_car.wheel_mass_kg=0"],
        "quarter_car.wheel_mass_kg",
        "must be > 0, got 0",
    ),
    thesis(
        "simulate",
        &["--set", "quarter_car.spring_rate_n_per_m=0"],
        "quarter_car.spring_rate_n_per_m",
        "must be > 0, got 0",
    ),
    thesis(
        "modes",
        &["--set", "quarter_car.tire_rate_n_per_m=nan"],
        "quarter_car.tire_rate_n_per_m",
        "must be a finite number, got NaN",
    ),
    thesis(
        "simulate",
        &["--set", "links.section.youngs_modulus_pa=-2.1e11"],
        "links.section.youngs_modulus_pa",
        "must be > 0",
    ),
    thesis(
        "simulate",
        &["--set", "links.section.area_m2=0"],
        "links.section.area_m2",
        "must be > 0, got 0",
    ),
    thesis(
        "modes",
        &["--set", "links.section.second_moment_m4=inf"],
        "links.section.second_moment_m4",
        "must be a finite number, got inf",
    ),
    thesis(
        "simulate",
        &["--set", "links.elements_per_arm=0"],
        "links.elements_per_arm",
        "must be a whole number in [1, 64], got 0",
    ),
    // --- the 3-D hardpoints and the rates -------------------------------
    thesis(
        "simulate",
        &["--set", "hardpoints.lca_rear_m=[0.18, 0.3, 0.26567]"],
        "hardpoints.lca_rear_m",
        "the arm's two chassis pivots must be at least 1 mm apart",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.uca_outer_m=[0.0, 0.242, 0.51384]"],
        "hardpoints.uca_outer_m",
        "lies on (or within 1 mm of) its arm's pivot axis: the arm has zero length",
    ),
    thesis(
        "loads",
        &["--set", "hardpoints.tierod_outer_m=[-0.15, 0.3, 0.39]"],
        "hardpoints.tierod_outer_m",
        "the tie rod must be at least 1 mm long",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.tierod_outer_m=[0.0, 0.671, 0.389755]"],
        "hardpoints.tierod_outer_m",
        "lies on the steering axis",
    ),
    thesis(
        "kinematics",
        // the tie rod square to the steering arm's motion: the upright can steer freely
        &[
            "--set",
            "hardpoints.tierod_inner_m=[-0.45796395046193683, 0.7, 0.645261053072884]",
        ],
        "hardpoints.tierod_outer_m",
        "the linkage is singular at design",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.uca_outer_m=[0.0, 0.7, 0.26567]"],
        "hardpoints.uca_outer_m",
        "the two ball joints must be at least 1 mm apart",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.spindle_inner_m=[0.0, 0.79668, 0.33]"],
        "hardpoints.spindle_inner_m",
        "to define the spin axis",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.spring_upper_m=[0.0, 0.5, 0.26567]"],
        "hardpoints.spring_upper_m",
        "the element must be at least 1 mm long",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.spring_upper_m=[0.0, 0.9, 0.26567]"],
        "hardpoints.spring_upper_m",
        "the spring does not act on the wheel",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.spring_lower_m=[0.0, 0.31, 0.26567]"],
        "hardpoints.spring_lower_m",
        "between 5 % and 95 % of the way along the lower arm",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.spring_arm=\"middle\""],
        "hardpoints.spring_arm",
        "must be `lower` or `upper`, got `middle`",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.wheel_center_m=[0.0, nan, 0.33]"],
        "hardpoints.wheel_center_m.1",
        "must be a finite number, got NaN",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.wheel_center_m=[0.797, 0.33]"],
        "hardpoints.wheel_center_m",
        "invalid length 2",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.wheel_center_m.2=1e20"],
        "hardpoints.wheel_center_m.2",
        "must lie in [-10, 10], got 100000000000000000000",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.tire_radius_m=0"],
        "hardpoints.tire_radius_m",
        "must lie in [0.05, 2], got 0",
    ),
    thesis(
        "loads",
        &["--set", "hardpoints.uca_outer_m=[0.0, 0.642, 0.2]"],
        "hardpoints.uca_outer_m",
        "the upper ball joint must be above the lower one",
    ),
    thesis(
        "loads",
        &["--set", "joint_geometry.upper_link_angle_deg=95"],
        "joint_geometry.upper_link_angle_deg",
        "must lie in [-80, 80], got 95",
    ),
    thesis(
        "modes",
        &["--set", "quarter_car.wheel_rate_n_per_m=85000"],
        "quarter_car.wheel_rate_n_per_m",
        "not both",
    ),
    // (a sweep beyond reach keeps the others' results and exits 3:
    // tests/kinematics.rs `a_sweep_beyond_reach_keeps_the_others_and_exits_3`)
    Case {
        command: "kinematics",
        scene: Scene::Good("passenger_car.toml"),
        args: &["--set", "hardpoints.lca_outer_m=[0.01, 0.37, 0.16]"],
        key: "hardpoints.lca_outer_m",
        problem: "its arm's pivot axis",
    },
    thesis(
        "modes",
        &["--set", "vehicle.wheelbase_m=3.0"],
        "vehicle.wheelbase_m",
        "must equal cg_to_front_axle_m + cg_to_rear_axle_m",
    ),
    thesis(
        "loads",
        &["--set", "vehicle.mass_kg=1e308"],
        "vehicle",
        "the load analysis overflows",
    ),
    thesis(
        "modes",
        &["--set", "vehicle.speeds_kmh=[]"],
        "vehicle.speeds_kmh",
        "must list at least one speed",
    ),
    thesis(
        "simulate",
        &["--set", "damping={ ratio = 0.2, a1_per_s = 3.0 }"],
        "damping.a2_s",
        "give both a1_per_s and a2_s, or neither",
    ),
    // --- damping model, damper tables, stops, tyre contact ----
    thesis(
        "modes",
        &["--set", "damping={ model = \"skyhook\", ratio = 0.2 }"],
        "damping.model",
        "must be `rayleigh` or `damper`, got `skyhook`",
    ),
    thesis(
        "modes",
        &["--set", "damping.ratio=0.3"],
        "damping.ratio",
        "Delete `damping.ratio` to keep the coefficients, or delete `damping.a1_per_s` and `damping.a2_s`",
    ),
    thesis(
        "modes",
        &["--set", "damping={ ratio = 0.2, reference_ratio = 0.2 }"],
        "damping.reference_ratio",
        "only goes with explicit a1_per_s and a2_s",
    ),
    thesis(
        "modes",
        &["--set", "damping={ model = \"rayleigh\" }"],
        "damping",
        "missing: give `ratio`, or both `a1_per_s` and `a2_s`",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "damping={ ratio = 0.2, coefficient_n_s_per_m = 3000.0 }",
        ],
        "damping.coefficient_n_s_per_m",
        "belongs to `model = ",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "damping={ model = \"damper\", a1_per_s = 1.0, a2_s = 0.001 }",
        ],
        "damping.a1_per_s",
        "belongs to `model = ",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "damping={ model = \"damper\", ratio = 0.3, coefficient_n_s_per_m = 3000.0 }",
        ],
        "damping",
        "a damper takes exactly one of",
    ),
    thesis(
        "modes",
        &["--set", "damping={ model = \"damper\" }"],
        "damping",
        "a damper takes exactly one of",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "damping={ model = \"damper\", coefficient_n_s_per_m = -5.0 }",
        ],
        "damping.coefficient_n_s_per_m",
        "must be ≥ 0, got -5",
    ),
    thesis(
        "modes",
        &["--set", "damping={ model = \"damper\", ratio = 1.2 }"],
        "damping.ratio",
        "must lie in [0, 0.999], got 1.2",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "simulation.integrator=\"auto\"",
            "--set",
            "damping={ model = \"damper\", ratio = 0.95 }",
        ],
        "damping",
        "no damper between body and wheel gives the body mode ξ = 0.95",
    ),
    thesis(
        "simulate",
        &[
            "--set",
            "damping={ model = \"damper\", coefficient_n_s_per_m = 3000.0 }",
        ],
        "simulation.integrator",
        "`exact` needs Rayleigh damping",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "damping={ model = \"damper\", bump = { velocity_m_s = [0.1], force_n = [300.0] } }",
        ],
        "damping.rebound",
        "missing: a damper table needs both `bump` and `rebound`",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "damping={ model = \"damper\", bump = { velocity_m_s = [0.1, 0.2], force_n = [300.0] }, rebound = { velocity_m_s = [0.1], force_n = [600.0] } }",
        ],
        "damping.bump",
        "needs as many forces as speeds",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "damping={ model = \"damper\", bump = { velocity_m_s = [0.2, 0.1], force_n = [300.0, 400.0] }, rebound = { velocity_m_s = [0.1], force_n = [600.0] } }",
        ],
        "damping.bump.velocity_m_s.1",
        "speeds must rise from 0",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "damping={ model = \"damper\", bump = { velocity_m_s = [0.1], force_n = [300.0] }, rebound = { velocity_m_s = [0.1], force_n = [-3.0] } }",
        ],
        "damping.rebound.force_n.0",
        "must lie in [0, 10000000], got -3",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "damping={ model = \"damper\", bump = { velocity_m_s = [0.1, 0.5], force_n = [0.0, 300.0] }, rebound = { velocity_m_s = [0.1], force_n = [600.0] } }",
        ],
        "damping.bump.force_n.0",
        "must be > 0",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "damping={ model = \"damper\", bump = { velocity_m_s = [-0.1], force_n = [300.0] }, rebound = { velocity_m_s = [0.1], force_n = [600.0] } }",
        ],
        "damping.bump.velocity_m_s.0",
        "must lie in [0, 100], got -0.1",
    ),
    thesis(
        "modes",
        &["--set", "quarter_car.tire_contact=\"sticky\""],
        "quarter_car.tire_contact",
        "must be `linear`",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "stops={ bump_travel_m = 0.0, rebound_travel_m = 0.06, bump_rate_n_per_m = 5e4, rebound_rate_n_per_m = 2e5 }",
        ],
        "stops.bump_travel_m",
        "must lie in [0.0001, 1], got 0",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "stops={ bump_travel_m = 0.05, rebound_travel_m = 0.06, bump_rate_n_per_m = 5e4, rebound_rate_n_per_m = 0.0 }",
        ],
        "stops.rebound_rate_n_per_m",
        "must lie in [1, 1000000000], got 0",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "stops={ bump_travel_m = 0.05, rebound_travel_m = 0.06, bump_rate_n_per_m = 5e4, rebound_rate_n_per_m = 2e5, bump_cubic_n_per_m3 = -1.0 }",
        ],
        "stops.bump_cubic_n_per_m3",
        "must lie in [0, 1000000000000000], got -1",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "stops={ bump_travel_m = 0.05, bump_rate_n_per_m = 5e4, rebound_rate_n_per_m = 2e5 }",
        ],
        "stops.rebound_travel_m",
        "missing field `rebound_travel_m`",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "stops={ bump_travel_m = 0.05, rebound_travel_m = 0.06, bump_rate_n_per_m = 5e4, rebound_rate_n_per_m = 2e5, bump_gap_m = 0.1 }",
        ],
        "stops.bump_gap_m",
        "unknown field `bump_gap_m`",
    ),
    thesis(
        "simulate",
        &[
            "--set",
            "stops={ bump_travel_m = 0.05, rebound_travel_m = 0.06, bump_rate_n_per_m = 5e4, rebound_rate_n_per_m = 2e5 }",
        ],
        "simulation.integrator",
        "`exact` needs Rayleigh damping",
    ),
    thesis(
        "simulate",
        &["--set", "quarter_car.tire_contact=\"unilateral\""],
        "simulation.integrator",
        "`exact` needs Rayleigh damping",
    ),
    thesis(
        "simulate",
        &[
            "--integrator",
            "exact",
            "--set",
            "simulation.integrator=\"auto\"",
            "--set",
            "quarter_car.tire_contact=\"unilateral\"",
        ],
        "simulation.integrator",
        "`exact` needs Rayleigh damping",
    ),
    Case {
        command: "modes",
        scene: Scene::Good("reference/cantilever.toml"),
        args: &["--set", "damping={ model = \"damper\", ratio = 0.1 }"],
        key: "damping.model",
        problem: "a frame scene takes only `rayleigh` damping",
    },
    // --- axial loads past buckling --------------------------------------
    thesis(
        "simulate",
        &["--set", "link_loads.lower_n=-1e9", "--model", "fe_loaded"],
        "link_loads",
        "the axial loads exceed buckling",
    ),
    thesis(
        "modes",
        &["--set", "link_loads.upper_n=1e308", "--model", "fe_loaded"],
        "link_loads",
        "the stiffness matrix has entries that are not finite numbers",
    ),
    // --- road -------------------------------------------------------------
    thesis(
        "simulate",
        &["--set", "road.wavelength_m=0"],
        "road.wavelength_m",
        "must be > 0, got 0",
    ),
    thesis(
        "simulate",
        &["--set", "road.wavelength_m=-6"],
        "road.wavelength_m",
        "must be > 0, got -6",
    ),
    thesis(
        "simulate",
        &[
            "--set",
            "road={ profile = \"iso8608\", class = \"Z\", seed = 1 }",
        ],
        "road.class",
        "must be one of A–H, got `Z`",
    ),
    thesis(
        "simulate",
        &["--set", "road={}"],
        "road.profile",
        "missing field `profile`",
    ),
    // --- messages a user can act on ---------------------------------------
    thesis(
        "modes",
        &["--set", "no.such.key=1"],
        "no",
        "unknown field `no`",
    ),
    thesis(
        "simulate",
        &["--set", "road.profile=bump"],
        "road",
        "a new road.profile keeps the other road keys of the scene",
    ),
    thesis(
        "simulate",
        &["--speed-kmh", "0"],
        "vehicle.speeds_kmh.0",
        "must lie in (0, 400], got 0",
    ),
    thesis(
        "loads",
        &["--set", "vehicle.speeds_kmh=[0]"],
        "vehicle.speeds_kmh.0",
        "must lie in (0, 400], got 0",
    ),
    thesis(
        "simulate",
        &["--set", "vehicle.speeds_kmh=[80, 80]"],
        "vehicle.speeds_kmh.1",
        "80 km/h is listed twice",
    ),
    // --- simulation settings and flags ------------------------------------
    thesis(
        "simulate",
        &["--speed-kmh", "-10"],
        "vehicle.speeds_kmh.0",
        "must lie in (0, 400], got -10",
    ),
    thesis(
        "simulate",
        &["--speed-kmh", "nan"],
        "vehicle.speeds_kmh.0",
        "must be a finite number, got NaN",
    ),
    thesis(
        "simulate",
        &["--duration-s", "1e9"],
        "simulation.duration_s",
        "must lie in [0.000001, 3600], got 1000000000",
    ),
    thesis(
        "simulate",
        &["--duration-s", "-1"],
        "simulation.duration_s",
        "must lie in [0.000001, 3600], got -1",
    ),
    thesis(
        "simulate",
        &["--output-hz", "1e9"],
        "simulation.output_hz",
        "must lie in [0.001, 100000], got 1000000000",
    ),
    thesis(
        "simulate",
        &["--output-hz", "inf"],
        "simulation.output_hz",
        "must be a finite number, got inf",
    ),
    thesis(
        "simulate",
        &["--duration-s", "3600", "--output-hz", "100000"],
        "simulation.output_hz",
        "is 360000000 samples, more than 10000000",
    ),
    thesis(
        "simulate",
        &["--integrator", "euler"],
        "simulation.integrator",
        "must be `exact`, `rk45` or `newmark`, got `euler`",
    ),
    // --- figures and animate flags ---------------------------------
    thesis(
        "figures",
        &["--format", "bmp"],
        "--format",
        "must be `svg`, `png` or `both`, got `bmp`",
    ),
    thesis(
        "figures",
        &["--size", "10x10"],
        "--size",
        "expected WxH with whole numbers in [200, 8000], got `10x10`",
    ),
    thesis(
        "figures",
        &["--only", "nope"],
        "--only",
        "unknown figure `nope`",
    ),
    thesis(
        "figures",
        &["--style", "poster"],
        "--style",
        "must be `paper` or `slide`, got `poster`",
    ),
    thesis(
        "figures",
        &["--font-scale", "0.1"],
        "--font-scale",
        "must be in [0.5, 3], got 0.1",
    ),
    thesis(
        "figures",
        &["--font-scale", "NaN"],
        "--font-scale",
        "must be in [0.5, 3], got NaN",
    ),
    thesis(
        "animate",
        &["--mode", "fe:0", "--out", "a.gif"],
        "--mode",
        "model `fe` has modes 1–14, got `0`",
    ),
    thesis(
        "animate",
        &["--mode", "wheelbarrow:1", "--out", "a.gif"],
        "--mode",
        "unknown model `wheelbarrow`",
    ),
    thesis(
        "animate",
        &["--response", "rigid:-5", "--out", "a.gif"],
        "--response",
        "the speed must be in (0, 500] km/h",
    ),
    thesis(
        "animate",
        &["--mode", "fe:1", "--out", "a.avi"],
        "--out",
        "must end in .gif or .mp4",
    ),
    thesis(
        "animate",
        &["--mode", "fe:1", "--out", "a.gif", "--view", "top"],
        "--view",
        "must be `front` or `iso`, got `top`",
    ),
    thesis(
        "animate",
        &["--mode", "fe:1", "--out", "a.gif", "--magnify", "0.5"],
        "--magnify",
        "must be in [1, 100], got 0.5",
    ),
    thesis(
        "animate",
        &["--mode", "fe:1", "--out", "a.gif", "--slow-motion", "0"],
        "--slow-motion",
        "must be in [0.1, 100], got 0",
    ),
    thesis(
        "animate",
        &["--mode", "fe:1", "--out", "a.gif", "--fps", "60"],
        "--fps",
        "a GIF cannot play 60 fps",
    ),
    thesis(
        "animate",
        &["--mode", "fe:1", "--out", "a.mp4", "--size", "801x450"],
        "--out",
        "needs an even --size",
    ),
    thesis(
        "modes",
        &["--set", "view.modes_per_model=0"],
        "view.modes_per_model",
        "must be a whole number in [1, 100], got 0",
    ),
    thesis(
        "modes",
        &["--set", "view.modes_per_model=2.5"],
        "view.modes_per_model",
        "expected a whole number (e.g. -3), got the number `2.5`",
    ),
    thesis(
        "simulate",
        &["--set", "simulation.max_steps=0"],
        "simulation.max_steps",
        "must be a whole number in [1, 1000000000], got 0",
    ),
    thesis(
        "simulate",
        &["--model", "wheelbarrow"],
        "--model",
        "unknown model `wheelbarrow`",
    ),
    // --- bad --set paths and values ---------------------------------------
    thesis(
        "simulate",
        &["--set", "quarter_car.body_mass_kg"],
        "--set",
        "quarter_car.body_mass_kg: expected `dotted.key=value`",
    ),
    thesis(
        "modes",
        &["--set", "quarter_car..body_mass_kg=1"],
        "--set",
        "is not a dotted key path",
    ),
    thesis(
        "simulate",
        &["--set", "quarter_car.colour=1"],
        "quarter_car.colour",
        "unknown field `colour`",
    ),
    thesis(
        "loads",
        &["--set", "colour=1"],
        "colour",
        "unknown field `colour`",
    ),
    thesis(
        "simulate",
        &["--set", "quarter_car.body_mass_kg.x=1"],
        "--set",
        "`body_mass_kg` is a float, not a table or array",
    ),
    thesis(
        "simulate",
        &["--set", "quarter_car.body_mass_kg=heavy"],
        "quarter_car.body_mass_kg",
        "expected a number in SI units (e.g. -20000 or 1.5e5), got the text \"heavy\" (a number needs no quotes)",
    ),
    thesis(
        "loads",
        &["--set", "vehicle.speeds_kmh.5=1"],
        "--set",
        "index 5 is out of range (the array has 2 entries)",
    ),
    thesis(
        "modes",
        &["--set", "template=quarter_bike"],
        "template",
        "unknown template `quarter_bike`",
    ),
    thesis(
        "modes",
        &["--set", "links.elements_per_arm=100000000000000000000"],
        "links.elements_per_arm",
        "a number out of range",
    ),
    // --- wishbone optimize ----------------------------------------------
    thesis(
        "optimize",
        &[
            "--target",
            "camber_gian_deg_per_m=1",
            "--free",
            "hardpoints.uca_front_m.2=0.4:0.6",
            "--out",
            "o.toml",
        ],
        "--target `camber_gian_deg_per_m=1`",
        "unknown metric `camber_gian_deg_per_m`: did you mean `camber_gain_deg_per_m`?",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "camber_gain_deg_per_m",
            "--free",
            "hardpoints.uca_front_m.2=0.4:0.6",
            "--out",
            "o.toml",
        ],
        "--target `camber_gain_deg_per_m`",
        "expected METRIC[@AT]=VALUE[±TOL]",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "toe_deg@25=0",
            "--free",
            "hardpoints.uca_front_m.2=0.4:0.6",
        ],
        "--target `toe_deg@25=0`",
        "give the place with its unit",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "camber_gain_deg_per_m=-20±0",
            "--free",
            "hardpoints.uca_front_m.2=0.4:0.6",
        ],
        "--target `camber_gain_deg_per_m=-20±0`",
        "TOL `0` must be a number > 0",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "camber_gain_deg_per_m=-20",
            "--free",
            "hardpoints.uca_front_m.2=0.6:0.4",
            "--out",
            "o.toml",
        ],
        "--free `hardpoints.uca_front_m.2=0.6:0.4`",
        "MIN (0.6) must be less than MAX (0.4)",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "camber_gain_deg_per_m=-20",
            "--free",
            "hardpoints.uca_frnt_m.2=0.4:0.6",
            "--out",
            "o.toml",
        ],
        "--free hardpoints.uca_frnt_m.2",
        "unknown field `uca_frnt_m`",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "camber_gain_deg_per_m=-20",
            "--free",
            "hardpoints.spring_arm=0:1",
        ],
        "--free hardpoints.spring_arm",
        "the scene value is a string, not a number",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "camber_gain_deg_per_m=-20",
            "--free",
            "links.elements_per_arm=1:4",
        ],
        "--free links.elements_per_arm",
        "whole number",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "camber_gain_deg_per_m=-20",
            "--free",
            "hardpoints.uca_front_m.2=0.6:0.7",
        ],
        "--free hardpoints.uca_front_m.2",
        "the scene's value 0.51384 lies outside MIN:MAX = 0.6:0.7",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "camber_gain_deg_per_m=-20",
            "--free",
            "hardpoints.uca_front_m.2=0.4:0.6",
            "--link",
            "hardpoints.uca_rear_m.2=hardpoints.uca_front_m.2+x",
        ],
        "--link `hardpoints.uca_rear_m.2=hardpoints.uca_front_m.2+x`",
        "OFFSET `+x` is not a finite number",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "camber_gain_deg_per_m=-20",
            "--free",
            "hardpoints.uca_front_m.2=0.4:0.6",
            "--link",
            "hardpoints.uca_front_m.2=hardpoints.uca_rear_m.2",
        ],
        "--link hardpoints.uca_front_m.2",
        "the key is also given to --free",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "camber_gain_deg_per_m=-20",
            "--free",
            "hardpoints.uca_front_m.2=0.4:0.6",
            "--weight",
            "caster_deg=2",
        ],
        "--weight `caster_deg=2`",
        "no --target reads `caster_deg`",
    ),
    thesis(
        "optimize",
        &[
            "--target",
            "camber_deg@-450mm=0",
            "--free",
            "hardpoints.uca_front_m.2=0.4:0.6",
            "--out",
            "o.toml",
        ],
        "--target camber_deg@-450mm=0",
        "cannot be read on the scene as given, where the optimiser starts: the linkage cannot reach -450.0 mm of bump travel",
    ),
    Case {
        command: "modes",
        scene: Scene::Embedded,
        args: &["--set", "quarter_car.body_mass_kg=-1"],
        key: "quarter_car.body_mass_kg",
        problem: "must be > 0, got -1",
    },
    // --- actuation: pushrod, pullrod, rocker (issue 19 §1) ---------------
    thesis(
        "modes",
        &["--set", "hardpoints.actuation=\"bellcrank\""],
        "hardpoints.actuation",
        "must be `direct`, `pushrod` or `pullrod`, got `bellcrank`",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.pushrod_outer_m=[0.0, 0.6, 0.27]"],
        "hardpoints.pushrod_outer_m",
        "belongs to a pushrod or pullrod",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.pushrod_on=\"lower_arm\""],
        "hardpoints.pushrod_on",
        "belongs to a pushrod or pullrod",
    ),
    thesis(
        "modes",
        &["--set", "hardpoints.actuation=\"pushrod\""],
        "hardpoints.pushrod_outer_m",
        "missing: `actuation = \"pushrod\"` needs pushrod_outer_m (on the lower arm)",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "hardpoints.actuation=\"pullrod\"",
            "--set",
            "hardpoints.pushrod_outer_m=[0.0, 0.6, 0.51]",
            "--set",
            "hardpoints.pushrod_inner_m=[0.0, 0.4, 0.2]",
            "--set",
            "hardpoints.rocker_pivot_m=[0.0, 0.35, 0.22]",
        ],
        "hardpoints.rocker_axis_m",
        "missing: `actuation = \"pullrod\"` needs pushrod_outer_m (on the upper arm)",
    ),
    thesis(
        "modes",
        &[
            "--set",
            "hardpoints.actuation=\"pushrod\"",
            "--set",
            "hardpoints.pushrod_outer_m=[0.0, 0.6, 0.27]",
            "--set",
            "hardpoints.pushrod_inner_m=[0.0, 0.4, 0.7]",
            "--set",
            "hardpoints.rocker_pivot_m=[0.0, 0.35, 0.68]",
            "--set",
            "hardpoints.rocker_axis_m=[0.05, 0.35, 0.68]",
        ],
        "hardpoints.spring_arm",
        "the spring's and damper's lower ends lie on the rocker, not on an arm: leave spring_arm out",
    ),
    Case {
        command: "modes",
        scene: Scene::Good("pushrod.toml"),
        args: &["--set", "hardpoints.pushrod_on=\"chassis\""],
        key: "hardpoints.pushrod_on",
        problem: "must be `lower_arm`, `upper_arm` or `upright`, got `chassis`",
    },
    Case {
        command: "modes",
        scene: Scene::Good("pushrod.toml"),
        args: &["--set", "hardpoints.rocker_axis_m=[0.0, 0.26, 0.5]"],
        key: "hardpoints.rocker_axis_m",
        problem: "must be at least 1 mm from rocker_pivot_m to define the rocker's pivot axis",
    },
    Case {
        command: "modes",
        scene: Scene::Good("pushrod.toml"),
        args: &["--set", "hardpoints.pushrod_inner_m=[0.0, 0.53, 0.14]"],
        key: "hardpoints.pushrod_inner_m",
        problem: "the pushrod must be at least 1 mm long",
    },
    Case {
        command: "modes",
        scene: Scene::Good("pushrod.toml"),
        args: &["--set", "hardpoints.spring_lower_m=[0.03, 0.26, 0.5]"],
        key: "hardpoints.spring_lower_m",
        problem: "lies on (or within 1 mm of) the rocker's pivot axis",
    },
    Case {
        command: "modes",
        scene: Scene::Good("pushrod.toml"),
        args: &["--set", "hardpoints.pushrod_inner_m=[0.0, 0.227, 0.544]"],
        key: "hardpoints.pushrod_inner_m",
        problem: "the pushrod is over centre on the rocker at design",
    },
    Case {
        command: "modes",
        scene: Scene::Good("pushrod.toml"),
        args: &["--set", "hardpoints.pushrod_outer_m=[0.0, 0.214, 0.121]"],
        key: "hardpoints.pushrod_outer_m",
        problem: "the pushrod's outer end must lie between 5 % and 95 % of the way along the lower arm",
    },
    Case {
        command: "modes",
        scene: Scene::Good("pushrod.toml"),
        args: &["--set", "hardpoints.rocker_pivot_m=[0.0, 0.26, \"high\"]"],
        key: "hardpoints.rocker_pivot_m.2",
        problem: "expected a number in SI units",
    },
    Case {
        command: "modes",
        scene: Scene::Good("pushrod.toml"),
        args: &["--model", "multibody"],
        key: "hardpoints.actuation",
        problem: "--model multibody carries direct actuation only",
    },
    // --- [anti_roll_bar] (issue 19 §2) ---------------------------------
    arb(
        &["--set", "anti_roll_bar.bar_pivot_m=[nan, 0.42, 0.42]"],
        "anti_roll_bar.bar_pivot_m.0",
        "must be a finite number, got NaN",
    ),
    arb(
        &["--set", "anti_roll_bar.bar_pivot_m=[0.19, -0.42, 0.42]"],
        "anti_roll_bar.bar_pivot_m",
        "must lie left of the centreline (y > 0",
    ),
    arb(
        &["--set", "anti_roll_bar.bar_arm_end_m=[0.19, 0.65, 0.42]"],
        "anti_roll_bar.bar_arm_end_m",
        "the arm has zero length",
    ),
    arb(
        &[
            "--set",
            "anti_roll_bar.drop_link_lower_m=[-0.06, 0.65, 0.42]",
        ],
        "anti_roll_bar.drop_link_lower_m",
        "the drop link must be at least 1 mm long, got 0 m",
    ),
    arb(
        &[
            "--set",
            "anti_roll_bar.drop_link_lower_m=[-0.31, 0.88, 0.42]",
        ],
        "anti_roll_bar.drop_link_lower_m",
        "from square to the path of the bar arm's end (in line with the arm or along the bar's axis: over centre",
    ),
    arb(
        &[
            "--set",
            "anti_roll_bar.drop_link_lower_m=[0.2, 0.36, 0.155]",
        ],
        "anti_roll_bar.drop_link_lower_m",
        "does not move along the link with the wheel",
    ),
    arb(
        &["--set", "anti_roll_bar.drop_link_on=\"rocker\""],
        "anti_roll_bar.drop_link_on",
        "rocker actuation is not yet available",
    ),
    arb(
        &["--set", "anti_roll_bar.drop_link_on=\"chassis\""],
        "anti_roll_bar.drop_link_on",
        "must be `lower_arm`, `upper_arm` or `upright`, got `chassis`",
    ),
    arb(
        &["--set", "anti_roll_bar.torsional_rate_n_m_per_deg=30"],
        "anti_roll_bar.diameter_m",
        "given together with torsional_rate_n_m_per_deg: pick one: delete `torsional_rate_n_m_per_deg` to use the solid bar's G·J/L, or delete `diameter_m`, `active_length_m` to use the rate",
    ),
    arb(
        &[
            "--set",
            "anti_roll_bar={bar_pivot_m=[0.19, 0.42, 0.42], bar_arm_end_m=[-0.06, 0.65, 0.42], drop_link_lower_m=[-0.06, 0.66, 0.16]}",
        ],
        "anti_roll_bar.torsional_rate_n_m_per_deg",
        "missing: give the bar's torsional_rate_n_m_per_deg, or a solid bar's diameter_m and active_length_m",
    ),
    arb(
        &[
            "--set",
            "anti_roll_bar={bar_pivot_m=[0.19, 0.42, 0.42], bar_arm_end_m=[-0.06, 0.65, 0.42], drop_link_lower_m=[-0.06, 0.66, 0.16], diameter_m=0.02}",
        ],
        "anti_roll_bar.active_length_m",
        "missing: the solid bar needs diameter_m and active_length_m",
    ),
    arb(
        &[
            "--set",
            "anti_roll_bar={bar_pivot_m=[0.19, 0.42, 0.42], bar_arm_end_m=[-0.06, 0.65, 0.42], drop_link_lower_m=[-0.06, 0.66, 0.16], torsional_rate_n_m_per_deg=-30}",
        ],
        "anti_roll_bar.torsional_rate_n_m_per_deg",
        "must be > 0, got -30",
    ),
    arb(
        &["--set", "anti_roll_bar.diameter_m=22"],
        "anti_roll_bar.diameter_m",
        "must lie in [0.001, 0.2], got 22",
    ),
    arb(
        &["--set", "anti_roll_bar.active_length_m=0"],
        "anti_roll_bar.active_length_m",
        "must lie in [0.01, 5], got 0",
    ),
    arb(
        &["--set", "anti_roll_bar.shear_modulus_pa=-1"],
        "anti_roll_bar.shear_modulus_pa",
        "must be > 0, got -1",
    ),
    arb(
        &["--set", "anti_roll_bar.diamter_m=0.02"],
        "anti_roll_bar.diamter_m",
        "did you mean `diameter_m`?",
    ),
    // --- vehicle.class and --allow (issue 19 §5) -------------------------
    thesis(
        "modes",
        &["--set", "vehicle.class=\"truck\""],
        "vehicle.class",
        "must be `passenger`, `race`, `off_road`, got `truck`",
    ),
    thesis(
        "modes",
        &["--allow", "ride_frequncy"],
        "--allow",
        "`ride_frequncy` is not a warning that can be allowed: did you mean `ride_frequency`? expected one of",
    ),
];

/// Runs one case in an empty directory and checks every promise.
fn check(case: &Case) -> Result<(), String> {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut args: Vec<String> = vec![case.command.into()];
    if let Some(p) = case.scene.path() {
        args.push(p.display().to_string());
    }
    args.extend(case.args.iter().map(|a| a.to_string()));
    if case.command == "simulate" {
        args.extend(["--csv".into(), "out.csv".into()]);
    }
    let argv: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = run_in(dir.path(), &argv);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let fail = |why: &str| Err(format!("wishbone {argv:?}: {why}\n  stderr: {stderr}"));
    if stderr.contains("panicked") {
        return fail("panicked");
    }
    if out.status.code() != Some(2) {
        return fail(&format!("exit status {:?}, expected 2", out.status.code()));
    }
    let file = case.scene.file_name();
    // A problem at a key that a `--set` changed is attributed to it.
    let set = case
        .args
        .windows(2)
        .filter(|w| w[0] == "--set")
        .map(|w| w[1])
        .rfind(|o| {
            let path = o.split_once('=').map_or(*o, |(p, _)| p);
            !case.key.is_empty()
                && (path == case.key
                    || path.starts_with(&format!("{}.", case.key))
                    || case.key.starts_with(&format!("{path}.")))
        });
    let prefix = match (case.key.is_empty(), set) {
        (true, _) => format!("error: {file}: "),
        (false, Some(o)) => format!("error: {file}: --set {o}: {}: ", case.key),
        (false, None) => format!("error: {file}: {}: ", case.key),
    };
    if !stderr.starts_with(&prefix) {
        return fail(&format!("does not start with `{prefix}`"));
    }
    if !stderr.contains(case.problem) {
        return fail(&format!("does not say `{}`", case.problem));
    }
    if stderr.trim_end().lines().count() != 1 {
        return fail("more than one line");
    }
    if !out.stdout.is_empty() {
        return fail(&format!(
            "printed to stdout: {}",
            String::from_utf8_lossy(&out.stdout)
        ));
    }
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    if !left.is_empty() {
        return fail(&format!("left files behind: {left:?}"));
    }
    Ok(())
}

#[test]
fn every_bad_input_exits_2_naming_file_key_and_constraint() {
    assert!(CASES.len() >= 40, "{} cases", CASES.len());
    let failures: Vec<String> = CASES.iter().filter_map(|c| check(c).err()).collect();
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        CASES.len(),
        failures.join("\n")
    );
}

#[test]
fn every_file_of_the_corpus_has_a_case() {
    let listed: Vec<&str> = CASES
        .iter()
        .filter_map(|c| {
            if let Scene::Bad(n) = c.scene {
                Some(n)
            } else {
                None
            }
        })
        .collect();
    let files: Vec<String> = std::fs::read_dir(repo_root().join("tests/bad_scenes"))
        .unwrap()
        .map(|e| {
            e.unwrap()
                .path()
                .file_stem()
                .unwrap()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    assert!(files.len() >= 40, "{} files", files.len());
    for f in &files {
        assert!(
            listed.contains(&f.as_str()),
            "tests/bad_scenes/{f}.toml has no case in CASES"
        );
    }
    for f in &listed {
        assert!(
            files.iter().any(|g| g == f),
            "CASES names tests/bad_scenes/{f}.toml, which does not exist"
        );
    }
}

/// `--set key VALUE` with a space where the `=` goes: whether the value
/// reads as a negative number, a scene path or an extra argument, the
/// message says what was meant, exit 2.
#[test]
fn a_space_for_the_equals_sign_in_set_is_named() {
    let scene = crate::util::scene_path("thesis.toml").display().to_string();
    let key = "quarter_car.body_mass_kg";
    let cases: [(Vec<&str>, &str); 4] = [
        (vec!["modes", "--set", key, "-20000"], "-20000"),
        (vec!["modes", "--set", key, "800"], "800"),
        (vec!["modes", &scene, "--set", key, "-20000"], "-20000"),
        (vec!["loads", "--set", key, "-2e4"], "-2e4"),
    ];
    for (args, value) in cases {
        let (out, _dir) = crate::util::run(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(&format!("did you mean --set {key}={value}?")),
            "{args:?}: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    }
}
