//! Linear algebra for large (finely meshed) models: the FE double wishbone
//! with many elements per arm has a few hundred coordinates but only a few
//! nonzeros per row, and the analyses need its lowest modes only. Dense
//! O(n³) work per load factor or per frequency is what made a 64-element
//! run take minutes.
//!
//! | module | concept | follows |
//! |---|---|---|
//! | [`skyline`] | symmetric matrices in variable-band (envelope) storage, their Cholesky and LDLᵀ factors | George & Liu, *Computer Solution of Large Sparse Positive Definite Systems* (1981), ch. 4; Bathe, *Finite Element Procedures* (1996), §8.2.3 |
//! | [`subspace`] | the lowest eigenpairs of K φ = ω² M φ by subspace iteration, with a Sturm sequence check | Bathe, *Finite Element Procedures*, §11.6 (subspace iteration), §11.4.3 (Sturm sequence) |
//! | [`lanczos`] | the largest eigenvalue of a symmetric operator by Lanczos with full reorthogonalisation | Golub & Van Loan, *Matrix Computations* (4th ed.), §10.1 |
//!
//! Models of at most [`DENSE_MAX_DOFS`] coordinates (the thesis scene has
//! 14) keep the dense methods of [`crate::modal`] and [`crate::analysis`],
//! which stay in the code as the second method the fast paths are tested
//! against.

pub mod lanczos;
pub mod skyline;
pub mod subspace;

/// Models with at most this many coordinates use the dense methods; larger
/// ones the structured ones of this module and of
/// [`crate::analysis::modal_frf`]. 64 coordinates are 10 elements per arm
/// of the FE double wishbone (2 + 6 per element).
pub const DENSE_MAX_DOFS: usize = 64;
