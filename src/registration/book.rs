//! The exact expected touches of `informed`, and the opening book built from it ([`Book`]).
//!
//! With the base height known and exact touches, the search after a first touch in face r
//! is a fixed tree: its candidate set is r's cells, and each touch splits the set by the
//! face every placement would read. So the expected number of touches over a first touch
//! uniform on the map needs no trials: it is `1 + Σ_r |r|/N · C(r)`, with the cost of a set
//! `C(S) = 1 + Σ_o |S_o|/|S| · C(S_o)` over the outcomes o of the move the policy makes in S
//! (0 for the goal's outcome, where the search ends). For the bench's 400² maps that is a
//! few hundred decisions, 0.1 s, against a 100-trial bench's standard error of 0.15–0.3
//! touches ([`exact_touches`]).
//!
//! The one-step choice's randomness (its candidate sample) is drawn from the set's size
//! here, so the policy evaluated is a function of the set alone; a search's own generator
//! draws other samples, so its figures scatter about this one.
//!
//! **The book** ([`build`]) is a rollout of the one-step policy (Bertsekas' rollout): at
//! every set of the tree, the `candidates` best one-step moves and the policy's own are each
//! played out exactly, `Q(d) = 1 + Σ_o |S_o|/|S| · C(S_o)`, and the lowest is kept. Since
//! the policy's own move is among them, the book's tree costs no more than the policy's at
//! every set (the rollout's improvement property), and [`exact_touches`] with the book says
//! by how much.
//!
//! **A deep book** ([`build_deep`], [`Deep`]) chooses at its widest sets on playouts with
//! books of its own, then builds the plain book below the move it chose; that move is not
//! sure to be the cheaper under the book built below it, so a deep book keeps the rollout's
//! guarantee only at the sets it did not decide deeply, and is kept where [`exact_touches`]
//! measures it below the plain one.

use super::hypotheses::Hypotheses;
use super::informed::{self, Counts, InformedParams};
use crate::map::{Book, Built, Cell, Deep, Map, RegionId};
use crate::rng::Rng;

/// Deepest set of the tree evaluated: every move aims at a candidate, which a miss rules
/// out, so no branch is longer than the set; this only guards a defect.
const MAX_DEPTH: usize = 400;

/// Each face a first touch may read (not the goal), with its candidate set and its cells.
fn first_sets(map: &Map) -> Vec<(RegionId, Hypotheses)> {
    (0..map.regions.len())
        .filter(|&r| r != map.goal)
        .filter_map(|r| {
            let h = Hypotheses::after_first_touch(map, map.regions[r].height_m, Some(0.0))?;
            (h.list.len() == 1 && h.list[0].region0 == r && h.count() > 0).then_some((r, h))
        })
        .collect()
}

/// The map's cells (every placement of the first touch).
fn all_cells(map: &Map) -> usize {
    map.width * map.height
}

/// What a move at `delta` splits `s` into: per face read, the set left and whether it is the
/// goal's (the search ends).
fn split(map: &Map, s: &Hypotheses, delta: Cell) -> Vec<(usize, Hypotheses, bool)> {
    map.regions
        .iter()
        .enumerate()
        .filter_map(|(g, region)| {
            let mut t = s.clone();
            let n = t.observe(map, delta, region.height_m);
            (n > 0).then_some((n, t, g == map.goal))
        })
        .collect()
}

/// The policy evaluated: the book's move, else the one-step choice drawn from the set's size.
fn policy(map: &Map, s: &Hypotheses, params: &InformedParams, book: Option<&Book>) -> Option<Cell> {
    let h = s.list.first()?;
    if let Some(d) = book.and_then(|b| b.get(h.region0, &h.cells, map.goal_cell)) {
        return Some(d);
    }
    let mut rng = Rng::new(0x5eed ^ s.count() as u64);
    informed::choose(map, s, &mut rng, params).map(|m| m.delta)
}

/// Expected touches from `s` on (the next included) under [`policy`].
fn cost(map: &Map, s: &Hypotheses, params: &InformedParams, book: Option<&Book>, depth: usize) -> f64 {
    match policy(map, s, params, book) {
        Some(d) if depth < MAX_DEPTH => q(map, s, d, depth, &|t, k| cost(map, t, params, book, k)),
        _ => 0.0,
    }
}

