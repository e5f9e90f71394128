//! Plane frame finite elements, thesis Section 3.2: element matrices, the
//! spring element, the coordinate transformation, and the assembly of a
//! frame with shared (tied) and released degrees of freedom.

pub mod assembly;
pub mod condense;
pub mod element;
pub mod frame;
pub mod layout;
pub mod wishbone;
pub mod wishbone_node;
