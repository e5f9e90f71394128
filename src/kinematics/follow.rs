//! Following a history of wheel travel with the exact linkage, frame by
//! frame (the 3-D animations of a time response or a mode): each target is
//! solved by Newton's method continued from the previous frame's pose
//! (docs/kinematics.md §2.3), in steps of at most [`MAX_STEP_M`] that are
//! halved where Newton cannot take them. Where a target lies beyond the
//! linkage's reach the travel is clamped at the furthest pose reached (to
//! [`MIN_STEP_M`]; just short of a fold such as an arm over centre, so it
//! can be driven back) and the result says so, with the reason — never a
//! least-squares best fit.

use super::solver::{Input, Linkage, SolveError, State};
use super::sweep::diagnose;

/// The largest travel step solved in one go, m.
pub const MAX_STEP_M: f64 = 0.005;
/// The smallest step tried before a target is declared out of reach, m.
pub const MIN_STEP_M: f64 = 1e-5;
/// The fastest the linkage may turn per metre of travel, rad/m: beyond it
/// a pose counts as at a fold (for an arm of length r, dθ/dz = 1/(r·cos θ):
/// 0.4 m arms stop 0.14° short of over centre, 4 µm of travel).
pub const MAX_RATE_PER_M: f64 = 1e3;

/// A target the linkage could not reach.
#[derive(Debug, Clone, PartialEq)]
pub struct Clamp {
    /// The travel asked for, m (bump +).
    pub target_m: f64,
    /// The travel drawn instead (the furthest reached), m.
    pub reached_m: f64,
    /// Why the linkage stops there.
    pub reason: String,
}

/// One followed frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Followed {
    /// The linkage's configuration.
    pub state: State,
    /// The travel it is at, m (the target unless clamped).
    pub travel_m: f64,
    /// Set where the target was out of reach.
    pub clamp: Option<Clamp>,
}

/// The linkage and where it was last.
#[derive(Debug, Clone)]
pub struct Follower {
    /// The linkage followed.
    pub linkage: Linkage,
    state: State,
    travel_m: f64,
}

fn bump(travel_m: f64) -> Input {
    Input {
        travel_m,
        ..Input::default()
    }
}

impl Follower {
    /// A follower of `linkage` starting at the design position.
    pub fn new(linkage: Linkage) -> Follower {
        Follower {
            linkage,
            state: State::design(),
            travel_m: 0.0,
        }
    }

    /// Moves the linkage to wheel-centre travel `target_m` (bump +, the
    /// wheel relative to the body) from where it was, or as far towards it
    /// as it reaches. A target that is not a number is not reached either.
    pub fn follow(&mut self, target_m: f64) -> Followed {
        let clamp = |at: &Follower, reason: String| {
            Some(Clamp {
                target_m,
                reached_m: at.travel_m,
                reason,
            })
        };
        if !target_m.is_finite() {
            return Followed {
                state: self.state,
                travel_m: self.travel_m,
                clamp: clamp(self, "the travel is not a number".into()),
            };
        }
        let mut step = (target_m - self.travel_m).clamp(-MAX_STEP_M, MAX_STEP_M);
        while self.travel_m != target_m {
            let next = if (target_m - self.travel_m).abs() <= step.abs() {
                target_m
            } else {
                self.travel_m + step
            };
            match self.solve_clear_of_a_fold(next) {
                Ok(s) => {
                    self.state = s;
                    self.travel_m = next;
                    step = (2.0 * step).clamp(-MAX_STEP_M, MAX_STEP_M);
                }
                Err(e) => {
                    step /= 2.0;
                    if step.abs() < MIN_STEP_M {
                        let reason = diagnose(&self.linkage, &self.state, &bump(self.travel_m), e);
                        return Followed {
                            state: self.state,
                            travel_m: self.travel_m,
                            clamp: clamp(self, reason),
                        };
                    }
                }
            }
        }
        Followed {
            state: self.state,
            travel_m: self.travel_m,
            clamp: None,
        }
    }

    /// Solves at `travel_m` from the current state; a pose so near a fold
    /// (an arm over centre) that the linkage could not be driven back from
    /// it counts as out of reach.
    fn solve_clear_of_a_fold(&self, travel_m: f64) -> Result<State, SolveError> {
        let s = self.linkage.solve(&bump(travel_m), &self.state)?;
        match self.linkage.tangent(&s, &bump(travel_m)) {
            Some(t) if t.amax() <= MAX_RATE_PER_M => Ok(s),
            _ => Err(SolveError::Singular),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::corner::{Corner, Point, SpringArm};

    /// A parallelogram: both arms 0.4 m, level, pivot axes along x.
    fn parallelogram() -> Corner {
        let p = Point::new;
        Corner {
            lca_front: p(0.18, 0.3, 0.2),
            lca_rear: p(-0.18, 0.3, 0.2),
            lca_outer: p(0.0, 0.7, 0.2),
            uca_front: p(0.18, 0.3, 0.5),
            uca_rear: p(-0.18, 0.3, 0.5),
            uca_outer: p(0.0, 0.7, 0.5),
            tierod_inner: p(-0.15, 0.3, 0.35),
            tierod_outer: p(-0.15, 0.7, 0.35),
            spring_lower: p(0.0, 0.5, 0.2),
            spring_upper: p(0.0, 0.5, 0.7),
            damper_lower: p(0.0, 0.5, 0.2),
            damper_upper: p(0.0, 0.5, 0.7),
            spring_arm: SpringArm::Lower,
            rocker: None,
            wheel_center: p(0.0, 0.8, 0.33),
            spindle_inner: p(0.0, 0.7, 0.33),
            tire_radius_m: 0.33,
            tire_width_m: 0.2,
        }
    }

    #[test]
    fn a_reachable_history_is_followed_exactly() {
        let link = Linkage::new(&parallelogram());
        let mut f = Follower::new(link);
        for k in 0..200 {
            // ±120 mm at frames 2 ms apart of a 3 Hz sine, and a 60 mm jump
            let z = 0.12 * (k as f64 * 0.04).sin() + if k == 100 { 0.06 } else { 0.0 };
            let got = f.follow(z);
            assert!(got.clamp.is_none());
            assert_eq!(got.travel_m, z);
            // the parallelogram's arm angle: sin θ = z / 0.4 (both arms)
            let theta = (z / 0.4).asin();
            assert!((got.state.theta_lower.abs() - theta.abs()).abs() < 1e-9);
            assert!(link.residual(&got.state, &bump(z)).amax() <= 1e-12);
        }
    }

    #[test]
    fn beyond_reach_it_clamps_at_the_limit_and_says_why() {
        // 0.4 m arms from level: the wheel centre rises at most 0.4 m
        let link = Linkage::new(&parallelogram());
        let mut f = Follower::new(link);
        let got = f.follow(0.5);
        let c = got.clamp.expect("0.5 m is out of reach");
        assert_eq!(c.target_m, 0.5);
        assert!(c.reached_m > 0.39 && c.reached_m <= 0.4 + 1e-9, "{c:?}");
        assert_eq!(got.travel_m, c.reached_m);
        assert!(c.reason.contains("over centre"), "{}", c.reason);
        // back within reach it follows again
        let back = f.follow(0.1);
        assert!(back.clamp.is_none());
        // on the branch it left: B back outboard of its pivot, 0.1 m up
        let b = link.pose(&back.state, &bump(0.1)).lca_outer;
        assert!((b.z - 0.3).abs() < 1e-9 && (b.y - (0.3 + 0.15f64.sqrt())).abs() < 1e-9);
        assert!(f.follow(f64::NAN).clamp.is_some());
    }
}
