//! The strategies' choice of the next move (paper, informed, probabilistic, random, sweeps),
//! and the search's internal mode per strategy.

use super::*;

pub(super) enum Mode {
    /// paper, informed: exact elimination.
    Discrete { hyps: Option<Hypotheses> },
    /// Alg. 2 (when needed), then the belief.
    Probabilistic { hyps: Option<Hypotheses>, belief: Option<Belief> },
    /// Shuffled grid offsets; `hyps` only to tell the base height, when unknown.
    Random { order: Vec<Cell>, next: usize, hyps: Option<Hypotheses> },
    /// spiral, combined: `hyps` tell the base height, and are `combined`'s exact registration
    /// while they explain every contact; `combined`'s belief (Eqs. 9–10 along the path) runs
    /// beside them from one base height on, and alone after them ([`sweep`]).
    Sweep { sweep: sweep::Sweep, hyps: Option<Hypotheses>, belief: Option<Belief> },
}

pub(super) enum Next {
    Touch(Cell, Phase),
    Slide(Cell),
    Stop(Outcome, &'static str),
}

const NO_HYPOTHESIS: &str = "no hypothesis left to choose a probe from";

/// The strategy's choice of the next move.
/// `prior`: the vision prior's rings, weighting `informed`'s hypotheses ([`informed::PriorRing`]).
pub(super) fn choose(
    mode: &mut Mode,
    rng: &mut Rng,
    map: &Map,
    params: &SearchParams,
    at: Cell,
    prior: Option<&[informed::PriorRing]>,
    book_cursor: Option<&Hypotheses>,
) -> Next {
    let goal = map.goal_cell;
    let aim = |p: Cell| (goal.0 - p.0, goal.1 - p.1);
    let inconsistent = Next::Stop(Outcome::Inconsistent, NO_HYPOTHESIS);
    match mode {
        Mode::Discrete { hyps: None } | Mode::Probabilistic { hyps: None, belief: None } => inconsistent,
        Mode::Discrete { hyps: Some(hyps) } => {
            let phase = if hyps.is_resolved() { Phase::Registration } else { Phase::HeightEstimation };
            // The cursor is kept only for `informed` and `robust` with a book to play
            // ([`Search::start`]).
            if let Some((c, h)) = book_cursor.and_then(|cursor| book_hypothesis(hyps, cursor)) {
                // A vision prior gives way only where its trust region leaves the whole set
                // and it tells little about it.
                let prior_weak = prior.is_none_or(|r| prior_gives_way(h, c, r));
                if let Some(d) = book_move(map, hyps, h, c).filter(|_| prior_weak) {
                    return Next::Touch(d, phase);
                }
            }
            if matches!(params.strategy, StrategyKind::Informed | StrategyKind::Robust) {
                // `robust`'s own α while its hypotheses hold more than the one scale (not under a
                // yaw grid, where it has none, nor once the touches leave scale 1 alone).
                let scaled = params.strategy == StrategyKind::Robust && hyps.list.iter().any(|h| h.scale != 1.0);
                let tuned = if scaled {
                    informed::InformedParams { alpha: params.informed.robust_alpha, ..params.informed }
                } else {
                    params.informed
                };
                match informed::choose_weighted(map, hyps, rng, &tuned, prior) {
                    Some(s) => Next::Touch(s.delta, phase),
                    None => inconsistent,
                }
            } else if !hyps.is_resolved() {
                Next::Touch(height_probe(map, hyps, rng, params.height_probes, &params.informed), phase)
            } else {
                match get_point(&hyps.list[0].cells, params.paper_point, rng) {
                    Some(p) => Next::Touch(aim(p), phase),
                    None => inconsistent,
                }
            }
        }
        Mode::Probabilistic { belief: Some(b), .. } => match b.estimate() {
            // p_e is the current cell; the goal is `goal − p_e` away from here.
            Some(pe) => Next::Touch((at.0 + goal.0 - pe.0, at.1 + goal.1 - pe.1), Phase::Registration),
            None => inconsistent,
        },
        Mode::Probabilistic { hyps: Some(hyps), belief: None } => {
            Next::Touch(height_probe(map, hyps, rng, params.height_probes, &params.informed), Phase::HeightEstimation)
        }
        Mode::Random { order, next, .. } => {
            if order.is_empty() {
                *order = random_order(map, params.random_grid_m, rng);
            }
            while let Some(&d) = order.get(*next) {
                *next += 1;
                if d != (0, 0) {
                    return Next::Touch(d, Phase::Registration);
                }
            }
            Next::Stop(Outcome::NotFound, "every grid point of the search area was touched")
        }
        Mode::Sweep { sweep, hyps, belief } => {
            let jump = sweep.jump_target(hyps.as_ref(), belief.as_ref(), at, map);
            match sweep.next(jump) {
                sweep::Step::Slide(d) => Next::Slide(d),
                sweep::Step::Touch(d) => Next::Touch(d, Phase::Moving),
                sweep::Step::GiveUp(why) => Next::Stop(Outcome::NotFound, why),
            }
        }
    }
}

/// The map's opening book's move ([`crate::map::Book`]) for the exact candidate set `c` (the
/// cursor's: the first face's cells, each touch read on the faces themselves; the base height
/// known), for `h`, the hypothesis it stands for ([`book_hypothesis`]): taken when `h` holds
/// [`BOOK_SHARE`] of the belief (`informed`'s one hypothesis all of it; `robust`'s scale 1
/// among its others) and the move aims the goal at one of its cells: the cursor's set
/// itself, or within the hypothesis when a touch may fit a face a cell away. None otherwise.
fn book_move(map: &Map, hyps: &Hypotheses, h: &Hypothesis, c: &Hypothesis) -> Option<Cell> {
    let book = map.book.as_ref()?;
    let total: f64 = hyps.list.iter().map(Hypothesis::mass).sum();
    if h.mass() < BOOK_SHARE * total {
        return None;
    }
    let d = book.get(c.region0, &c.cells, map.goal_cell)?;
    h.cells.contains((map.goal_cell.0 - d.0, map.goal_cell.1 - d.1)).then_some(d)
}

/// The cursor's exact set and the one hypothesis of `hyps` it stands for: scale 1 with no
/// miss to spare, of the cursor's first face; None when there is not exactly one, or a
/// hypothesis of another yaw is beside it.
fn book_hypothesis<'a>(hyps: &'a Hypotheses, cursor: &'a Hypotheses) -> Option<(&'a Hypothesis, &'a Hypothesis)> {
    let [c] = cursor.list.as_slice() else { return None };
    if hyps.list.iter().any(|h| h.yaw != 0.0) {
        return None;
    }
    let exact = |h: &&Hypothesis| h.scale == 1.0 && h.mismatches_left == 0 && h.region0 == c.region0;
    let mut ones = hyps.list.iter().filter(exact);
    match (ones.next(), ones.next()) {
        (Some(h), None) => Some((c, h)),
        _ => None,
    }
}

