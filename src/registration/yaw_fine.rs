//! The yaw below the grid's cell of play (`yaw_tolerance` finer than about ±0.5°).
//!
//! The yaw hypotheses ([`super::yaw`]) are (grid yaw, placement cell) pairs that forgive a
//! touch landing a cell off, since the true yaw lies between two grid yaws and the first touch
//! anywhere inside its cell. That play is what keeps the truth, and also what stops the yaw's
//! spread near ±0.5° on a 400² map of 0.1 mm cells: a far edge moves by a cell for every
//! 0.2°, and a cell off is forgiven.
//!
//! Here, once the pairs are few, they become particles: yaws every `step / L` and first-touch
//! points every quarter cell, over each pair's cell grown by a cell and its grid yaw's step
//! either side (the grid's play may have ruled out the truth's own pair and kept a
//! neighbour's), `L` so fine that the particle nearest the truth predicts every touch within
//! [`PLAY`] (0.3 cells) per axis of where the truth's lands, out to the map's diagonal. A
//! particle is kept while a touch's face lies under some corner of the `±PLAY` square about
//! its predicted point (at most four cells, so one of them is the truth's). Every touch made
//! so far is replayed on them, from the measured contacts (not the commanded offsets), and
//! the probe then aims at far edges where their yaws disagree most. With exact touches and
//! some pair left within a cell and a step of the truth, the truth lies within
//! `[lo − step/2L, hi + step/2L]` of the yaws left, so the yaw is known as far as the touches
//! tell it, not to the cell of play. Touches off by more than the play (a real arm's lateral
//! error above 0.03 mm at 0.1 mm cells) can rule the truth out: then every particle may go
//! (the grid's hypotheses go on alone) or a wrong narrow yaw may be left, so this is for
//! touches as exact as the map's cells.

use super::hypotheses::Hypotheses;
use crate::map::{Cell, CellSet, Map, RegionId};
use crate::rng::Rng;

/// First-touch points per cell and axis.
pub const SUB_CELL: usize = 4;
/// How far (cells, per axis) a particle's predicted touch may lie from the face it read.
pub const PLAY: f64 = 0.3;
/// The corners of the ±[`PLAY`] square about a particle's predicted point.
const CORNERS: [(f64, f64); 4] = [(-PLAY, -PLAY), (PLAY, -PLAY), (-PLAY, PLAY), (PLAY, PLAY)];
/// Most particles made: 12 bytes each, 24 MB. Above it the pairs are narrowed first.
pub const MAX_PARTICLES: usize = 2_000_000;
/// Most yaws per grid step (a touch farther than ~12 diagonals would need more).
const MAX_SUB_YAWS: usize = 64;
/// Particles that score the candidate touches (all of them are observed).
const SCORE_SAMPLE: usize = 4096;
/// Candidate targets and the particles that aim at them.
const TARGETS: usize = 96;
const AIMS: usize = 3;
/// A touch must be expected to cut the yaw's variance by this share.
const MIN_GAIN: f64 = 0.05;

#[derive(Debug, Clone, Copy)]
struct Particle {
    /// Index into [`FineYaw::yaws`].
    yaw: u16,
    /// Index into [`FineYaw::base_heights`].
    origin: u16,
    /// The first touch's point on the map (cells, continuous: cell `(x, y)` spans `[x, x + 1)`).
    x: f32,
    y: f32,
}

/// Particles of (yaw, first-touch point).
#[derive(Debug, Clone)]
pub struct FineYaw {
    yaws: Vec<f64>,
    base_heights: Vec<f64>,
    particles: Vec<Particle>,
    /// The spacing of [`FineYaw::yaws`] within a grid step (rad).
    sub_step: f64,
    /// The longest offset from the first touch (cells) within which the particles keep the truth.
    reach: f64,
}

/// The yaw the particles say.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FineStats {
    pub lo: f64,
    pub hi: f64,
    pub mean: f64,
    /// rad².
    pub variance: f64,
}

fn rotate(v: (f64, f64), angle: f64) -> (f64, f64) {
    let (s, c) = angle.sin_cos();
    (c * v.0 - s * v.1, s * v.0 + c * v.1)
}

/// An outcome's tally in [`FineYaw::choose`]: its height key; the particles that read it
/// exactly (its odds); and the particles it leaves, their yaws' sum and sum of squares.
type Tally = (i64, f64, f64, f64, f64);

