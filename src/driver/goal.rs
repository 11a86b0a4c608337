//! Goal admission: a `LocateHole` goal and the parameters in force become a validated
//! [`GoalSpec`], or a typed refusal whose outcome follows from its type.

use crate::map::{Map, MapError};
use crate::msgs::LocateHoleGoal;
use crate::params::NodeParams;
use crate::registration::{yaw, ParamError, SearchParams, Setup, StrategyKind};
use crate::session::{GoalOutcome, GoalSpec, StartError};
use nalgebra::{Point3, Rotation3, UnitQuaternion, Vector3};
use std::sync::Arc;

/// A goal field that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("goal field `{field}` {detail}")]
pub struct FieldError {
    pub field: &'static str,
    pub detail: String,
}

fn field(field: &'static str, detail: String) -> GoalError {
    GoalError::Field(FieldError { field, detail })
}

/// Why a goal did not start.
#[derive(Debug, thiserror::Error)]
pub enum GoalError {
    #[error("goal field `map` is empty: give a bundled map name or a path to a map YAML")]
    EmptyMap,
    #[error("goal field `map`: {0}")]
    Map(#[from] MapError),
    #[error(transparent)]
    Field(FieldError),
    /// The goal's own tuning (its `max_touches`) is out of range.
    #[error(transparent)]
    Tuning(#[from] ParamError),
    /// The TCP pose is not known now: joint states missing or unusable.
    #[error("{0}")]
    Pose(PoseError),
    #[error(transparent)]
    Start(#[from] StartError),
    /// The controller ignores its target while another node publishes on its topic.
    #[error("controller {controller} ignores every target on {topic} while another node publishes there, and {} does: stop that publisher or remap its topic, then send the goal again", .others.join(" and "))]
    TargetShared { controller: String, topic: String, others: Vec<String> },
}

impl GoalError {
    /// The outcome the goal ends with.
    pub fn outcome(&self) -> GoalOutcome {
        match self {
            GoalError::Pose(_) => GoalOutcome::SensorFault,
            GoalError::Start(e) => e.outcome(),
            GoalError::EmptyMap
            | GoalError::Map(_)
            | GoalError::Field(_)
            | GoalError::Tuning(_)
            | GoalError::TargetShared { .. } => GoalOutcome::InvalidGoal,
        }
    }
}

/// Why the TCP pose is not known when a goal needs it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PoseError {
    #[error("{} on {} arrive but are unusable: {why}", .input.what, .input.topic)]
    Unusable { input: PoseSource, why: String },
    #[error("no {} on {} within {wait_s} s of the goal: the TCP pose is unknown (is {} right?)", .input.what, .input.topic, .input.param)]
    Missing { input: PoseSource, wait_s: f64 },
}

/// Where the TCP pose comes from, for messages: the input, its topic and the parameter
/// naming that topic.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseSource {
    /// "joint states" or "current poses".
    pub what: &'static str,
    pub topic: String,
    pub param: &'static str,
}

/// The goal's own choices, which hold for the whole goal whatever the parameters do later.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GoalChoices {
    pub strategy: Option<StrategyKind>,
    pub max_touches: Option<u32>,
}

impl GoalChoices {
    pub fn of(goal: &LocateHoleGoal) -> Result<GoalChoices, GoalError> {
        let strategy = match goal.strategy.as_str() {
            "" => None,
            s => Some(s.parse::<StrategyKind>().map_err(|e| field("strategy", format!(": {e}")))?),
        };
        Ok(GoalChoices { strategy, max_touches: (goal.max_touches > 0).then_some(goal.max_touches) })
    }

    /// The search tuning of the parameters in force, with the goal's own choices kept.
    pub fn search_params(&self, p: &NodeParams) -> SearchParams {
        let mut search = p.search_params();
        if let Some(s) = self.strategy {
            search.strategy = s;
        }
        if let Some(n) = self.max_touches {
            search.max_touches = n;
        }
        search
    }
}

/// The largest vision prior a goal may give (m): wider is no prior at all on any map.
pub const MAX_PRIOR_SIGMA_M: f64 = 1.0;