/// `robust` plays the book while scale 1 holds this share of its belief: the book's tree is
/// `informed`'s on exact data, and a scale the touches come to favour takes over. Its touches
/// hardly tell scales apart (on exact data scale 1 keeps 0.26–0.36 of the belief along the
/// book, from 0.35 before the first move), so the share falls only once they reach one off
/// by a few per cent or more. Measured (`robust`, exact / ×1.2 / ×0.85 / 0.3 mm / map ×1.05)
/// on audio_socket, taskboard_probe, taskboard_connector, 100 trials of seed 1 and 400 of
/// seed 7: without the book 8.98 / 10.16 / 10.65 / 9.44 / 9.41, 4.83 / 5.18 / 5.51 / 5.04 /
/// 5.12, 4.84 / 5.80 / 5.44 / 5.17 / 4.99 and 8.81 / 10.06 / 10.19 / 9.10 / 9.02, 4.80 / 5.36
/// / 5.26 / 4.96 / 4.93, 4.91 / 5.66 / 5.64 / 5.15 / 5.07; at 0.2 8.37 / 10.84 / 10.45 / 8.74
/// / 8.35, 4.55 / 5.40 / 5.28 / 4.70 / 4.78, 4.67 / 6.17 / 5.55 / 5.13 / 4.84 and 8.13 /
/// 10.27 / 10.69 / 8.93 / 8.71, 4.63 / 5.68 / 5.38 / 4.69 / 4.75, 4.83 / 6.03 / 5.93 / 5.05 /
/// 5.08: exact data within 5 % of `informed` (it was 12 % over on the audio socket), a touch
/// 0.3 mm off and a map 5 % off up to 1.1 fewer (the connector's 0.15 fewer or less), the
/// displacement errors of 15–20 % up to 0.7 more, two rows of twelve 0.2 fewer (the book's
/// moves tell less of the scale). 0.25 and 0.3 cost the audio socket's exact row at seed 1
/// (8.46, 8.59), 0.15 the displacement rows at seed 7 (10.47 / 10.81 on the audio socket);
/// always (0) 12.18 / 11.46
/// on the audio socket's displacement rows at seed 1, the book only at sets of 20 000 cells
/// or more 9.14 on its exact data (a book's first moves are worth their sequel). Choosing by
/// the weighted one-step score instead, the book's move unless the best is 0.05–0.3 cheaper,
/// gave the exact rows as well and the displacement rows worse (11.1 / 10.7 at 0.3).
pub(super) const BOOK_SHARE: f64 = 0.2;

