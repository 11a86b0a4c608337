//! The probabilistic belief's grid ([`super::Belief`]): how fine it may be and how many
//! cells it may hold ([`BeliefGrid`]), and a face's share of each of its cells, counted
//! from the map's bits ([`shares`]) or cached per face and scale on a grid aligned with the
//! map ([`Coverage`]).

use crate::map::{CellSet, Map, RegionId};

/// One face's share of every belief cell of a coarse grid aligned with the map (cell
/// `(X, Y)` is map cells `[sX, sX + s) × [sY, sY + s)`), the outside at the face's fill.
#[derive(Debug, Clone)]
pub(super) struct Coverage {
    pub(super) region: RegionId,
    pub(super) scale: i32,
    w: usize,
    h: usize,
    fill: f32,
    share: Vec<f32>,
}

impl Coverage {
    pub(super) fn new(map: &Map, region: RegionId, scale: i32) -> Self {
        let set = &map.regions[region].cells;
        let s = scale as usize;
        let (w, h) = (map.width.div_ceil(s), map.height.div_ceil(s));
        let mut share = vec![0f32; w * h];
        let mut counts = Vec::new();
        for (y, row) in share.chunks_mut(w.max(1)).enumerate() {
            shares(set, 0, (y * s) as i32, w, s, &mut counts, row);
        }
        // Off the grid every bit reads as the set's fill value.
        let fill = (set.bits_from(0, -1) & 1) as f32;
        Coverage { region, scale, w, h, fill, share }
    }

    /// The shares of the `out.len()` cells from coarse cell `(x, y)`; false when all are 0.
    pub(super) fn row(&self, x: i32, y: i32, out: &mut [f32]) -> bool {
        if y < 0 || y as usize >= self.h {
            out.fill(self.fill);
            return self.fill > 0.0;
        }
        let src = &self.share[y as usize * self.w..(y as usize + 1) * self.w];
        let (a, b) =
            ((-x).clamp(0, out.len() as i32) as usize, (self.w as i32 - x).clamp(0, out.len() as i32) as usize);
        out[..a].fill(self.fill);
        if a < b {
            out[a..b].copy_from_slice(&src[(x + a as i32) as usize..(x + b as i32) as usize]);
        }
        out[b.max(a)..].fill(self.fill);
        (self.fill > 0.0 && (a > 0 || b < out.len())) || out[a..b.max(a)].iter().any(|&v| v != 0.0)
    }
}

/// Adds, for `n` belief cells of `s` map cells each starting at map cell `(x, y)`, how many
/// of the `s` cells of row `y` lie in `set` (off the grid: its fill value).
fn add_counts(set: &CellSet, x: i32, y: i32, n: usize, s: usize, out: &mut [u32]) {
    if s >= 64 {
        for (i, o) in out.iter_mut().enumerate().take(n) {
            for k in 0..s / 64 {
                *o += set.bits_from(x + (i * s + 64 * k) as i32, y).count_ones();
            }
        }
        return;
    }
    let per = 64 / s;
    let mask = (1u64 << s) - 1;
    for (k, chunk) in out[..n].chunks_mut(per).enumerate() {
        let word = set.bits_from(x + 64 * k as i32, y);
        if word == 0 {
            continue;
        }
        if word == u64::MAX {
            chunk.iter_mut().for_each(|o| *o += s as u32);
            continue;
        }
        for (g, o) in chunk.iter_mut().enumerate() {
            *o += ((word >> (g * s)) & mask).count_ones();
        }
    }
}

