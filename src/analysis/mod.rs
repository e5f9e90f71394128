//! Analyses beyond the thesis: frequency response, speed maps, load sweeps to
//! buckling, the Rayleigh damping curve and ride comfort (ISO 2631-1).
