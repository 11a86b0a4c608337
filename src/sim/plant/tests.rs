//! Plant tests on a fake clock: every test steps simulated time at 1 kHz.

use super::*;

const DT_S: f64 = 0.001;

fn load(name: &str) -> Arc<Map> {
    Arc::new(Map::load(format!("{}/maps/{name}.yaml", env!("CARGO_MANIFEST_DIR"))).expect("bundled map"))
}

/// A fixed placement with the map's own orientation, z₀ = n·(0.4, −0.02, 0.05).
fn fixed(map: &Map, yaw_error_rad: f64) -> Placement {
    Placement {
        base_from_map: map.base_from_map.unwrap_or_else(Rotation3::identity),
        map_origin: Point3::new(0.4, -0.02, 0.05),
        yaw_error_rad,
    }
}

fn at(p: Point3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(p.coords), UnitQuaternion::identity())
}

/// Per base axis: `normal` along n, `lateral` across it.
fn stiffness(n: &Vector3<f64>, normal: f64, lateral: f64) -> [f64; 6] {
    let k = |i: usize| if n[i].abs() > 0.5 { normal } else { lateral };
    [k(0), k(1), k(2), 10.0, 10.0, 10.0]
}

/// The fake clock: steps the plant for `seconds`, calling `each` after every tick.
fn run(plant: &mut Plant, seconds: f64, mut each: impl FnMut(&mut Plant)) {
    for _ in 0..(seconds / DT_S).round() as usize {
        plant.step(DT_S);
        each(plant);
    }
}

#[test]
fn free_space_settles_on_the_equilibrium_without_overshoot() {
    let map = load("audio_socket");
    let placement = fixed(&map, 0.0);
    let start = Point3::new(0.42, 0.0, 0.2);
    let goal = start + Vector3::new(0.03, -0.04, 0.02);
    let mut plant = Plant::new(map, placement, PlantConfig::default(), at(start)).expect("plant");
    plant.set_equilibrium(at(goal), [1000.0, 2000.0, 5000.0, 10.0, 10.0, 10.0]).expect("equilibrium");
    let d = goal - start;
    let mut overshoot_m: f64 = 0.0;
    run(&mut plant, 2.0, |p| {
        let along = (Point3::from(p.tcp().translation.vector) - start).dot(&d.normalize());
        overshoot_m = overshoot_m.max(along - d.norm());
    });
    let err = (plant.tcp().translation.vector - goal.coords).norm();
    assert!(err < 1e-6, "TCP {err} m from the equilibrium");
    assert!(overshoot_m < 0.05 * d.norm(), "overshoot {overshoot_m} m of {} m", d.norm());
    assert_eq!(plant.contact_force_n(), Vector3::zeros());
    assert!((plant.time_s() - 2.0).abs() < 1e-9);
}

#[test]
fn stiff_commands_stay_stable_at_1khz() {
    let map = load("audio_socket");
    let placement = fixed(&map, 0.0);
    let top = placement.robot_point(&Vector3::new(0.02, 0.027, 0.010));
    // Without friction, whose smoothing adds a damper of up to μ·20 N / slip speed (then a
    // step is sub-stepped: the sliding tests run with it).
    let cfg = PlantConfig { friction_coefficient: 0.0, ..PlantConfig::exact() };
    let mut plant = Plant::new(map, placement, cfg, at(top + Vector3::z() * 0.001)).expect("plant");
    assert!(plant.max_substep_s() > DT_S);
    plant.set_equilibrium(at(top - Vector3::z() * 0.002), [5000.0; 6]).expect("equilibrium");
    assert!(plant.max_substep_s() > DT_S, "1 kHz must need no sub-steps at K = 5000");
    run(&mut plant, 1.0, |_| {});
    // Rests on the face: 5000·(2 mm − δ) = k_c·δ.
    let kc = PlantConfig::exact().contact_stiffness_n_per_m;
    let force = plant.contact_force_n().z;
    assert!((force - 5000.0 * 0.002 * kc / (kc + 5000.0)).abs() < 0.01, "force {force}");
    assert!(plant.velocity_mps().norm() < 1e-6);
}

/// Descends onto map point `xy` with the equilibrium 5 mm below its face at normal
/// stiffness 200 N/m; returns the settled plant.
fn press(map: &Arc<Map>, placement: Placement, cfg: PlantConfig, xy: Vector2<f64>) -> Plant {
    let above = placement.robot_point(&Vector3::new(xy.x, xy.y, map.top_height_m() + 0.01));
    let region = map.region_at(map.cell_of(xy));
    let below = placement.robot_point(&Vector3::new(xy.x, xy.y, map.regions[region].height_m - 0.005));
    let mut plant = Plant::new(map.clone(), placement, cfg, at(above)).expect("plant");
    plant.set_equilibrium(at(below), stiffness(&placement.normal(), 200.0, 1000.0)).expect("equilibrium");
    run(&mut plant, 3.0, |_| {});
    plant
}