/// A vision prior that tells less than this about a candidate set the book holds (its
/// trust region leaves the whole set) gives way to the book. Measured on the prior rows
/// (`informed`, σ 2 mm and 5 mm, 1000 trials each of seeds 1 and 7): 0.3 and 0.5 bits give
/// the same searches, the best on every row (2 mm 4.13 / 2.33 / 2.51 and 4.00 / 2.34 / 2.53;
/// 5 mm 6.48 / 3.44 / 3.56 and 6.24 / 3.42 / 3.52); 0.75 (the figure before) and up cost
/// the boards 0.04–0.08 (the book played where the prior's weighted choice is better: 2.37 /
/// 2.57 and 2.38 / 2.61 at 2 mm), 0.1 and under cost the audio socket's 5 mm row 0.1–0.26
/// (the weighted one-step choice where the book is better). At 0.75, choosing instead by the
/// weighted one-step score (the book's move unless the best is 0–0.2 expected touches
/// cheaper) moved every prior row by noise only (±0.2; 100 trials, seed 1).
const PRIOR_BITS_FOR_BOOK: f64 = 0.4;

/// Whether a vision prior gives way to the book: its trust region leaves the book's whole
/// candidate set (`c`) to the book's hypothesis `h` and it tells under
/// [`PRIOR_BITS_FOR_BOOK`] about it (only scale 1's cells count for `robust`: the book is
/// its plan).
fn prior_gives_way(h: &Hypothesis, c: &Hypothesis, rings: &[informed::PriorRing]) -> bool {
    h.cells.count() == c.cells.count() && prior_bits(std::slice::from_ref(h), rings) < PRIOR_BITS_FOR_BOOK
}

/// What the prior's rings tell about the hypotheses' cells beyond their count: `log₂ n`
/// less the entropy of the cells weighted by their rings (bits; 0 for a flat prior).
fn prior_bits(hyps: &[Hypothesis], rings: &[informed::PriorRing]) -> f64 {
    let mut pieces: Vec<(f64, f64)> = Vec::new();
    for h in hyps {
        for ring in rings {
            let mut c = h.cells.clone();
            c.intersect(&ring.cells);
            let n = c.count() as f64;
            if n > 0.0 {
                pieces.push((n, ring.weight * h.weight));
            }
        }
    }
    let n: f64 = pieces.iter().map(|p| p.0).sum();
    let w: f64 = pieces.iter().map(|p| p.0 * p.1).sum();
    if n <= 0.0 || w <= 0.0 {
        return 0.0;
    }
    let h: f64 = pieces.iter().filter(|p| p.1 > 0.0).map(|&(k, x)| -k * (x / w) * (x / w).log2()).sum();
    (n.log2() - h).max(0.0)
}

/// After Alg. 2 (or at once with a known base height) the belief takes over.
/// `prior`: the vision prior, `(centre cell, σ in cells)`, weighting the first belief.
pub(super) fn promote_belief(
    hyps: &mut Option<Hypotheses>,
    belief: &mut Option<Belief>,
    at: Cell,
    prior: Option<(Cell, f64)>,
    grid: BeliefGrid,
) {
    if let Some(h) = hyps {
        if h.is_resolved() {
            *belief = match prior {
                Some((centre, sigma)) => Belief::with_prior(&h.list[0].cells, at, centre, sigma, grid),
                None => Belief::uniform(&h.list[0].cells, at, grid),
            };
        }
    }
}

