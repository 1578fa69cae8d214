//! Requests and commands built from plain values: the client side's one
//! copy of them (the server's `convert` is the other side of the wire).
//! Rule names are the core's (`arata`, `bingham`, `sorted`, `prorata`, or
//! their numbers); axes are lattice axes 0, 1, 2 (x, y, z).

use clay_core::Rule;

use crate::{ClientError, pb};

/// A rule of the core as the protocol numbers it.
pub fn rule_to_pb(r: Rule) -> pb::Rule {
    match r {
        Rule::Arata => pb::Rule::Arata,
        Rule::Bingham => pb::Rule::Bingham,
        Rule::Sorted => pb::Rule::Sorted,
        Rule::Prorata => pb::Rule::Prorata,
    }
}

/// A rule named on a command line, as the protocol numbers it.
pub fn rule_pb(name: &str) -> Result<i32, ClientError> {
    Ok(rule_to_pb(name.parse()?) as i32)
}

/// Parameters with the server's defaults for alpha (1/2) and seed (0).
pub fn params(rule: pb::Rule, threshold: u32) -> pb::Params {
    pb::Params { rule: rule as i32, threshold, alpha: 0.0, seed: 0 }
}

/// A request carrying a bearer token.
pub fn authed<T>(msg: T, token: &str) -> Result<tonic::Request<T>, ClientError> {
    let mut r = tonic::Request::new(msg);
    add_bearer(&mut r, token)?;
    Ok(r)
}

/// Adds one more `authorization: Bearer` entry (a create key beside a
/// session's token, for ForkSession on a server with create keys).
pub fn add_bearer<T>(r: &mut tonic::Request<T>, token: &str) -> Result<(), ClientError> {
    let value = format!("Bearer {token}").parse().map_err(|_| ClientError::Token)?;
    r.metadata_mut().append("authorization", value);
    Ok(())
}

/// A request with the create key, if one is given (CreateSession on a
/// server with `--create-tokens`).
pub fn with_key<T>(msg: T, key: Option<&str>) -> Result<tonic::Request<T>, ClientError> {
    match key {
        Some(k) => authed(msg, k),
        None => Ok(tonic::Request::new(msg)),
    }
}

/// The initial state of a named scenario (`press2d`, `cube-small-plate`, …)
/// of side `size` (0: the scenario's own).
pub fn scenario(name: &str, size: u32) -> pb::create_session_request::Initial {
    pb::create_session_request::Initial::Scenario(pb::ScenarioInit { name: name.into(), size, m0: 0 })
}

/// An empty initial lattice of these sides.
pub fn empty(sides: &[u32]) -> pb::create_session_request::Initial {
    pb::create_session_request::Initial::Empty(pb::EmptyInit { sides: sides.to_vec() })
}

/// A command of any kind, without an idempotency key.
pub fn command(session: &str, id: u64, c: pb::tool_command::Command, settle: u64) -> pb::ToolCommand {
    pb::ToolCommand {
        session_id: session.into(),
        command_id: id,
        command: Some(c),
        settle_max_steps: settle,
        ..Default::default()
    }
}

/// One unit move of `tool` along lattice axis `axis`, up (`positive`) or down.
pub fn unit_move(session: &str, id: u64, tool: u32, axis: usize, positive: bool, settle: u64) -> pb::ToolCommand {
    let m = pb::UnitMove { tool, axis: axis as i32, positive };
    command(session, id, pb::tool_command::Command::UnitMove(m), settle)
}

/// A press of tool 0 along the vertical axis `vertical` (the lattice's
/// last): one unit down (`down`) or up.
pub fn press(session: &str, id: u64, vertical: usize, down: bool, settle: u64) -> pb::ToolCommand {
    unit_move(session, id, 0, vertical, !down, settle)
}

/// `tool` moved along `path`.
pub fn stroke(session: &str, id: u64, tool: u32, path: Vec<pb::Point>, settle: u64) -> pb::ToolCommand {
    command(session, id, pb::tool_command::Command::Move(pb::MoveTool { tool, path }), settle)
}

/// A box shape from its low corner and its sides.
pub fn box_shape(min: [i64; 3], size: [i64; 3]) -> pb::Shape {
    pb::Shape {
        kind: Some(pb::shape::Kind::Box(pb::BoxShape {
            min: Some(pb::Point { x: min[0], y: min[1], z: min[2] }),
            size: Some(pb::Point { x: size[0], y: size[1], z: size[2] }),
        })),
    }
}

/// The points of a path file: `x y [z]` per line, blank lines and lines
/// starting with `#` skipped. Errors name the line (`NAME:LINE`).
pub fn parse_points(text: &str, name: &str) -> Result<Vec<pb::Point>, ClientError> {
    let mut path = Vec::new();
    for (n, line) in text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
    {
        let at = format!("{name}:{}", n + 1);
        let v: Vec<i64> = line
            .split_whitespace()
            .map(|w| w.parse())
            .collect::<Result<_, _>>()
            .map_err(|e| ClientError::Points { at: at.clone(), reason: "not integers", source: Some(e) })?;
        match v[..] {
            [x, y] => path.push(pb::Point { x, y, z: 0 }),
            [x, y, z] => path.push(pb::Point { x, y, z }),
            _ => return Err(ClientError::Points { at, reason: "want `x y [z]`", source: None }),
        }
    }
    Ok(path)
}

/// Whether a session in this state is at rest (stable, or stopped by the
/// server's step cap): nothing changes until a command arrives.
pub fn at_rest(state: i32) -> bool {
    matches!(pb::SessionState::try_from(state), Ok(pb::SessionState::Stable | pb::SessionState::Capped))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_by_name_or_number_and_the_rest_refused() {
        assert_eq!(rule_pb("bingham").unwrap(), pb::Rule::Bingham as i32);
        assert_eq!(rule_pb("Arata").unwrap(), pb::Rule::Arata as i32);
        for r in Rule::ALL {
            assert_eq!(rule_pb(r.name()).unwrap(), rule_to_pb(r) as i32);
        }
        assert!(rule_pb("clay").unwrap_err().to_string().contains("clay"));
    }

    #[test]
    fn a_press_down_is_a_unit_move_of_tool_0_toward_negative() {
        let c = press("s", 7, 1, true, 100);
        assert_eq!((c.session_id.as_str(), c.command_id, c.settle_max_steps), ("s", 7, 100));
        let Some(pb::tool_command::Command::UnitMove(m)) = c.command else { panic!("{c:?}") };
        assert_eq!((m.tool, m.axis, m.positive), (0, 1, false));
        assert!(c.idempotency_key.is_empty());
    }

    #[test]
    fn points_are_read_per_line_and_errors_name_the_line() {
        let p = parse_points("# a path\n1 2\n\n3 4 5\n", "p.txt").unwrap();
        assert_eq!(p, vec![pb::Point { x: 1, y: 2, z: 0 }, pb::Point { x: 3, y: 4, z: 5 }]);
        assert!(parse_points("1 2\n1 x\n", "p.txt").unwrap_err().to_string().contains("p.txt:2: not integers"));
        assert!(parse_points("1\n", "p.txt").unwrap_err().to_string().contains("p.txt:1: want `x y [z]`"));
    }

    #[test]
    fn a_token_must_fit_a_header() {
        let r = authed((), "abc").unwrap();
        assert_eq!(r.metadata().get("authorization").unwrap(), "Bearer abc");
        assert!(matches!(authed((), "a\nb"), Err(ClientError::Token)));
    }
}
