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

use crate::map::{Cell, CellSet, Map, RegionId};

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

/// Relative weight below which a cell no longer widens the window.
const PRUNE_RELATIVE: f32 = 1e-12;
/// Cell-sample products above which an update is split over the cores (about 1 ms of work).
const PARALLEL_WORK: usize = 2_000_000;
/// The vision prior's weight never falls below this fraction of its peak.
pub const PRIOR_FLOOR: f32 = 1e-6;
/// Cells within this factor of the maximum count as "most probable".
const TIE_RELATIVE: f32 = 1e-4;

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
#[derive(Debug, Clone, PartialEq)]
pub struct Belief {
    x0: i32,
    y0: i32,
    w: usize,
    h: usize,
    p: Vec<f32>,
}

impl Belief {
    /// Uniform over `cells` shifted by `delta`.
    pub fn uniform(cells: &CellSet, delta: Cell) -> Option<Self> {
        let (ymin, ymax) = cells.row_span()?;
        let (mut xmin, mut xmax) = (i32::MAX, i32::MIN);
        for (x, _) in cells.iter() {
            xmin = xmin.min(x);
            xmax = xmax.max(x);
        }
        let (w, h) = ((xmax - xmin + 1) as usize, ymax - ymin + 1);
        let mut b = Belief { x0: xmin + delta.0, y0: ymin as i32 + delta.1, w, h, p: vec![0.0; w * h] };
        for (x, y) in cells.iter() {
            b.p[(y as usize - ymin) * w + (x - xmin) as usize] = 1.0;
        }
        b.normalise();
        Some(b)
    }

    /// Over `cells` shifted by `delta`, each cell weighted by the vision prior: a Gaussian of
    /// its distance from `centre` (the cell the initial guess is believed to be over),
    /// `sigma` cells. Weights are floored at [`PRIOR_FLOOR`] of the peak, so a placement far
    /// out keeps a little weight and the touches can still find it.
    pub fn with_prior(cells: &CellSet, delta: Cell, centre: Cell, sigma: f64) -> Option<Self> {
        let mut b = Belief::uniform(cells, delta)?;
        let k = -0.5 / (sigma * sigma);
        for (i, v) in b.p.iter_mut().enumerate() {
            if *v > 0.0 {
                let (x, y) = (b.x0 - delta.0 + (i % b.w) as i32, b.y0 - delta.1 + (i / b.w) as i32);
                let d2 = ((x - centre.0) as f64).powi(2) + ((y - centre.1) as f64).powi(2);
                *v = ((k * d2).exp() as f32).max(PRIOR_FLOOR);
            }
        }
        b.normalise();
        Some(b)
    }