/// The most yaw hypotheses a goal may ask for: 1 001 yaws (±57° on a 400² map at two cells
/// per step at its diagonal) hold every decision within a second and the search within a
/// few hundred MB; a wider range fits a smaller map, or none is needed (a round map).
pub const MAX_YAWS: usize = 1001;

/// A goal's `yaw_uncertainty`: a half-range in [0, π], searched by the strategies that can
/// (`informed`, `robust`), within [`MAX_YAWS`] on this map. A map whose symmetry makes the
/// yaw irrelevant takes any range with any strategy.
fn yaw_admitted(range: f64, map: &Map, strategy: StrategyKind) -> Result<(), GoalError> {
    if !(range.is_finite() && (0.0..=std::f64::consts::PI).contains(&range)) {
        return Err(field(
            "yaw_uncertainty",
            format!("{range} is not a half-range in radians between 0 (known) and π"),
        ));
    }
    let yaws = yaw::yaws(map, range).len();
    if yaws > 1 && !matches!(strategy, StrategyKind::Informed | StrategyKind::Robust) {
        return Err(field(
            "yaw_uncertainty",
            format!(
                "{range} rad: strategy `{}` does not search the yaw; use `informed` or `robust`, or 0",
                strategy.as_str()
            ),
        ));
    }
    if yaws > MAX_YAWS {
        return Err(field(
            "yaw_uncertainty",
            format!(
                "{range} rad is {yaws} yaw hypotheses on `{}` (one every {:.3}°), more than {MAX_YAWS}: narrow it",
                map.name,
                yaw::yaw_step(map).to_degrees()
            ),
        ));
    }
    Ok(())
}