/// The share of each of `n` belief cells (`s` × `s` map cells, the first at map cell
/// `(x, y)`) that lies in `set`, into `out`; false when every share is 0.
pub(super) fn shares(
    set: &CellSet,
    x: i32,
    y: i32,
    n: usize,
    s: usize,
    counts: &mut Vec<u32>,
    out: &mut [f32],
) -> bool {
    if s == 1 {
        let mut any = false;
        for (k, chunk) in out[..n].chunks_mut(64).enumerate() {
            let bits = set.bits_from(x + 64 * k as i32, y);
            any |= bits != 0;
            match bits {
                0 => chunk.fill(0.0),
                u64::MAX => chunk.fill(1.0),
                _ => chunk.iter_mut().enumerate().for_each(|(j, o)| *o = ((bits >> j) & 1) as f32),
            }
        }
        return any;
    }
    counts.clear();
    counts.resize(n, 0);
    for j in 0..s {
        add_counts(set, x, y + j as i32, n, s, counts);
    }
    let area = (s * s) as f32;
    let mut any = false;
    for (o, &c) in out.iter_mut().zip(counts.iter()) {
        any |= c != 0;
        *o = c as f32 / area;
    }
    any
}

/// The coarsest grid: 2¹⁵ map cells a side, so a cell's count of map cells (2³⁰) fits a u32.
pub(super) const MAX_SCALE: i32 = 1 << 15;

/// How fine a belief's grid may be and how many cells it may hold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeliefGrid {
    /// The finest scale (map cells per belief cell, a power of two).
    pub min_scale: i32,
    /// Most belief cells before the scale doubles.
    pub max_cells: usize,
}

impl BeliefGrid {
    /// Map cells, unbounded: the definition.
    pub const EXACT: BeliefGrid = BeliefGrid { min_scale: 1, max_cells: usize::MAX };

    /// For a map of `map_resolution_m`: belief cells no finer than `resolution_m` (the
    /// largest power of two of map cells within it; 1 when the map is coarser), at most
    /// `max_cells` of them.
    pub fn new(map_resolution_m: f64, resolution_m: f64, max_cells: usize) -> Self {
        let mut s = 1i32;
        while s < MAX_SCALE && (2 * s) as f64 * map_resolution_m <= resolution_m * (1.0 + 1e-9) {
            s *= 2;
        }
        BeliefGrid { min_scale: s, max_cells }
    }
}

/// The smallest power of two from `from` at which a `w` × `h` window (map cells) grown by
/// `grow` map cells along each axis fits in `budget` cells.
pub(super) fn scale_for(w: usize, h: usize, grow: (usize, usize), budget: usize, from: i32) -> i32 {
    let mut s = from.max(1) as usize;
    while s < MAX_SCALE as usize
        && (w.div_ceil(s) + grow.0.div_ceil(s)).saturating_mul(h.div_ceil(s) + grow.1.div_ceil(s)) > budget
    {
        s *= 2;
    }
    s as i32
}

#[cfg(test)]
mod tests {
    use super::super::tests::{bundled, MAPS};
    use super::*;

    /// A face's cached coverage on an aligned coarse grid reads as its shares counted from
    /// the map's bits, on and off the map, at every scale.
    #[test]
    fn cached_coverage_is_the_counted_shares() {
        let mut rng = crate::rng::Rng::new(8);
        for name in MAPS {
            let map = bundled(name);
            for region in 0..map.regions.len() {
                for s in [2usize, 4, 8, 64, 128] {
                    let cov = Coverage::new(&map, region, s as i32);
                    for _ in 0..40 {
                        let n = 1 + rng.below(600 / s + 3);
                        let x = rng.below(2 * map.width / s + 8) as i32 - (map.width / s) as i32 - 4;
                        let y = rng.below(2 * map.height / s + 8) as i32 - (map.height / s) as i32 - 4;
                        let (mut a, mut b, mut counts) = (vec![9f32; n], vec![7f32; n], Vec::new());
                        let any_a = cov.row(x, y, &mut a);
                        let any_b =
                            shares(&map.regions[region].cells, x * s as i32, y * s as i32, n, s, &mut counts, &mut b);
                        assert_eq!(a, b, "{name} region {region} scale {s} at ({x}, {y}) n {n}");
                        assert_eq!(any_a, any_b, "{name} region {region} scale {s} at ({x}, {y}) n {n}");
                    }
                }
            }
        }
    }
}
