//! Validation of the `frame` template: nodes, members, supports, ties,
//! springs and masses by name, checked and assembled into a [`Frame`].

use super::error::{Checker, SceneError};
use super::raw_frame::RawFrame;
use super::validate::{damping, section, view};
use super::{FrameScene, Scene, SceneKind};
use crate::fe::frame::{Dof, Frame, Member, NodeDof, PointMass, Spring};
use std::collections::BTreeMap;

fn dof(c: &Checker, key: &str, name: &str) -> Result<Dof, SceneError> {
    Dof::ALL
        .into_iter()
        .find(|d| d.as_str() == name)
        .ok_or_else(|| c.error(key, format!("must be `u`, `v` or `rot`, got `{name}`")))
}

/// The most finite elements a frame may have, all divisions together: about
/// 600 coordinates, under a second of dense eigensolving in a release build
/// (200 took 0.8 s, 400 took 13 s).
pub const MAX_FRAME_ELEMENTS: usize = 200;

/// Validates a parsed `frame` scene from `file`.
pub fn frame(file: &str, raw: RawFrame) -> Result<Scene, SceneError> {
    let c = Checker { file: file.into() };
    let mut f = Frame::default();
    if raw.nodes.is_empty() {
        return Err(c.error("nodes", "must list at least two nodes"));
    }
    for (i, n) in raw.nodes.iter().enumerate() {
        if f.node_index(&n.name).is_some() {
            return Err(c.error(
                &format!("nodes[{i}].name"),
                format!("`{}` is used by an earlier node", n.name),
            ));
        }
        let at = c.point(&format!("nodes[{i}].at_m"), n.at_m)?;
        f.add_node(n.name.clone(), at);
    }
    let node = |key: &str, name: &str, f: &Frame| {
        f.node_index(name)
            .ok_or_else(|| c.error(key, format!("no node is named `{name}`")))
    };
    let mut sections = BTreeMap::new();
    for (name, s) in &raw.sections {
        sections.insert(name.clone(), section(&c, &format!("sections.{name}"), s)?);
    }
    if raw.elements.is_empty() {
        return Err(c.error("elements", "must list at least one element"));
    }
    let mut used = vec![false; raw.nodes.len()];
    let mut total_elements = 0;
    for (i, e) in raw.elements.iter().enumerate() {
        let key = |k: &str| format!("elements[{i}].{k}");
        let start = node(&key("from"), &e.from, &f)?;
        let end = node(&key("to"), &e.to, &f)?;
        let (a, b) = (f.nodes[start].position_m, f.nodes[end].position_m);
        let length = (b[0] - a[0]).hypot(b[1] - a[1]);
        if length <= 1e-9 {
            return Err(c.error(
                &key("to"),
                format!(
                    "the element from `{}` to `{}` has zero length",
                    e.from, e.to
                ),
            ));
        }
        let section = *sections.get(&e.section).ok_or_else(|| {
            c.error(
                &key("section"),
                format!("no section is named `{}`", e.section),
            )
        })?;
        let divisions = c.count(&key("divisions"), e.divisions, 1, MAX_FRAME_ELEMENTS as i64)?;
        total_elements += divisions;
        if total_elements > MAX_FRAME_ELEMENTS {
            return Err(c.error(
                &key("divisions"),
                format!("the frame would have {total_elements} elements in all, more than {MAX_FRAME_ELEMENTS} (the dense eigensolver's time grows as the cube)"),
            ));
        }
        let axial_force_n = c.finite(&key("axial_force_n"), e.axial_force_n)?;
        // The geometric stiffness (eq 3.8) linearises about a small axial
        // strain P/(EA); a load of EA or more is no such state (and drowns the
        // elastic stiffness in rounding, leaving modes of no stiffness).
        let ea = section.axial_rigidity_n();
        if axial_force_n.abs() >= ea {
            return Err(c.error(
                &key("axial_force_n"),
                format!(
                    "{axial_force_n:e} N is not below the section's axial rigidity E·A = {ea:.3e} N: the axial strain P/(EA) would be 100 % or more, and the geometric stiffness (thesis eq 3.8) holds for small strains only"
                ),
            ));
        }
        let member = Member {
            name: e.name.clone().unwrap_or_else(|| format!("e{i}")),
            start,
            end,
            section,
            axial_force_n,
            hinge_start: e.hinge_start,
            hinge_end: e.hinge_end,
        };
        let prefix = member.name.clone();
        f.add_member(member, divisions, &prefix);
        used[start] = true;
        used[end] = true;
    }
    for (i, s) in raw.supports.iter().enumerate() {
        let n = node(&format!("supports[{i}].node"), &s.node, &f)?;
        for (j, d) in s.fix.iter().enumerate() {
            let d = dof(&c, &format!("supports[{i}].fix[{j}]"), d)?;
            f.supports.push(NodeDof { node: n, dof: d });
        }
    }
    for (i, t) in raw.ties.iter().enumerate() {
        let a = node(&format!("ties[{i}].nodes[0]"), &t.nodes[0], &f)?;
        let b = node(&format!("ties[{i}].nodes[1]"), &t.nodes[1], &f)?;
        for (j, d) in t.dofs.iter().enumerate() {
            let d = dof(&c, &format!("ties[{i}].dofs[{j}]"), d)?;
            f.ties
                .push((NodeDof { node: a, dof: d }, NodeDof { node: b, dof: d }));
        }
        used[a] = true;
        used[b] = true;
    }
    for (i, s) in raw.springs.iter().enumerate() {
        let key = |k: &str| format!("springs[{i}].{k}");
        let from = NodeDof {
            node: node(&key("node"), &s.node, &f)?,
            dof: dof(&c, &key("dof"), &s.dof)?,
        };
        let to = match (&s.to_node, &s.to_dof) {
            (None, None) => None,
            (Some(n), d) => Some(NodeDof {
                node: node(&key("to_node"), n, &f)?,
                dof: dof(&c, &key("to_dof"), d.as_deref().unwrap_or(&s.dof))?,
            }),
            (None, Some(_)) => return Err(c.error(&key("to_dof"), "needs `to_node`")),
        };
        f.springs.push(Spring {
            from,
            to,
            stiffness_n_per_m: c.positive(&key("stiffness_n_per_m"), s.stiffness_n_per_m)?,
            road_driven: false,
        });
    }
    for (i, m) in raw.masses.iter().enumerate() {
        let key = |k: &str| format!("masses[{i}].{k}");
        let n = node(&key("node"), &m.node, &f)?;
        let dofs = m
            .dofs
            .iter()
            .enumerate()
            .map(|(j, d)| dof(&c, &format!("masses[{i}].dofs[{j}]"), d))
            .collect::<Result<_, _>>()?;
        f.masses.push(PointMass {
            node: n,
            mass_kg: c.positive(&key("mass_kg"), m.mass_kg)?,
            dofs,
        });
    }
    if let Some(i) = used.iter().position(|u| !u) {
        return Err(c.error(
            &format!("nodes[{i}]"),
            format!("node `{}` is connected to no element", raw.nodes[i].name),
        ));
    }
    let damping = raw
        .damping
        .as_ref()
        .map(|d| damping(&c, "damping", d))
        .transpose()?;
    let scene = FrameScene {
        model_name: raw.model_name,
        frame: f,
        damping,
        view: view(&c, &raw.view)?,
    };
    Ok(Scene {
        file: file.into(),
        title: raw.title.unwrap_or_else(|| "plane frame".into()),
        kind: SceneKind::Frame(Box::new(scene)),
    })
}