fn group(groups: &mut Vec<Tally>, key: i64) -> &mut Tally {
    match groups.iter().position(|g| g.0 == key) {
        Some(i) => &mut groups[i],
        None => {
            let i = groups.len();
            groups.push((key, 0.0, 0.0, 0.0, 0.0));
            &mut groups[i]
        }
    }
}

fn cell_at(x: f64, y: f64) -> Cell {
    (x.floor() as i32, y.floor() as i32)
}

impl FineYaw {
    /// Particles for the pairs of `hyps` (their yaws on `grid`, the searched yaws, evenly
    /// spaced), every touch of `touches` (offset from the first contact in cells, map axes;
    /// normal height) replayed on them. The grid forgives a cell of play, so it may have ruled
    /// out the truth's own pair and kept a neighbour's: each pair's cells are grown by a cell
    /// and its yaws reach a grid step either side, so the particles hold the truth whenever
    /// some pair within a step and a cell of it is left. `None` when that would make more
    /// than [`MAX_PARTICLES`], a hypothesis has a scale other than 1, or the touches reach so
    /// far that [`MAX_SUB_YAWS`] is too few.
    pub fn build(map: &Map, hyps: &Hypotheses, grid: &[f64], touches: &[((f64, f64), f64)]) -> Option<FineYaw> {
        let live: Vec<_> = hyps.list.iter().filter(|h| h.cells.count() > 0).collect();
        let step = match grid {
            [a, b, ..] => b - a,
            _ => return None,
        };
        if live.is_empty() || live.iter().any(|h| h.scale != 1.0) || !(step > 0.0 && step.is_finite()) {
            return None;
        }
        let diag = (map.width as f64).hypot(map.height as f64);
        let farthest = touches.iter().map(|(d, _)| d.0.hypot(d.1)).fold(0.0, f64::max);
        let reach = diag.max(farthest) + 1.0;
        // The particle nearest the truth: a quarter cell's half (0.125) off per axis in the
        // first point, at most half a sub-step in yaw, which moves a touch `reach` away by
        // `reach · step / 2L`; together within PLAY.
        let spare = PLAY - 0.5 / SUB_CELL as f64;
        let sub = (reach * step / (2.0 * spare)).ceil().max(1.0) as usize;
        if sub > MAX_SUB_YAWS {
            return None;
        }
        let mut bases: Vec<f64> = live.iter().map(|h| h.base_height_m).collect();
        bases.sort_by(f64::total_cmp);
        bases.dedup();
        let index = |yaw: f64| (((yaw - grid[0]) / step).round().max(0.0) as usize).min(grid.len() - 1);
        // Per base height and grid yaw: the cells left, grown by a cell.
        let mut grown: Vec<Vec<Option<CellSet>>> = vec![vec![None; grid.len()]; bases.len()];
        for h in &live {
            let b = bases.partition_point(|&v| v < h.base_height_m);
            let set = grown[b][index(h.yaw)].get_or_insert_with(|| CellSet::empty(map.width, map.height, false));
            for (x, y) in h.cells.iter() {
                for (dx, dy) in (-1..=1).flat_map(|dx| (-1..=1).map(move |dy| (dx, dy))) {
                    let (nx, ny) = (x + dx, y + dy);
                    if nx >= 0 && ny >= 0 && (nx as usize) < map.width && (ny as usize) < map.height {
                        set.insert(nx as usize, ny as usize);
                    }
                }
            }
        }
        // Every grid yaw within a step of one left, with the grown cells of those within a step.
        let mut sets: Vec<(usize, usize, CellSet)> = Vec::new();
        for (b, per_yaw) in grown.iter().enumerate() {
            for e in 0..grid.len() {
                let mut cells: Option<CellSet> = None;
                for set in per_yaw[e.saturating_sub(1)..=(e + 1).min(grid.len() - 1)].iter().flatten() {
                    match &mut cells {
                        Some(c) => c.union_with(set),
                        None => cells = Some(set.clone()),
                    }
                }
                if let Some(c) = cells {
                    sets.push((b, e, c));
                }
            }
        }
        let count: usize = sets.iter().map(|(_, _, c)| c.count()).sum();
        if count.saturating_mul(sub * SUB_CELL * SUB_CELL) > MAX_PARTICLES
            || grid.len() * sub > usize::from(u16::MAX)
            || bases.len() > usize::from(u16::MAX)
        {
            return None;
        }
        let sub_step = step / sub as f64;
        let yaws: Vec<f64> =
            grid.iter().flat_map(|&g| (0..sub).map(move |l| g + sub_step * (l as f64 + 0.5) - step / 2.0)).collect();
        let mut particles = Vec::with_capacity(count * sub * SUB_CELL * SUB_CELL);
        for (b, e, cells) in &sets {
            for (cx, cy) in cells.iter() {
                for l in 0..sub {
                    for kx in 0..SUB_CELL {
                        for ky in 0..SUB_CELL {
                            particles.push(Particle {
                                yaw: (e * sub + l) as u16,
                                origin: *b as u16,
                                x: (cx as f64 + (kx as f64 + 0.5) / SUB_CELL as f64) as f32,
                                y: (cy as f64 + (ky as f64 + 0.5) / SUB_CELL as f64) as f32,
                            });
                        }
                    }
                }
            }
        }
        let mut fine = FineYaw { yaws, base_heights: bases, particles, sub_step, reach };
        for &(offset, z) in touches {
            fine.observe(map, offset, z);
        }
        Some(fine)
    }

