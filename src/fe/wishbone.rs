//! The finite-element double wishbone, thesis Section 3.3.3, Figure 3.5 and
//! Table 3.1 (its lost digits filled in as `docs/thesis-table-3-1.md`
//! explains).
//!
//! Each arm is a chain of plane frame elements from its body pivot to its
//! outer ball joint. The body is rigid and translates only: both arms' inner
//! ends share `u₁, v₁`, and `u₁` is fixed. The ends are hinges (each arm end
//! has its own rotation). The outer joints share the vertical displacement
//! `v₃` (a rigid upright) but keep their own horizontal ones. The coil spring
//! (eq 3.11) acts vertically between the spring seat (on the lower arm in the
//! thesis; on the arm the scene names) and the body, with the rate that gives
//! the kinematic wheel rate k·MR² in the rigid-link limit (`scene::build`);
//! m_c sits on `v₁`, m_t on `v₃`, and the tire k_t joins `v₃` to the road
//! (eq 3.33). The arm with the spring always has a node at the spring seat.

use super::condense::{self, CondenseError};
use super::element::{self, Section};
use super::frame::{Dof, Frame, Member, NodeDof, PointMass, Spring};
use super::layout::FrameLayout;
use super::wishbone_node::WishboneNode;
use super::{assembly, assembly::AssembledFrame};
use crate::model::{Model, ModelKind, Probe, QuarterCarOutputs, Rayleigh};
use crate::rigid::QuarterCar;
use nalgebra::DVector;

/// Hardpoints of the suspension in its plane (lateral, vertical), m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hardpoints {
    /// Upper arm body pivot.
    pub upper_inner_m: [f64; 2],
    /// Upper ball joint (A).
    pub upper_outer_m: [f64; 2],
    /// Lower arm body pivot.
    pub lower_inner_m: [f64; 2],
    /// Lower ball joint (B).
    pub lower_outer_m: [f64; 2],
}

/// Everything the FE double wishbone needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WishboneSpec {
    /// Masses, spring and tire (Table 4.4).
    pub quarter_car: QuarterCar,
    /// Link section and material (Table 4.5).
    pub section: Section,
    /// Elements per arm (the thesis uses 2).
    pub elements_per_arm: usize,
    /// Hardpoints.
    pub hardpoints: Hardpoints,
}

/// Axial forces of the two links, N, tension positive.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LinkForces {
    /// Upper link (the thesis: +A_x).
    pub upper_n: f64,
    /// Lower link (the thesis: −B_x).
    pub lower_n: f64,
}

/// The names of the two links, as member names.
pub const LINKS: [&str; 2] = ["upper", "lower"];

/// Whether the spring acts on the wheel's own vertical travel (seat
/// fraction 1: a pushrod on the upright) rather than at a seat on an arm.
pub fn spring_on_wheel(qc: &QuarterCar) -> bool {
    qc.spring_seat_fraction >= 1.0
}

/// The frame of the double wishbone with its links loaded by `forces`.
pub fn frame(spec: &WishboneSpec, forces: LinkForces) -> Frame {
    let h = &spec.hardpoints;
    let qc = &spec.quarter_car;
    let mut f = Frame::default();
    // the named nodes first, in WishboneNode::ALL order (their indices)
    let ui = f.add_node(WishboneNode::UpperInner.name(), h.upper_inner_m);
    let uo = f.add_node(WishboneNode::UpperOuter.name(), h.upper_outer_m);
    let li = f.add_node(WishboneNode::LowerInner.name(), h.lower_inner_m);
    let lo = f.add_node(WishboneNode::LowerOuter.name(), h.lower_outer_m);
    // the spring seat splits the arm that carries it (the thesis: the lower);
    // a spring that acts on the wheel itself (a pushrod on the upright) has
    // its seat node at mid-arm, unused, and acts at the ball joint
    let on_wheel = spring_on_wheel(qc);
    let s = if on_wheel {
        0.5
    } else {
        qc.spring_seat_fraction
    };
    let (inner, outer, inner_m, outer_m) = if qc.spring_on_upper_arm {
        (ui, uo, h.upper_inner_m, h.upper_outer_m)
    } else {
        (li, lo, h.lower_inner_m, h.lower_outer_m)
    };
    let seat_at = [
        inner_m[0] + s * (outer_m[0] - inner_m[0]),
        inner_m[1] + s * (outer_m[1] - inner_m[1]),
    ];
    let seat = f.add_node(WishboneNode::SpringSeat.name(), seat_at);
    let member = |name: &str, start, end, p| Member {
        name: name.into(),
        start,
        end,
        section: spec.section,
        axial_force_n: p,
        hinge_start: false,
        hinge_end: false,
    };
    let n = spec.elements_per_arm.max(1);
    let inboard = ((n as f64 * s).round() as usize).clamp(1, n.max(2) - 1);
    let outboard = n.saturating_sub(inboard).max(1);
    let (split, whole, whole_ends, whole_force, split_force) = if qc.spring_on_upper_arm {
        ("upper", "lower", (li, lo), forces.lower_n, forces.upper_n)
    } else {
        ("lower", "upper", (ui, uo), forces.upper_n, forces.lower_n)
    };
    f.add_member(
        member(whole, whole_ends.0, whole_ends.1, whole_force),
        n,
        whole,
    );
    f.add_member(
        member(split, inner, seat, split_force),
        inboard,
        &format!("{split}_in"),
    );
    f.add_member(
        member(split, seat, outer, split_force),
        outboard,
        &format!("{split}_out"),
    );
    let at = |node, dof| NodeDof { node, dof };
    f.ties.extend([
        (at(ui, Dof::U), at(li, Dof::U)),
        (at(ui, Dof::V), at(li, Dof::V)),
        (at(uo, Dof::V), at(lo, Dof::V)),
    ]);
    f.supports.push(at(ui, Dof::U));
    f.springs.push(Spring {
        from: at(if on_wheel { lo } else { seat }, Dof::V),
        to: Some(at(ui, Dof::V)),
        stiffness_n_per_m: qc.spring_rate_n_per_m,
        road_driven: false,
    });
    f.springs.push(Spring {
        from: at(uo, Dof::V),
        to: None,
        stiffness_n_per_m: qc.tire_rate_n_per_m,
        road_driven: true,
    });
    f.masses.push(PointMass {
        node: ui,
        mass_kg: qc.body_mass_kg,
        dofs: vec![Dof::V],
    });
    f.masses.push(PointMass {
        node: uo,
        mass_kg: qc.wheel_mass_kg,
        dofs: vec![Dof::V],
    });
    f
}

