//! `robust` through the search, step by step: what it keeps on exact touches, the errors
//! it survives, the scale its estimate follows, and the missed-touch set taking over
//! ([`crate::registration::robust`]).

use super::*;
use crate::registration::choice::BOOK_SHARE;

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
/// scales hold the same cells then, and the unlikely ones must not win the tie), on exact
/// touches while the book plays (scale 1 holding [`BOOK_SHARE`] of the belief) and at all
/// but a step or two after (the book's moves tell scales apart less than `robust`'s own, so
/// a scale 10 % off may hold more for a touch), and on an arm 1.2× off another scale once
/// the touches rule scale 1 out.
#[test]
fn robust_estimates_with_its_most_believed_scale() {
    let map = bundled("taskboard_connector");
    let x12 = Noise { displacement_scale: 1.2, ..Noise::NONE };
    let mut turned_to = Vec::new();
    let (mut exact_steps, mut off_scale) = (0, 0);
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
                    let all = s.hyps().unwrap();
                    let one: f64 = all.list.iter().filter(|h| h.scale == 1.0).map(|h| h.mass()).sum();
                    let total: f64 = all.list.iter().map(|h| h.mass()).sum();
                    if one >= BOOK_SHARE * total {
                        assert_eq!(best.scale, 1.0, "{label} seed {seed}: scale 1 holds {one} of {total}");
                    }
                    exact_steps += 1;
                    off_scale += usize::from(best.scale != 1.0);
                }
                last = Some(best.scale);
            });
            if label == "x1.2" {
                turned_to.extend(last);
            }
        }
    }
    assert!(off_scale * 10 <= exact_steps, "{off_scale} of {exact_steps} exact steps estimated off scale 1");
    // Most of them find the hole before the touches rule scale 1 out; some do not.
    assert!(turned_to.iter().any(|&s| s > 1.0), "no x1.2 search left scale 1: {turned_to:?}");
}

/// Touches that no scale explains (each 0.3 mm off near an edge): the set with a miss to
/// spare takes over, with the cells the first set had ruled out, and the search goes on to
/// the hole, the book left behind. The seeds are searched until three such take-overs
/// happen (one in about 100 searches).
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
                assert!(s.book_cursor.is_none(), "seed {seed}: the book's cursor outlived the exact set");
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
/// than 1: set far from `informed`'s it changes `robust`'s own choices (the book unplayed)
/// and none of `informed`'s,
/// and with σ_d = 0 (scale 1 alone) `robust` moves touch for touch as `informed`, the book
/// played by both, whatever its α.
#[test]
fn robusts_own_alpha_prices_only_a_choice_over_scales() {
    let map = bundled("taskboard_connector");
    let targets = |params: SearchParams, seed: u64| touch_targets(&map, params, Noise::NONE, seed);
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
        // Its own choices: on exact touches it would play the book, which no α moves.
        let (r, r3) = (with(StrategyKind::Robust, alpha, 0.2, false), with(StrategyKind::Robust, 3.0, 0.2, false));
        changed += usize::from(targets(r, seed) != targets(r3, seed));
        let one = with(StrategyKind::Robust, 3.0, 0.0, true);
        let plain = with(StrategyKind::Informed, alpha, 0.0, true);
        assert_eq!(targets(one, seed), targets(plain, seed), "seed {seed}: robust with scale 1 alone");
    }
    assert!(changed > 0, "robust's α changed none of 8 searches over every scale");
}

/// Every touch target of one search, in order.
fn touch_targets(map: &std::sync::Arc<Map>, params: SearchParams, noise: Noise, seed: u64) -> Vec<Point3<f64>> {
    let mut w = world_with(map, params, true, noise, seed);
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
}

/// On exact touches `robust` plays `informed`'s book while scale 1 holds its share: its first
/// three touches are `informed`'s on every seed (scale 1 keeps about a third of the belief
/// over them), and without the book they are not on some; on an arm 1.2× off, the touches
/// leave the book (scale 1's share falls, or its set runs out) and `robust` still ends in
/// the hole.
#[test]
fn robust_plays_informeds_book_on_exact_touches() {
    let map = bundled("audio_socket");
    let with = |strategy, use_book: bool| {
        let d = SearchParams::default();
        SearchParams { strategy, informed: InformedParams { use_book, ..d.informed }, ..d }
    };
    let mut differ_without = 0;
    for seed in 0..8 {
        let informed = touch_targets(&map, with(StrategyKind::Informed, true), Noise::NONE, seed);
        let robust = touch_targets(&map, with(StrategyKind::Robust, true), Noise::NONE, seed);
        let n = 3.min(informed.len());
        assert_eq!(robust[..n.min(robust.len())], informed[..n], "seed {seed}: robust left the book");
        let bare = touch_targets(&map, with(StrategyKind::Robust, false), Noise::NONE, seed);
        differ_without += usize::from(bare[..n.min(bare.len())] != informed[..n]);
    }
    assert!(
        differ_without > 0,
        "robust without the book moved as informed's book on every seed: the test shows nothing"
    );
    let x12 = Noise { displacement_scale: 1.2, ..Noise::NONE };
    for seed in 0..8 {
        let mut w = world_with(&map, with(StrategyKind::Robust, true), true, x12, seed);
        let f = run(&mut w, |_, _| {});
        assert!(f.outcome == Outcome::Succeeded && w.model.last_region() == Some(map.goal), "x1.2 seed {seed}: {f:?}");
    }
}
