//! `probabilistic`: Eqs. 9–10, the search region as a probability over cells.
//!
//! The belief is over the probe's *current* position in map cells, on a window that may
//! extend past the map (a position off the map is on the base plane). A move by the
//! commanded displacement `d` is modelled as a move by `s·d` with the length factor
//! `s ~ N(1, σ_d)`, sampled at `N_d` lengths evenly spread over ±2.45 σ_d (where the Gaussian
//! falls to 5 % of its peak, as the paper describes) with normalised weights `P_{d,n}`. After a
//! touch on face `t` the belief becomes
//!
//! `P'(q) = Σ_n P_{d,n} · P(q − d_n) · [q ∈ S_t]`,
//!
//! the union of the N_d shifted regions of Eq. 9 weighted as in Eq. 10. The estimate p_e is
//! the most probable cell (ties: the one nearest the centroid of the tied cells, which makes
//! σ_d → 0 the deterministic algorithm).
//!
//! **Scale.** The window grows with every long move (each one widens it by about
//! 4.9 σ_d ‖d‖ along the move, and positions off the map are on the base plane, so the
//! table keeps them): on the 400² audio socket it reaches 4.3 M cells, on the same socket
//! drawn at 4096² 170 M, and the update costs N_d multiply-adds per cell. The belief is
//! therefore kept on a grid of `scale` × `scale` map cells, `scale` a power of two
//! ([`BeliefGrid`]): no finer than [`SearchParams::belief_resolution_m`](super::SearchParams)
//! (0.1 mm: a map drawn finer, as a CAD export at 25 µm or 10 µm, gives its fine cells to
//! the likelihood and to the deterministic strategies, while the belief, which a move spreads
//! over millimetres, is not kept finer than the bundled maps' own cells), and with at most
//! [`SearchParams::belief_max_cells`](super::SearchParams) cells (4 M): before a
//! move whose window would exceed the budget the belief's cells are merged in 2×2 blocks
//! (their masses added), and once it would fit at half the scale in a quarter of the budget
//! each cell is split back into four (its mass shared). On a coarse grid a belief cell stands
//! for the probe anywhere in its `scale²` map cells, so the likelihood of landing on face
//! `t` is the share of those cells in `S_t` (exactly `[q ∈ S_t]` at scale 1), and a move is
//! by the samples in whole belief cells, the commanded step's remainder moving the grid's
//! origin so that the nominal sample stays exact. A window within the budget is never
//! coarsened, and at scale 1 the update is the definition bit for bit; the budget trades
//! a search's resolution, while the belief is wide, for a bounded cost per touch.

use super::belief_grid::{scale_for, shares, BeliefGrid, Coverage, MAX_SCALE};
use crate::map::{Cell, CellSet, Map, RegionId};
use kernel::{par_rows, Sweep};

mod kernel;

/// The largest value (0 for none), eight lanes at a time.
fn max_of(p: &[f32]) -> f32 {
    let mut lanes = [0f32; 8];
    let chunks = p.chunks_exact(8);
    let rest = chunks.remainder();
    for c in chunks {
        for (l, &v) in lanes.iter_mut().zip(c) {
            *l = if v > *l { v } else { *l };
        }
    }
    lanes.iter().chain(rest).fold(0f32, |m, &v| if v > m { v } else { m })
}

/// The sum in f64, eight lanes at a time (lanes added in order, then the rest).
fn sum_of(p: &[f32]) -> f64 {
    let mut lanes = [0f64; 8];
    let chunks = p.chunks_exact(8);
    let rest = chunks.remainder();
    for c in chunks {
        for (l, &v) in lanes.iter_mut().zip(c) {
            *l += v as f64;
        }
    }
    lanes.iter().sum::<f64>() + rest.iter().map(|&v| v as f64).sum::<f64>()
}

