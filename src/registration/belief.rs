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

/// Relative weight below which a cell no longer widens the window.
const PRUNE_RELATIVE: f32 = 1e-12;
/// Cells within this factor of the maximum count as "most probable".
const TIE_RELATIVE: f32 = 1e-4;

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
    pub fn move_and_observe(&mut self, map: &Map, d: (f64, f64), sigma_d: f64, n_d: u32, touched: RegionId) -> f32 {
        let samples = Self::displacement_samples(d, sigma_d, n_d);
        let (dxmin, dxmax) = samples.iter().fold((i32::MAX, i32::MIN), |a, (c, _)| (a.0.min(c.0), a.1.max(c.0)));
        let (dymin, dymax) = samples.iter().fold((i32::MAX, i32::MIN), |a, (c, _)| (a.0.min(c.1), a.1.max(c.1)));
        let (nx0, ny0) = (self.x0 + dxmin, self.y0 + dymin);
        let nw = self.w + (dxmax - dxmin) as usize;
        let nh = self.h + (dymax - dymin) as usize;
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
        *self = Belief { x0: nx0, y0: ny0, w: nw, h: nh, p: next };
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

    /// p_e: the most probable current cell.
    pub fn estimate(&self) -> Option<Cell> {
        let max = self.p.iter().cloned().fold(0.0f32, f32::max);
        if max <= 0.0 {
            return None;
        }
        let tie = max * (1.0 - TIE_RELATIVE);
        let tied = || {
            self.p
                .iter()
                .enumerate()
                .filter(move |(_, &v)| v >= tie)
                .map(|(i, _)| (self.x0 + (i % self.w) as i32, self.y0 + (i / self.w) as i32))
        };
        let (mut sx, mut sy, mut n) = (0.0, 0.0, 0usize);
        for (x, y) in tied() {
            sx += x as f64;
            sy += y as f64;
            n += 1;
        }
        let c = (sx / n as f64, sy / n as f64);
        // As Algorithm 1's GetPoint: the centroid itself when it is one of the tied cells.
        let rc = (c.0.round() as i32, c.1.round() as i32);
        if self.prob(rc) >= tie {
            return Some(rc);
        }
        tied().min_by(|a, b| {
            let da = (a.0 as f64 - c.0).powi(2) + (a.1 as f64 - c.1).powi(2);
            let db = (b.0 as f64 - c.0).powi(2) + (b.1 as f64 - c.1).powi(2);
            da.total_cmp(&db)
        })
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
