//! The models a `double_wishbone` scene builds, as one type: the rigid 2-DOF
//! quarter car (thesis Section 3.3.2), the FE double wishbone with unloaded
//! links and with the service link loads (Section 3.3.3, the thesis'
//! Sections 4.2–4.4). Code names a model by its [`ModelId`]; the name it
//! prints, `--model` reads and JSON carries is [`ModelId::name`].

use std::fmt;

/// One model of the double wishbone template, in the order they are built.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ModelId {
    /// Rigid links, 2 DOF (Section 3.3.2).
    Rigid,
    /// FE double wishbone, links without axial load.
    Fe,
    /// FE double wishbone carrying the link loads (geometric stiffness).
    FeLoaded,
}

impl ModelId {
    /// Every model, in build (and output) order.
    pub const ALL: [ModelId; 3] = [ModelId::Rigid, ModelId::Fe, ModelId::FeLoaded];

    /// The displayed name: `rigid`, `fe`, `fe_loaded`.
    pub const fn name(self) -> &'static str {
        match self {
            ModelId::Rigid => "rigid",
            ModelId::Fe => "fe",
            ModelId::FeLoaded => "fe_loaded",
        }
    }

    /// The model of this displayed name.
    pub fn from_name(name: &str) -> Option<ModelId> {
        ModelId::ALL.into_iter().find(|m| m.name() == name)
    }

    /// The names, comma separated, for messages: `rigid, fe, fe_loaded`.
    pub fn names() -> String {
        ModelId::ALL.map(ModelId::name).join(", ")
    }
}

impl fmt::Display for ModelId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_are_none() {
        for m in ModelId::ALL {
            assert_eq!(ModelId::from_name(m.name()), Some(m));
        }
        assert_eq!(ModelId::from_name("steel"), None);
        assert_eq!(ModelId::names(), "rigid, fe, fe_loaded");
    }
}
