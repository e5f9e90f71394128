//! The exact integrator's loop ([`super::exact`]) for large models, with the
//! modal-to-physical products batched. Each output step of the exact method
//! costs three products q = Φη, q̇ = Φη̇, q̈ = Φη̈ with the dense n × n mode
//! matrix, memory-bound matrix–vector products; here the modal coordinates
//! of [`BATCH`] steps are gathered as the columns of one n × 3·BATCH matrix
//! and multiplied by Φ at once (a matrix–matrix product, several times the
//! throughput), then handed to the observer step by step as before. The
//! recursion on the modal state is the same; only the summation order of the
//! products differs (rounding). Samples computed past an observer's stop are
//! dropped.

use super::exact::{ExactDiscretisation, ModalState};
use super::observer::{Observer, Sample};
use super::road::RoadInput;
use super::simulate::{RunStats, SimulationError};
use nalgebra::{DMatrix, DVector};

/// Hands a sample to the observer (counting it); `true` when it asked to stop.
pub(crate) type Emit<'a> =
    dyn FnMut(&Sample, &mut dyn Observer, &mut RunStats) -> Result<bool, SimulationError> + 'a;

/// Output steps per matrix–matrix product.
pub const BATCH: usize = 64;

/// Runs steps 0..=`steps` of step `h_s` from modal state `z`, handing each
/// sample to `emit` (which returns whether to stop).
#[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
pub(crate) fn run(
    exact: &ExactDiscretisation,
    road: &RoadInput,
    h_s: f64,
    steps: u64,
    mut z: ModalState,
    observer: &mut dyn Observer,
    stats: &mut RunStats,
    emit: &mut Emit,
) -> Result<(), SimulationError> {
    let phi = exact.modes();
    let n = phi.nrows();
    let time = |k: u64| k as f64 * h_s;
    let mut w = DMatrix::<f64>::zeros(n, 3 * BATCH);
    let mut p = DMatrix::<f64>::zeros(n, 3 * BATCH);
    let (mut q, mut qd, mut qdd) = (DVector::zeros(n), DVector::zeros(n), DVector::zeros(n));
    let mut roads = [0.0; BATCH];
    let mut u = road.height_at(0.0);
    let mut k: u64 = 0;
    while k <= steps {
        let count = BATCH.min((steps - k + 1) as usize);
        for b in 0..count {
            let step = k + b as u64;
            if step > 0 {
                let u1 = road.height_at(time(step));
                exact.step(&mut z, u, u1);
                u = u1;
            }
            roads[b] = u;
            let (eta, rest) = w.as_mut_slice()[3 * b * n..3 * (b + 1) * n].split_at_mut(n);
            let (eta_d, eta_dd) = rest.split_at_mut(n);
            exact.modal_coordinates(&z, u, eta, eta_d, eta_dd);
        }
        let cols = 3 * count;
        p.columns_mut(0, cols)
            .gemm(1.0, phi, &w.columns(0, cols), 0.0);
        for (b, &road_m) in roads.iter().enumerate().take(count) {
            let step = k + b as u64;
            if step > 0 {
                stats.integrator_steps += 1;
            }
            q.copy_from(&p.column(3 * b));
            qd.copy_from(&p.column(3 * b + 1));
            qdd.copy_from(&p.column(3 * b + 2));
            let s = Sample {
                t_s: time(step),
                road_m,
                q: &q,
                qd: &qd,
                qdd: &qdd,
            };
            if emit(&s, observer, stats)? && step < steps {
                stats.stopped_early = true;
                return Ok(());
            }
        }
        k += count as u64;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::system::LinearSystem;
    use crate::dynamics::{IntegratorKind, RoadProfile, SimulationSpec, simulate};
    use std::ops::ControlFlow;

    /// Keeps q, q̇, q̈ of every sample, stopping after `stop_after` samples.
    struct Keep(Vec<[DVector<f64>; 3]>, usize);

    impl Observer for Keep {
        fn observe(&mut self, s: &Sample) -> ControlFlow<()> {
            self.0.push([s.q.clone(), s.qd.clone(), s.qdd.clone()]);
            if self.0.len() >= self.1 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        }
    }

    /// The batched loop (what `simulate` runs for the 386-coordinate model of
    /// 64 elements per arm) equals the step-by-step matrix–vector loop of the
    /// exact method to 1e-12 of each quantity's largest value, over 0.3 s
    /// (five batches and a part); a stop inside a batch stops there.
    #[test]
    fn batched_products_equal_the_step_by_step_loop() {
        let scene =
            crate::scene::load_embedded_thesis(&["links.elements_per_arm=64".into()]).unwrap();
        let model = crate::scene::build::solve_scene(&scene).unwrap()[2]
            .model
            .clone();
        assert!(model.dof_count() > crate::linalg::DENSE_MAX_DOFS);
        let road = RoadInput::from_kmh(
            RoadProfile::Sine {
                wavelength_m: 6.0,
                amplitude_m: 0.02,
            },
            80.0,
        );
        let spec = SimulationSpec {
            duration_s: 0.3,
            output_hz: 1000.0,
            integrator: IntegratorKind::Exact,
            rtol: 1e-6,
            atol: 1e-9,
            max_steps: 1_000_000,
            initial: None,
        };
        let mut batched = Keep(Vec::new(), usize::MAX);
        let stats = simulate(&model, &road, &spec, &mut batched).unwrap();
        assert_eq!(batched.0.len(), 301);
        assert_eq!(stats.integrator_steps, 300);

        let sys = LinearSystem::new(&model).unwrap();
        let exact =
            ExactDiscretisation::new(&sys, model.damping.a1_per_s, model.damping.a2_s, 1e-3)
                .unwrap();
        let n = model.dof_count();
        let mut z = exact.modal_state(&DVector::zeros(n), &DVector::zeros(n));
        let mut work = [DVector::zeros(n), DVector::zeros(n), DVector::zeros(n)];
        let (mut q, mut qd, mut qdd) = (DVector::zeros(n), DVector::zeros(n), DVector::zeros(n));
        let mut u = road.height_at(0.0);
        let mut worst = 0.0f64;
        for (k, kept) in batched.0.iter().enumerate() {
            if k > 0 {
                let u1 = road.height_at(k as f64 * 1e-3);
                exact.step(&mut z, u, u1);
                u = u1;
            }
            exact.physical(&z, u, &mut q, &mut qd, &mut qdd, &mut work);
            for (a, b) in kept.iter().zip([&q, &qd, &qdd]) {
                worst = worst.max((a - b).amax() / b.amax().max(f64::MIN_POSITIVE));
            }
        }
        eprintln!("worst relative difference {worst:.2e}");
        assert!(worst < 1e-12);

        let mut stopped = Keep(Vec::new(), 70);
        let stats = simulate(&model, &road, &spec, &mut stopped).unwrap();
        assert!(stats.stopped_early);
        assert_eq!((stopped.0.len(), stats.output_steps), (70, 70));
    }
}
