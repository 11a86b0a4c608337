//! Centring in the hole after a sweep's drop ([`crate::registration::walls`]), against the
//! touch model (whose goal floor ends at a wall) and scripted observations.

use super::*;
use crate::registration::walls::{goal_radius_m, reach_cells};

/// A sweep with `hole_tolerance`, run until its drop into the goal: the search then asks
/// for its first wall slide.
fn dropped(strategy: StrategyKind, seed: u64) -> (World, Arc<Map>, Point3<f64>) {
    let map = bundled("taskboard_connector");
    let params = SearchParams { strategy, hole_tolerance_m: 0.001, ..SearchParams::default() };
    let mut w = world_with(&map, params, true, Noise::NONE, seed);
    loop {
        let obs = match w.search.poll() {
            Request::Touch { target, .. } => w.model.touch(&target),
            Request::Slide { to } => w.model.slide(&to),
            Request::Finished(f) => panic!("seed {seed}: finished before the drop: {}", f.message),
        };
        w.search.observe(obs).unwrap();
        if w.model.last_region() == Some(map.goal) {
            let drop = w.search.progress().last_contact.unwrap();
            return (w, map, drop);
        }
    }
}

/// The goal point in the robot frame (the goal cell's centre on the goal face).
fn true_centre(w: &World) -> Point3<f64> {
    w.model.true_goal()
}

/// Both sweeps centre between the walls: steps on the floor towards +x, −x, then (through
/// their midpoint) +y and −y; the centre within a cell and a half of the goal point, the drop
/// kept as `hole_position`.
#[test]
fn a_sweep_centres_between_the_hole_walls() {
    for strategy in [StrategyKind::Spiral, StrategyKind::Combined] {
        for seed in 0..6 {
            let (mut w, map, drop) = dropped(strategy, seed);
            let reach = reach_cells(&map);
            assert!(reach as f64 * map.resolution_m > 2.0 * goal_radius_m(&map));
            let (mut slides, mut touch_downs) = (0, 0);
            let f = loop {
                let obs = match w.search.poll() {
                    Request::Touch { target, .. } => {
                        touch_downs += 1;
                        w.model.touch(&target)
                    }
                    Request::Slide { to } => {
                        slides += 1;
                        w.model.slide(&to)
                    }
                    Request::Finished(f) => break f,
                };
                w.search.observe(obs).unwrap();
            };
            let what = format!("{strategy:?} seed {seed}");
            assert_eq!(f.outcome, Outcome::Succeeded, "{what}: {}", f.message);
            assert!(f.message.contains("centred between its walls"), "{what}: {}", f.message);
            // Steps pressed on the floor: no lift, so no touch-down.
            assert_eq!(touch_downs, 0, "{what}");
            assert!(slides >= 5, "{what}: {slides} slides");
            assert_eq!(f.hole_position, Some(drop), "{what}: the drop is the hole_position");
            let c = f.hole_centre.unwrap();
            let e = (c - true_centre(&w)).xy().norm();
            assert!(e <= 1.5 * map.resolution_m, "{what}: centre {:.3} mm off", e * 1e3);
        }
    }
}

/// Without `hole_tolerance` the drop ends the search, the drop as the hole.
#[test]
fn without_hole_tolerance_the_drop_is_the_hole() {
    let map = bundled("taskboard_connector");
    let params = SearchParams { strategy: StrategyKind::Spiral, ..SearchParams::default() };
    let mut w = world_with(&map, params, true, Noise::NONE, 2);
    let f = run(&mut w, |_, _| {});
    assert_eq!(f.outcome, Outcome::Succeeded);
    assert_eq!(f.hole_centre, f.hole_position);
    assert!(!f.message.contains("walls"), "{}", f.message);
}