    /// Keeps the particles that put a touch at `offset` (cells from the first contact, map
    /// axes) within [`PLAY`] of a face at normal height `z_m`; returns how many are left.
    pub fn observe(&mut self, map: &Map, offset: (f64, f64), z_m: f64) -> usize {
        let turned: Vec<(f64, f64)> = self.yaws.iter().map(|&y| rotate(offset, -y)).collect();
        let faces: Vec<Option<RegionId>> = self.base_heights.iter().map(|&b| map.classify_height(z_m - b)).collect();
        let far = offset.0.hypot(offset.1) > self.reach;
        self.particles.retain(|p| {
            let Some(face) = faces[usize::from(p.origin)] else { return false };
            let (dx, dy) = turned[usize::from(p.yaw)];
            let (x, y) = (f64::from(p.x) + dx, f64::from(p.y) + dy);
            if far {
                // Beyond the reach the nearest particle may be off by more than PLAY: keep all
                // (such a touch is not made by [`FineYaw::choose`], and tells nothing here).
                return true;
            }
            CORNERS.iter().any(|&(ex, ey)| map.region_at(cell_at(x + ex, y + ey)) == face)
        });
        self.particles.len()
    }

    pub fn is_empty(&self) -> bool {
        self.particles.is_empty()
    }

    pub fn len(&self) -> usize {
        self.particles.len()
    }

    /// Half the spacing of the particles' yaws: the truth lies within it of a yaw left.
    pub fn half_sub_step(&self) -> f64 {
        self.sub_step / 2.0
    }

    /// The yaws left: least, greatest, mean and variance (each particle weighs one).
    pub fn stats(&self) -> Option<FineStats> {
        if self.particles.is_empty() {
            return None;
        }
        let (mut lo, mut hi, mut s, mut s2) = (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0.0);
        for p in &self.particles {
            let y = self.yaws[usize::from(p.yaw)];
            lo = lo.min(y);
            hi = hi.max(y);
            s += y;
            s2 += y * y;
        }
        let n = self.particles.len() as f64;
        let mean = s / n;
        Some(FineStats { lo, hi, mean, variance: (s2 / n - mean * mean).max(0.0) })
    }

    /// The estimate: the middle of the yaws left (the least worst error), with the least and
    /// greatest of them.
    pub fn estimate(&self) -> Option<(f64, f64, f64)> {
        self.stats().map(|s| ((s.lo + s.hi) / 2.0, s.lo, s.hi))
    }