/// [`sum_of`] and [`max_of`] in one pass (the same sum: the same lanes in the same order).
fn sum_and_max(p: &[f32]) -> (f64, f32) {
    let (mut sums, mut maxes) = ([0f64; 8], [0f32; 8]);
    let chunks = p.chunks_exact(8);
    let rest = chunks.remainder();
    for c in chunks {
        for ((l, m), &v) in sums.iter_mut().zip(maxes.iter_mut()).zip(c) {
            *l += v as f64;
            *m = if v > *m { v } else { *m };
        }
    }
    let sum = sums.iter().sum::<f64>() + rest.iter().map(|&v| v as f64).sum::<f64>();
    (sum, maxes.iter().chain(rest).fold(0f32, |m, &v| if v > m { v } else { m }))
}

/// Relative weight below which a cell no longer widens the window.
const PRUNE_RELATIVE: f32 = 1e-12;
/// Cell-sample products above which an update is split over the cores (about 1 ms of work).
const PARALLEL_WORK: usize = 2_000_000;
/// Rows of the window a core takes at a time.
const BAND: usize = 16;
/// The vision prior's weight never falls below this fraction of its peak.
pub const PRIOR_FLOOR: f32 = 1e-6;
/// Cells within this factor of the maximum count as "most probable".
const TIE_RELATIVE: f32 = 1e-4;

/// The cores to split `work` cell operations over.
fn threads_for(work: usize) -> usize {
    if work < PARALLEL_WORK {
        1
    } else {
        std::thread::available_parallelism().map_or(1, |n| n.get().min(8))
    }
}

/// Bands of [`BAND`] rows out of `rows`: their bounds, from 0 to `rows`.
fn bands(rows: usize) -> Vec<usize> {
    (0..rows).step_by(BAND).chain([rows]).collect()
}

/// The window after a move: the smallest sample offsets, the new origin and size.
struct Spread {
    dxmin: i32,
    dymin: i32,
    nx0: i32,
    ny0: i32,
    nw: usize,
    nh: usize,
}

/// Probability over the probe's current cell.
#[derive(Debug, Clone)]
pub struct Belief {
    /// The map cell at the corner of belief cell (0, 0); a multiple of `scale`.
    x0: i32,
    y0: i32,
    /// Map cells of the commanded moves a coarse grid has not applied yet (under half a
    /// belief cell): the probe is `carry` further than its belief cell says.
    carry: Cell,
    /// Map cells per belief cell along x and y (a power of two; 1 = the map's cells).
    scale: i32,
    /// Most belief cells before the scale doubles.
    budget: usize,
    /// The finest scale the belief is kept at.
    min_scale: i32,
    w: usize,
    h: usize,
    p: Vec<f32>,
    /// The faces' shares on the coarse grids used so far (derived from the map).
    cover: Vec<Coverage>,
    /// A window's worth of memory from an earlier update, for the next one.
    spare: Spare,
}

/// Memory kept for reuse: a window of 4 M cells is 16 MB, and fresh memory of that size
/// costs a page fault every 4 KB on first write. Its content is stale (every use writes each
/// cell before reading it), and a clone of the belief does not take it.
#[derive(Debug, Default)]
struct Spare(Vec<f32>);

impl Clone for Spare {
    fn clone(&self) -> Self {
        Spare(Vec::new())
    }
}

impl Spare {
    /// A buffer of `n` cells, each to be written before it is read.
    fn take(&mut self, n: usize) -> Vec<f32> {
        let mut v = std::mem::take(&mut self.0);
        v.resize(n, 0.0);
        v
    }
}

impl PartialEq for Belief {
    fn eq(&self, o: &Self) -> bool {
        (self.x0, self.y0, self.carry, self.scale, self.budget, self.min_scale, self.w, self.h)
            == (o.x0, o.y0, o.carry, o.scale, o.budget, o.min_scale, o.w, o.h)
            && self.p == o.p
    }
}

