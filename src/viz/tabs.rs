//! The tabs a recording can open on (`run --open-tab`, `snapshot --tab`):
//! each names its place in the blueprint ([`super::blueprint::Opening`])
//! and the timeline its views are drawn against, so that a tab opens with
//! its data in view rather than on another tab's timeline.

use super::blueprint::Opening;
use super::paths;

/// A tab of the default layout, or a sub-tab of the Analyses tab.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tab {
    /// The 3-D time response and its plots.
    Time,
    /// The mode shapes, animated.
    Modes,
    /// The Analyses tab on its static figures.
    Analyses,
    /// The Analyses tab on the frequency response.
    Frf,
    /// The Analyses tab on the speed map.
    SpeedMap,
    /// The Analyses tab on the load sweep to buckling.
    LoadSweep,
    /// The Analyses tab on damping and ride comfort.
    Comfort,
    /// The exact 3-D kinematics over wheel travel.
    Kinematics,
    /// Frequencies, loads and the scene as a table.
    Table,
}

impl Tab {
    /// Every tab, in the layout's order.
    pub const ALL: [Tab; 9] = [
        Tab::Time,
        Tab::Modes,
        Tab::Analyses,
        Tab::Frf,
        Tab::SpeedMap,
        Tab::LoadSweep,
        Tab::Comfort,
        Tab::Kinematics,
        Tab::Table,
    ];

    /// The name on the command line (and of `snapshot`'s PNG).
    pub fn name(self) -> &'static str {
        match self {
            Tab::Time => "time",
            Tab::Modes => "modes",
            Tab::Analyses => "analyses",
            Tab::Frf => "frf",
            Tab::SpeedMap => "speed-map",
            Tab::LoadSweep => "load-sweep",
            Tab::Comfort => "comfort",
            Tab::Kinematics => "kinematics",
            Tab::Table => "table",
        }
    }

    /// The tab called `name`, or a message listing the names.
    pub fn parse(name: &str) -> Result<Tab, String> {
        Tab::ALL
            .into_iter()
            .find(|t| t.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = Tab::ALL.iter().map(|t| t.name()).collect();
                format!("no tab `{name}`; one of {}", names.join(", "))
            })
    }

    /// Where it sits in the layout.
    pub fn opening(self) -> Opening {
        let (tab, analyses_tab) = match self {
            Tab::Time => (0, 0),
            Tab::Modes => (1, 0),
            Tab::Analyses => (2, 0),
            Tab::Frf => (2, 1),
            Tab::SpeedMap => (2, 2),
            Tab::LoadSweep => (2, 3),
            Tab::Comfort => (2, 4),
            Tab::Kinematics => (3, 0),
            Tab::Table => (4, 0),
        };
        Opening { tab, analyses_tab }
    }

    /// The timeline its views are drawn against.
    pub fn timeline(self) -> &'static str {
        match self {
            Tab::Time | Tab::Modes | Tab::Analyses | Tab::Table => paths::SIM_TIME,
            Tab::Frf | Tab::Comfort => paths::analysis::FREQUENCY_MHZ,
            Tab::SpeedMap => paths::analysis::SPEED_KMH,
            Tab::LoadSweep => paths::analysis::LOAD_FACTOR,
            Tab::Kinematics => super::kinematics::TRAVEL_MM,
        }
    }

    /// Whether the recording plays on opening (the animated tabs), or stays
    /// at the end of its timeline (a curve drawn whole).
    pub fn plays(self) -> bool {
        matches!(self, Tab::Time | Tab::Modes)
    }

    /// The default layout of `s` and its `models`, opened on this tab.
    pub fn layout(
        self,
        s: &crate::scene::WishboneScene,
        models: &[crate::scene::build::SolvedModel],
    ) -> super::blueprint_tree::Layout {
        let mut layout = super::blueprint::layout_for(s, models, self.opening());
        layout.timeline = self.timeline().into();
        layout.play = self.plays();
        layout
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_parses_back_and_an_unknown_one_lists_them() {
        for t in Tab::ALL {
            assert_eq!(Tab::parse(t.name()), Ok(t));
        }
        let e = Tab::parse("mode").unwrap_err();
        assert!(
            e.contains("no tab `mode`") && e.contains("modes, analyses"),
            "{e}"
        );
    }

    #[test]
    fn each_tab_opens_at_its_own_place() {
        let places: std::collections::HashSet<_> = Tab::ALL
            .iter()
            .map(|t| (t.opening().tab, t.opening().analyses_tab))
            .collect();
        assert_eq!(places.len(), Tab::ALL.len());
    }
}