/// Every way centring can fail ends as without it: SUCCEEDED, the hole at the drop, and the
/// message says why.
#[test]
fn a_centring_that_fails_keeps_the_drop() {
    let slide_past = |w: &mut World| match w.search.poll() {
        Request::Slide { to } => to,
        r => panic!("expected a wall slide, got {r:?}"),
    };
    // Steps that always get where they were sent, on the goal's floor: no wall.
    let (mut w, map, drop) = dropped(StrategyKind::Spiral, 1);
    let n = w.search.normal;
    let on_floor = |to: Point3<f64>| to + n * (n.dot(&drop.coords) - n.dot(&to.coords));
    let mut steps = 0;
    let f = loop {
        match w.search.poll() {
            Request::Slide { to } => w.search.observe(Observation::Contact(on_floor(to))).unwrap(),
            Request::Finished(f) => break f,
            r => panic!("expected a step, got {r:?}"),
        }
        steps += 1;
    };
    assert_eq!((f.outcome, f.hole_centre), (Outcome::Succeeded, Some(drop)));
    assert!(f.message.contains("no wall within"), "{}", f.message);
    let step_cells = crate::registration::walls::STEP_M / map.resolution_m;
    assert_eq!(steps, (reach_cells(&map) as f64 / step_cells).floor() as i32 + 1, "{}", f.message);

    // A touch-down at the drop that lands on another face.
    let (mut w, _, drop) = dropped(StrategyKind::Spiral, 1);
    let to = slide_past(&mut w);
    w.search.observe(Observation::Walled(to)).unwrap();
    assert!(matches!(w.search.poll(), Request::Touch { .. }));
    let housing = map.regions.iter().find(|r| r.name == "housing").unwrap();
    let up = w.search.normal * (housing.height_m - map.goal_region().height_m);
    w.search.observe(Observation::Contact(drop + up)).unwrap();
    let Request::Finished(f) = w.search.poll() else { panic!("not finished") };
    assert_eq!(f.hole_centre, Some(drop));
    assert!(f.message.contains("missed the hole"), "{}", f.message);

    // Walls farther apart than the region (and its margin) is wide: each 6 mm on from where
    // its steps started, the lateral guard lifting the probe there.
    let (mut w, _, drop) = dropped(StrategyKind::Spiral, 1);
    let n = w.search.normal;
    let on_floor = |to: Point3<f64>| to + n * (n.dot(&drop.coords) - n.dot(&to.coords));
    let mut prev = drop;
    let f = loop {
        match w.search.poll() {
            Request::Touch { target, .. } => {
                prev = on_floor(target);
                w.search.observe(Observation::Contact(prev)).unwrap();
            }
            Request::Slide { to } => {
                prev += (on_floor(to) - prev).normalize() * 0.006;
                w.search.observe(Observation::Walled(prev)).unwrap();
            }
            Request::Finished(f) => break f,
        }
    };
    assert_eq!(f.hole_centre, Some(drop));
    assert!(f.message.contains("apart, more than the region"), "{}", f.message);

    // A non-finite contact is refused and the request stays in flight.
    let (mut w, _, _) = dropped(StrategyKind::Spiral, 1);
    let req = w.search.poll();
    let bad = Point3::new(f64::NAN, 0.0, 0.0);
    assert!(w.search.observe(Observation::Contact(bad)).is_err());
    assert_eq!(w.search.poll(), req);
}

/// A step lifted for another reason (a sensor pause, the force band) is not a wall: the
/// probe touches down on the floor it slid over and the steps go on, ending centred; a lift
/// reported for a touch-down is refused as misuse.
#[test]
fn a_lift_while_centring_touches_down_and_goes_on() {
    let (mut w, map, drop) = dropped(StrategyKind::Spiral, 1);
    let Request::Slide { .. } = w.search.poll() else { panic!("expected a step") };
    w.search.observe(Observation::Lifted).unwrap();
    let Request::Touch { target, .. } = w.search.poll() else { panic!("expected a touch-down") };
    let n = w.search.normal;
    let down = target + n * (n.dot(&drop.coords) - n.dot(&target.coords));
    // Within the region: halfway along what was slid, which was nothing yet: the drop.
    assert!((down - drop).norm() < map.resolution_m, "touch-down {down:?}, drop {drop:?}");
    assert_eq!(w.search.observe(Observation::Lifted), Err(SearchError::LiftedTouch));
    w.search.observe(w.model.touch(&target)).unwrap();
    let f = loop {
        let obs = match w.search.poll() {
            Request::Touch { target, .. } => w.model.touch(&target),
            Request::Slide { to } => w.model.slide(&to),
            Request::Finished(f) => break f,
        };
        w.search.observe(obs).unwrap();
    };
    assert!(f.message.contains("centred between its walls"), "{}", f.message);
    let e = (f.hole_centre.unwrap() - w.model.true_goal()).xy().norm();
    assert!(e <= 1.5 * map.resolution_m, "centre {:.3} mm off", e * 1e3);
}
