//! Analyses beyond the thesis: frequency response, speed maps, load sweeps to
//! buckling, the Rayleigh damping curve and ride comfort (ISO 2631-1).
//!
//! Every analysis consumes a [`crate::model::Model`] (or its bare matrices)
//! and returns plain result structs; none names a viewer type.
//!
//! | module | concept | follows |
//! |---|---|---|
//! | [`frequency_response`] | complex response per unit road amplitude | (K + S − ω²M + iωC)X = r, thesis eq 3.40 |
//! | [`modal_frf`] | the frequency response of a large model by modal superposition (Sherman–Morrison for a damper), one decomposition for all analyses | Φᵀ C Φ diagonal for eq 3.36 |
//! | [`speed_map`] | response amplitudes versus vehicle speed | ω_e = 2πV/L_r, thesis eq 3.34 |
//! | [`generalized_eigen`] | symmetric generalized eigenproblems by Cholesky, for buckling | (K + λS)φ = 0 |
//! | [`link_load_cases`] | the thesis load cases as link axial forces, unit-load geometric stiffness per link | eqs 2.5–2.26, 3.8 |
//! | [`load_sweep`] | natural frequencies versus load factor up to linear buckling, link utilisation | (K + λS₁)φ = 0, eq 3.41, P_E = π²EI/L² |
//! | [`load_sweep_lowest`] | the load sweep of a large model: lowest modes by subspace iteration, buckling by Lanczos | Bathe §11.6; Golub & Van Loan §10.1 |
//! | [`rayleigh_curve`] | damping ratio versus frequency | thesis eq 3.37 |
//! | [`iso2631`] | the W_k weighting, weighted RMS, comfort bands | ISO 2631-1:1997 Annex A, Annex C |
//! | [`ride_comfort`] | a_w on an ISO 8608 random road, spectrally | ISO 8608, ISO 2631-1 |
//! | [`suite`] | all of the above for one scene at the commands' defaults | what `wishbone run` shows |

// Parameter checks are written `!(x > 0.0)` on purpose: they reject NaN too.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod error;
pub mod frequency_response;
pub mod generalized_eigen;
pub mod iso2631;
pub mod link_load_cases;
pub mod load_sweep;
pub mod load_sweep_lowest;
pub mod modal_frf;
pub mod rayleigh_curve;
pub mod ride_comfort;
pub mod speed_map;
pub mod suite;

#[cfg(test)]
mod test_models;

pub use error::AnalysisError;