/// A built frame model with its layout.
#[derive(Debug, Clone)]
pub struct FrameModel {
    /// The model.
    pub model: Model,
    /// Its geometry.
    pub layout: FrameLayout,
}

/// Assembles and reduces a frame into a [`FrameModel`] without quarter-car outputs.
pub fn frame_model(
    name: &str,
    f: &Frame,
    damping: Rayleigh,
) -> Result<(FrameModel, AssembledFrame), CondenseError> {
    let assembled = assembly::assemble(f);
    let reduced = condense::reduce(&assembled)?;
    let layout = FrameLayout::new(
        f,
        assembled.node_dofs.clone(),
        &assembled.member_dofs,
        reduced.expand.clone(),
    );
    let model = Model {
        name: name.into(),
        kind: ModelKind::Frame,
        dof_labels: reduced.labels,
        mass: reduced.mass,
        elastic_stiffness: reduced.elastic,
        geometric_stiffness: reduced.geometric,
        road_input_n_per_m: reduced.road_input,
        damping,
        outputs: None,
        suspension: None,
    };
    Ok((FrameModel { model, layout }, assembled))
}

/// Builds the FE double wishbone model named `name`.
pub fn wishbone_model(
    name: &str,
    spec: &WishboneSpec,
    forces: LinkForces,
    damping: Rayleigh,
) -> Result<FrameModel, CondenseError> {
    let f = frame(spec, forces);
    let (mut built, assembled) = frame_model(name, &f, damping)?;
    let full_weight = |pairs: &[(NodeDof, f64)]| {
        let mut w = DVector::zeros(assembled.labels.len());
        for (at, c) in pairs {
            if let Some(e) = assembled.equation(*at) {
                w[e] += c;
            }
        }
        built.layout.expand.transpose() * w
    };
    let vertical = |node: WishboneNode| NodeDof {
        node: node.index(),
        dof: Dof::V,
    };
    let body = vertical(WishboneNode::UpperInner);
    let wheel = vertical(WishboneNode::UpperOuter);
    let seat = vertical(if spring_on_wheel(&spec.quarter_car) {
        WishboneNode::LowerOuter
    } else {
        WishboneNode::SpringSeat
    });
    let index_of = |at: NodeDof| {
        let label = &assembled.labels[assembled.equation(at).expect("free")];
        built
            .model
            .dof_labels
            .iter()
            .position(|l| l == label)
            .expect("kept: carries mass")
    };
    let (body_dof, wheel_dof) = (index_of(body), index_of(wheel));
    let deflection = full_weight(&[(seat, 1.0), (body, -1.0)]);
    let link_axial_force_n = LINKS
        .iter()
        .map(|link| link_force_probe(link, &f, &assembled, &built.layout))
        .collect();
    built.model.dof_labels[body_dof] = "body.v".into();
    built.model.dof_labels[wheel_dof] = "wheel.v".into();
    built.model.outputs = Some(QuarterCarOutputs {
        body_dof,
        wheel_dof,
        suspension_deflection: Probe {
            name: "suspension".into(),
            weights: deflection,
        },
        tire_stiffness_n_per_m: spec.quarter_car.tire_rate_n_per_m,
        tire_static_load_n: None,
        tire_damping_n_s_per_m: 0.0,
        link_axial_force_n,
    });
    Ok(built)
}

/// The mean axial force over the elements of `link`, tension positive.
fn link_force_probe(
    link: &str,
    f: &Frame,
    assembled: &AssembledFrame,
    layout: &FrameLayout,
) -> Probe {
    let mut w = DVector::zeros(assembled.labels.len());
    let members: Vec<usize> = (0..f.members.len())
        .filter(|&i| f.members[i].name == link)
        .collect();
    for &i in &members {
        let (length, angle) = f.member_length_and_angle(i);
        let row = element::axial_force_weights(&f.members[i].section, length, angle);
        for (slot, dof) in assembled.member_dofs[i].iter().enumerate() {
            if let Some(e) = dof {
                w[*e] += row[slot] / members.len() as f64;
            }
        }
    }
    Probe {
        name: link.into(),
        weights: layout.expand.transpose() * w,
    }
}