/// `1 + Σ_o |S_o|/|S| · c(S_o)` for a move at `delta`.
fn q(map: &Map, s: &Hypotheses, delta: Cell, depth: usize, c: &dyn Fn(&Hypotheses, usize) -> f64) -> f64 {
    let n = s.count() as f64;
    1.0 + split(map, s, delta)
        .into_iter()
        .filter(|(_, _, goal)| !goal)
        .map(|(k, t, _)| k as f64 / n * c(&t, depth + 1))
        .sum::<f64>()
}

/// Exact expected touches (the first included) over a first touch uniform on the map, known
/// base height, exact touches: `informed` (its sample drawn from each set's size), with
/// `book`'s moves where it has them.
pub fn exact_touches(map: &Map, params: &InformedParams, book: Option<&Book>) -> f64 {
    let n = all_cells(map) as f64;
    1.0 + first_sets(map).iter().map(|(_, s)| s.count() as f64 / n * cost(map, s, params, book, 0)).sum::<f64>()
}

/// How far [`build`] has come: sets decided, and the face at work.
#[derive(Debug, Clone)]
pub struct BuildProgress {
    pub sets: usize,
    pub face: String,
    pub faces_done: usize,
    pub faces: usize,
}

/// The book of `map`: at every set of `min_cells` cells or more that the book's own tree
/// reaches, the best of the policy's move and the `candidates` best one-step moves (by the
/// one-step score, out of 4 × as many drawn), each played out exactly with the policy.
pub fn build(
    map: &Map,
    params: &InformedParams,
    candidates: usize,
    min_cells: usize,
    progress: &mut dyn FnMut(&BuildProgress),
) -> Book {
    build_deep(map, params, &Plan { candidates, min_cells, deep: None, parallel: true }, progress)
}

/// How a book is built: `candidates` and `min_cells` as in [`build`], and the deeper rollout
/// at the widest sets.
#[derive(Debug, Clone, Copy)]
pub struct Plan {
    pub candidates: usize,
    pub min_cells: usize,
    pub deep: Option<Deep>,
    /// Moves scored over the machine's cores (the books inside a deep set's playouts are
    /// built on one, their caller already on all).
    pub parallel: bool,
}

/// The book of `map` under `plan` ([`build`], with [`Deep`] at the widest sets).
pub fn build_deep(map: &Map, params: &InformedParams, plan: &Plan, progress: &mut dyn FnMut(&BuildProgress)) -> Book {
    let informed_touches = exact_touches(map, params, None);
    let (candidates, min_cells, deep) = (plan.candidates, plan.min_cells, plan.deep);
    let built = Built { candidates, min_cells, informed_touches, book_touches: informed_touches, deep };
    let mut book = Book::new(built);
    let faces = first_sets(map);
    let mut at = BuildProgress { sets: 0, face: String::new(), faces_done: 0, faces: faces.len() };
    for (r, s) in &faces {
        at.face = map.regions[*r].name.clone();
        progress(&at);
        roll(map, s, params, plan, &mut book, &mut at, progress, 0);
        at.faces_done += 1;
    }
    at.face.clear();
    progress(&at);
    book.built.book_touches = exact_touches(map, params, Some(&book));
    book
}