impl Belief {
    /// Uniform over `cells` shifted by `delta`, on the finest grid `grid` allows.
    pub fn uniform(cells: &CellSet, delta: Cell, grid: BeliefGrid) -> Option<Self> {
        let BeliefGrid { min_scale, max_cells: budget } = grid;
        let (ymin, ymax) = cells.row_span()?;
        let (mut xmin, mut xmax) = (i32::MAX, i32::MIN);
        for y in ymin..=ymax {
            if let Some((a, b)) = cells.col_span_of_row(y) {
                xmin = xmin.min(a);
                xmax = xmax.max(b);
            }
        }
        let (fw, fh) = ((xmax - xmin + 1) as usize, ymax - ymin + 1);
        let s = scale_for(fw + 1, fh + 1, (0, 0), budget, min_scale);
        // The grid's corner: the window's, down to a multiple of the scale.
        let (x0, y0) = ((xmin + delta.0).div_euclid(s) * s, (ymin as i32 + delta.1).div_euclid(s) * s);
        let (w, h) = (((xmax + delta.0 - x0) / s + 1) as usize, ((ymax as i32 + delta.1 - y0) / s + 1) as usize);
        let mut b = Belief {
            x0,
            y0,
            carry: (0, 0),
            scale: s,
            budget,
            min_scale,
            w,
            h,
            p: vec![0.0; w * h],
            cover: Vec::new(),
            spare: Spare::default(),
        };
        let mut counts = Vec::new();
        for (y, row) in b.p.chunks_mut(w).enumerate() {
            let (sx, sy) = (x0 - delta.0, y0 - delta.1 + s * y as i32);
            shares(cells, sx, sy, w, s as usize, &mut counts, row);
        }
        b.normalise();
        Some(b)
    }

    /// Over `cells` shifted by `delta`, each cell weighted by the vision prior: a Gaussian of
    /// its distance from `centre` (the cell the initial guess is believed to be over),
    /// `sigma` cells. Weights are floored at [`PRIOR_FLOOR`] of the peak, so a placement far
    /// out keeps a little weight and the touches can still find it.
    /// On a coarse grid each belief cell is weighted at its centre.
    pub fn with_prior(cells: &CellSet, delta: Cell, centre: Cell, sigma: f64, grid: BeliefGrid) -> Option<Self> {
        let mut b = Belief::uniform(cells, delta, grid)?;
        let k = -0.5 / (sigma * sigma);
        let (s, half) = (b.scale, (b.scale - 1) as f64 / 2.0);
        for (i, v) in b.p.iter_mut().enumerate() {
            if *v > 0.0 {
                let x = (b.x0 - delta.0 + s * (i % b.w) as i32 - centre.0) as f64 + half;
                let y = (b.y0 - delta.1 + s * (i / b.w) as i32 - centre.1) as f64 + half;
                let wgt = ((k * (x.powi(2) + y.powi(2))).exp() as f32).max(PRIOR_FLOOR);
                *v = if s == 1 { wgt } else { *v * wgt };
            }
        }
        b.normalise();
        Some(b)
    }

    /// Scales to a total of 1 (the total summed row by row, each row by [`sum_of`]); the
    /// total before.
    fn normalise(&mut self) -> f32 {
        let s: f64 = self.p.chunks(self.w.max(1)).map(sum_of).sum();
        if s > 0.0 {
            let k = (1.0 / s) as f32;
            self.p.iter_mut().for_each(|v| *v *= k);
        }
        s as f32
    }

