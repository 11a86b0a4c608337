//! Deterministic elimination over region hypotheses (Alg. 1 and Alg. 2 in one structure).
//!
//! A hypothesis says "the first touch hit region `region0`, so the base plane lies at
//! `base_height_m`" and carries the cells `p₀` of the map where the first touch may have
//! landed. With a known base height there is one hypothesis; with an unknown one (Alg. 2)
//! there is one per region. Each touch at offset `Δ` (map cells, relative to the first touch)
//! with measured height `z` keeps, in every hypothesis, the cells with `p₀ + Δ` in the region
//! that `z` indicates under that hypothesis's base height (Eqs. 3 and 8); hypotheses left
//! with no cell are dropped. Tracking `p₀` with the cumulative offset, rather than the
//! current position with the last step, makes the sets nested: `S(k+1) ⊆ S(k)`, and the true
//! `p₀` is never eliminated by exact touches (the paper's appendix).

use crate::map::{Cell, CellSet, Map, RegionId};

/// One explanation of the first touch.
#[derive(Debug, Clone)]
pub struct Hypothesis {
    pub region0: RegionId,
    /// Base-plane height along the map normal in the robot frame (z₀), under this hypothesis.
    pub base_height_m: f64,
    /// Cells where the first touch may have landed.
    pub cells: CellSet,
    /// The arm moves `scale ×` the commanded offset on the object (1: exactly; `robust`'s
    /// hypotheses of a displacement or map-scale error, [`super::robust`]).
    pub scale: f64,
    /// The object's yaw about the map normal against the given orientation (rad; 0 when it
    /// is known, [`super::yaw`]): a commanded offset δ lands at `R(−yaw)·δ` on the object.
    pub yaw: f64,
    /// Touches this hypothesis may still not fit: a cell a touch rules out passes to the
    /// hypothesis like this one with one fewer (0: ruled out for good).
    pub mismatches_left: u8,
    /// Prior weight, for the probe choice (1 unless `robust` says otherwise).
    pub weight: f64,
    /// A touch may land a cell off the face this hypothesis puts under it and still fit
    /// ([`Map::near_regions`]): the object is turned by a yaw off the hypotheses' grid, so
    /// its touches fall between cells.
    pub near: bool,
}

impl Hypothesis {
    /// Weight × cells: how much of the belief this hypothesis holds.
    pub fn mass(&self) -> f64 {
        self.weight * self.cells.count() as f64
    }

    /// An exact hypothesis (scale 1, no mismatch allowed, weight 1).
    pub fn exact(region0: RegionId, base_height_m: f64, cells: CellSet) -> Self {
        Hypothesis { region0, base_height_m, cells, scale: 1.0, yaw: 0.0, mismatches_left: 0, weight: 1.0, near: false }
    }

    /// Where a touch commanded at offset `delta` lands under this hypothesis, from its
    /// first touch (map cells).
    pub fn shift(&self, delta: Cell) -> Cell {
        if self.scale == 1.0 && self.yaw == 0.0 {
            return delta;
        }
        turned(delta, -self.yaw, |v| v * self.scale)
    }

    /// The commanded offset that puts map cell `target` under the probe when the first touch
    /// was at `from` (the inverse of [`Hypothesis::shift`], to the nearest cell).
    pub fn aim(&self, target: Cell, from: Cell) -> Cell {
        let d = (target.0 - from.0, target.1 - from.1);
        if self.scale == 1.0 && self.yaw == 0.0 {
            return d;
        }
        turned(d, self.yaw, |v| v / self.scale)
    }

    /// The cells where a touch fits face `r` under this hypothesis: the face's own, or
    /// grown by a cell when it forgives one ([`Hypothesis::near`]).
    pub fn face<'m>(&self, map: &'m Map, r: RegionId) -> &'m CellSet {
        if self.near {
            &map.near_regions()[r]
        } else {
            &map.regions[r].cells
        }
    }

    /// What tells this hypothesis from another one apart from its misses left.
    fn kind(&self) -> (RegionId, u64, u64) {
        (self.region0, self.scale.to_bits(), self.yaw.to_bits())
    }
}

/// `d` turned by `angle`, then each axis through `f`, to the nearest cell (no trigonometry
/// for angle 0: the scale alone, as exactly as without a turn).
fn turned(d: Cell, angle: f64, f: impl Fn(f64) -> f64) -> Cell {
    let (s, c) = if angle == 0.0 { (0.0, 1.0) } else { angle.sin_cos() };
    let (x, y) = (d.0 as f64, d.1 as f64);
    (f(c * x - s * y).round() as i32, f(s * x + c * y).round() as i32)
}

/// All surviving hypotheses.
#[derive(Debug, Clone)]
pub struct Hypotheses {
    pub list: Vec<Hypothesis>,
}

impl Hypotheses {
    /// After the first touch at normal height `z_first_m` (robot frame, along n).
    /// `known_base_m` = Some(z₀) gives Alg. 1's single hypothesis; None gives Alg. 2's N.
    /// Returns None when a known base height puts the touch on no face.
    pub fn after_first_touch(map: &Map, z_first_m: f64, known_base_m: Option<f64>) -> Option<Self> {
        let list = match known_base_m {
            Some(z0) => {
                let r = map.classify_height(z_first_m - z0)?;
                vec![Hypothesis::exact(r, z0, map.regions[r].cells.clone().with_fill(false).indexed())]
            }
            None => map
                .regions
                .iter()
                .enumerate()
                .filter(|(_, r)| r.area_cells() > 0)
                .map(|(i, r)| Hypothesis::exact(i, z_first_m - r.height_m, r.cells.clone().with_fill(false).indexed()))
                .collect(),
        };
        Some(Hypotheses { list })
    }