#[allow(clippy::too_many_arguments)]
fn roll(
    map: &Map,
    s: &Hypotheses,
    params: &InformedParams,
    plan: &Plan,
    book: &mut Book,
    at: &mut BuildProgress,
    progress: &mut dyn FnMut(&BuildProgress),
    depth: usize,
) {
    let n = s.count();
    let Some(h) = s.list.first() else { return };
    if n < plan.min_cells.max(2) || depth >= MAX_DEPTH {
        return;
    }
    let Some(own) = policy(map, s, params, None) else { return };
    let moves = top_moves(map, s, own, plan.candidates, params.alpha);
    let scores =
        informed::par_map(&moves, plan.parallel, |&d| q(map, s, d, depth, &|t, k| cost(map, t, params, None, k)));
    let mut best = cheapest(&moves, &scores, own);
    if let Some(deep) = plan.deep.filter(|d| n >= d.cells) {
        let mut moves = top_moves(map, s, own, deep.candidates, params.alpha);
        if !moves.contains(&best) {
            moves.push(best);
        }
        let inner = Plan { candidates: deep.inner, min_cells: plan.min_cells, deep: None, parallel: false };
        let scores = informed::par_map(&moves, plan.parallel, |&d| {
            q(map, s, d, depth, &|t, k| {
                let mut own = Book::new(book.built);
                let mut quiet = BuildProgress { sets: 0, face: String::new(), faces_done: 0, faces: 0 };
                roll(map, t, params, &inner, &mut own, &mut quiet, &mut |_| {}, k);
                cost(map, t, params, Some(&own), k)
            })
        });
        best = cheapest(&moves, &scores, best);
    }
    book.insert(h.region0, &h.cells, best);
    at.sets += 1;
    progress(at);
    for (_, t, goal) in split(map, s, best) {
        if !goal {
            roll(map, &t, params, plan, book, at, progress, depth + 1);
        }
    }
}

/// The move of the lowest score (the first of equals), `fallback` when none is finite.
fn cheapest(moves: &[Cell], scores: &[f64], fallback: Cell) -> Cell {
    let mut best = (f64::INFINITY, fallback);
    for (&d, &c) in moves.iter().zip(scores) {
        if c < best.0 - 1e-12 {
            best = (c, d);
        }
    }
    best.1
}

/// The policy's own move first, then the `k` best by the one-step score of `4k` drawn ones,
/// each aiming the goal at a candidate (so each rules at least that one out on a miss).
fn top_moves(map: &Map, s: &Hypotheses, own: Cell, k: usize, alpha: f64) -> Vec<Cell> {
    let mut rng = Rng::new(0xb00c ^ s.count() as u64);
    let counts = Counts::of(s);
    let goal_cells = map.goal_region().area_cells().max(1) as f64;
    let h = &s.list[0];
    let n = h.cells.count();
    let mut drawn: Vec<informed::Scored> = (0..4 * k)
        .filter_map(|_| h.cells.nth(rng.below(n)))
        .map(|c| informed::score(map, s, &counts, h.aim(map.goal_cell, c), goal_cells, alpha))
        .collect();
    drawn.sort_by(|a, b| a.expected_cost.total_cmp(&b.expected_cost).then(a.delta.cmp(&b.delta)));
    let mut moves = vec![own];
    for m in drawn {
        if moves.len() > k {
            break;
        }
        if !moves.contains(&m.delta) {
            moves.push(m.delta);
        }
    }
    moves
}

#[cfg(test)]
mod tests {
    use super::super::tests::{bundled, MAPS};
    use super::*;
    use std::path::Path;

    /// A map small enough (80 cells) that `informed` scores a move aimed at every candidate,
    /// so its choice draws nothing at random and a forward run equals the evaluated policy.
    const TINY: &str = "name: tiny\nresolution: 0.001\nsize: [0.01, 0.008]\ngoal: hole\nbase_name: table\n\
        height_tolerance: 0.0005\nregions:\n\
        \x20 - {name: step, height: 0.002, shape: {rect: {min: [0.0, 0.0], max: [0.003, 0.008]}}}\n\
        \x20 - {name: boss, height: 0.004, shape: {rect: {min: [0.003, 0.002], max: [0.008, 0.006]}}}\n\
        \x20 - {name: hole, height: 0.001, shape: {circle: {center: [0.0055, 0.004], radius: 0.0011}}}\n";

    fn tiny() -> Map {
        Map::from_yaml(TINY, Path::new("/tiny.yaml")).unwrap()
    }