    /// The displacement samples `(d_n, P_{d,n})` for a commanded step `d` (cells).
    pub fn displacement_samples(d: (f64, f64), sigma_d: f64, n_d: u32) -> Vec<(Cell, f32)> {
        let n = n_d.max(1) as usize;
        let mut out: Vec<(Cell, f32)> = Vec::with_capacity(n);
        for i in 0..n {
            let t = if n == 1 { 0.0 } else { -2.45 + 4.9 * i as f64 / (n - 1) as f64 };
            let s = 1.0 + sigma_d * t;
            let w = (-0.5 * t * t).exp() as f32;
            let c = ((d.0 * s).round() as i32, (d.1 * s).round() as i32);
            match out.iter_mut().find(|(c0, _)| *c0 == c) {
                Some((_, w0)) => *w0 += w,
                None => out.push((c, w)),
            }
        }
        let total: f32 = out.iter().map(|(_, w)| w).sum();
        out.iter_mut().for_each(|(_, w)| *w /= total);
        out
    }

    /// The samples of a move by `d` (map cells) in whole cells of this belief's grid, and the
    /// carry after it: the commanded step plus the carry so far, less the nominal sample's
    /// whole cells (0 at scale 1).
    fn grid_samples(&self, d: (f64, f64), sigma_d: f64, n_d: u32) -> (Vec<(Cell, f32)>, Cell) {
        let samples = Self::displacement_samples(d, sigma_d, n_d);
        let (s, c) = (self.scale, self.carry);
        if s == 1 && c == (0, 0) {
            return (samples, (0, 0));
        }
        let cells = |v: i32| (v as f64 / s as f64).round() as i32;
        let total = (d.0.round() as i32 + c.0, d.1.round() as i32 + c.1);
        let carry = (total.0 - s * cells(total.0), total.1 - s * cells(total.1));
        let mut out: Vec<(Cell, f32)> = Vec::with_capacity(samples.len());
        for ((dx, dy), w) in samples {
            let k = (cells(dx + c.0 - carry.0), cells(dy + c.1 - carry.1));
            match out.iter_mut().find(|(k0, _)| *k0 == k) {
                Some((_, w0)) => *w0 += w,
                None => out.push((k, w)),
            }
        }
        (out, carry)
    }

    /// The coverage of face `region` on this belief's grid, built the first time.
    fn coverage(&mut self, map: &Map, region: RegionId) -> usize {
        let s = self.scale;
        match self.cover.iter().position(|c| c.region == region && c.scale == s) {
            Some(i) => i,
            None => {
                self.cover.push(Coverage::new(map, region, s));
                self.cover.len() - 1
            }
        }
    }

    /// Merges or splits cells until a move by `d` keeps the window within the budget (and
    /// the grid is as fine as that allows, with room to spare).
    fn rescale_for(&mut self, d: (f64, f64), sigma_d: f64) {
        let reach = |v: f64| (2.0 * 2.45 * sigma_d * v.abs()).ceil() as usize + 2;
        let grow = (reach(d.0), reach(d.1));
        let fits = |b: &Belief, s: i32, budget: usize| {
            let (fw, fh) = (b.w * b.scale as usize, b.h * b.scale as usize);
            scale_for(fw, fh, grow, budget, 1) <= s
        };
        while !fits(self, self.scale, self.budget) && self.scale < MAX_SCALE {
            self.coarsen();
        }
        while self.scale > self.min_scale && fits(self, self.scale / 2, self.budget / 4) {
            self.refine();
        }
    }

    /// Twice the scale: each 2×2 block of cells becomes one, with their mass (the grid's
    /// corner moving down to a multiple of the new scale).
    fn coarsen(&mut self) {
        let s2 = self.scale * 2;
        let (x0, y0) = (self.x0.div_euclid(s2) * s2, self.y0.div_euclid(s2) * s2);
        let (ox, oy) = (((self.x0 - x0) / self.scale) as usize, ((self.y0 - y0) / self.scale) as usize);
        let (w, h) = ((self.w + ox).div_ceil(2), (self.h + oy).div_ceil(2));
        let mut p = vec![0f32; w * h];
        for (y, row) in self.p.chunks(self.w).enumerate() {
            let out = &mut p[((y + oy) / 2) * w..((y + oy) / 2 + 1) * w];
            for (x, &v) in row.iter().enumerate() {
                out[(x + ox) / 2] += v;
            }
        }
        (self.x0, self.y0, self.scale, self.w, self.h, self.p) = (x0, y0, s2, w, h, p);
    }

