//! `robust` through the search, step by step: what it keeps on exact touches, the errors
//! it survives, the scale its estimate follows, and the missed-touch set taking over
//! ([`crate::registration::robust`]).

use super::*;

/// `robust` on exact touches, step by step: the true first-touch point is never ruled out,
/// and the candidates never grow (scale 1 explains every exact touch, so the missed-touch
/// set never takes over with cells the touches had ruled out), and every search ends in the
/// hole.
#[test]
fn robust_keeps_the_true_point_on_exact_touches() {
    keeps_the_true_point_and_never_grows(StrategyKind::Robust, 15);
}

/// The errors of a real cell (the arm's displacement 1.2× and 0.85× the commanded one, the
/// part 5 % larger than its map, every touch 0.3 mm off): `robust` ends each of these 20
/// searches in the hole (the bench's 100 with 0.3 mm on the connector: 99 %), and
/// `informed`, which rules the truth out, fails some of those with the displacement errors.
#[test]
fn robust_survives_the_errors_that_break_informed() {
    let noises = [
        ("x1.2", Noise { displacement_scale: 1.2, ..Noise::NONE }, true),
        ("x0.85", Noise { displacement_scale: 0.85, ..Noise::NONE }, true),
        ("map x1.05", Noise { map_scale: 1.05, ..Noise::NONE }, false),
        ("0.3 mm", Noise { position_sigma_m: 0.0003, ..Noise::NONE }, false),
    ];
    let trials = 20;
    for name in ["audio_socket", "taskboard_connector"] {
        let map = bundled(name);
        for (label, noise, breaks_informed) in noises {
            let mut ok = [0; 2];
            for seed in 0..trials {
                for (i, st) in [StrategyKind::Informed, StrategyKind::Robust].into_iter().enumerate() {
                    let mut w = world(&map, st, true, noise, seed);
                    let f = run(&mut w, |_, _| {});
                    if f.outcome == Outcome::Succeeded && w.model.last_region() == Some(map.goal) {
                        ok[i] += 1;
                    }
                }
            }
            assert_eq!(ok[1], trials, "{name} {label}: robust succeeded {} of {trials}", ok[1]);
            if breaks_informed {
                assert!(ok[0] < trials, "{name} {label}: informed succeeded every time; the test shows nothing");
            }
        }
    }
}

/// `robust`'s estimate is its heaviest hypothesis's: scale 1 after the first touch (all 21
/// scales hold the same cells then, and the unlikely ones must not win the tie) and on
/// exact touches throughout, and on an arm 1.2× off another scale once the touches rule
/// scale 1 out.
#[test]
fn robust_estimates_with_its_most_believed_scale() {
    let map = bundled("taskboard_connector");
    let x12 = Noise { displacement_scale: 1.2, ..Noise::NONE };
    let mut turned_to = Vec::new();
    for seed in 0..10 {
        for (noise, label) in [(Noise::NONE, "exact"), (x12, "x1.2")] {
            let mut w = world(&map, StrategyKind::Robust, true, noise, seed);
            let mut first = true;
            let mut last = None;
            run(&mut w, |s, _| {
                let Some(best) = s.largest_hypothesis() else { return };
                let top = s.hyps().unwrap().list.iter().map(|h| h.mass()).fold(0.0, f64::max);
                assert_eq!(best.mass(), top, "{label} seed {seed}");
                if first {
                    assert_eq!(best.scale, 1.0, "{label} seed {seed}: the first estimate under scale {}", best.scale);
                    first = false;
                }
                if label == "exact" {
                    assert_eq!(best.scale, 1.0, "{label} seed {seed}");
                }
                last = Some(best.scale);
            });
            if label == "x1.2" {
                turned_to.extend(last);
            }
        }
    }
    // Most of them find the hole before the touches rule scale 1 out; some do not.
    assert!(turned_to.iter().any(|&s| s > 1.0), "no x1.2 search left scale 1: {turned_to:?}");
}