    /// Mean touches of searches run forward from every first-touch cell, each touch read off
    /// the map at the true placement (not the recursion's split), the true cell checked to
    /// stay a candidate.
    fn forward_mean(map: &Map, book: Option<&Book>) -> f64 {
        let params = InformedParams::default();
        let mut total = 0usize;
        for y in 0..map.height as i32 {
            for x in 0..map.width as i32 {
                let r0 = map.region_at((x, y));
                let mut touches = 1;
                if r0 != map.goal {
                    let mut s = Hypotheses::after_first_touch(map, map.regions[r0].height_m, Some(0.0)).unwrap();
                    loop {
                        let h = &s.list[0];
                        let d = book
                            .and_then(|b| b.get(r0, &h.cells, map.goal_cell))
                            .or_else(|| informed::choose(map, &s, &mut Rng::new(99), &params).map(|m| m.delta))
                            .unwrap();
                        touches += 1;
                        let r = map.region_at((x + d.0, y + d.1));
                        if r == map.goal {
                            break;
                        }
                        s.observe(map, d, map.regions[r].height_m);
                        assert!(s.list[0].cells.contains((x, y)), "({x}, {y}) ruled out");
                        assert!(touches < 100, "({x}, {y}) does not end");
                    }
                }
                total += touches;
            }
        }
        total as f64 / (map.width * map.height) as f64
    }

    /// The recursion is the mean over every placement, with and without a book, and the book
    /// (a rollout of the policy) costs no more than the policy.
    #[test]
    fn exact_touches_are_the_mean_over_every_placement() {
        let map = tiny();
        let params = InformedParams::default();
        let alone = exact_touches(&map, &params, None);
        let fwd = forward_mean(&map, None);
        assert!((alone - fwd).abs() < 1e-9, "recursion {alone} against forward runs {fwd}");
        let book = build(&map, &params, 8, 1, &mut |_| {});
        assert!(!book.is_empty());
        let with = exact_touches(&map, &params, Some(&book));
        assert!((with - forward_mean(&map, Some(&book))).abs() < 1e-9);
        assert!(with <= alone + 1e-12, "the book {with} costs more than the policy {alone}");
        assert_eq!((book.built.informed_touches, book.built.book_touches), (alone, with));
        // A file round trip gives the same book.
        let text = book.to_yaml(&map).unwrap();
        assert_eq!(Book::parse(&text, &map, Path::new("/tiny.book.yaml")).unwrap(), book);
    }

    /// The rollout of the rollout: on the tiny map, with every set deep and books of two
    /// candidates inside, the book is worked out as the forward runs play it, is cheaper than
    /// the plain book of as many candidates, says how it was built, and survives its file.
    #[test]
    fn a_deep_book_plays_as_worked_out_and_is_no_dearer() {
        let map = tiny();
        let params = InformedParams::default();
        let plain = build(&map, &params, 2, 1, &mut |_| {});
        let deep = Deep { cells: 2, candidates: 6, inner: 2 };
        let plan = Plan { candidates: 2, min_cells: 1, deep: Some(deep), parallel: true };
        let mut sets = 0;
        let book = build_deep(&map, &params, &plan, &mut |p| sets = p.sets);
        assert!(sets > 0 && book.len() == sets, "{sets} sets, {} moves", book.len());
        let with = exact_touches(&map, &params, Some(&book));
        assert!((with - forward_mean(&map, Some(&book))).abs() < 1e-9);
        // 4.075 against 4.1375 (4.2 alone): the books inside see past the one-step policy.
        assert!(with < plain.built.book_touches - 0.03, "deep {with} against plain {}", plain.built.book_touches);
        assert_eq!((book.built.book_touches, book.built.deep), (with, Some(deep)));
        let text = book.to_yaml(&map).unwrap();
        assert!(text.contains("deep:") && !plain.to_yaml(&map).unwrap().contains("deep:"));
        assert_eq!(Book::parse(&text, &map, Path::new("/tiny.book.yaml")).unwrap(), book);
        // The same plan, the same book.
        assert_eq!(build_deep(&map, &params, &plan, &mut |_| {}), book);
    }

    /// The bundled maps carry their books, current (checked against the map on load), and
    /// each pays: fewer exact expected touches than `informed` alone.
    #[test]
    fn the_bundled_books_are_current_and_pay() {
        let params = InformedParams::default();
        for name in MAPS {
            let map = bundled(name);
            let book = map.book.as_deref().unwrap_or_else(|| panic!("{name}: no book beside the map"));
            let alone = exact_touches(&map, &params, None);
            let with = exact_touches(&map, &params, Some(book));
            assert!(with < alone - 0.05, "{name}: {with} with the book against {alone}");
            assert!((with - book.built.book_touches).abs() < 1e-9, "{name}: the book says {:?}", book.built);
        }
    }