#[test]
fn pressing_onto_a_face_rests_on_it_with_the_spring_force() {
    let map = load("audio_socket");
    let placement = fixed(&map, 0.0);
    let cfg = PlantConfig::default();
    let bias = cfg.wrench_bias_n;
    let mut plant = press(&map, placement, cfg, Vector2::new(0.02, 0.027));
    let n = placement.normal();
    let tcp = Point3::from(plant.tcp().translation.vector);
    let height_m = n.dot(&tcp.coords) - placement.base_height_m();
    assert!((height_m - 0.010).abs() < 1e-4, "TCP at {height_m} m, face at 0.010 m");
    let force = plant.contact_force_n().dot(&n);
    assert!((force - 1.0).abs() < 0.05, "contact force {force} N");
    let samples = 1000;
    let mean = (0..samples).map(|_| plant.wrench().expect("sample").force_n).sum::<Vector3<f64>>() / samples as f64;
    let measured = -(mean - bias).dot(&n); // franka's sign: the force on the environment
    assert!((measured - 1.0).abs() < 0.05, "measured {measured} N along n");
    assert!((mean - bias + n * measured).norm() < 0.01, "no lateral force: {mean:?}");
}

#[test]
fn the_face_hit_is_the_region_under_the_probe() {
    let cases: [(&str, &[[f64; 2]]); 2] = [
        ("audio_socket", &[[0.02, 0.02], [0.02, 0.027], [0.005, 0.005], [-0.01, 0.02], [0.0285, 0.02]]),
        ("taskboard_probe", &[[0.022, 0.021], [0.022, 0.026], [0.009, 0.02], [0.03, 0.012], [0.002, 0.002]]),
    ];
    for (name, points) in cases {
        let map = load(name);
        for yaw in [0.0, 0.05] {
            let placement = fixed(&map, yaw);
            for xy in points {
                let xy = Vector2::new(xy[0], xy[1]);
                let expected = map.region_at(map.cell_of(xy));
                let plant = press(&map, placement, PlantConfig::exact(), xy);
                let tcp = Point3::from(plant.tcp().translation.vector);
                let height_m = placement.normal().dot(&tcp.coords) - placement.base_height_m();
                let what = format!("{name} yaw {yaw} at {xy:?}: height {height_m}");
                assert_eq!(map.classify_height(height_m), Some(expected), "{what}");
                assert_eq!(plant.surface_region_under(&tcp), expected, "{what}");
                assert_eq!(plant.in_goal(&tcp), expected == map.goal, "{what}");
            }
        }
    }
    // The rotated map presses along robot x.
    let map = load("taskboard_probe");
    assert!((fixed(&map, 0.0).normal() - Vector3::x()).norm() < 1e-12);
}

#[test]
fn displacement_scale_stretches_lateral_moves_only() {
    let map = load("audio_socket");
    let placement = fixed(&map, 0.0);
    let start = Point3::new(0.42, 0.0, 0.2);
    let cfg = PlantConfig { displacement_scale: 1.2, ..PlantConfig::exact() };
    let mut plant = Plant::new(map, placement, cfg, at(start)).expect("plant");
    let d = Vector3::new(0.01, -0.005, 0.004);
    plant.set_equilibrium(at(start + d), [1000.0; 6]).expect("equilibrium");
    run(&mut plant, 2.0, |_| {});
    let moved = plant.true_tcp().translation.vector - start.coords;
    let expected = Vector3::new(0.012, -0.006, 0.004);
    assert!((moved - expected).norm() < 1e-6, "moved {moved:?}");
    // The arm reports where it was told to go: the error is invisible to it.
    let reported = plant.tcp().translation.vector - start.coords;
    assert!((reported - d).norm() < 1e-6, "reported {reported:?}");
    // From another origin, the same command lands elsewhere.
    plant.set_displacement_origin(start + Vector3::new(0.01, 0.0, 0.0));
    run(&mut plant, 2.0, |_| {});
    let moved = plant.true_tcp().translation.vector - start.coords;
    assert!((moved - Vector3::new(0.01, -0.006, 0.004)).norm() < 1e-6, "moved {moved:?}");
}

#[test]
fn yaw_error_rotates_the_object_about_the_normal() {
    let map = load("audio_socket");
    let straight = Plant::new(map.clone(), fixed(&map, 0.0), PlantConfig::exact(), at(Point3::origin()));
    let turned = Plant::new(map.clone(), fixed(&map, 0.1), PlantConfig::exact(), at(Point3::origin()));
    let (straight, turned) = (straight.expect("plant"), turned.expect("plant"));
    let o = fixed(&map, 0.0).map_origin;
    let c = map.cell_center(map.goal_cell);
    let local = Vector3::new(c.x, c.y, 0.005);
    let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), 0.1);
    let hole = turned.truth().hole_center;
    assert!((hole - (o + rz * local)).norm() < 1e-12, "{hole:?}");
    assert!((straight.truth().hole_center - (o + local)).norm() < 1e-12);
    assert!(turned.in_goal(&hole) && !straight.in_goal(&hole), "the hole moved by 0.1 rad · 28 mm");
    // On the housing's rim without yaw, on the table with it.
    let rim = o + Vector3::new(0.0295, 0.02, 0.02);
    let housing = map.classify_height(0.010).expect("housing");
    assert_eq!(straight.surface_region_under(&rim), housing);
    assert_eq!(turned.surface_region_under(&rim), map.base);
}

