//! `informed`: our probe choice, one step of expected-cost lookahead over the hypotheses.
//!
//! The paper moves as if one hypothesis (the point nearest the centroid of S_s) were true.
//! That guarantees progress (that hypothesis is eliminated unless the touch succeeds) but
//! ignores what the touch will *tell* about all the others. Here every candidate move is
//! scored by what it is expected to cost from then on:
//!
//! 1. Candidates are moves "as if h were true" (`Δ = p_g − h`) for a sample of K hypothesis
//!    cells h (and the paper's own choice). Each of them can succeed, so each one eliminates
//!    at least h when it does not, and the paper's convergence argument still holds.
//! 2. For a candidate, the cells of every hypothesis are split by the face they would land
//!    on (`|S_i ∩ (R_r − Δ)|`, a shifted bitset AND and popcount per face). Landings that the
//!    height sensor cannot tell apart (the same height relative to the first touch, as under
//!    different base-height hypotheses) form one outcome o with n_o cells.
//! 3. The expected cost is `Σ_o P(o) · T(o)` with `P(o) = n_o / N`, `T(o) = 0` when every
//!    cell of o lands in the goal (the search ends), otherwise the estimated touches still
//!    needed, `T(n) = 1 + α · log₂(max(n, g) / g)`, with g the goal area in cells: a touch is
//!    worth about 1/α bits until the candidates fit in the goal.
//!
//! The lowest expected cost wins (ties: the higher chance of success now). The choice is a
//! trade between landing in the goal now and splitting the candidates evenly, which the
//! paper's rule does not make: when S_s is a wide ring (the first touch on the housing of
//! the audio socket) the centroid rule probes one edge, while the lookahead probes where the
//! housing edge halves the ring. The same scoring works over Alg. 2's per-region hypotheses,
//! so with an unknown base height no separate height phase is needed: moves that tell the
//! base height apart score well because they split the hypotheses.

use super::hypotheses::Hypotheses;
use crate::map::{Cell, CellSet, Map};
use crate::rng::Rng;

/// Tuning of the lookahead.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InformedParams {
    /// Hypothesis cells sampled as candidate moves.
    pub candidates: usize,
    /// Touches per bit of remaining uncertainty in the cost-to-go estimate.
    pub alpha: f64,
    /// `alpha` for `robust` while its hypotheses hold displacement scales other than 1
    /// ([`super::robust::ALPHA`]).
    pub robust_alpha: f64,
    /// Extra candidates that send a hypothesis to a random goal cell rather than p_g.
    pub explore: usize,
    /// Look two touches ahead once fewer cells than this are left (0: never).
    pub lookahead_below_cells: usize,
    /// How many of the best one-step moves get the second step.
    pub lookahead_top: usize,
    /// Candidate replies per outcome in the second step.
    pub lookahead_candidates: usize,
    /// Play the map's opening book where it holds the candidate set ([`crate::map::Book`];
    /// `robust` too, while its scale 1 holds a fifth of its belief).
    pub use_book: bool,
}

impl Default for InformedParams {
    fn default() -> Self {
        InformedParams {
            candidates: 96,
            alpha: 0.45,
            robust_alpha: super::robust::ALPHA,
            explore: 0,
            lookahead_below_cells: 0,
            lookahead_top: 8,
            lookahead_candidates: 32,
            use_book: true,
        }
    }
}

/// Candidate-cells products (hypothesis cells × candidates) from which a decision's scoring
/// is split over the cores.
const PARALLEL_CELLS: usize = 4_000_000;

/// `f` of every item, in order; over the machine's cores (contiguous chunks, scoped threads)
/// when `heavy`.
pub(super) fn par_map<T: Sync, R: Send>(items: &[T], heavy: bool, f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let threads = if heavy { std::thread::available_parallelism().map_or(1, |n| n.get().min(8)) } else { 1 };
    if threads <= 1 || items.len() < 2 {
        return items.iter().map(f).collect();
    }
    let each = items.len().div_ceil(threads);
    std::thread::scope(|scope| {
        let f = &f;
        let parts: Vec<_> =
            items.chunks(each).map(|part| scope.spawn(move || part.iter().map(f).collect::<Vec<R>>())).collect();
        parts.into_iter().flat_map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e))).collect()
    })
}

/// A scored move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scored {
    pub delta: Cell,
    pub expected_cost: f64,
    pub p_goal: f64,
}

/// Chooses the next offset from the first touch (map cells); None if no hypothesis is left.
pub fn choose(map: &Map, hyps: &Hypotheses, rng: &mut Rng, params: &InformedParams) -> Option<Scored> {
    choose_weighted(map, hyps, rng, params, None)
}