    /// The commanded offset (cells from the first touch's commanded point; `origin`: where the
    /// first contact was from that point) of the touch that most cuts the yaw's expected
    /// variance: far edges (`edges`, farthest from the goal first), aimed at as a few particles
    /// would reach them. `None` when none is expected to cut it by [`MIN_GAIN`].
    pub fn choose(&self, map: &Map, edges: &[Cell], origin: (f64, f64), rng: &mut Rng) -> Option<Cell> {
        if self.particles.is_empty() || edges.is_empty() {
            return None;
        }
        let n = self.particles.len();
        let sample: Vec<Particle> = if n <= SCORE_SAMPLE {
            self.particles.clone()
        } else {
            (0..SCORE_SAMPLE).map(|_| self.particles[rng.below(n)]).collect()
        };
        let yaw_of = |p: &Particle| self.yaws[usize::from(p.yaw)];
        let before = {
            let m = sample.iter().map(yaw_of).sum::<f64>() / sample.len() as f64;
            sample.iter().map(|p| (yaw_of(p) - m).powi(2)).sum::<f64>() / sample.len() as f64
        };
        if before <= 0.0 {
            return None;
        }
        let far = edges.len().min(TARGETS * 4);
        let mut targets: Vec<Cell> = (0..TARGETS / 2).map(|_| edges[rng.below(far)]).collect();
        targets.extend((0..TARGETS / 2).map(|_| edges[rng.below(edges.len())]));
        let aims: Vec<Particle> = (0..AIMS).map(|_| sample[rng.below(sample.len())]).collect();
        let mut best: Option<(f64, Cell)> = None;
        let mut groups: Vec<Tally> = Vec::new();
        for a in &aims {
            for t in &targets {
                let to = (t.0 as f64 + 0.5 - f64::from(a.x), t.1 as f64 + 0.5 - f64::from(a.y));
                let d = rotate(to, yaw_of(a));
                let delta = ((d.0 + origin.0).round() as i32, (d.1 + origin.1).round() as i32);
                let offset = (delta.0 as f64 - origin.0, delta.1 as f64 - origin.1);
                if offset.0.hypot(offset.1) > self.reach {
                    continue;
                }
                let within = self.expected_variance(map, &sample, offset, &mut groups);
                if best.is_none_or(|(b, _)| within < b - 1e-18) {
                    best = Some((within, delta));
                }
            }
        }
        best.filter(|(v, _)| *v < before * (1.0 - MIN_GAIN)).map(|(_, d)| d)
    }