/// GetPoint of Algorithm 1: the centroid when it is in the set, else the closest cell.
pub fn paper_point(cells: &CellSet) -> Option<Cell> {
    let c = cells.centroid()?;
    let rc = (c.0.round() as i32, c.1.round() as i32);
    if cells.contains(rc) {
        Some(rc)
    } else {
        cells.closest_to(c)
    }
}

fn get_point(cells: &CellSet, mode: PaperPoint, rng: &mut Rng) -> Option<Cell> {
    match mode {
        PaperPoint::Closest => paper_point(cells),
        PaperPoint::Random => {
            let c = cells.centroid()?;
            let rc = (c.0.round() as i32, c.1.round() as i32);
            if cells.contains(rc) {
                Some(rc)
            } else {
                cells.nth(rng.below(cells.count()))
            }
        }
    }
}

/// A probe while the base height is unknown.
fn height_probe(map: &Map, hyps: &Hypotheses, rng: &mut Rng, mode: HeightProbes, informed: &InformedParams) -> Cell {
    match mode {
        HeightProbes::Informed => informed::choose(map, hyps, rng, informed).map_or((0, 0), |s| s.delta),
        HeightProbes::Random => {
            let (hw, hh) = (map.width as f64 / 2.0, map.height as f64 / 2.0);
            (rng.range(-hw, hw).round() as i32, rng.range(-hh, hh).round() as i32)
        }
    }
}

/// The random baseline's grid over the search area, shuffled: every offset `p_g − c` for a
/// grid cell c of the map, which is where the goal can be from a first touch anywhere.
fn random_order(map: &Map, grid_m: f64, rng: &mut Rng) -> Vec<Cell> {
    let step = (grid_m / map.resolution_m).round().max(1.0) as usize;
    let g = map.goal_cell;
    let mut order: Vec<Cell> = (0..map.height)
        .step_by(step)
        .flat_map(|y| (0..map.width).step_by(step).map(move |x| (g.0 - x as i32, g.1 - y as i32)))
        .collect();
    for i in (1..order.len()).rev() {
        order.swap(i, rng.below(i + 1));
    }
    order
}

#[cfg(test)]
mod tests {
    use super::super::hypotheses::Hypothesis;
    use super::super::prior::PRIOR_TRUST_SIGMAS;
    use super::super::tests::bundled;
    use super::*;