#[test]
fn draw_puts_a_uniform_map_point_under_the_initial_guess() {
    let map = load("taskboard_probe");
    let r0 = map.base_from_map.expect("rotation");
    let guess = Point3::new(0.45, 0.1, 0.3);
    let mut rng = Rng::new(3);
    let mut seen = Vec::new();
    for yaw in [0.0, 0.03, -0.03] {
        let placement = Placement::draw(&map, r0, guess, 0.42, yaw, &mut rng);
        let m = placement.map_point(&guess);
        let size = map.size_m();
        assert!(m.x > 0.0 && m.x < size.x && m.y > 0.0 && m.y < size.y, "{m:?}");
        assert!((m.z - 0.03).abs() < 1e-12 && (placement.base_height_m() - 0.42).abs() < 1e-12);
        seen.push(m.xy());
    }
    assert!(seen[0] != seen[1] && seen[1] != seen[2]);
    // The configured base-height offset moves the true base plane.
    let placement = Placement::draw(&map, r0, guess, 0.42, 0.0, &mut rng);
    let cfg = PlantConfig { base_height_offset_m: 0.002, ..PlantConfig::exact() };
    let plant = Plant::new(map, placement, cfg, at(guess)).expect("plant");
    assert!((plant.truth().base_height_m - 0.422).abs() < 1e-12);
}

#[test]
fn force_spike_and_dropout_reach_the_sensor() {
    let map = load("audio_socket");
    let placement = fixed(&map, 0.0);
    let mut plant = Plant::new(map, placement, PlantConfig::exact(), at(Point3::new(0.42, 0.0, 0.2))).expect("plant");
    assert_eq!(plant.wrench().expect("sample").force_n, Vector3::zeros());
    plant.inject_force_spike(40.0, 0.01);
    let mut spiked = 0;
    run(&mut plant, 0.05, |p| spiked += usize::from(p.wrench().expect("sample").force_n.z < -39.0));
    assert!((9..=11).contains(&spiked), "{spiked} samples spiked");
    assert!(plant.velocity_mps().norm() < 1e-12, "a sensor spike does not push the arm");
    plant.set_wrench_dropout(true);
    assert!(plant.wrench().is_none() && !plant.wrench_available());
    plant.set_wrench_dropout(false);
    assert!(plant.wrench().is_some() && plant.wrench_available());
}

#[test]
fn bad_config_and_commands_are_refused() {
    let map = load("audio_socket");
    let placement = fixed(&map, 0.0);
    let cfg = PlantConfig { mass_kg: 0.0, ..PlantConfig::default() };
    let err = Plant::new(map.clone(), placement, cfg, at(Point3::origin())).expect_err("zero mass");
    assert!(matches!(err, PlantError::Config { field: "mass_kg", .. }), "{err}");
    let mut plant = Plant::new(map, placement, PlantConfig::default(), at(Point3::origin())).expect("plant");
    assert!(plant.set_equilibrium(at(Point3::new(f64::NAN, 0.0, 0.0)), [100.0; 6]).is_err());
    assert!(plant.set_equilibrium(at(Point3::origin()), [-1.0; 6]).is_err());
}

/// Descends onto the housing, then reads every wrench sample on the way.
fn trace(seed: u64) -> Vec<(Vector3<f64>, Vector3<f64>)> {
    let map = load("audio_socket");
    let placement = fixed(&map, 0.02);
    let above = placement.robot_point(&Vector3::new(0.02, 0.025, 0.02));
    let cfg = PlantConfig { seed, ..PlantConfig::default() };
    let mut plant = Plant::new(map, placement, cfg, at(above)).expect("plant");
    plant.set_equilibrium(at(above - Vector3::z() * 0.015), [1000.0, 1000.0, 200.0, 10.0, 10.0, 10.0]).expect("eq");
    let mut out = Vec::new();
    run(&mut plant, 0.5, |p| {
        let w = p.wrench().expect("sample");
        out.push((p.tcp().translation.vector, w.force_n + w.torque_nm));
    });
    out
}

#[test]
fn same_seed_same_run() {
    let (a, b, c) = (trace(11), trace(11), trace(12));
    if let Some(i) = (0..a.len()).find(|&i| a[i] != b[i]) {
        panic!("runs differ first at tick {i}: {:?} vs {:?}", a[i], b[i]);
    }
    assert_ne!(a, c, "another seed, other noise");
    assert!(a.iter().any(|(_, f)| f.z > 0.5), "the run touched the housing");
}
