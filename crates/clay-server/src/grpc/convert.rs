//! The only place that converts between protobuf messages and the core's
//! and the session's types. Every conversion validates, and errors name the
//! field that is wrong.

use clay_core::scenario::DensityStats;
use clay_core::tool::{Axis, Direction, Operation, Shape, ToolId};
use clay_core::{AlphaQ16, Params, Rule};
use clay_proto::v1 as pb;

use crate::data::{Cut, Listed};
use crate::error::ServiceError;
use crate::registry::Dormant;
use crate::session::{HistoryItem, Life, OpRequest, OpResult, RunState, Session, Status, ToolPos};

type R<T> = Result<T, ServiceError>;

pub fn rule(r: i32) -> R<Rule> {
    match pb::Rule::try_from(r) {
        Ok(pb::Rule::Arata) => Ok(Rule::Arata),
        Ok(pb::Rule::Bingham) => Ok(Rule::Bingham),
        Ok(pb::Rule::Sorted) => Ok(Rule::Sorted),
        Ok(pb::Rule::Prorata) => Ok(Rule::Prorata),
        _ => Err(ServiceError::invalid(
            "params.rule",
            format!("{r} is not a rule (1 arata, 2 bingham, 3 sorted, 4 prorata)"),
        )),
    }
}

pub fn rule_to_pb(r: Rule) -> pb::Rule {
    match r {
        Rule::Arata => pb::Rule::Arata,
        Rule::Bingham => pb::Rule::Bingham,
        Rule::Sorted => pb::Rule::Sorted,
        Rule::Prorata => pb::Rule::Prorata,
    }
}

pub fn params(p: Option<&pb::Params>) -> R<Params> {
    let p = p.ok_or_else(|| ServiceError::invalid("params", "missing"))?;
    let alpha = if p.alpha == 0.0 {
        AlphaQ16::default()
    } else {
        AlphaQ16::from_real(p.alpha).map_err(|e| ServiceError::invalid("params.alpha", e))?
    };
    Ok(Params::new(rule(p.rule)?, p.threshold).with_alpha(alpha).with_seed(p.seed))
}

pub fn params_to_pb(p: &Params) -> pb::Params {
    pb::Params {
        rule: rule_to_pb(p.rule) as i32,
        threshold: p.threshold,
        alpha: p.alpha.q16() as f64 / 65536.0,
        seed: p.seed,
    }
}

pub fn point(p: Option<&pb::Point>, field: &str) -> R<[i64; 3]> {
    let p = p.ok_or_else(|| ServiceError::invalid(field, "missing"))?;
    Ok([p.x, p.y, p.z])
}

pub fn point_to_pb(p: [i64; 3]) -> pb::Point {
    pb::Point { x: p[0], y: p[1], z: p[2] }
}

pub fn axis(a: i32, field: &str) -> R<Axis> {
    match pb::Axis::try_from(a) {
        Ok(pb::Axis::X) => Ok(Axis::X),
        Ok(pb::Axis::Y) => Ok(Axis::Y),
        Ok(pb::Axis::Z) => Ok(Axis::Z),
        Err(_) => Err(ServiceError::invalid(field, format!("{a} is not an axis"))),
    }
}

pub fn shape(s: Option<&pb::Shape>, field: &str) -> R<Shape> {
    let kind = s.and_then(|s| s.kind.as_ref()).ok_or_else(|| ServiceError::invalid(field, "missing"))?;
    Ok(match kind {
        pb::shape::Kind::Box(b) => {
            let size = point(b.size.as_ref(), &format!("{field}.box.size"))?;
            if size.iter().any(|&v| v < 0) {
                return Err(ServiceError::invalid(&format!("{field}.box.size"), "sides must not be negative"));
            }
            Shape::Box { min: point(b.min.as_ref(), &format!("{field}.box.min"))?, size: size.map(|v| v as u64) }
        }
        pb::shape::Kind::Sphere(s) => {
            Shape::Sphere { center: point(s.center.as_ref(), &format!("{field}.sphere.center"))?, radius: s.radius }
        }
        pb::shape::Kind::Cylinder(c) => Shape::Cylinder {
            axis: axis(c.axis, &format!("{field}.cylinder.axis"))?,
            center: point(c.center.as_ref(), &format!("{field}.cylinder.center"))?,
            radius: c.radius,
            length: c.length,
        },
    })
}