/// [`choose`] with the hypotheses' cells weighted by a vision prior's rings (`None`: every
/// cell alike, exactly [`choose`] when no hypothesis is weighted): an outcome's probability is
/// its share of the mass, and its cost-to-go counts the cells it leaves by their hypothesis's
/// weight ([`score_weighted`]).
pub fn choose_weighted(
    map: &Map,
    hyps: &Hypotheses,
    rng: &mut Rng,
    params: &InformedParams,
    prior: Option<&[PriorRing]>,
) -> Option<Scored> {
    let total = hyps.count();
    if total == 0 {
        return None;
    }
    let sample = sample_cells(hyps, total, params.candidates, rng);
    let mut deltas: Vec<Cell> = sample.iter().map(|&(c, i)| hyps.list[i].aim(map.goal_cell, c)).collect();
    // A hypothesis sent to a random cell of the goal instead of p_g: the goal disc then
    // covers a different part of an elongated candidate set.
    let goal_region = &map.goal_region().cells;
    let n_goal = goal_region.count();
    for &(from, i) in sample.iter().take(params.explore) {
        if let Some(c) = goal_region.nth(rng.below(n_goal.max(1))) {
            deltas.push(hyps.list[i].aim(c, from));
        }
    }
    let big = &hyps.list[hyps.heaviest_index().unwrap_or(0)];
    if let Some(p) = super::paper_point(&big.cells) {
        deltas.push(big.aim(map.goal_cell, p));
    }
    deltas.sort_unstable();
    deltas.dedup();
    let goal_cells = map.goal_region().area_cells().max(1) as f64;
    // Each candidate's score is independent of the others: large decisions are split over
    // the cores, the scores kept in candidate order (the same choice on any machine).
    let heavy = total.saturating_mul(deltas.len()) >= PARALLEL_CELLS;
    let weighted = prior.is_some() || hyps.weighted();
    let mut scored: Vec<Scored> = if weighted {
        let pieces = Pieces::of(hyps, prior);
        par_map(&deltas, heavy, |&d| score_weighted(map, hyps, &pieces, d, goal_cells, params.alpha))
    } else {
        let counts = Counts::of(hyps);
        par_map(&deltas, heavy, |&d| score(map, hyps, &counts, d, goal_cells, params.alpha))
    };
    scored.sort_by(|a, b| a.expected_cost.total_cmp(&b.expected_cost).then(b.p_goal.total_cmp(&a.p_goal)));
    if !weighted && params.lookahead_below_cells > 0 && total <= params.lookahead_below_cells && scored.len() > 1 {
        // Second step for the best few: the expected cost with the best reply to each outcome.
        let mut best: Option<Scored> = None;
        for s in scored.iter().take(params.lookahead_top) {
            let c = two_step(map, hyps, total, s.delta, goal_cells, params, rng);
            let cand = Scored { expected_cost: c, ..*s };
            if best.is_none_or(|b| c < b.expected_cost - 1e-9) {
                best = Some(cand);
            }
        }
        return best;
    }
    scored.into_iter().next()
}

/// Expected touches after moving to `delta` and replying to each outcome with the best
/// one-step move.
fn two_step(
    map: &Map,
    hyps: &Hypotheses,
    total: usize,
    delta: Cell,
    goal_cells: f64,
    params: &InformedParams,
    rng: &mut Rng,
) -> f64 {
    let mut cost = 0.0;
    for (key, members) in outcome_groups(map, hyps, delta) {
        let _ = key;
        let mut sub = Hypotheses { list: Vec::new() };
        let mut all_goal = true;
        for (i, r) in members {
            let mut h = hyps.list[i].clone();
            let shift = h.shift(delta);
            h.cells.retain_shifted(&map.regions[r].cells, shift);
            all_goal &= r == map.goal;
            if !h.cells.is_empty() {
                sub.list.push(h);
            }
        }
        let n = sub.count();
        if n == 0 || all_goal {
            continue;
        }
        // Merge hypotheses of one base height (they are one after this outcome).
        let sample = sample_cells(&sub, n, params.lookahead_candidates, rng);
        let counts = Counts::of(&sub);
        let reply = sample
            .iter()
            .map(|&(c, i)| {
                score(map, &sub, &counts, sub.list[i].aim(map.goal_cell, c), goal_cells, params.alpha).expected_cost
            })
            .fold(f64::INFINITY, f64::min);
        cost += n as f64 / total as f64
            * (1.0 + reply.min(1.0 + params.alpha * ((n as f64).max(goal_cells) / goal_cells).log2()));
    }
    cost
}

