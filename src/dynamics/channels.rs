//! The quarter-car output channels of a time response (thesis Figures
//! 4.1–4.12): road input, body displacement / velocity /
//! acceleration, wheel displacement, suspension deflection, dynamic tire
//! force and link axial force increments, read off a [`Sample`] through the
//! model's [`QuarterCarOutputs`] probes.

use super::channel::Channel;
use super::observer::{Observer, Sample};
use crate::model::QuarterCarOutputs;
use std::ops::ControlFlow;

/// The fixed columns: `time_s`, then each [`Channel::TIME_RESPONSE`]
/// channel's [`Channel::column`] (unit in the name).
pub const FIXED_CHANNEL_NAMES: [&str; 8] = {
    let mut names = ["time_s"; 8];
    let mut i = 0;
    while i < Channel::TIME_RESPONSE.len() {
        names[i + 1] = Channel::TIME_RESPONSE[i].column();
        i += 1;
    }
    names
};

/// The column of the axial force increment of link `probe`:
/// `link_axial_force_<probe>_n`.
pub fn link_column(probe: &str) -> String {
    format!("link_axial_force_{probe}_n")
}

/// All channel names of a model: the fixed ones, then one [`link_column`]
/// per link probe. Used as CSV headers.
pub fn channel_names(outputs: &QuarterCarOutputs) -> Vec<String> {
    FIXED_CHANNEL_NAMES
        .iter()
        .map(|s| s.to_string())
        .chain(
            outputs
                .link_axial_force_n
                .iter()
                .map(|p| link_column(&p.name)),
        )
        .collect()
}

/// The channel values of one output step.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelSample {
    /// Time, s.
    pub time_s: f64,
    /// Road input y_g, m.
    pub road_m: f64,
    /// Body vertical displacement, m.
    pub body_displacement_m: f64,
    /// Body vertical velocity, m/s.
    pub body_velocity_m_s: f64,
    /// Body vertical acceleration, m/s².
    pub body_acceleration_m_s2: f64,
    /// Wheel vertical displacement, m.
    pub wheel_displacement_m: f64,
    /// Suspension deflection, m, compression positive.
    pub suspension_deflection_m: f64,
    /// Dynamic tire force k_t·(y_g − q_wheel), N, compression positive.
    pub tire_force_n: f64,
    /// Axial force increment of each link, N, tension positive.
    pub link_axial_force_n: Vec<f64>,
}

impl ChannelSample {
    /// Reads the channels off a sample.
    pub fn new(outputs: &QuarterCarOutputs, s: &Sample) -> ChannelSample {
        let wheel = s.q[outputs.wheel_dof];
        ChannelSample {
            time_s: s.t_s,
            road_m: s.road_m,
            body_displacement_m: s.q[outputs.body_dof],
            body_velocity_m_s: s.qd[outputs.body_dof],
            body_acceleration_m_s2: s.qdd[outputs.body_dof],
            wheel_displacement_m: wheel,
            suspension_deflection_m: outputs.suspension_deflection.value(s.q),
            tire_force_n: {
                let f = outputs.tire_stiffness_n_per_m * (s.road_m - wheel);
                outputs.tire_static_load_n.map_or(f, |f0| f.max(-f0))
            },
            link_axial_force_n: outputs
                .link_axial_force_n
                .iter()
                .map(|p| p.value(s.q))
                .collect(),
        }
    }

    /// The value of one channel.
    pub fn get(&self, channel: Channel) -> f64 {
        match channel {
            Channel::Road => self.road_m,
            Channel::BodyDisplacement => self.body_displacement_m,
            Channel::BodyVelocity => self.body_velocity_m_s,
            Channel::BodyAcceleration => self.body_acceleration_m_s2,
            Channel::WheelDisplacement => self.wheel_displacement_m,
            Channel::SuspensionDeflection => self.suspension_deflection_m,
            Channel::TireForce => self.tire_force_n,
        }
    }

    /// The values in the order of [`channel_names`].
    pub fn values(&self) -> Vec<f64> {
        let mut v = vec![self.time_s];
        v.extend(Channel::TIME_RESPONSE.map(|c| self.get(c)));
        v.extend_from_slice(&self.link_axial_force_n);
        v
    }
}

/// A whole run's channels, one `Vec` per channel (an observer that records
/// everything; use it for plots and CSV of bounded runs).
#[derive(Debug, Clone)]
pub struct Channels {
    /// The model's output probes.
    outputs: QuarterCarOutputs,
    /// Link names, one per `link_axial_force_n` series.
    pub link_names: Vec<String>,
    /// Time, s.
    pub time_s: Vec<f64>,
    /// Road input, m.
    pub road_m: Vec<f64>,
    /// Body displacement, m.
    pub body_displacement_m: Vec<f64>,
    /// Body velocity, m/s.
    pub body_velocity_m_s: Vec<f64>,
    /// Body acceleration, m/s².
    pub body_acceleration_m_s2: Vec<f64>,
    /// Wheel displacement, m.
    pub wheel_displacement_m: Vec<f64>,
    /// Suspension deflection, m.
    pub suspension_deflection_m: Vec<f64>,
    /// Dynamic tire force, N.
    pub tire_force_n: Vec<f64>,
    /// Link axial force increments, N: `link_axial_force_n[link][step]`.
    pub link_axial_force_n: Vec<Vec<f64>>,
}

impl Channels {
    /// An empty recorder for a model with these outputs.
    pub fn new(outputs: &QuarterCarOutputs) -> Channels {
        Channels {
            outputs: outputs.clone(),
            link_names: outputs
                .link_axial_force_n
                .iter()
                .map(|p| p.name.clone())
                .collect(),
            time_s: vec![],
            road_m: vec![],
            body_displacement_m: vec![],
            body_velocity_m_s: vec![],
            body_acceleration_m_s2: vec![],
            wheel_displacement_m: vec![],
            suspension_deflection_m: vec![],
            tire_force_n: vec![],
            link_axial_force_n: vec![vec![]; outputs.link_axial_force_n.len()],
        }
    }

    /// Appends one step.
    pub fn push(&mut self, c: ChannelSample) {
        self.time_s.push(c.time_s);
        self.road_m.push(c.road_m);
        self.body_displacement_m.push(c.body_displacement_m);
        self.body_velocity_m_s.push(c.body_velocity_m_s);
        self.body_acceleration_m_s2.push(c.body_acceleration_m_s2);
        self.wheel_displacement_m.push(c.wheel_displacement_m);
        self.suspension_deflection_m.push(c.suspension_deflection_m);
        self.tire_force_n.push(c.tire_force_n);
        for (series, v) in self.link_axial_force_n.iter_mut().zip(c.link_axial_force_n) {
            series.push(v);
        }
    }

    /// Number of recorded steps.
    pub fn len(&self) -> usize {
        self.time_s.len()
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.time_s.is_empty()
    }

    /// One channel's series.
    pub fn series(&self, channel: Channel) -> &[f64] {
        match channel {
            Channel::Road => &self.road_m,
            Channel::BodyDisplacement => &self.body_displacement_m,
            Channel::BodyVelocity => &self.body_velocity_m_s,
            Channel::BodyAcceleration => &self.body_acceleration_m_s2,
            Channel::WheelDisplacement => &self.wheel_displacement_m,
            Channel::SuspensionDeflection => &self.suspension_deflection_m,
            Channel::TireForce => &self.tire_force_n,
        }
    }
}

impl Observer for Channels {
    fn observe(&mut self, sample: &Sample) -> ControlFlow<()> {
        let c = ChannelSample::new(&self.outputs, sample);
        self.push(c);
        ControlFlow::Continue(())
    }
}