    /// The bits a prior tells about a candidate set decide whether it gives way to the book.
    /// On the audio socket's face around the goal, within 8 mm of it (a 2 mm prior's trust
    /// region): a flat prior tells nothing, a 1 m one under a thousandth of a bit and gives
    /// way, a 2 mm one over a bit and does not; the bits fall as σ grows (by the rings'
    /// steps), and a prior that tells 0.45–0.7 bits keeps its own choice (it gave way under
    /// the 0.75 bits before) where one that tells 0.05–0.35 gives way. A set the trust region
    /// has cut (the book's is larger) never gives way.
    #[test]
    fn a_prior_gives_way_to_the_book_only_where_it_tells_little() {
        let map = bundled("audio_socket");
        let mm = 0.001 / map.resolution_m;
        let rings = |sigma_mm: f64| informed::prior_rings(&map, map.goal_cell, sigma_mm * mm, PRIOR_TRUST_SIGMAS);
        let near = rings(2.0);
        let within = |cells: &CellSet| {
            let mut all = CellSet::empty(map.width, map.height, false);
            for ring in &near {
                let mut c = cells.clone();
                c.intersect(&ring.cells);
                all.union_with(&c);
            }
            all
        };
        let (r, face) = map
            .regions
            .iter()
            .enumerate()
            .filter(|&(r, _)| r != map.goal)
            .max_by_key(|(_, g)| within(&g.cells).count())
            .expect("faces");
        let set = within(&face.cells);
        assert!(set.count() > 1000, "{} cells of `{}` near the goal", set.count(), face.name);
        let hyps = Hypotheses { list: vec![Hypothesis::exact(r, 0.0, set)] };
        let whole = Hypotheses { list: vec![Hypothesis::exact(r, 0.0, face.cells.clone())] };
        let mut flat = rings(5.0);
        flat.iter_mut().for_each(|r| r.weight = 1.0);
        assert!(
            prior_bits(&hyps.list, &flat).abs() < 1e-9,
            "a flat prior tells {} bits",
            prior_bits(&hyps.list, &flat)
        );
        let sigmas: Vec<f64> = (0..60).map(|i| 2.0 * 1.08f64.powi(i)).chain([1000.0]).collect();
        let bits: Vec<f64> = sigmas.iter().map(|&s| prior_bits(&hyps.list, &rings(s))).collect();
        eprintln!(
            "`{}`: bits from σ 2 mm up {:?}",
            face.name,
            bits.iter().map(|b| format!("{b:.2}")).collect::<Vec<_>>()
        );
        assert!(bits[0] > 1.0, "a 2 mm prior tells only {} bits", bits[0]);
        assert!(bits[bits.len() - 1] < 1e-3, "a 1 m prior tells {} bits", bits[bits.len() - 1]);
        // Falling as σ grows, give or take the rings' steps (a ring is one σ wide).
        assert!(bits.windows(2).all(|w| w[1] <= w[0] + 0.05), "the bits do not fall as σ grows");
        let gives = |s: f64| prior_gives_way(&hyps.list[0], &hyps.list[0], &rings(s));
        let at = |lo: f64, hi: f64| sigmas.iter().zip(&bits).find(|(_, &b)| b > lo && b < hi).map(|(&s, _)| s);
        let mid = at(0.45, 0.7).expect("a σ telling 0.45–0.7 bits");
        let low = at(0.05, 0.35).expect("a σ telling 0.05–0.35 bits");
        assert!(!gives(2.0) && !gives(mid), "a prior telling {:.2} bits gave way", prior_bits(&hyps.list, &rings(mid)));
        assert!(
            gives(low) && gives(1000.0),
            "a prior telling {:.2} bits kept its choice",
            prior_bits(&hyps.list, &rings(low))
        );
        assert!(!prior_gives_way(&hyps.list[0], &whole.list[0], &rings(1000.0)), "a cut set gave way");
    }

    /// `robust` plays the book's move for its scale-1 hypothesis while that holds
    /// [`BOOK_SHARE`] of the belief, and not below it, nor with a yaw hypothesis beside it,
    /// nor when scale 1's set is not the cursor's; `informed`'s one hypothesis always.
    #[test]
    fn robust_plays_the_book_while_scale_one_holds_its_share() {
        let map = bundled("audio_socket");
        let exact =
            Hypotheses::after_first_touch(&map, map.regions[map.base].height_m, Some(0.0)).expect("a base touch");
        let play = |hyps: &Hypotheses| book_hypothesis(hyps, &exact).and_then(|(c, h)| book_move(&map, hyps, h, c));
        let d = play(&exact).expect("the book holds the base's first set");
        let spread = super::super::robust::spread(&exact, 0.2, 20, 0);
        assert!(spread.list.len() > 1);
        assert_eq!(play(&spread), Some(d), "robust at scale 1's prior share");
        // Scale 1 weighing `w` against the others' 1.83 (the same cells): a share of w / (w + 1.83).
        let at_share = |share: f64| {
            let w = super::super::robust::OTHER_ODDS * share / (1.0 - share);
            let list = spread
                .list
                .iter()
                .map(|h| Hypothesis { weight: if h.scale == 1.0 { w } else { h.weight }, ..h.clone() });
            Hypotheses { list: list.collect() }
        };
        assert_eq!(play(&at_share(BOOK_SHARE * 1.01)), Some(d));
        assert_eq!(play(&at_share(BOOK_SHARE * 0.99)), None, "scale 1 under its share");
        let mut turned = spread.clone();
        turned.list.push(Hypothesis { yaw: 0.01, weight: 1e-6, ..exact.list[0].clone() });
        assert_eq!(play(&turned), None, "a yaw hypothesis beside scale 1");
        // Scale 1 with a miss to spare is not the cursor's hypothesis.
        let missed = super::super::robust::spread(&exact, 0.2, 20, 1);
        assert_eq!(play(&missed), None, "the missed-touch set");
    }
}