/// The outcomes of a move: per indistinguishable height, the (hypothesis, region) pairs.
fn outcome_groups(map: &Map, hyps: &Hypotheses, delta: Cell) -> Vec<(f64, Vec<(usize, usize)>)> {
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for (i, h) in hyps.list.iter().enumerate() {
        let h0 = map.regions[h.region0].height_m;
        for (r, region) in map.regions.iter().enumerate() {
            if h.cells.count_shifted(&region.cells, h.shift(delta)) > 0 {
                pairs.push((region.height_m - h0, i, r));
            }
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut groups: Vec<(f64, Vec<(usize, usize)>)> = Vec::new();
    for (k, i, r) in pairs {
        match groups.last_mut() {
            Some((k0, m)) if k - *k0 <= map.height_tolerance_m * 0.5 => m.push((i, r)),
            _ => groups.push((k, vec![(i, r)])),
        }
    }
    groups
}

/// K cells drawn uniformly from all hypotheses' cells (all of them when there are few),
/// each with its hypothesis's index, in the order of the hypotheses and, within each, row
/// order; found by rank a word at a time ([`crate::map::CellSet::select`]), not by walking
/// every cell.
fn sample_cells(hyps: &Hypotheses, total: usize, k: usize, rng: &mut Rng) -> Vec<(Cell, usize)> {
    if total <= k {
        return hyps.list.iter().enumerate().flat_map(|(i, h)| h.cells.iter().map(move |c| (c, i))).collect();
    }
    let mut picks: Vec<usize> = (0..k).map(|_| rng.below(total)).collect();
    picks.sort_unstable();
    let mut out = Vec::with_capacity(k);
    let mut offset = 0;
    for (i, h) in hyps.list.iter().enumerate() {
        let n = h.cells.count();
        let from = picks.partition_point(|&p| p < offset);
        let to = picks.partition_point(|&p| p < offset + n);
        let ranks: Vec<usize> = picks[from..to].iter().map(|&p| p - offset).collect();
        let mut cells = Vec::with_capacity(ranks.len());
        h.cells.select(&ranks, &mut cells);
        out.extend(cells.into_iter().map(|c| (c, i)));
        offset += n;
    }
    out
}

/// The cells of each hypothesis and their total, counted once per decision (every
/// candidate's score needs them).
pub struct Counts {
    each: Vec<usize>,
    total: usize,
}

impl Counts {
    pub fn of(hyps: &Hypotheses) -> Counts {
        let each: Vec<usize> = hyps.list.iter().map(|h| h.cells.count()).collect();
        let total = each.iter().sum();
        Counts { each, total }
    }
}

/// Expected cost of moving to offset `delta`.
pub fn score(map: &Map, hyps: &Hypotheses, counts: &Counts, delta: Cell, goal_cells: f64, alpha: f64) -> Scored {
    let total = counts.total;
    // (height relative to the first touch, mass = cells, every cell lands in the goal, cells)
    let mut outcomes: Vec<(f64, f64, bool, f64)> = Vec::with_capacity(hyps.list.len() * map.regions.len());
    let mut goal_hits = 0usize;
    for (h, &n_h) in hyps.list.iter().zip(&counts.each) {
        let h0 = map.regions[h.region0].height_m;
        let shift = h.shift(delta);
        let mut rest = n_h;
        for (r, region) in map.regions.iter().enumerate() {
            if r == map.base {
                continue;
            }
            let n = h.cells.count_shifted(&region.cells, shift);
            rest -= n;
            if n > 0 {
                outcomes.push((region.height_m - h0, n as f64, r == map.goal, n as f64));
                if r == map.goal {
                    goal_hits += n;
                }
            }
        }
        if rest > 0 {
            let base = map.base;
            outcomes.push((map.regions[base].height_m - h0, rest as f64, base == map.goal, rest as f64));
        }
    }
    let cost = expected_cost(outcomes, total as f64, map.height_tolerance_m * 0.5, goal_cells, alpha);
    Scored { delta, expected_cost: cost, p_goal: goal_hits as f64 / total as f64 }
}

/// One ring of a vision prior: the map cells at a range of distances from the believed goal
/// cell, and the Gaussian's weight at the ring's middle.
#[derive(Debug, Clone)]
pub struct PriorRing {
    pub cells: CellSet,
    pub weight: f64,
}

/// Rings one σ wide out to `sigmas` σ around `centre` (σ in cells): each ring costs the
/// scoring one more pass, so they are few.
pub fn prior_rings(map: &Map, centre: Cell, sigma: f64, sigmas: f64) -> Vec<PriorRing> {
    use super::prior::{band, reach_by_row};
    let n = sigmas.ceil().max(1.0) as usize;
    let (w, h, cx) = (map.width, map.height, centre.0 as i64);
    // Ring k holds the cells with ⌊d/σ⌋ = k (the last ring also the rest out to `sigmas`):
    // per row, |x − cx| between the reach of ⌊d/σ⌋ ≤ k − 1 and that of ⌊d/σ⌋ ≤ k.
    let outer = reach_by_row(w, h, centre, |d| d / sigma <= sigmas);
    let upto = |k: usize| -> Vec<Option<i64>> {
        let r = reach_by_row(w, h, centre, |d| ((d / sigma) as usize) <= k);
        r.iter()
            .zip(&outer)
            .map(|(a, o)| match (a, o) {
                (Some(a), Some(o)) => Some(*a.min(o)),
                _ => None,
            })
            .collect()
    };
    let mut inner = vec![None; h];
    (0..n)
        .map(|k| {
            let mid = k as f64 + 0.5;
            let edge = if k + 1 == n { outer.clone() } else { upto(k) };
            let cells = band(w, h, cx, &inner, &edge);
            inner = edge;
            PriorRing { cells, weight: (-0.5 * mid * mid).exp() }
        })
        .collect()
}

/// Each hypothesis's cells split by ring, once per decision: (hypothesis, cells, weight,
/// count, the hypothesis's own weight over the largest of them).
pub struct Pieces {
    list: Vec<(usize, CellSet, f64, usize, f64)>,
    mass: f64,
}

impl Pieces {
    /// Each hypothesis's cells split by the rings, a piece weighing the ring's weight times
    /// the hypothesis's; without rings, one piece per hypothesis. The cost-to-go's own
    /// weight is relative to the heaviest hypothesis left, so the choice is the same whatever
    /// the weights' common factor (after scale 1 is ruled out, or the missed-touch set takes
    /// over at a tenth of the weight, the most likely cells still count as one each).
    pub fn of(hyps: &Hypotheses, rings: Option<&[PriorRing]>) -> Pieces {
        let mut list = Vec::new();
        let mut mass = 0.0;
        let top = hyps.list.iter().filter(|h| !h.cells.is_empty()).map(|h| h.weight).fold(0.0, f64::max);
        let top = if top > 0.0 && top.is_finite() { top } else { 1.0 };
        for (i, h) in hyps.list.iter().enumerate() {
            let own = h.weight / top;
            let Some(rings) = rings else {
                let n = h.cells.count();
                mass += h.weight * n as f64;
                list.push((i, h.cells.clone(), h.weight, n, own));
                continue;
            };
            for ring in rings {
                let mut cells = h.cells.clone();
                cells.intersect(&ring.cells);
                let n = cells.count();
                if n > 0 {
                    let w = ring.weight * h.weight;
                    mass += w * n as f64;
                    // Indexed: a ring is a thin band of the map, counted many times a decision.
                    list.push((i, cells.indexed(), w, n, own));
                }
            }
        }
        Pieces { list, mass }
    }
}

/// [`score`] with weighted cells: an outcome of mass W (Σ weight · cells) has probability
/// W / total, and its cost-to-go counts the cells it leaves by their hypothesis's weight
/// (`robust`'s scales and misses), not by a vision prior's rings: a ring's cells are all
/// placements still to tell apart, while a scale's weight is how far it is believed at all.
/// (Counting every cell alike gave `robust` over every scale 5.25 touches on
/// taskboard_connector's exact rows against `informed`'s 4.59, 100 trials: the search worked
/// at telling apart scales it hardly believed; counting the prior's rings too, or the
/// weights' effective number W² / Σ weight² · cells, cost the prior rows 0.1–0.45 touches.)
pub fn score_weighted(
    map: &Map,
    hyps: &Hypotheses,
    pieces: &Pieces,
    delta: Cell,
    goal_cells: f64,
    alpha: f64,
) -> Scored {
    // (height relative to the first touch, mass, every cell in the goal, weighted cells)
    let mut outcomes: Vec<(f64, f64, bool, f64)> = Vec::new();
    let mut goal_mass = 0.0;
    for (i, cells, w, count, own) in &pieces.list {
        let h0 = map.regions[hyps.list[*i].region0].height_m;
        let shift = hyps.list[*i].shift(delta);
        let mut rest = *count;
        for (r, region) in map.regions.iter().enumerate() {
            if r == map.base {
                continue;
            }
            let n = cells.count_shifted(&region.cells, shift);
            rest -= n;
            if n > 0 {
                outcomes.push((region.height_m - h0, w * n as f64, r == map.goal, own * n as f64));
                if r == map.goal {
                    goal_mass += w * n as f64;
                }
            }
        }
        if rest > 0 {
            let base = map.base;
            outcomes.push((map.regions[base].height_m - h0, w * rest as f64, base == map.goal, own * rest as f64));
        }
    }
    let cost = expected_cost(outcomes, pieces.mass, map.height_tolerance_m * 0.5, goal_cells, alpha);
    Scored { delta, expected_cost: cost, p_goal: goal_mass / pieces.mass }
}

/// `Σ_o P(o) · T(o)` over the outcomes (height relative to the first touch, mass, every cell
/// lands in the goal, cells as the cost-to-go counts them): landings within `merge_within` of
/// each other are one outcome, `P(o)` is its share of `total_mass`, `T(o)` counts its cells
/// (the module's `T(n)`), 0 when all of them land in the goal.
fn expected_cost(
    mut outcomes: Vec<(f64, f64, bool, f64)>,
    total_mass: f64,
    merge_within: f64,
    goal_cells: f64,
    alpha: f64,
) -> f64 {
    outcomes.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut cost = 0.0;
    let mut i = 0;
    while i < outcomes.len() {
        let (key, mut m, mut all_goal, mut n) = outcomes[i];
        let mut j = i + 1;
        while j < outcomes.len() && outcomes[j].0 - key <= merge_within {
            m += outcomes[j].1;
            all_goal &= outcomes[j].2;
            n += outcomes[j].3;
            j += 1;
        }
        if !all_goal && m > 0.0 {
            let t = 1.0 + alpha * (n.max(goal_cells) / goal_cells).log2();
            cost += m / total_mass * t;
        }
        i = j;
    }
    cost
}

#[cfg(test)]
mod tests {
    use super::super::hypotheses::Hypothesis;
    use super::super::tests::bundled;
    use super::*;

    /// A weighted outcome costs by the weight of the cells it leaves: two copies of the same
    /// hypotheses, the second weighing 1 or 0.001, give the same outcome probabilities, but
    /// the light copy adds almost nothing to tell apart (a scale hardly believed is not worth
    /// touches of its own). With equal weights, whatever their value, the weighted score is
    /// the plain one.
    #[test]
    fn a_weighted_outcome_costs_by_the_weight_of_the_cells_it_leaves() {
        let map = bundled("taskboard_connector");
        let z = map.regions[map.base].height_m;
        let one = Hypotheses::after_first_touch(&map, z, Some(0.0)).expect("a base touch fits");
        let goal_cells = map.goal_region().area_cells() as f64;
        let twice = |w: f64| {
            let mut h = one.clone();
            let light: Vec<_> = one.list.iter().map(|x| Hypothesis { weight: w, ..x.clone() }).collect();
            h.list.extend(light);
            h
        };
        let (even, light) = (twice(1.0), twice(0.001));
        let counts = Counts::of(&one);
        for delta in [(0, 0), (37, -12), (-80, 45), (120, 130)] {
            let plain = score(&map, &one, &counts, delta, goal_cells, 1.0);
            let flat = score_weighted(&map, &one, &Pieces::of(&one, None), delta, goal_cells, 1.0);
            assert!((plain.expected_cost - flat.expected_cost).abs() < 1e-9, "{delta:?}: {plain:?} {flat:?}");
            let half = Hypotheses { list: one.list.iter().map(|x| Hypothesis { weight: 0.5, ..x.clone() }).collect() };
            let h = score_weighted(&map, &half, &Pieces::of(&half, None), delta, goal_cells, 1.0);
            assert!((plain.expected_cost - h.expected_cost).abs() < 1e-9, "{delta:?}: a common factor changed {h:?}");
            let e = score_weighted(&map, &even, &Pieces::of(&even, None), delta, goal_cells, 1.0);
            let l = score_weighted(&map, &light, &Pieces::of(&light, None), delta, goal_cells, 1.0);
            // A second copy at full weight doubles every outcome's cells to tell apart; one
            // weighing a thousandth adds a thousandth of them (log2(1.001) < 0.0015).
            assert!(e.expected_cost > plain.expected_cost, "{delta:?}: twice the cells cost more");
            assert!(l.expected_cost >= plain.expected_cost - 1e-9, "{delta:?}: {l:?} against {plain:?}");
            assert!(l.expected_cost < plain.expected_cost + 0.0015, "{delta:?}: {l:?} against {plain:?}");
            assert!(e.expected_cost > l.expected_cost + 0.1, "{delta:?}: {e:?} against {l:?}");
            assert!((e.p_goal - l.p_goal).abs() < 1e-9);
        }
    }
}