    /// Half the scale: each cell becomes four, sharing its mass.
    fn refine(&mut self) {
        let (w, h) = (self.w * 2, self.h * 2);
        let mut p = Vec::with_capacity(w * h);
        for row in self.p.chunks(self.w) {
            let start = p.len();
            p.extend(row.iter().flat_map(|&v| [0.25 * v, 0.25 * v]));
            p.extend_from_within(start..start + w);
        }
        (self.scale, self.w, self.h, self.p) = (self.scale / 2, w, h, p);
    }

    /// Moves by the commanded step `d` (map cells) and conditions on landing on region
    /// `touched`. Returns the total probability before normalising (0: every hypothesis
    /// eliminated).
    ///
    /// Row by row: each row first holds the face's shares, the samples' sums are added to
    /// it while it is in cache ([`kernel`]: in registers, blocks the face does not reach
    /// skipped), and rows the face does not reach are left at zero unread. At scale 1 each
    /// cell gets the same sums in the same order as the sample-by-sample pass
    /// ([`Belief::move_and_observe_plain`]), so the belief is bit-identical. Large windows
    /// are split over the machine's cores in bands of rows (independent, so the result does
    /// not depend on the split), and the memory of the window before is kept for the next
    /// update.
    pub fn move_and_observe(&mut self, map: &Map, d: (f64, f64), sigma_d: f64, n_d: u32, touched: RegionId) -> f32 {
        self.rescale_for(d, sigma_d);
        let (samples, carry) = self.grid_samples(d, sigma_d, n_d);
        let Spread { dxmin, dymin, nx0, ny0, nw, nh } = self.spread(&samples);
        let s = self.scale as usize;
        let cover = if s > 1 { Some(self.coverage(map, touched)) } else { None };
        let region = &map.regions[touched].cells;
        // Every row of `next` is written (the face's shares) before it is read.
        let mut next = self.spare.take(nw * nh);
        let threads = threads_for(nw * nh * samples.len());
        let sweep = Sweep {
            src: &self.p,
            w: self.w,
            samples: samples.iter().map(|&((dx, dy), w)| ((dx - dxmin) as usize, (dy - dymin) as usize, w)).collect(),
            nw,
        };
        // Bands of rows dealt out to the cores in turn (so that a face covering one part of
        // the window still spreads its work), each row first holding its cells' shares of
        // the face (rows with none stay 0 and are not summed), then the samples' sums, then
        // its sum and largest value (for the normalisation and the crop).
        let stats = par_rows(&mut next, nw, &bands(nh), threads, |rows, first| {
            let mut counts = Vec::new();
            let live: Vec<bool> = rows
                .chunks_mut(nw)
                .enumerate()
                .map(|(i, row)| match cover {
                    Some(k) => self.cover[k].row(nx0 / s as i32, ny0 / s as i32 + (first + i) as i32, row),
                    None => shares(region, nx0, ny0 + ((first + i) * s) as i32, nw, s, &mut counts, row),
                })
                .collect();
            sweep.run(rows, first, &live);
            rows.chunks(nw).zip(&live).map(|(row, &l)| if l { sum_and_max(row) } else { (0.0, 0.0) }).collect()
        });
        self.carry = carry;
        self.finish(nx0, ny0, nw, nh, next, &stats)
    }

