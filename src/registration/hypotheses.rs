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
                vec![Hypothesis {
                    region0: r,
                    base_height_m: z0,
                    cells: map.regions[r].cells.clone().with_fill(false).indexed(),
                }]
            }
            None => map
                .regions
                .iter()
                .enumerate()
                .filter(|(_, r)| r.area_cells() > 0)
                .map(|(i, r)| Hypothesis {
                    region0: i,
                    base_height_m: z_first_m - r.height_m,
                    cells: r.cells.clone().with_fill(false).indexed(),
                })
                .collect(),
        };
        Some(Hypotheses { list })
    }

    /// Applies a touch at offset `delta` with normal height `z_m`; returns the cells left.
    pub fn observe(&mut self, map: &Map, delta: Cell, z_m: f64) -> usize {
        let mut left = Vec::with_capacity(self.list.len());
        for h in &mut self.list {
            left.push(match map.classify_height(z_m - h.base_height_m) {
                Some(r) => h.cells.retain_shifted(&map.regions[r].cells, delta),
                None => 0,
            });
        }
        let mut counts = left.iter();
        self.list.retain(|_| counts.next().is_some_and(|&n| n > 0));
        // Indexed again (a touch changes the sets): the next decision counts each against
        // every face many times, and skips the rows and words a set no longer holds.
        for h in &mut self.list {
            let cells = std::mem::replace(&mut h.cells, CellSet::empty(0, 0, false));
            h.cells = cells.indexed();
        }
        left.iter().sum()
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
        self.list.len() == 1
    }

    /// Whether every surviving hypothesis reads normal height `z_m` as the goal face.
    pub fn all_read_goal(&self, map: &Map, z_m: f64) -> bool {
        !self.list.is_empty() && self.list.iter().all(|h| map.classify_height(z_m - h.base_height_m) == Some(map.goal))
    }

    /// The base height if resolved, else the one with most cells.
    pub fn best_base_height(&self) -> Option<f64> {
        self.list.iter().max_by_key(|h| h.cells.count()).map(|h| h.base_height_m)
    }

    /// All candidate cells of all hypotheses.
    pub fn union(&self, map: &Map) -> CellSet {
        let mut u = CellSet::empty(map.width, map.height, false);
        for h in &self.list {
            u.union_with(&h.cells);
        }
        u
    }
}