pub fn tool_id(t: u32, field: &str) -> R<ToolId> {
    if t as usize >= clay_core::tool::MAX_TOOLS {
        return Err(ServiceError::invalid(
            field,
            format!("tool id {t} is past the limit of {}", clay_core::tool::MAX_TOOLS),
        ));
    }
    Ok(ToolId(t as u8))
}

/// A command as a core operation; `max_path` bounds stroke paths.
pub fn operation(c: &pb::ToolCommand, max_path: usize) -> R<Operation> {
    use pb::tool_command::Command as C;
    let cmd = c.command.as_ref().ok_or_else(|| ServiceError::invalid("command", "missing"))?;
    Ok(match cmd {
        C::Place(p) => {
            Operation::Place { tool: tool_id(p.tool, "place.tool")?, shape: shape(p.shape.as_ref(), "place.shape")? }
        }
        C::Move(m) => {
            if m.path.is_empty() || m.path.len() > max_path {
                return Err(ServiceError::invalid(
                    "move.path",
                    format!("needs 1 to {max_path} points, got {}", m.path.len()),
                ));
            }
            Operation::Stroke {
                tool: tool_id(m.tool, "move.tool")?,
                path: m.path.iter().map(|p| [p.x, p.y, p.z]).collect(),
            }
        }
        C::UnitMove(u) => Operation::Move {
            tool: tool_id(u.tool, "unit_move.tool")?,
            direction: Direction { axis: axis(u.axis, "unit_move.axis")?, positive: u.positive },
        },
        C::Remove(r) => Operation::Remove { tool: tool_id(r.tool, "remove.tool")? },
        C::Deposit(d) => Operation::Deposit { shape: shape(d.shape.as_ref(), "deposit.shape")?, amount: d.amount },
        C::Carve(c) => Operation::Carve { shape: shape(c.shape.as_ref(), "carve.shape")? },
    })
}

/// Longest `idempotency_key`, in bytes: what the log keeps.
pub const MAX_IDEMPOTENCY_KEY: usize = crate::codec::MAX_KEY_BYTES;

/// A command as the actor's request: a conversion error becomes a refusal
/// acknowledged in order, like any other.
pub fn op_request(c: &pb::ToolCommand, max_path: usize) -> OpRequest {
    let key = (!c.idempotency_key.is_empty()).then(|| c.idempotency_key.clone());
    let op = if c.idempotency_key.len() > MAX_IDEMPOTENCY_KEY {
        Err(format!("`idempotency_key` is {} bytes, more than {MAX_IDEMPOTENCY_KEY}", c.idempotency_key.len()))
    } else {
        operation(c, max_path).map_err(|e| e.to_string())
    };
    OpRequest { op, settle_max_steps: c.settle_max_steps, key, command_id: c.command_id }
}

pub fn state_to_pb(s: RunState) -> pb::SessionState {
    match s {
        RunState::Running => pb::SessionState::Running,
        RunState::Stable => pb::SessionState::Stable,
        RunState::Capped => pb::SessionState::Capped,
    }
}

pub fn ack(command_id: u64, r: &OpResult) -> pb::Ack {
    use clay_core::OpOutcome;
    let mut ack = pb::Ack {
        command_id,
        step: r.step,
        settle_steps: r.settle_steps,
        stable: r.settle_steps > 0 && r.state == RunState::Stable,
        state: state_to_pb(r.state) as i32,
        ..Default::default()
    };
    if r.duplicate_of.is_some() {
        ack.duplicate = true;
        return ack;
    }
    match &r.outcome {
        Err(why) => {
            ack.refused = true;
            ack.reason = why.clone();
        }
        Ok(OpOutcome::Moved { unit_moves, refused }) => {
            ack.unit_moves = *unit_moves;
            if let Some(why) = refused {
                ack.reason = why.clone();
            }
        }
        Ok(OpOutcome::Deposited { added }) => ack.mass_delta = *added as i64,
        Ok(OpOutcome::Carved { removed }) => ack.mass_delta = -(*removed as i64),
        Ok(OpOutcome::Placed { .. } | OpOutcome::Removed) => {}
    }
    ack
}