    /// [`Belief::move_and_observe`] sample by sample over the whole window: the definition,
    /// kept as the reference the fast pass is tested against. Map cells only: the belief
    /// must be at scale 1 (as it is while it fits its budget), and it is never rescaled.
    pub fn move_and_observe_plain(
        &mut self,
        map: &Map,
        d: (f64, f64),
        sigma_d: f64,
        n_d: u32,
        touched: RegionId,
    ) -> f32 {
        let samples = Self::displacement_samples(d, sigma_d, n_d);
        debug_assert!(self.scale == 1 && self.carry == (0, 0), "the plain update is on map cells only");
        let Spread { dxmin, dymin, nx0, ny0, nw, nh } = self.spread(&samples);
        let mut next = vec![0f32; nw * nh];
        for &((dx, dy), wgt) in &samples {
            let ox = (dx - dxmin) as usize;
            let oy = (dy - dymin) as usize;
            for y in 0..self.h {
                let src = &self.p[y * self.w..(y + 1) * self.w];
                let dst = &mut next[(y + oy) * nw + ox..(y + oy) * nw + ox + self.w];
                for (a, &b) in dst.iter_mut().zip(src) {
                    *a += wgt * b;
                }
            }
        }
        // Condition on the touched face.
        let region = &map.regions[touched].cells;
        for (y, row) in next.chunks_mut(nw).enumerate() {
            let cy = ny0 + y as i32;
            for (k, chunk) in row.chunks_mut(64).enumerate() {
                let bits = region.bits_from(nx0 + 64 * k as i32, cy);
                for (j, v) in chunk.iter_mut().enumerate() {
                    *v *= ((bits >> j) & 1) as f32;
                }
            }
        }
        self.replace(nx0, ny0, nw, nh, next)
    }

    /// The window a move by `samples` (grid cells) spreads the belief over.
    fn spread(&self, samples: &[(Cell, f32)]) -> Spread {
        let (dxmin, dxmax) = samples.iter().fold((i32::MAX, i32::MIN), |a, (c, _)| (a.0.min(c.0), a.1.max(c.0)));
        let (dymin, dymax) = samples.iter().fold((i32::MAX, i32::MIN), |a, (c, _)| (a.0.min(c.1), a.1.max(c.1)));
        Spread {
            dxmin,
            dymin,
            nx0: self.x0 + dxmin * self.scale,
            ny0: self.y0 + dymin * self.scale,
            nw: self.w + (dxmax - dxmin) as usize,
            nh: self.h + (dymax - dymin) as usize,
        }
    }

    /// Takes the moved and conditioned window, normalised and cropped; the mass before.
    fn replace(&mut self, x0: i32, y0: i32, w: usize, h: usize, p: Vec<f32>) -> f32 {
        let stats: Vec<(f64, f32)> = p.chunks(w.max(1)).map(sum_and_max).collect();
        self.finish(x0, y0, w, h, p, &stats)
    }

    /// [`Belief::replace`] with each row's sum and largest value known: normalised as
    /// [`Belief::normalise`] does (the rows' sums added in order), then shrunk to the cells
    /// that still carry weight (the rows whose largest value is above the floor, and in them
    /// the columns from the first such cell of any row to the last, each row scanned from
    /// its ends only), the scaling done once over what is kept. The mass before.
    fn finish(&mut self, x0: i32, y0: i32, w: usize, h: usize, p: Vec<f32>, stats: &[(f64, f32)]) -> f32 {
        // The window before becomes spare memory (the crop's destination, or the next update's).
        self.spare = Spare(std::mem::replace(&mut self.p, p));
        (self.x0, self.y0, self.w, self.h) = (x0, y0, w, h);
        let total: f64 = stats.iter().map(|s| s.0).sum();
        if total <= 0.0 {
            return total as f32;
        }
        let k = (1.0 / total) as f32;
        let crop = if total as f32 > 0.0 { self.crop(stats, k) } else { None };
        let Some((xmin, ymin, cw, ch)) = crop else {
            par_rows(&mut self.p, w, &bands(h), threads_for(w * h * 4), |rows, _| {
                rows.iter_mut().for_each(|v| *v *= k);
                Vec::<()>::new()
            });
            return total as f32;
        };
        // The kept cells, scaled, into spare memory (every cell written).
        let mut kept = self.spare.take(cw * ch);
        let from = &self.p;
        par_rows(&mut kept, cw, &bands(ch), threads_for(cw * ch * 4), |rows, first| {
            for (i, row) in rows.chunks_mut(cw).enumerate() {
                let at = (ymin + first + i) * w + xmin;
                row.iter_mut().zip(&from[at..at + cw]).for_each(|(o, &v)| *o = v * k);
            }
            Vec::<()>::new()
        });
        let s = self.scale;
        self.spare = Spare(std::mem::replace(&mut self.p, kept));
        (self.x0, self.y0, self.w, self.h) = (self.x0 + s * xmin as i32, self.y0 + s * ymin as i32, cw, ch);
        total as f32
    }

