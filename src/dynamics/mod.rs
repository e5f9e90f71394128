//! Response to base excitation, thesis Sections 3.4 and 3.5.2: road profiles,
//! integrators of M q̈ + C q̇ + (K + S) q = r · y_g(t), and the output channels.
