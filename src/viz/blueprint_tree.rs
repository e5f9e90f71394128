//! A viewer layout logged by hand to a blueprint stream, so that views can
//! carry properties the Rust blueprint builder keeps crate-private (the 3-D
//! camera `EyeControls3D`, `PlotLegend`, `TimeAxis`, …). It does what
//! `re_sdk`'s own blueprint code does (re_sdk 0.36.3 `blueprint/api.rs`,
//! `container.rs`, `view.rs`) with public pieces only: a memory
//! `RecordingStreamBuilder::blueprint()` stream on the `blueprint` sequence
//! timeline, the blueprint archetypes (`ViewportBlueprint`,
//! `ContainerBlueprint`, `ViewBlueprint`, `ViewContents`, panels) and each
//! property archetype at `view/<id>/<ArchetypeName>`, then
//! `RecordingStream::send_blueprint` with an activation command. Ids are
//! deterministic, so the same scene gives the same layout.

use rerun::external::re_log_types::BlueprintActivationCommand;
use rerun::external::re_sdk_types::blueprint::{archetypes as bp, components as bpc};
use rerun::log::LogMsg;
use rerun::{AsComponents, RecordingStream, RecordingStreamResult, SerializedComponentBatch};

/// One node of the layout: a container or a view.
pub enum Node {
    /// Tabs, horizontal, vertical or grid.
    Container {
        /// Its kind.
        kind: bpc::ContainerKind,
        /// Its name (the tab title).
        name: String,
        /// Its children.
        children: Vec<Node>,
        /// Column shares (horizontal).
        col_shares: Option<Vec<f32>>,
        /// Row shares (vertical).
        row_shares: Option<Vec<f32>>,
        /// The active tab (tabs).
        active: Option<usize>,
    },
    /// A view.
    View {
        /// `3D`, `TimeSeries`, `TextDocument`, `2D`.
        class: &'static str,
        /// Its title.
        name: String,
        /// Space origin.
        origin: String,
        /// Properties: archetype name and its component batches.
        properties: Vec<(&'static str, Vec<SerializedComponentBatch>)>,
    },
}

fn container(kind: bpc::ContainerKind, name: impl Into<String>, children: Vec<Node>) -> Node {
    Node::Container {
        kind,
        name: name.into(),
        children,
        col_shares: None,
        row_shares: None,
        active: None,
    }
}

impl Node {
    /// Tabs.
    pub fn tabs(name: impl Into<String>, children: Vec<Node>) -> Node {
        container(bpc::ContainerKind::Tabs, name, children)
    }
    /// Side by side.
    pub fn horizontal(name: impl Into<String>, children: Vec<Node>) -> Node {
        container(bpc::ContainerKind::Horizontal, name, children)
    }
    /// Stacked.
    pub fn vertical(name: impl Into<String>, children: Vec<Node>) -> Node {
        container(bpc::ContainerKind::Vertical, name, children)
    }
    /// A grid.
    pub fn grid(name: impl Into<String>, children: Vec<Node>) -> Node {
        container(bpc::ContainerKind::Grid, name, children)
    }
    /// A view of class `class`.
    pub fn view(class: &'static str, name: impl Into<String>, origin: impl Into<String>) -> Node {
        Node::View {
            class,
            name: name.into(),
            origin: origin.into(),
            properties: Vec::new(),
        }
    }
    /// Column shares of a horizontal container.
    pub fn with_col_shares(mut self, shares: &[f32]) -> Node {
        if let Node::Container { col_shares, .. } = &mut self {
            *col_shares = Some(shares.to_vec());
        }
        self
    }
    /// Row shares of a vertical container.
    pub fn with_row_shares(mut self, shares: &[f32]) -> Node {
        if let Node::Container { row_shares, .. } = &mut self {
            *row_shares = Some(shares.to_vec());
        }
        self
    }
    /// The tab shown first.
    pub fn with_active(mut self, index: usize) -> Node {
        if let Node::Container { active, .. } = &mut self {
            *active = Some(index);
        }
        self
    }
    /// A view property, e.g. `("EyeControls3D", &EyeControls3D::new()…)`.
    pub fn with_property(mut self, name: &'static str, archetype: &dyn AsComponents) -> Node {
        if let Node::View { properties, .. } = &mut self {
            properties.push((name, archetype.as_serialized_batches()));
        }
        self
    }
}

/// The whole layout: the root and the time panel's settings.
pub struct Layout {
    /// The root container.
    pub root: Node,
    /// The active timeline.
    pub timeline: String,
    /// Start playing (looping over the whole timeline).
    pub play: bool,
}

/// A deterministic id: its uuid text and bytes.
fn id(counter: &mut u64) -> (String, [u8; 16]) {
    *counter += 1;
    let mut b = [0u8; 16];
    b[..8].copy_from_slice(b"wishbone");
    b[8..].copy_from_slice(&counter.to_be_bytes());
    b[6] = 0x40 | (b[6] & 0x0f);
    b[8] = 0x80 | (b[8] & 0x3f);
    let h: Vec<String> = b.iter().map(|x| format!("{x:02x}")).collect();
    let text = format!(
        "{}-{}-{}-{}-{}",
        h[0..4].concat(),
        h[4..6].concat(),
        h[6..8].concat(),
        h[8..10].concat(),
        h[10..16].concat()
    );
    (text, b)
}

/// Logs `node` and its children; returns its blueprint path and id bytes.
fn log_node(
    rec: &RecordingStream,
    node: &Node,
    counter: &mut u64,
) -> RecordingStreamResult<(String, [u8; 16])> {
    let (text, bytes) = id(counter);
    match node {
        Node::View {
            class,
            name,
            origin,
            properties,
        } => {
            let path = format!("view/{text}");
            rec.log(
                format!("{path}/ViewContents"),
                &bp::ViewContents::new([bpc::QueryExpression("$origin/**".into())]),
            )?;
            rec.log(
                path.as_str(),
                &bp::ViewBlueprint::new(bpc::ViewClass((*class).into()))
                    .with_display_name(rerun::components::Name(name.clone().into()))
                    .with_space_origin(origin.as_str()),
            )?;
            for (prop, batches) in properties {
                rec.log_serialized_batches(
                    format!("{path}/{prop}"),
                    false,
                    batches.iter().cloned(),
                )?;
            }
            Ok((path, bytes))
        }
        Node::Container {
            kind,
            name,
            children,
            col_shares,
            row_shares,
            active,
        } => {
            let path = format!("container/{text}");
            let mut kids = Vec::new();
            for c in children {
                kids.push(log_node(rec, c, counter)?.0);
            }
            let mut arch = bp::ContainerBlueprint::new(*kind)
                .with_display_name(rerun::components::Name(name.clone().into()))
                .with_contents(kids.iter().map(|k| bpc::IncludedContent(k.as_str().into())));
            if let Some(s) = col_shares {
                arch = arch.with_col_shares(s.iter().map(|&v| bpc::ColumnShare(v.into())));
            }
            if let Some(s) = row_shares {
                arch = arch.with_row_shares(s.iter().map(|&v| bpc::RowShare(v.into())));
            }
            if let Some(k) = active.and_then(|i| kids.get(i)) {
                arch = arch.with_active_tab(bpc::ActiveTab(k.as_str().into()));
            }
            rec.log(path.as_str(), &arch)?;
            Ok((path, bytes))
        }
    }
}

/// The blueprint messages of `layout` for application `app`, and the
/// command that makes it active (and the default).
pub fn layout_messages(
    app: &'static str,
    layout: &Layout,
) -> RecordingStreamResult<(Vec<LogMsg>, BlueprintActivationCommand)> {
    let (rec, storage) = rerun::RecordingStreamBuilder::new(app)
        .blueprint()
        .memory()?;
    rec.set_time_sequence("blueprint", 0);
    let mut counter = 0;
    let (_, root) = log_node(&rec, &layout.root, &mut counter)?;
    rec.log(
        "viewport",
        &bp::ViewportBlueprint::new()
            .with_root_container(bpc::RootContainer(root.into()))
            .with_auto_layout(bpc::AutoLayout(false.into()))
            .with_auto_views(bpc::AutoViews(false.into())),
    )?;
    let collapsed = bp::PanelBlueprint::new().with_state(bpc::PanelState::Collapsed);
    rec.log("blueprint_panel", &collapsed)?;
    rec.log("selection_panel", &collapsed)?;
    let mut time = bp::TimePanelBlueprint::new()
        .with_state(bpc::PanelState::Collapsed)
        .with_timeline(bpc::TimelineName(layout.timeline.as_str().into()));
    if layout.play {
        time = time
            .with_play_state(bpc::PlayState::Playing)
            .with_loop_mode(bpc::LoopMode::All);
    } else {
        time = time.with_play_state(bpc::PlayState::Paused);
    }
    rec.log("time_panel", &time)?;
    let store = rec
        .store_info()
        .expect("a blueprint stream has store info")
        .store_id
        .clone();
    // A memory sink holds what it got; take() flushes the batcher first.
    let msgs = storage.take();
    Ok((msgs, BlueprintActivationCommand::make_active(store)))
}

/// Sends `layout` to `rec` and makes it the active blueprint.
pub fn send_layout(
    rec: &RecordingStream,
    app: &'static str,
    layout: &Layout,
) -> RecordingStreamResult<()> {
    let (msgs, activate) = layout_messages(app, layout)?;
    rec.send_blueprint(msgs, activate);
    Ok(())
}
