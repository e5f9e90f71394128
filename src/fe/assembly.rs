//! Assembly of a plane frame into global matrices, thesis Section 3.3.3.
//!
//! Each node owns three freedoms; a hinged member end owns a rotation of its
//! own; ties merge freedoms (the element freedom table, Table 3.1, is the
//! result); supports remove them. Element matrices (eqs 3.6, 3.8, 3.10) are
//! rotated to global axes (eqs 3.18–3.20) and added in; springs (eq 3.11) and
//! point masses go straight onto their freedoms.

use super::element::{self, Section};
use super::frame::{Dof, Frame, NodeDof};
use nalgebra::{DMatrix, DVector};

/// The assembled frame, before massless freedoms are condensed.
#[derive(Debug, Clone)]
pub struct AssembledFrame {
    /// One label per free freedom, e.g. `upper.1.v`.
    pub labels: Vec<String>,
    /// Global mass matrix.
    pub mass: DMatrix<f64>,
    /// Global elastic stiffness.
    pub elastic: DMatrix<f64>,
    /// Global geometric stiffness from the members' axial forces.
    pub geometric: DMatrix<f64>,
    /// Road-input vector (k of road-driven springs), N/m.
    pub road_input: DVector<f64>,
    /// For each node, the equation number of (u, v, rot), `None` if fixed.
    pub node_dofs: Vec<[Option<usize>; 3]>,
    /// For each member, the equation numbers of its six end freedoms.
    pub member_dofs: Vec<[Option<usize>; 6]>,
}

impl AssembledFrame {
    /// Equation number of a node freedom, `None` when it is fixed.
    pub fn equation(&self, at: NodeDof) -> Option<usize> {
        self.node_dofs[at.node][at.dof.index()]
    }
}

/// Disjoint-set forest over raw freedom numbers.
struct Ties(Vec<usize>);

impl Ties {
    fn root(&mut self, mut i: usize) -> usize {
        while self.0[i] != i {
            self.0[i] = self.0[self.0[i]];
            i = self.0[i];
        }
        i
    }

    fn join(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.root(a), self.root(b));
        // Keep the smaller number as representative so labels follow the first node.
        let (keep, drop) = (ra.min(rb), ra.max(rb));
        self.0[drop] = keep;
    }
}

/// Raw freedom numbering: 3 per node, then one per hinged member end.
fn raw_numbering(frame: &Frame) -> (usize, Vec<[usize; 6]>) {
    let mut count = 3 * frame.nodes.len();
    let member_raw = frame
        .members
        .iter()
        .map(|m| {
            let mut ends = [
                3 * m.start,
                3 * m.start + 1,
                3 * m.start + 2,
                3 * m.end,
                3 * m.end + 1,
                3 * m.end + 2,
            ];
            for (released, slot) in [(m.hinge_start, 2), (m.hinge_end, 5)] {
                if released {
                    ends[slot] = count;
                    count += 1;
                }
            }
            ends
        })
        .collect();
    (count, member_raw)
}

fn raw_label(frame: &Frame, raw: usize, member_raw: &[[usize; 6]]) -> String {
    if raw < 3 * frame.nodes.len() {
        return format!(
            "{}.{}",
            frame.nodes[raw / 3].name,
            Dof::ALL[raw % 3].as_str()
        );
    }
    let (m, slot) = member_raw
        .iter()
        .enumerate()
        .find_map(|(m, ends)| ends.iter().position(|&r| r == raw).map(|s| (m, s)))
        .expect("every extra freedom belongs to a member end");
    let node = if slot < 3 {
        frame.members[m].start
    } else {
        frame.members[m].end
    };
    format!("{}.rot@{}", frame.nodes[node].name, frame.members[m].name)
}

/// Assembles `frame` into global matrices.
pub fn assemble(frame: &Frame) -> AssembledFrame {
    let (raw_count, member_raw) = raw_numbering(frame);
    let raw = |at: NodeDof| 3 * at.node + at.dof.index();
    let mut ties = Ties((0..raw_count).collect());
    for &(a, b) in &frame.ties {
        ties.join(raw(a), raw(b));
    }
    let mut fixed = vec![false; raw_count];
    for &s in &frame.supports {
        let r = ties.root(raw(s));
        fixed[r] = true;
    }
    let mut equation_of_root = vec![None; raw_count];
    let mut labels = Vec::new();
    for r in 0..raw_count {
        if ties.root(r) == r && !fixed[r] {
            equation_of_root[r] = Some(labels.len());
            labels.push(raw_label(frame, r, &member_raw));
        }
    }
    let mut equation = |r: usize| equation_of_root[ties.root(r)];
    let node_dofs: Vec<[Option<usize>; 3]> = (0..frame.nodes.len())
        .map(|n| [equation(3 * n), equation(3 * n + 1), equation(3 * n + 2)])
        .collect();
    let member_dofs: Vec<[Option<usize>; 6]> = member_raw
        .iter()
        .map(|ends| ends.map(&mut equation))
        .collect();

    let n = labels.len();
    let mut out = AssembledFrame {
        labels,
        mass: DMatrix::zeros(n, n),
        elastic: DMatrix::zeros(n, n),
        geometric: DMatrix::zeros(n, n),
        road_input: DVector::zeros(n),
        node_dofs,
        member_dofs,
    };
    add_members(frame, &mut out);
    add_springs_and_masses(frame, &mut out);
    out
}

fn scatter(target: &mut DMatrix<f64>, dofs: &[Option<usize>; 6], local: &nalgebra::Matrix6<f64>) {
    for (i, di) in dofs.iter().enumerate() {
        for (j, dj) in dofs.iter().enumerate() {
            if let (Some(a), Some(b)) = (di, dj) {
                target[(*a, *b)] += local[(i, j)];
            }
        }
    }
}

fn add_members(frame: &Frame, out: &mut AssembledFrame) {
    for (i, member) in frame.members.iter().enumerate() {
        let (length, angle) = frame.member_length_and_angle(i);
        let section: &Section = &member.section;
        let dofs = out.member_dofs[i];
        scatter(
            &mut out.elastic,
            &dofs,
            &element::to_global(&element::local_elastic_stiffness(section, length), angle),
        );
        scatter(
            &mut out.mass,
            &dofs,
            &element::to_global(&element::local_consistent_mass(section, length), angle),
        );
        if member.axial_force_n != 0.0 {
            let s = element::local_geometric_stiffness(member.axial_force_n, length);
            scatter(&mut out.geometric, &dofs, &element::to_global(&s, angle));
        }
    }
}

fn add_springs_and_masses(frame: &Frame, out: &mut AssembledFrame) {
    for spring in &frame.springs {
        let k = spring.stiffness_n_per_m;
        let a = out.equation(spring.from);
        let b = spring.to.and_then(|t| out.equation(t));
        if let Some(a) = a {
            out.elastic[(a, a)] += k;
            if spring.road_driven {
                out.road_input[a] += k;
            }
        }
        if let Some(b) = b {
            out.elastic[(b, b)] += k;
        }
        if let (Some(a), Some(b)) = (a, b) {
            out.elastic[(a, b)] -= k;
            out.elastic[(b, a)] -= k;
        }
    }
    for mass in &frame.masses {
        for &dof in &mass.dofs {
            if let Some(e) = out.equation(NodeDof {
                node: mass.node,
                dof,
            }) {
                out.mass[(e, e)] += mass.mass_kg;
            }
        }
    }
}