    /// The cells that still carry weight once scaled by `k` (`xmin, ymin, width, height`),
    /// from the rows' largest values: `None` when that is the whole window or nothing.
    fn crop(&self, stats: &[(f64, f32)], k: f32) -> Option<(usize, usize, usize, usize)> {
        // A positive factor keeps the order: the largest scaled value is the largest scaled.
        let row_max: Vec<f32> = stats.iter().map(|s| s.1 * k).collect();
        let floor = max_of(&row_max) * PRUNE_RELATIVE;
        let ymin = row_max.iter().position(|&m| m > floor)?;
        let ymax = row_max.iter().rposition(|&m| m > floor)?;
        let (mut xmin, mut xmax) = (usize::MAX, 0);
        for (y, row) in self.p.chunks(self.w).enumerate().take(ymax + 1).skip(ymin) {
            if row_max[y] <= floor {
                continue;
            }
            if let Some(a) = row[..xmin.min(self.w)].iter().position(|&v| v * k > floor) {
                xmin = a;
            }
            if let Some(b) = row[xmax..].iter().rposition(|&v| v * k > floor) {
                xmax += b;
            }
        }
        let whole = (xmin, ymin, xmax + 1, ymax + 1) == (0, 0, self.w, self.h);
        (xmin != usize::MAX && !whole).then(|| (xmin, ymin, xmax - xmin + 1, ymax - ymin + 1))
    }

    /// p_e: the most probable current cell. Row by row, the centroid of the tied cells summed
    /// in integers (exactly the cell-by-cell f64 sum: every partial sum is an integer
    /// below 2⁵³), the nearest tied cell then by a second pass only when the centroid's own
    /// cell is not tied (ties in distance: the first in row order). On a coarse grid, the map
    /// cell at the centre of the most probable belief cell.
    pub fn estimate(&self) -> Option<Cell> {
        let s = self.scale;
        // Grid coordinates: map cells at scale 1, belief cells from the window's corner else.
        let (bx, by) = if s == 1 { (self.x0, self.y0) } else { (0, 0) };
        let at = |c: Cell| -> f32 {
            let (x, y) = (c.0 - bx, c.1 - by);
            if x < 0 || y < 0 || x as usize >= self.w || y as usize >= self.h {
                return 0.0;
            }
            self.p[y as usize * self.w + x as usize]
        };
        let row_max: Vec<f32> = self.p.chunks(self.w).map(max_of).collect();
        let max = max_of(&row_max);
        if max <= 0.0 {
            return None;
        }
        let tie = max * (1.0 - TIE_RELATIVE);
        let (mut sx, mut sy, mut n) = (0i64, 0i64, 0i64);
        for (y, row) in self.p.chunks(self.w).enumerate() {
            if row_max[y] < tie {
                continue;
            }
            let (mut row_x, mut row_n) = (0i64, 0i64);
            for (x, &v) in row.iter().enumerate() {
                let hit = i64::from(v >= tie);
                row_x += hit * x as i64;
                row_n += hit;
            }
            sx += row_x + row_n * i64::from(bx);
            sy += row_n * (y as i64 + i64::from(by));
            n += row_n;
        }
        let c = (sx as f64 / n as f64, sy as f64 / n as f64);
        let c0 = self.carry;
        let to_map = |g: Cell| {
            if s == 1 {
                (g.0 + c0.0, g.1 + c0.1)
            } else {
                (self.x0 + s * g.0 + s / 2 + c0.0, self.y0 + s * g.1 + s / 2 + c0.1)
            }
        };
        // As Algorithm 1's GetPoint: the centroid itself when it is one of the tied cells.
        let rc = (c.0.round() as i32, c.1.round() as i32);
        if at(rc) >= tie {
            return Some(to_map(rc));
        }
        let mut best: Option<(f64, Cell)> = None;
        for (y, row) in self.p.chunks(self.w).enumerate() {
            let cy = by + y as i32;
            let dy2 = (cy as f64 - c.1).powi(2);
            if row_max[y] < tie || best.is_some_and(|(d, _)| dy2 > d) {
                continue;
            }
            for (x, &v) in row.iter().enumerate() {
                if v >= tie {
                    let cell = (bx + x as i32, cy);
                    let d = (cell.0 as f64 - c.0).powi(2) + dy2;
                    if best.is_none_or(|(bd, _)| d < bd) {
                        best = Some((d, cell));
                    }
                }
            }
        }
        best.map(|(_, cell)| to_map(cell))
    }