/// Validates a goal against the parameters in force, with its map already loaded.
pub fn goal_spec(goal: &LocateHoleGoal, p: &NodeParams, map: Arc<Map>, seed: u64) -> Result<GoalSpec, GoalError> {
    let q = goal.map_orientation;
    let orientation = goal.map_orientation.to_unit().map_err(|e| field("map_orientation", format!("{q:?}: {e}")))?;
    let base_from_map: Rotation3<f64> = orientation.to_rotation_matrix();
    let guess: Point3<f64> = goal.initial_guess.into();
    if !guess.coords.iter().all(|v| v.is_finite()) {
        return Err(field("initial_guess", format!("{:?} is not finite", goal.initial_guess)));
    }
    if !p.workspace().contains(&guess) {
        return Err(field(
            "initial_guess",
            format!(
                "({:.3}, {:.3}, {:.3}) is outside the workspace {:?}..{:?}",
                guess.x, guess.y, guess.z, p.workspace_min_m, p.workspace_max_m
            ),
        ));
    }
    if goal.base_height_known && !goal.base_height.is_finite() {
        return Err(field("base_height", format!("{} is not finite", goal.base_height)));
    }
    let sigma = goal.initial_guess_sigma;
    if !(sigma.is_finite() && (0.0..=MAX_PRIOR_SIGMA_M).contains(&sigma)) {
        return Err(field(
            "initial_guess_sigma",
            format!("{sigma} is not a σ in metres between 0 (no prior) and {MAX_PRIOR_SIGMA_M}"),
        ));
    }
    let search = GoalChoices::of(goal)?.search_params(p);
    search.validate()?;
    yaw_admitted(goal.yaw_uncertainty, &map, search.strategy)?;
    let normal = base_from_map * Vector3::z();
    if goal.base_height_known {
        let top = goal.base_height + map.top_height_m();
        if normal.dot(&guess.coords) < top {
            return Err(field(
                "initial_guess",
                format!(
                    "lies {:.4} m below the top face of `{}` (base height {} + {} m): raise it along the normal",
                    top - normal.dot(&guess.coords),
                    map.name,
                    goal.base_height,
                    map.top_height_m()
                ),
            ));
        }
    }
    // The probe points along −n: the TCP frame is the map frame turned half a turn about x.
    let tcp = UnitQuaternion::from_rotation_matrix(&base_from_map)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    Ok(GoalSpec {
        map,
        setup: Setup {
            base_from_map,
            initial_guess: guess,
            base_height_m: goal.base_height_known.then_some(goal.base_height),
            prior_sigma_m: goal.initial_guess_sigma,
            yaw_uncertainty_rad: goal.yaw_uncertainty,
        },
        search,
        touch: p.touch_params(),
        orientation: tcp,
        clearance_m: p.clearance_m,
        max_sensor_pauses: p.max_sensor_pauses,
        // The driver sets both from the controller it was made for.
        stiffness_call: String::new(),
        seed,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::driver::maps::{FileMaps, MapSource};
    use crate::msgs::{Point, Quaternion};

    fn goal() -> LocateHoleGoal {
        LocateHoleGoal {
            map: "audio_socket".into(),
            initial_guess: Point { x: 0.45, y: 0.0, z: 0.1 },
            map_orientation: Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 0.0 },
            base_height_known: true,
            base_height: 0.05,
            strategy: String::new(),
            max_touches: 0,
            initial_guess_sigma: 0.0,
            yaw_uncertainty: 0.0,
        }
    }

    fn params() -> NodeParams {
        NodeParams { maps_dir: concat!(env!("CARGO_MANIFEST_DIR"), "/maps").into(), ..NodeParams::default() }
    }

    fn spec_of(g: &LocateHoleGoal, p: &NodeParams, maps: &mut FileMaps) -> Result<GoalSpec, GoalError> {
        if g.map.is_empty() {
            return Err(GoalError::EmptyMap);
        }
        let map = maps.load(&g.map, p)?.map;
        goal_spec(g, p, map, 1)
    }

    #[test]
    fn a_good_goal_becomes_a_spec_with_the_parameters_in_force() {
        let spec = spec_of(&goal(), &params(), &mut FileMaps::default()).unwrap();
        assert_eq!(spec.search.strategy, StrategyKind::Informed);
        assert_eq!(spec.setup.base_height_m, Some(0.05));
        // Identity orientation: the probe points down.
        let down = spec.orientation * Vector3::z();
        assert!((down + Vector3::z()).norm() < 1e-12);
    }

    #[test]
    fn invalid_goals_are_refused_with_the_field_named() {
        let p = params();
        let mut maps = FileMaps::default();
        let mut check = |g: LocateHoleGoal, field: &str| {
            let e = spec_of(&g, &p, &mut maps).expect_err("refused");
            assert_eq!(e.outcome(), GoalOutcome::InvalidGoal, "{e}");
            let e = e.to_string();
            assert!(e.contains(field), "expected `{field}` in: {e}");
        };
        check(LocateHoleGoal { map: "no_such_map".into(), ..goal() }, "no_such_map");
        check(LocateHoleGoal { map: String::new(), ..goal() }, "`map`");
        check(
            LocateHoleGoal { map_orientation: Quaternion { x: 1.0, y: 1.0, z: 0.0, w: 0.0 }, ..goal() },
            "map_orientation",
        );
        check(
            LocateHoleGoal { map_orientation: Quaternion { x: f64::NAN, y: 0.0, z: 0.0, w: 1.0 }, ..goal() },
            "map_orientation",
        );
        check(LocateHoleGoal { initial_guess: Point { x: 3.0, y: 0.0, z: 0.1 }, ..goal() }, "workspace");
        check(LocateHoleGoal { initial_guess: Point { x: f64::NAN, y: 0.0, z: 0.1 }, ..goal() }, "initial_guess");
        check(LocateHoleGoal { strategy: "psychic".into(), ..goal() }, "strategy");
        check(LocateHoleGoal { base_height: 0.095, ..goal() }, "below the top face");
        check(LocateHoleGoal { base_height: f64::INFINITY, ..goal() }, "base_height");
        check(LocateHoleGoal { max_touches: 1_000_000, ..goal() }, "max_touches");
        check(LocateHoleGoal { initial_guess_sigma: f64::NAN, ..goal() }, "initial_guess_sigma");
        check(LocateHoleGoal { initial_guess_sigma: -0.002, ..goal() }, "initial_guess_sigma");
        check(LocateHoleGoal { initial_guess_sigma: 2.0, ..goal() }, "initial_guess_sigma");
        let board = || LocateHoleGoal { map: "taskboard_connector".into(), ..goal() };
        for bad in [f64::NAN, -0.1, 4.0, f64::INFINITY] {
            check(LocateHoleGoal { yaw_uncertainty: bad, ..board() }, "yaw_uncertainty");
        }
        check(LocateHoleGoal { yaw_uncertainty: 0.1, strategy: "paper".into(), ..board() }, "does not search the yaw");
        check(LocateHoleGoal { yaw_uncertainty: 2.0, ..board() }, "narrow it");
    }

    /// A yaw range reaches the search; a round map takes one with any strategy (it has no
    /// yaw to search), and a board takes one with the strategies that search it.
    #[test]
    fn a_yaw_range_is_admitted_where_it_can_be_searched() {
        let p = params();
        let mut maps = FileMaps::default();
        let board = LocateHoleGoal { map: "taskboard_connector".into(), yaw_uncertainty: 0.17, ..goal() };
        for strategy in ["", "informed", "robust"] {
            let spec = spec_of(&LocateHoleGoal { strategy: strategy.into(), ..board.clone() }, &p, &mut maps).unwrap();
            assert_eq!(spec.setup.yaw_uncertainty_rad, 0.17);
        }
        let round = LocateHoleGoal { yaw_uncertainty: std::f64::consts::PI, strategy: "paper".into(), ..goal() };
        assert_eq!(spec_of(&round, &p, &mut maps).unwrap().setup.yaw_uncertainty_rad, std::f64::consts::PI);
    }

    /// A goal whose controller takes stiffness by a call: the session asks for it before
    /// the first move, and a refusal ends the goal SENSOR_FAULT naming the call and the
    /// controller's reason; an unanswered call names the call and the wait.
    #[test]
    fn a_refused_or_unanswered_stiffness_call_ends_the_goal_naming_the_call() {
        use crate::session::{Session, SessionEvent};
        use crate::touch::{PoseSample, StiffnessMode};
        let mut spec = spec_of(&goal(), &params(), &mut FileMaps::default()).unwrap();
        spec.touch.stiffness_mode = StiffnessMode::Acknowledged { settle_s: 0.1, timeout_s: 0.5 };
        spec.stiffness_call = "franka_example: service /c/set_cartesian_stiffness".into();
        let pose =
            PoseSample { stamp_s: 0.0, position: nalgebra::Point3::new(0.45, 0.0, 0.2), orientation: spec.orientation };
        let result = |events: &[SessionEvent]| {
            events.iter().find_map(|e| if let SessionEvent::Finished(r) = e { Some(r.clone()) } else { None })
        };
        let (mut session, events) = Session::start(spec.clone(), pose, 0.0).unwrap();
        assert!(events.iter().any(|e| matches!(e, SessionEvent::Stiffness(k) if !k.compliant)), "{events:?}");
        let events = session.on_stiffness_ack(Err("Cartesian stiffness must contain 6 finite values".into()), 0.01);
        let r = result(&events).expect("ended");
        assert_eq!(r.outcome, crate::session::GoalOutcome::SensorFault);
        assert!(r.message.starts_with("franka_example: service /c/set_cartesian_stiffness: "), "{}", r.message);
        assert!(r.message.contains("refused the travel stiffness: Cartesian stiffness must"), "{}", r.message);
        assert!(!r.message.contains("sensor_grace"), "{}", r.message);

        let (mut session, _) = Session::start(spec, pose, 0.0).unwrap();
        let mut ended = None;
        for i in 1..=600 {
            let t = i as f64 * 0.001;
            session.on_pose(PoseSample { stamp_s: t, ..pose }, t);
            let zero = nalgebra::Vector3::zeros();
            session.on_wrench(crate::touch::WrenchSample { stamp_s: t, force: zero, torque: zero }, t);
            ended = ended.or_else(|| result(&session.tick(t)));
        }
        let r = ended.expect("timed out");
        assert!(
            r.message
                .contains("/c/set_cartesian_stiffness: the controller did not take the travel stiffness within 0.5 s"),
            "{}",
            r.message
        );
    }
}
