//! The named nodes of the FE double wishbone (thesis Figure 3.5): the four
//! hardpoints and the spring seat. [`super::wishbone::frame`] adds them
//! first, in [`WishboneNode::ALL`] order, so each one's node index is known
//! without a lookup; the arms' interior nodes follow.

/// A named node of the FE double wishbone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WishboneNode {
    /// Upper arm body pivot; carries the body mass m_c (body coordinate v₁).
    UpperInner,
    /// Upper ball joint (A); carries the wheel mass m_t and the tire (v₃).
    UpperOuter,
    /// Lower arm body pivot.
    LowerInner,
    /// Lower ball joint (B).
    LowerOuter,
    /// The coil spring's seat on the arm that carries it.
    SpringSeat,
}

impl WishboneNode {
    /// Every named node, in the order the frame adds them.
    pub const ALL: [WishboneNode; 5] = [
        WishboneNode::UpperInner,
        WishboneNode::UpperOuter,
        WishboneNode::LowerInner,
        WishboneNode::LowerOuter,
        WishboneNode::SpringSeat,
    ];

    /// The node's name in the frame (and its layout): `upper_inner`, ….
    pub const fn name(self) -> &'static str {
        match self {
            WishboneNode::UpperInner => "upper_inner",
            WishboneNode::UpperOuter => "upper_outer",
            WishboneNode::LowerInner => "lower_inner",
            WishboneNode::LowerOuter => "lower_outer",
            WishboneNode::SpringSeat => "spring_seat",
        }
    }

    /// The node's index in the wishbone frame.
    pub const fn index(self) -> usize {
        self as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fe::wishbone::{LinkForces, frame};
    use crate::scene::{SceneKind, build::wishbone_spec, load_embedded_thesis};

    /// Whichever arm carries the spring, every named node is where its index
    /// says, under its name, and the body, wheel and seat positions are the
    /// hardpoints and the seat fraction.
    #[test]
    fn named_nodes_sit_at_their_indices() {
        let scene = load_embedded_thesis(&[]).unwrap();
        let SceneKind::DoubleWishbone(s) = &scene.kind else {
            panic!("the thesis scene is a wishbone")
        };
        for on_upper in [false, true] {
            let mut spec = wishbone_spec(s);
            spec.quarter_car.spring_on_upper_arm = on_upper;
            let f = frame(&spec, LinkForces::default());
            for n in WishboneNode::ALL {
                assert_eq!(f.node_index(n.name()), Some(n.index()), "{n:?}");
            }
            let h = &spec.hardpoints;
            let at = |n: WishboneNode| f.nodes[n.index()].position_m;
            assert_eq!(at(WishboneNode::UpperInner), h.upper_inner_m);
            assert_eq!(at(WishboneNode::LowerOuter), h.lower_outer_m);
            let (inner, outer) = if on_upper {
                (h.upper_inner_m, h.upper_outer_m)
            } else {
                (h.lower_inner_m, h.lower_outer_m)
            };
            let t = spec.quarter_car.spring_seat_fraction;
            let seat = at(WishboneNode::SpringSeat);
            for k in 0..2 {
                assert!((seat[k] - (inner[k] + t * (outer[k] - inner[k]))).abs() < 1e-15);
            }
        }
    }
}