    fn normalise(&mut self) -> f32 {
        let s: f64 = self.p.iter().map(|&v| v as f64).sum();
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

    /// Moves by the commanded step `d` (cells) and conditions on landing on region `touched`.
    /// Returns the total probability before normalising (0: every hypothesis eliminated).
    ///
    /// Row by row: every sample's share of one output row is added while the row is in
    /// cache, the row is conditioned on the face, and rows the face does not reach are left
    /// at zero unread. Each cell gets the same sums in the same order as the sample-by-sample
    /// pass ([`Belief::move_and_observe_plain`]), so the belief is bit-identical; large
    /// windows are split over the machine's cores by rows (independent, so the result does
    /// not depend on the split).
    pub fn move_and_observe(&mut self, map: &Map, d: (f64, f64), sigma_d: f64, n_d: u32, touched: RegionId) -> f32 {
        let samples = Self::displacement_samples(d, sigma_d, n_d);
        let Spread { dxmin, dymin, nx0, ny0, nw, nh } = self.spread(&samples);
        let region = &map.regions[touched].cells;
        let mut next = vec![0f32; nw * nh];
        let src = &*self;
        let fill = |rows: &mut [f32], first: usize| {
            for (i, row) in rows.chunks_mut(nw).enumerate() {
                let y = first + i;
                let cy = ny0 + y as i32;
                let words: Vec<u64> = (0..nw.div_ceil(64)).map(|k| region.bits_from(nx0 + 64 * k as i32, cy)).collect();
                if words.iter().all(|&w| w == 0) {
                    continue;
                }
                for &((dx, dy), wgt) in &samples {
                    let oy = (dy - dymin) as usize;
                    let Some(sy) = y.checked_sub(oy).filter(|&sy| sy < src.h) else { continue };
                    let ox = (dx - dxmin) as usize;
                    let from = &src.p[sy * src.w..(sy + 1) * src.w];
                    for (a, &b) in row[ox..ox + src.w].iter_mut().zip(from) {
                        *a += wgt * b;
                    }
                }
                for (chunk, bits) in row.chunks_mut(64).zip(&words) {
                    for (j, v) in chunk.iter_mut().enumerate() {
                        *v *= ((bits >> j) & 1) as f32;
                    }
                }
            }
        };
        let work = nw * nh * samples.len();
        let threads =
            if work < PARALLEL_WORK { 1 } else { std::thread::available_parallelism().map_or(1, |n| n.get().min(8)) };
        if threads <= 1 || nh < 2 * threads {
            fill(&mut next, 0);
        } else {
            let rows_each = nh.div_ceil(threads);
            std::thread::scope(|scope| {
                for (k, part) in next.chunks_mut(rows_each * nw).enumerate() {
                    let fill = &fill;
                    scope.spawn(move || fill(part, k * rows_each));
                }
            });
        }
        self.replace(nx0, ny0, nw, nh, next)
    }

    /// [`Belief::move_and_observe`] sample by sample over the whole window: the definition,
    /// kept as the reference the fast pass is tested against.
    pub fn move_and_observe_plain(
        &mut self,
        map: &Map,
        d: (f64, f64),
        sigma_d: f64,
        n_d: u32,
        touched: RegionId,
    ) -> f32 {
        let samples = Self::displacement_samples(d, sigma_d, n_d);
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

    /// The window a move by `samples` spreads the belief over.
    fn spread(&self, samples: &[(Cell, f32)]) -> Spread {
        let (dxmin, dxmax) = samples.iter().fold((i32::MAX, i32::MIN), |a, (c, _)| (a.0.min(c.0), a.1.max(c.0)));
        let (dymin, dymax) = samples.iter().fold((i32::MAX, i32::MIN), |a, (c, _)| (a.0.min(c.1), a.1.max(c.1)));
        Spread {
            dxmin,
            dymin,
            nx0: self.x0 + dxmin,
            ny0: self.y0 + dymin,
            nw: self.w + (dxmax - dxmin) as usize,
            nh: self.h + (dymax - dymin) as usize,
        }
    }

    /// Takes the moved and conditioned window, normalised and cropped; the mass before.
    fn replace(&mut self, x0: i32, y0: i32, w: usize, h: usize, p: Vec<f32>) -> f32 {
        *self = Belief { x0, y0, w, h, p };
        let mass = self.normalise();
        if mass > 0.0 {
            self.crop();
        }
        mass
    }

    /// Shrinks the window to the cells that still carry weight.
    fn crop(&mut self) {
        let max = self.p.iter().cloned().fold(0.0f32, f32::max);
        let floor = max * PRUNE_RELATIVE;
        let (mut xmin, mut xmax, mut ymin, mut ymax) = (usize::MAX, 0, usize::MAX, 0);
        for y in 0..self.h {
            for x in 0..self.w {
                if self.p[y * self.w + x] > floor {
                    xmin = xmin.min(x);
                    xmax = xmax.max(x);
                    ymin = ymin.min(y);
                    ymax = ymax.max(y);
                }
            }
        }
        if xmin == usize::MAX {
            return;
        }
        let (w, h) = (xmax - xmin + 1, ymax - ymin + 1);
        let mut p = Vec::with_capacity(w * h);
        for y in ymin..=ymax {
            p.extend_from_slice(&self.p[y * self.w + xmin..y * self.w + xmax + 1]);
        }
        *self = Belief { x0: self.x0 + xmin as i32, y0: self.y0 + ymin as i32, w, h, p };
    }

    /// p_e: the most probable current cell. Row by row, the centroid of the tied cells summed
    /// in integers (exactly the cell-by-cell f64 sum: every partial sum is an integer
    /// below 2⁵³), the nearest tied cell then by a second pass only when the centroid's own
    /// cell is not tied (ties in distance: the first in row order).
    pub fn estimate(&self) -> Option<Cell> {
        let max = max_of(&self.p);
        if max <= 0.0 {
            return None;
        }
        let tie = max * (1.0 - TIE_RELATIVE);
        let (mut sx, mut sy, mut n) = (0i64, 0i64, 0i64);
        for (y, row) in self.p.chunks(self.w).enumerate() {
            let (mut row_x, mut row_n) = (0i64, 0i64);
            for (x, &v) in row.iter().enumerate() {
                let hit = i64::from(v >= tie);
                row_x += hit * x as i64;
                row_n += hit;
            }
            sx += row_x + row_n * i64::from(self.x0);
            sy += row_n * (y as i64 + i64::from(self.y0));
            n += row_n;
        }
        let c = (sx as f64 / n as f64, sy as f64 / n as f64);
        // As Algorithm 1's GetPoint: the centroid itself when it is one of the tied cells.
        let rc = (c.0.round() as i32, c.1.round() as i32);
        if self.prob(rc) >= tie {
            return Some(rc);
        }
        let mut best: Option<(f64, Cell)> = None;
        for (y, row) in self.p.chunks(self.w).enumerate() {
            let cy = self.y0 + y as i32;
            let dy2 = (cy as f64 - c.1).powi(2);
            if best.is_some_and(|(d, _)| dy2 > d) {
                continue;
            }
            for (x, &v) in row.iter().enumerate() {
                if v >= tie {
                    let cell = (self.x0 + x as i32, cy);
                    let d = (cell.0 as f64 - c.0).powi(2) + dy2;
                    if best.is_none_or(|(bd, _)| d < bd) {
                        best = Some((d, cell));
                    }
                }
            }
        }
        best.map(|(_, cell)| cell)
    }

    /// Cells that still carry weight (the support of S_s).
    pub fn support_cells(&self) -> usize {
        let max = self.p.iter().cloned().fold(0.0f32, f32::max);
        let floor = max * PRUNE_RELATIVE;
        self.p.iter().filter(|&&v| v > floor && v > 0.0).count()
    }

    /// Probability of a current cell.
    pub fn prob(&self, c: Cell) -> f32 {
        let (x, y) = (c.0 - self.x0, c.1 - self.y0);
        if x < 0 || y < 0 || x as usize >= self.w || y as usize >= self.h {
            return 0.0;
        }
        self.p[y as usize * self.w + x as usize]
    }

    /// Window origin and size (cells), for plots.
    pub fn window(&self) -> (Cell, usize, usize) {
        ((self.x0, self.y0), self.w, self.h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The estimate as the definition reads: every tied cell, one by one.
    fn estimate_cell_by_cell(b: &Belief) -> Option<Cell> {
        let max = b.p.iter().cloned().fold(0.0f32, f32::max);
        if max <= 0.0 {
            return None;
        }
        let tie = max * (1.0 - TIE_RELATIVE);
        let tied: Vec<Cell> = (0..b.p.len())
            .filter(|&i| b.p[i] >= tie)
            .map(|i| (b.x0 + (i % b.w) as i32, b.y0 + (i / b.w) as i32))
            .collect();
        let n = tied.len() as f64;
        let c = (tied.iter().map(|t| t.0 as f64).sum::<f64>() / n, tied.iter().map(|t| t.1 as f64).sum::<f64>() / n);
        let rc = (c.0.round() as i32, c.1.round() as i32);
        if b.prob(rc) >= tie {
            return Some(rc);
        }
        tied.into_iter().min_by(|a, d| {
            let da = (a.0 as f64 - c.0).powi(2) + (a.1 as f64 - c.1).powi(2);
            let db = (d.0 as f64 - c.0).powi(2) + (d.1 as f64 - c.1).powi(2);
            da.total_cmp(&db)
        })
    }

    /// The row-wise (and threaded) update against the sample-by-sample definition: the same
    /// bits, on the bundled maps, from first-touch beliefs on every face and after a second
    /// move, with moves of every direction and length.
    #[test]
    fn the_row_wise_update_is_the_plain_one_bit_for_bit() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
        let mut rng = crate::rng::Rng::new(5);
        for name in ["audio_socket", "taskboard_probe", "taskboard_connector"] {
            let map = Map::load(root.join(format!("{name}.yaml"))).unwrap();
            for start in 0..map.regions.len() {
                let Some(b0) = Belief::uniform(&map.regions[start].cells, (0, 0)) else { continue };
                for case in 0..6 {
                    let mut fast = b0.clone();
                    let mut plain = b0.clone();
                    for _ in 0..2 {
                        let d = (rng.range(-150.0, 150.0), rng.range(-150.0, 150.0));
                        let (sigma, n) = (rng.range(0.0, 0.4), 1 + rng.below(30) as u32);
                        let face = rng.below(map.regions.len());
                        let a = fast.move_and_observe(&map, d, sigma, n, face);
                        let b = plain.move_and_observe_plain(&map, d, sigma, n, face);
                        assert_eq!(a.to_bits(), b.to_bits(), "{name} start {start} case {case}: mass");
                        assert_eq!(fast, plain, "{name} start {start} case {case}: belief");
                        if a <= 0.0 {
                            break;
                        }
                    }
                }
            }
        }
    }

    /// Random windows (off-map origins, rings whose centroid is not tied, single peaks,
    /// all-zero): the row-wise estimate is the cell-by-cell one.
    #[test]
    fn the_row_wise_estimate_is_the_cell_by_cell_one() {
        let mut rng = crate::rng::Rng::new(12);
        for case in 0..400 {
            let (w, h) = (1 + rng.below(90), 1 + rng.below(70));
            let (x0, y0) = (rng.below(200) as i32 - 100, rng.below(200) as i32 - 100);
            let (cx, cy, r) = (rng.range(0.0, w as f64), rng.range(0.0, h as f64), rng.range(0.0, 30.0));
            let levels = 1 + rng.below(3);
            let p: Vec<f32> = (0..w * h)
                .map(|i| {
                    let (x, y) = ((i % w) as f64, (i / w) as f64);
                    let ring = ((x - cx).hypot(y - cy) - r).abs() < 2.0;
                    match case % 4 {
                        0 => f32::from(ring),
                        1 => (rng.below(levels + 1)) as f32,
                        2 => f32::from(i == 0) * 0.5,
                        _ => 0.0,
                    }
                })
                .collect();
            let b = Belief { x0, y0, w, h, p };
            assert_eq!(b.estimate(), estimate_cell_by_cell(&b), "case {case}: {w}x{h} at ({x0}, {y0})");
        }
    }
}
