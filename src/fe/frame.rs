//! A plane frame described by its parts: nodes, members, ties, supports,
//! springs and point masses — the input of the assembly.
//!
//! Members become thesis plane frame elements (Section 3.2); springs follow
//! eq 3.11 generalised to any pair of freedoms (or one freedom and ground);
//! ties make two nodes share a freedom, like the shared `u₁, v₁` of the
//! thesis' body pivots or the shared `v₃` of its upright (Table 3.1).

use super::element::Section;

/// One of the three freedoms of a plane frame node.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dof {
    /// Displacement along the first (lateral) axis, m.
    U,
    /// Displacement along the second (vertical) axis, m.
    V,
    /// Rotation about the normal, rad.
    Rot,
}

impl Dof {
    /// All three, in node order.
    pub const ALL: [Dof; 3] = [Dof::U, Dof::V, Dof::Rot];

    /// Position within a node's three freedoms.
    pub fn index(self) -> usize {
        match self {
            Dof::U => 0,
            Dof::V => 1,
            Dof::Rot => 2,
        }
    }

    /// The name used in scenes and labels.
    pub fn as_str(self) -> &'static str {
        match self {
            Dof::U => "u",
            Dof::V => "v",
            Dof::Rot => "rot",
        }
    }
}

/// A node of the frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// Unique name.
    pub name: String,
    /// Position (lateral, vertical), m.
    pub position_m: [f64; 2],
}

/// A straight member between two nodes, one frame element.
#[derive(Debug, Clone, PartialEq)]
pub struct Member {
    /// The member's name; elements split from one member share it.
    pub name: String,
    /// Start node index.
    pub start: usize,
    /// End node index.
    pub end: usize,
    /// Section and material.
    pub section: Section,
    /// Axial force for the geometric stiffness, N, tension positive.
    pub axial_force_n: f64,
    /// Whether the member's rotation at its start is released (a hinge).
    pub hinge_start: bool,
    /// Whether the member's rotation at its end is released (a hinge).
    pub hinge_end: bool,
}

/// A freedom of a node.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NodeDof {
    /// Node index.
    pub node: usize,
    /// Which freedom.
    pub dof: Dof,
}

/// A translational (or rotational) spring, eq 3.11: between two freedoms, or
/// from one freedom to ground when `to` is `None`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spring {
    /// First end.
    pub from: NodeDof,
    /// Second end, or ground.
    pub to: Option<NodeDof>,
    /// Stiffness, N/m (N·m/rad for rotations).
    pub stiffness_n_per_m: f64,
    /// A ground spring whose ground end follows the road `y_g(t)` (the tire,
    /// eq 3.33): it adds `k · y_g` to the generalized force.
    pub road_driven: bool,
}

/// A lumped mass acting on some freedoms of a node.
#[derive(Debug, Clone, PartialEq)]
pub struct PointMass {
    /// Node index.
    pub node: usize,
    /// Mass, kg (kg·m² on a rotation).
    pub mass_kg: f64,
    /// The freedoms it acts on.
    pub dofs: Vec<Dof>,
}

/// A whole plane frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Frame {
    /// Nodes.
    pub nodes: Vec<Node>,
    /// Members (one element each).
    pub members: Vec<Member>,
    /// Pairs of freedoms that are one and the same (equalDOF).
    pub ties: Vec<(NodeDof, NodeDof)>,
    /// Fixed freedoms.
    pub supports: Vec<NodeDof>,
    /// Springs.
    pub springs: Vec<Spring>,
    /// Lumped masses.
    pub masses: Vec<PointMass>,
}

impl Frame {
    /// Adds a node and returns its index.
    pub fn add_node(&mut self, name: impl Into<String>, position_m: [f64; 2]) -> usize {
        self.nodes.push(Node {
            name: name.into(),
            position_m,
        });
        self.nodes.len() - 1
    }

    /// Index of the node called `name`.
    pub fn node_index(&self, name: &str) -> Option<usize> {
        self.nodes.iter().position(|n| n.name == name)
    }

    /// Adds a member from `start` to `end` split into `divisions` equal
    /// elements; the intermediate nodes are named `{node_prefix}.1`,
    /// `{node_prefix}.2`, … Hinges apply to the member's two ends only.
    /// Returns the node indices along the member, `start` and `end` included.
    pub fn add_member(
        &mut self,
        template: Member,
        divisions: usize,
        node_prefix: &str,
    ) -> Vec<usize> {
        let (a, b) = (
            self.nodes[template.start].position_m,
            self.nodes[template.end].position_m,
        );
        let mut chain = vec![template.start];
        for k in 1..divisions {
            let t = k as f64 / divisions as f64;
            let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            chain.push(self.add_node(format!("{node_prefix}.{k}"), p));
        }
        chain.push(template.end);
        for (k, pair) in chain.windows(2).enumerate() {
            self.members.push(Member {
                start: pair[0],
                end: pair[1],
                hinge_start: template.hinge_start && k == 0,
                hinge_end: template.hinge_end && k + 1 == divisions,
                ..template.clone()
            });
        }
        chain
    }

    /// Length (m) and inclination (rad) of member `i`.
    pub fn member_length_and_angle(&self, i: usize) -> (f64, f64) {
        let m = &self.members[i];
        let (a, b) = (self.nodes[m.start].position_m, self.nodes[m.end].position_m);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        (dx.hypot(dy), dy.atan2(dx))
    }
}