pub fn tool_states(tools: &[ToolPos]) -> Vec<pb::ToolState> {
    tools.iter().map(|t| pb::ToolState { id: t.id as u32, position: Some(point_to_pb(t.position)) }).collect()
}

pub fn session_info(s: &Session, status: &Status, life: &Life, role: pb::Role) -> pb::SessionInfo {
    let (state, failure) = match life {
        Life::Failed(why) => (pb::SessionState::Failed, why.clone()),
        _ => (state_to_pb(status.state), String::new()),
    };
    pb::SessionInfo {
        session_id: s.id.clone(),
        sides: s.sides.clone(),
        params: Some(params_to_pb(&s.params)),
        threads: s.threads as u32,
        step: status.step,
        stable: status.state == RunState::Stable,
        total_mass: status.total_mass,
        tools: tool_states(&status.tools),
        viewers: s.viewers() as u32,
        history_len: status.history_len,
        state: state as i32,
        run_steps: status.run_steps,
        run_cap: s.run_cap,
        failure,
        caller_role: role as i32,
        redo_len: status.redo_len,
        undo_len: status.undo_len,
        holder: String::new(),
        creator: if role == pb::Role::Admin { s.creator.to_string() } else { String::new() },
        resident: true,
        last_used_unix_ms: s.last_used(),
    }
}

/// A hibernated session: what it said as it hibernated, or, not resident
/// since the server started, its newest stored cut (see
/// `SessionInfo.resident`).
pub fn dormant_session_info(d: &Dormant, run_cap: u64, role: pb::Role) -> pb::SessionInfo {
    let creator = if role == pb::Role::Admin { d.creator.to_string() } else { String::new() };
    let (step, state, history_len, total_mass, undo_len, redo_len) = match (&d.status, d.newest.as_ref()) {
        (Some(st), _) => (st.step, state_to_pb(st.state), st.history_len, st.total_mass, st.undo_len, st.redo_len),
        (None, n) => (n.map_or(0, |n| n.step), cut_state(n), n.map_or(0, |n| n.seq), 0, 0, 0),
    };
    pb::SessionInfo {
        session_id: d.id.clone(),
        sides: d.sides.clone(),
        params: Some(params_to_pb(&d.params)),
        threads: d.threads as u32,
        step,
        stable: state == pb::SessionState::Stable,
        total_mass,
        history_len,
        state: state as i32,
        run_cap,
        caller_role: role as i32,
        undo_len,
        redo_len,
        creator,
        resident: false,
        last_used_unix_ms: d.last_used_ms,
        ..Default::default()
    }
}

/// The state a session stood in where its newest stored snapshot was cut.
fn cut_state(newest: Option<&Cut>) -> pb::SessionState {
    match newest.and_then(|n| n.run) {
        Some(run) => state_to_pb(run.state),
        // Right after an operation: its run had just begun.
        None if newest.is_some_and(|n| n.seq > 0) => pb::SessionState::Running,
        None => pb::SessionState::Unspecified,
    }
}

/// A session another replica steps (or none does), as the store has it:
/// its record and newest snapshot (see `SessionInfo.holder`).
pub fn stored_session_info(listed: &Listed, params: &Params, run_cap: u64, role: pb::Role) -> pb::SessionInfo {
    let newest = listed.newest.as_ref();
    let state = cut_state(newest);
    pb::SessionInfo {
        session_id: listed.record.id.clone(),
        sides: listed.record.sides.clone(),
        params: Some(params_to_pb(params)),
        threads: listed.record.threads as u32,
        step: newest.map_or(0, |n| n.step),
        stable: state == pb::SessionState::Stable,
        history_len: newest.map_or(0, |n| n.seq),
        state: state as i32,
        run_cap,
        caller_role: role as i32,
        holder: listed.holder.clone().unwrap_or_else(|| "-".into()),
        creator: if role == pb::Role::Admin { listed.record.creator.clone() } else { String::new() },
        last_used_unix_ms: listed.last_used_ms,
        ..Default::default()
    }
}

pub fn stats(s: &DensityStats) -> pb::Stats {
    pb::Stats { clay_cells: s.cells, mean: s.mean, cv: s.cv, at_threshold: s.at_threshold }
}