    /// Map cells that still carry weight (the support of S_s; a belief cell counts for its
    /// `scale²` map cells).
    pub fn support_cells(&self) -> usize {
        let max = self.p.iter().cloned().fold(0.0f32, f32::max);
        let floor = max * PRUNE_RELATIVE;
        let s = self.scale as usize;
        self.p.iter().filter(|&&v| v > floor && v > 0.0).count() * s * s
    }

    /// The area of S_s for a belief: the fewest map cells that hold `mass` (0–1) of the
    /// probability, the most probable first (a belief cell counts for its `scale²` map
    /// cells). Eq. 9's union itself never shrinks below the spread of the last move, so
    /// `combined` compares this credible region with the goal region (Sec. 4.3).
    pub fn credible_cells(&self, mass: f64) -> usize {
        let mut v: Vec<f32> = self.p.iter().copied().filter(|&x| x > 0.0).collect();
        let total: f64 = v.iter().map(|&x| x as f64).sum();
        if total <= 0.0 {
            return 0;
        }
        v.sort_unstable_by(|a, b| b.total_cmp(a));
        let want = mass.clamp(0.0, 1.0) * total;
        let (mut acc, mut n) = (0.0f64, 0usize);
        for x in v {
            if acc >= want {
                break;
            }
            acc += x as f64;
            n += 1;
        }
        let s = self.scale as usize;
        n * s * s
    }

    /// Probability of the probe being in map cell `c` (a belief cell's mass shared evenly
    /// among its map cells).
    pub fn prob(&self, c: Cell) -> f32 {
        let s = self.scale;
        let (x, y) = ((c.0 - self.carry.0 - self.x0).div_euclid(s), (c.1 - self.carry.1 - self.y0).div_euclid(s));
        if x < 0 || y < 0 || x as usize >= self.w || y as usize >= self.h {
            return 0.0;
        }
        let v = self.p[y as usize * self.w + x as usize];
        if s == 1 {
            v
        } else {
            v / (s * s) as f32
        }
    }

    /// Window origin and size in map cells, for plots.
    pub fn window(&self) -> (Cell, usize, usize) {
        let s = self.scale as usize;
        ((self.x0 + self.carry.0, self.y0 + self.carry.1), self.w * s, self.h * s)
    }

    /// The belief's own grid: the map cell at its corner, map cells per belief cell, its
    /// width and height in belief cells and their probabilities, row by row.
    pub fn grid(&self) -> (Cell, usize, usize, usize, &[f32]) {
        ((self.x0 + self.carry.0, self.y0 + self.carry.1), self.scale as usize, self.w, self.h, &self.p)
    }
}

#[cfg(test)]
mod tests;