/// Touches that no scale explains (each 0.3 mm off near an edge): the set with a miss to
/// spare takes over, with the cells the first set had ruled out, and the search goes on to
/// the hole. The seeds are searched until three such take-overs happen (one in about 100
/// searches).
#[test]
fn robust_falls_back_to_a_missed_touch_when_no_scale_explains_the_touches() {
    let map = bundled("taskboard_connector");
    let noise = Noise { position_sigma_m: 0.0003, ..Noise::NONE };
    let (mut took, mut ok) = (0, 0);
    for seed in 0..400 {
        if took >= 3 {
            break;
        }
        let mut w = world(&map, StrategyKind::Robust, true, noise, seed);
        let mut before: Option<usize> = None;
        let mut over = false;
        let f = run(&mut w, |s, _| {
            let n = s.candidate_cells();
            if s.fallback.is_some() {
                before = Some(n);
            } else if before.is_some() && !over {
                over = true;
                let h = s.hyps().expect("the fallback's hypotheses");
                assert!(!h.is_empty(), "seed {seed}: the fallback took over empty");
                assert!(h.list.iter().all(|x| x.mismatches_left <= robust::MISMATCHES));
                assert!(h.list.iter().any(|x| x.mismatches_left == 0), "seed {seed}: no hypothesis used its miss");
            }
        });
        if over {
            took += 1;
            ok += (f.outcome == Outcome::Succeeded && w.model.last_region() == Some(map.goal)) as u32;
        }
    }
    assert!(took >= 1, "no search of 400 needed the missed-touch set: the test shows nothing");
    assert!(ok * 2 >= took, "{ok} of {took} searches that fell back found the hole");
}

/// `robust`'s own α ([`robust::ALPHA`]) prices its choice only while it holds scales other
/// than 1: set far from `informed`'s it changes `robust`'s searches and none of `informed`'s,
/// and with σ_d = 0 (scale 1 alone) `robust` moves touch for touch as `informed` (without the
/// book, which `robust` does not play) whatever its α.
#[test]
fn robusts_own_alpha_prices_only_a_choice_over_scales() {
    let map = bundled("taskboard_connector");
    let targets = |params: SearchParams, seed: u64| {
        let mut w = world_with(&map, params, true, Noise::NONE, seed);
        let mut out = Vec::new();
        loop {
            let obs = match w.search.poll() {
                Request::Touch { target, .. } => {
                    out.push(target);
                    w.model.touch(&target)
                }
                Request::Slide { to } => w.model.slide(&to),
                Request::Finished(_) => return out,
            };
            w.search.observe(obs).unwrap();
        }
    };
    let with = |strategy, robust_alpha: f64, sigma_d: f64, use_book: bool| {
        let d = SearchParams::default();
        let informed = InformedParams { robust_alpha, use_book, ..d.informed };
        SearchParams { strategy, sigma_d, informed, ..d }
    };
    let alpha = robust::ALPHA;
    let mut changed = 0;
    for seed in 0..8 {
        let (i, i3) = (with(StrategyKind::Informed, alpha, 0.2, true), with(StrategyKind::Informed, 3.0, 0.2, true));
        assert_eq!(targets(i, seed), targets(i3, seed), "seed {seed}: robust's α moved informed");
        let (r, r3) = (with(StrategyKind::Robust, alpha, 0.2, true), with(StrategyKind::Robust, 3.0, 0.2, true));
        changed += usize::from(targets(r, seed) != targets(r3, seed));
        let one = with(StrategyKind::Robust, 3.0, 0.0, true);
        let plain = with(StrategyKind::Informed, alpha, 0.0, false);
        assert_eq!(targets(one, seed), targets(plain, seed), "seed {seed}: robust with scale 1 alone");
    }
    assert!(changed > 0, "robust's α changed none of 8 searches over every scale");
}