/// A scene as the bytes of an export format (`clay_export`, the same code
/// as `clay export`); meshes need a 3D state.
pub fn export(scene: &clay_core::Scene, format: pb::ExportFormat, level: u32, threshold: u32) -> R<Vec<u8>> {
    use clay_export::Format;
    let format = match format {
        pb::ExportFormat::Npz => Format::Npz,
        pb::ExportFormat::Png => Format::Png,
        pb::ExportFormat::Vti => Format::Vti,
        pb::ExportFormat::Stl => Format::Stl,
        pb::ExportFormat::Obj => Format::Obj,
        pb::ExportFormat::Ply => Format::Ply,
    };
    let mut opts = clay_export::ExportOptions::new(threshold);
    if level > 0 {
        opts = opts.with_level(level);
    }
    clay_export::export(scene, format, &opts).map_err(|e| match e {
        clay_export::ExportError::TooLarge { .. } => ServiceError::ResourceExhausted(e.to_string()),
        clay_export::ExportError::Level => ServiceError::invalid("level", e),
        e => ServiceError::invalid("format", e),
    })
}

/// An upload's error: over the cell limit is RESOURCE_EXHAUSTED, anything
/// else about the file is INVALID_ARGUMENT.
pub fn upload_error(e: clay_core::ClayError) -> ServiceError {
    match e {
        clay_core::ClayError::StateArray { over_limit: true, .. } => {
            ServiceError::ResourceExhausted(format!("`npz`: {e}"))
        }
        e => ServiceError::invalid("npz", e),
    }
}

pub fn axis_to_pb(a: Axis) -> pb::Axis {
    match a {
        Axis::X => pb::Axis::X,
        Axis::Y => pb::Axis::Y,
        Axis::Z => pb::Axis::Z,
    }
}

pub fn shape_to_pb(s: &Shape) -> pb::Shape {
    use pb::shape::Kind;
    let kind = match s {
        Shape::Box { min, size } => Kind::Box(pb::BoxShape {
            min: Some(point_to_pb(*min)),
            size: Some(pb::Point { x: size[0] as i64, y: size[1] as i64, z: size[2] as i64 }),
        }),
        Shape::Sphere { center, radius } => {
            Kind::Sphere(pb::SphereShape { center: Some(point_to_pb(*center)), radius: *radius })
        }
        Shape::Cylinder { axis, center, radius, length } => Kind::Cylinder(pb::CylinderShape {
            axis: axis_to_pb(*axis) as i32,
            center: Some(point_to_pb(*center)),
            radius: *radius,
            length: *length,
        }),
    };
    pb::Shape { kind: Some(kind) }
}

/// A core operation as a command (for histories); `operation` turns it
/// back into the same operation.
/// A history entry, naming the command it came from (in the entry and in
/// its command, as the client sent it).
pub fn history_entry(e: &HistoryItem) -> pb::HistoryEntry {
    let key = e.key.clone().unwrap_or_default();
    let command = pb::ToolCommand { command_id: e.command_id, idempotency_key: key.clone(), ..operation_to_pb(&e.op) };
    pb::HistoryEntry {
        seq: e.seq,
        step: e.step,
        command: Some(command),
        undone: e.undone,
        command_id: e.command_id,
        idempotency_key: key,
    }
}

pub fn operation_to_pb(op: &Operation) -> pb::ToolCommand {
    use pb::tool_command::Command as C;
    let command = match op {
        Operation::Place { tool, shape } => {
            C::Place(pb::PlaceTool { tool: tool.0 as u32, shape: Some(shape_to_pb(shape)) })
        }
        Operation::Move { tool, direction } => C::UnitMove(pb::UnitMove {
            tool: tool.0 as u32,
            axis: axis_to_pb(direction.axis) as i32,
            positive: direction.positive,
        }),
        Operation::Stroke { tool, path } => {
            C::Move(pb::MoveTool { tool: tool.0 as u32, path: path.iter().map(|p| point_to_pb(*p)).collect() })
        }
        Operation::Remove { tool } => C::Remove(pb::RemoveTool { tool: tool.0 as u32 }),
        Operation::Deposit { shape, amount } => {
            C::Deposit(pb::Deposit { shape: Some(shape_to_pb(shape)), amount: *amount })
        }
        Operation::Carve { shape } => C::Carve(pb::Carve { shape: Some(shape_to_pb(shape)) }),
    };
    pb::ToolCommand { command: Some(command), ..Default::default() }
}