    /// The yaw's variance (rad²) expected after a touch at `offset` (cells from the first
    /// contact, map axes), over `sample`: an outcome's odds are the share of particles that
    /// read it exactly (were one of them the truth, the touch reads its face), and it leaves
    /// every particle [`FineYaw::observe`] would keep, those with the face under a corner of
    /// their ±[`PLAY`] square. So a touch whose readings part the yaws only within the play
    /// is expected to cut nothing (scored on the exact readings alone, such touches were
    /// chosen again and again near the end, each leaving every particle).
    fn expected_variance(&self, map: &Map, sample: &[Particle], offset: (f64, f64), groups: &mut Vec<Tally>) -> f64 {
        groups.clear();
        for p in sample {
            let y = self.yaws[usize::from(p.yaw)];
            let (dx, dy) = rotate(offset, -y);
            let (x, yy) = (f64::from(p.x) + dx, f64::from(p.y) + dy);
            let base = self.base_heights[usize::from(p.origin)];
            let key_of =
                |face: RegionId| ((base + map.regions[face].height_m) / (map.height_tolerance_m * 0.5)).round() as i64;
            let exact = key_of(map.region_at(cell_at(x, yy)));
            let mut kept: [Option<i64>; 4] = [None; 4];
            for (i, &(ex, ey)) in CORNERS.iter().enumerate() {
                let k = key_of(map.region_at(cell_at(x + ex, yy + ey)));
                if !kept[..i].contains(&Some(k)) {
                    kept[i] = Some(k);
                }
            }
            group(groups, exact).1 += 1.0;
            for k in kept.into_iter().flatten() {
                let g = group(groups, k);
                g.2 += 1.0;
                g.3 += y;
                g.4 += y * y;
            }
        }
        groups
            .iter()
            .filter(|g| g.1 > 0.0 && g.2 > 0.0)
            .map(|g| g.1 / sample.len() as f64 * (g.4 / g.2 - (g.3 / g.2).powi(2)).max(0.0))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::super::hypotheses::Hypothesis;
    use super::super::tests::bundled;
    use super::super::yaw::yaws;
    use super::*;
    use crate::map::CellSet;

    /// Where a touch `offset` (cells) from a first touch at continuous map point `u` lands on
    /// an object turned by `yaw`, and the normal height it reads (base height 0).
    fn read(map: &Map, u: (f64, f64), yaw: f64, offset: (f64, f64)) -> f64 {
        let (dx, dy) = rotate(offset, -yaw);
        map.regions[map.region_at(cell_at(u.0 + dx, u.1 + dy))].height_m
    }

    /// The truth anywhere between two grid yaws and anywhere in its cell is never ruled out
    /// (the true yaw stays within `[lo − step/2L, hi + step/2L]` of the yaws left) through
    /// far touches, whether the grid kept the truth's own pair (with its neighbours, cells
    /// about it) or only a neighbour's a cell off, as its play can leave it: the particles
    /// reach a cell and a grid step beyond the pairs. Checked by hand to fail with a play of
    /// 0.05 cells, and with the pairs not grown.
    #[test]
    fn the_particles_keep_a_truth_between_grid_yaws_and_cells() {
        let map = bundled("taskboard_connector");
        let grid = yaws(&map, 5f64.to_radians());
        let step = grid[1] - grid[0];
        let diag = (map.width as f64).hypot(map.height as f64);
        let edges = super::super::yaw::edges(&map);
        let mut rng = Rng::new(5);
        let mut narrowed = 0;
        for case in 0..60 {
            let yaw = rng.range(-4.5f64.to_radians(), 4.5f64.to_radians());
            let u = (rng.range(100.0, 300.0), rng.range(100.0, 300.0));
            let c = cell_at(u.0, u.1);
            let nearest = grid.iter().copied().min_by(|a, b| (a - yaw).abs().total_cmp(&(b - yaw).abs())).unwrap();
            let region0 = map.region_at(c);
            let hyp = |yaw: f64, cells: CellSet| Hypothesis { yaw, ..Hypothesis::exact(region0, 0.0, cells) };
            let near = CellSet::from_fn(map.width, map.height, false, |x, y| {
                (x as i32 - c.0).abs() <= 2 && (y as i32 - c.1).abs() <= 2
            });
            let own =
                Hypotheses { list: [nearest - step, nearest, nearest + step].map(|g| hyp(g, near.clone())).to_vec() };
            // Only a neighbour's pair, a cell off diagonally.
            let side = if rng.below(2) == 0 { -1 } else { 1 };
            let off = (c.0 + if rng.below(2) == 0 { -1 } else { 1 }, c.1 + if rng.below(2) == 0 { -1 } else { 1 });
            let one = CellSet::from_fn(map.width, map.height, false, |x, y| (x as i32, y as i32) == off);
            let neighbour = Hypotheses { list: vec![hyp(nearest + side as f64 * step, one)] };
            for (what, hyps) in [("own", &own), ("neighbour", &neighbour)] {
                // A first touch, a few anywhere out to 0.7 diagonals, then the particles' own
                // choice of far edges, each read off the truth.
                let mut touches = vec![((0.0, 0.0), read(&map, u, yaw, (0.0, 0.0)))];
                for _ in 0..5 {
                    let r = rng.range(0.2, 1.0) * diag * 0.7;
                    let a = rng.range(0.0, std::f64::consts::TAU);
                    let o = (r * a.cos(), r * a.sin());
                    touches.push((o, read(&map, u, yaw, o)));
                }
                let mut fine = FineYaw::build(&map, hyps, &grid, &touches).expect("few pairs");
                // The truth within the yaws left, after every touch.
                let holds = |fine: &FineYaw| {
                    let s = fine
                        .stats()
                        .unwrap_or_else(|| panic!("case {case} ({what}): the truth (yaw {yaw}, {u:?}) was ruled out"));
                    let half = fine.half_sub_step();
                    assert!(s.lo - half <= yaw && yaw <= s.hi + half, "case {case} ({what}): yaw {yaw} outside {s:?}");
                    s
                };
                for _ in 0..20 {
                    holds(&fine);
                    let Some(d) = fine.choose(&map, &edges, (0.0, 0.0), &mut rng) else { break };
                    let o = (d.0 as f64, d.1 as f64);
                    fine.observe(&map, o, read(&map, u, yaw, o));
                }
                let s = holds(&fine);
                if what == "own" && s.hi - s.lo < 2.0 * step {
                    narrowed += 1;
                }
            }
        }
        assert!(narrowed > 40, "20 chosen touches narrowed the yaw to ±1 grid step in only {narrowed} of 60 cases");
    }

    /// A touch's expected cut counts the play: two particles 0.02 rad apart, a touch whose
    /// readings for them part only within ±PLAY of an edge (0.2 cells apart there) leaves both
    /// whatever it reads, so it is expected to cut nothing; one 0.8 cells apart there parts
    /// them. Scored on the exact readings alone (as before), the first looked as good as the
    /// second.
    #[test]
    fn a_touch_that_parts_the_yaws_only_within_the_play_is_expected_to_cut_nothing() {
        let yaml = "name: edge\nresolution: 0.0001\nsize: [0.01, 0.01]\ngoal: hole\nbase_name: table\n\
                    regions:\n  - name: plate\n    height: 0.005\n    shape: {rect: {min: [0.0, 0.0], max: [0.005, 0.01]}}\n\
                    \x20 - name: hole\n    height: 0.002\n    shape: {rect: {min: [0.0005, 0.0005], max: [0.0015, 0.0015]}}\n";
        let map = Map::from_yaml(yaml, std::path::Path::new("edge.yaml")).expect("edge map");
        let theta = 0.02;
        let particles = (0..2).map(|yaw| Particle { yaw, origin: 0, x: 20.5, y: 50.5 }).collect::<Vec<_>>();
        let fine = FineYaw { yaws: vec![0.0, theta], base_heights: vec![0.0], particles, sub_step: theta, reach: 1e3 };
        let before = fine.stats().expect("two particles").variance;
        assert!(before > 0.0);
        // Where each yaw puts the touch: x moves by about θ·v₁ between them.
        let at = |v: (f64, f64), yaw: f64| f64::from(20.5f32) + rotate(v, -yaw).0;
        let close = (29.4, 10.0);
        let apart = (29.1, 40.0);
        assert!((at(close, 0.0) - 49.9).abs() < 0.02 && (at(close, theta) - 50.1).abs() < 0.02);
        assert!((at(apart, 0.0) - 49.6).abs() < 0.02 && (at(apart, theta) - 50.4).abs() < 0.02);
        let mut groups = Vec::new();
        let sample = fine.particles.clone();
        let close_cut = fine.expected_variance(&map, &sample, close, &mut groups);
        let apart_cut = fine.expected_variance(&map, &sample, apart, &mut groups);
        assert!((close_cut - before).abs() < 1e-12 * before.max(1e-12), "{close_cut} against {before}");
        assert!(apart_cut < 1e-12, "{apart_cut}");
        // And `observe` agrees: the close touch keeps both whatever it reads, the other one.
        for z in [0.0, 0.005] {
            let mut f = fine.clone();
            assert_eq!(f.observe(&map, close, z), 2, "close, read {z}");
            let mut f = fine.clone();
            assert_eq!(f.observe(&map, apart, z), 1, "apart, read {z}");
        }
    }

    /// Particles are not made for pairs too many (the grid's hypotheses narrow them first), nor
    /// under a scale other than 1.
    #[test]
    fn too_many_pairs_or_a_scale_make_no_particles() {
        let map = bundled("taskboard_connector");
        let grid = yaws(&map, 5f64.to_radians());
        let all = CellSet::from_fn(map.width, map.height, false, |_, _| true);
        let region0 = map.base;
        let wide = Hypotheses { list: vec![Hypothesis::exact(region0, 0.0, all)] };
        assert!(FineYaw::build(&map, &wide, &grid, &[]).is_none());
        let one = CellSet::from_fn(map.width, map.height, false, |x, y| x == 10 && y == 10);
        let scaled =
            Hypotheses { list: vec![Hypothesis { scale: 1.2, ..Hypothesis::exact(region0, 0.0, one.clone()) }] };
        assert!(FineYaw::build(&map, &scaled, &grid, &[]).is_none());
        let exact = Hypotheses { list: vec![Hypothesis::exact(region0, 0.0, one)] };
        let f = FineYaw::build(&map, &exact, &grid, &[]).expect("one pair");
        assert_eq!(f.len() % (SUB_CELL * SUB_CELL), 0);
        assert!(f.len() >= 6 * SUB_CELL * SUB_CELL, "at least six yaws a step: {}", f.len());
    }
}