    /// Applies a touch at offset `delta` with normal height `z_m`; returns the cells left.
    /// A hypothesis with mismatches left passes the cells the touch rules out to its
    /// sibling with one fewer (the same first face, base height and scale), made if need be.
    pub fn observe(&mut self, map: &Map, delta: Cell, z_m: f64) -> usize {
        let mut left = Vec::with_capacity(self.list.len());
        let mut passed: Vec<(usize, CellSet)> = Vec::new();
        for (i, h) in self.list.iter_mut().enumerate() {
            let before = (h.mismatches_left > 0).then(|| h.cells.clone());
            let n = match map.classify_height(z_m - h.base_height_m) {
                Some(r) => {
                    let face = h.face(map, r);
                    h.cells.retain_shifted(face, h.shift(delta))
                }
                None => {
                    h.cells.intersect(&CellSet::empty(h.cells.width(), h.cells.height(), false));
                    0
                }
            };
            if let Some(mut lost) = before {
                lost.subtract(&h.cells);
                if !lost.is_empty() {
                    passed.push((i, lost));
                }
            }
            left.push(n);
        }
        for (i, lost) in passed {
            let h = &self.list[i];
            let key = (h.kind(), h.mismatches_left - 1);
            let n = lost.count();
            match self.list.iter().position(|s| (s.kind(), s.mismatches_left) == key) {
                Some(j) => {
                    self.list[j].cells.union_with(&lost);
                    left[j] = self.list[j].cells.count();
                }
                None => {
                    let sibling = Hypothesis {
                        cells: lost,
                        mismatches_left: key.1,
                        weight: h.weight * super::robust::MISMATCH_WEIGHT,
                        ..h.clone()
                    };
                    self.list.push(sibling);
                    left.push(n);
                }
            }
        }
        let mut counts = left.iter();
        self.list.retain(|_| counts.next().is_some_and(|&n| n > 0));
        // Indexed again (a touch changes the sets): the next decision counts each against
        // every face many times, and skips the rows and words a set no longer holds.
        for h in &mut self.list {
            let cells = std::mem::replace(&mut h.cells, CellSet::empty(0, 0, false));
            h.cells = cells.indexed();
        }
        self.count()
    }

    /// A touch that found no surface at all: consistent with no cell (the base plane is
    /// everywhere), so every hypothesis goes.
    pub fn observe_no_contact(&mut self) {
        self.list.clear();
    }

    pub fn count(&self) -> usize {
        self.list.iter().map(|h| h.cells.count()).sum()
    }

    pub fn is_empty(&self) -> bool {
        self.list.is_empty()
    }

    /// One base height left (Alg. 2 done).
    pub fn is_resolved(&self) -> bool {
        self.list.first().is_some_and(|a| self.list.iter().all(|h| h.base_height_m == a.base_height_m))
    }

    /// Whether the probe choice must weigh the hypotheses (some prior weight is not 1).
    pub fn weighted(&self) -> bool {
        self.list.iter().any(|h| h.weight != 1.0)
    }

    /// Whether every surviving hypothesis reads normal height `z_m` as the goal face.
    pub fn all_read_goal(&self, map: &Map, z_m: f64) -> bool {
        !self.list.is_empty() && self.list.iter().all(|h| map.classify_height(z_m - h.base_height_m) == Some(map.goal))
    }

    /// The base height if resolved, else that of the hypothesis with most mass.
    pub fn best_base_height(&self) -> Option<f64> {
        self.heaviest().map(|h| h.base_height_m)
    }

    /// The hypothesis of most mass (weight × cells; most cells when none is weighted, the
    /// last of equals): not one of `robust`'s unlikely scales because it holds as many cells.
    pub fn heaviest(&self) -> Option<&Hypothesis> {
        self.heaviest_index().map(|i| &self.list[i])
    }

    /// [`Hypotheses::heaviest`]'s index in the list.
    pub fn heaviest_index(&self) -> Option<usize> {
        (0..self.list.len()).max_by(|&a, &b| self.list[a].mass().total_cmp(&self.list[b].mass()))
    }

    /// All candidate cells of all hypotheses.
    pub fn union(&self, map: &Map) -> CellSet {
        self.union_where(map, |_| true)
    }

    fn union_where(&self, map: &Map, keep: impl Fn(&Hypothesis) -> bool) -> CellSet {
        let mut u = CellSet::empty(map.width, map.height, false);
        for h in self.list.iter().filter(|h| keep(h)) {
            u.union_with(&h.cells);
        }
        u
    }

    /// The placements left: the cells some hypothesis holds, summed over base heights (a cell
    /// held under several yaws or scales of one base height counts once, and once per base
    /// height as [`Hypotheses::count`] has it).
    pub fn placements(&self, map: &Map) -> usize {
        let mut heights: Vec<u64> = self.list.iter().map(|h| h.base_height_m.to_bits()).collect();
        heights.sort_unstable();
        heights.dedup();
        heights.iter().map(|&b| self.union_where(map, |h| h.base_height_m.to_bits() == b).count()).sum()
    }
}