    /// A book is untrusted input: every defect is an error naming the file and the field,
    /// and none quotes the file.
    #[test]
    fn a_bad_book_is_refused_without_quoting_it() {
        let map = tiny();
        let good = build(&map, &InformedParams::default(), 4, 1, &mut |_| {}).to_yaml(&map).unwrap();
        let file = Path::new("/maps/tiny.book.yaml");
        let first_face = good.lines().find(|l| l.starts_with("- face: ")).unwrap().to_string();
        // The first move's dx out of the map's extent.
        let mut far = Vec::new();
        let mut after_delta = false;
        for line in good.lines() {
            let done = far.iter().any(|l: &String| l == "  - 99999");
            far.push(if after_delta && !done { "  - 99999".to_string() } else { line.to_string() });
            after_delta = line == "  delta:";
        }
        let far = far.join("\n") + "\n";
        let cases: Vec<(String, &str)> = vec![
            (good.replacen("format: touch_locator book 1", "format: SECRET-1", 1), "format"),
            (good.replacen(&first_face, "- face: SECRET-2", 1), "moves[0].face"),
            (good.replacen("  set: ", "  set: zz", 1), "moves[0].set"),
            (far, "moves[0].delta"),
            (good.replacen("moves:\n", "moves: SECRET-3\nextra:\n", 1), ""),
            (good.replacen("built:\n", "SECRET-4: 1\nbuilt:\n", 1), ""),
            ("SECRET-5: [".into(), ""),
            (good.replacen("  informed_touches: ", "  informed_touches: -", 1), "built"),
        ];
        for (text, field) in cases {
            let e = Book::parse(&text, &map, file).unwrap_err();
            let msg = e.to_string();
            assert!(msg.contains("/maps/tiny.book.yaml"), "{msg}");
            assert!(!msg.contains("SECRET"), "the error quotes the file: {msg}");
            if !field.is_empty() {
                assert_eq!(e.field(), Some(field), "{msg}");
            }
        }
        // Built for another map: the rebuild command is named.
        let other = Map::from_yaml(&TINY.replace("0.0011", "0.0012"), Path::new("/tiny.yaml")).unwrap();
        let msg = Book::parse(&good, &other, file).unwrap_err().to_string();
        assert!(msg.contains("touch_locator book /tiny.yaml"), "{msg}");
        // A second move for one set.
        let entry = good.find("- face: ").unwrap();
        let one = &good[entry..];
        let end = one[2..].find("- face: ").map_or(one.len(), |i| i + 2);
        let twice = format!("{good}{}", &one[..end]);
        let msg = Book::parse(&twice, &map, file).unwrap_err().to_string();
        assert!(msg.contains("a second move for the same candidate set"), "{msg}");
    }

    /// A move is taken only if it aims the goal at a candidate: the same fingerprint for
    /// another set, or a hand-made move elsewhere, gives nothing.
    #[test]
    fn a_move_off_the_set_is_not_taken() {
        let map = tiny();
        let s = Hypotheses::after_first_touch(&map, map.regions[map.base].height_m, Some(0.0)).unwrap();
        let h = &s.list[0];
        let c = h.cells.nth(0).unwrap();
        let on = (map.goal_cell.0 - c.0, map.goal_cell.1 - c.1);
        let mut book =
            Book::new(Built { candidates: 1, min_cells: 1, informed_touches: 0.0, book_touches: 0.0, deep: None });
        book.insert(h.region0, &h.cells, on);
        assert_eq!(book.get(h.region0, &h.cells, map.goal_cell), Some(on));
        let goal = map.goal_cell;
        let off = (0..map.width as i32)
            .flat_map(|x| (0..map.height as i32).map(move |y| (x, y)))
            .find(|&p| !h.cells.contains(p))
            .map(|p| (goal.0 - p.0, goal.1 - p.1))
            .unwrap();
        book.insert(h.region0, &h.cells, off);
        assert_eq!(book.get(h.region0, &h.cells, map.goal_cell), None);
        assert_eq!(book.get(map.goal, &h.cells, map.goal_cell), None, "another first face");
    }
}
