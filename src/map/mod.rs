//! The prior map of the object: faces at distinct heights over an `x, y` grid.
//!
//! A map is loaded from the YAML format of `SPEC.md` ([`Map::load`]): shapes painted in order
//! or a 16-bit height image. Cells are grouped into [`Region`]s, one per height (faces closer
//! than `height_tolerance` are one region); the region named by `goal` is the target and its
//! centroid (or the goal cell closest to it) is the goal point p_g. Everything outside the
//! map's extent is the base plane.

mod book;
mod cellset;
mod file;
mod fnv;
mod shape;

pub use book::{book_path, Book, Built, Deep, BOOK_FORMAT, MAX_BOOK_BYTES};
pub use cellset::{set_sparse_shifts, Cell, CellSet};
pub use file::{
    check_nesting as check_yaml_nesting, read_capped, LoadBudget, MapError, MapSources, MAX_IMAGE_BYTES, MAX_YAML_BYTES,
};
pub use fnv::Fnv;
pub use shape::Shape;

use nalgebra::{Rotation3, Vector2};
use std::path::{Path, PathBuf};

/// Index of a region in [`Map::regions`].
pub type RegionId = usize;

/// One face height of the object: all cells at that height (possibly disjoint patches).
#[derive(Debug, Clone)]
pub struct Region {
    pub name: String,
    /// Height above the base plane, along the map normal (metres).
    pub height_m: f64,
    /// The region's cells; off-grid cells read as members only for the base region.
    pub cells: CellSet,
}

impl Region {
    pub fn area_cells(&self) -> usize {
        self.cells.count()
    }
}

/// A validated map, ready for registration.
#[derive(Debug, Clone)]
pub struct Map {
    pub name: String,
    /// The file it was loaded from (or a label for maps built in code).
    pub source: PathBuf,
    /// Metres per cell.
    pub resolution_m: f64,
    /// Grid size in cells.
    pub width: usize,
    pub height: usize,
    /// Regions, sorted by height; ids index this vector.
    pub regions: Vec<Region>,
    /// Region id of every cell, row-major (`y * width + x`).
    pub labels: Vec<RegionId>,
    pub goal: RegionId,
    pub base: RegionId,
    /// p_g as a cell of the goal region.
    pub goal_cell: Cell,
    /// Two faces closer than this are one region; a touch is classified within it.
    pub height_tolerance_m: f64,
    /// The object's usual orientation in the robot frame (R₀), if the map file gives one.
    pub base_from_map: Option<Rotation3<f64>>,
    /// The map's rotational symmetry, worked out the first time a search asks
    /// (`registration::yaw::symmetry`).
    pub(crate) symmetry: std::sync::OnceLock<u32>,
    /// Every region grown by a cell ([`Map::near_regions`]), made the first time asked.
    pub(crate) near: std::sync::OnceLock<Vec<CellSet>>,
    /// The opening book read beside the map file ([`Book`]), checked against it.
    pub book: Option<std::sync::Arc<Book>>,
}

impl Map {
    /// Loads and validates a map file; errors name the file and the field.
    pub fn load(path: impl AsRef<Path>) -> Result<Map, MapError> {
        file::load(path.as_ref())
    }

    /// Parses a map from YAML text; `origin` names it in errors. A `height_image` is read
    /// from disk relative to `origin` (use [`Map::from_sources`] to give its bytes).
    pub fn from_yaml(text: &str, origin: &Path) -> Result<Map, MapError> {
        file::parse(&MapSources::with_image_from_disk(text.into(), origin)?, LoadBudget::unlimited())
    }

    /// Parses a map from its source bytes (no file is read).
    pub fn from_sources(sources: &MapSources) -> Result<Map, MapError> {
        file::parse(sources, LoadBudget::unlimited())
    }

    /// [`Map::from_sources`] within a time budget ([`MapError::OverBudget`] past it).
    pub fn from_sources_within(sources: &MapSources, budget: LoadBudget<'_>) -> Result<Map, MapError> {
        file::parse(sources, budget)
    }

    /// Resolves a goal's `map` field: a bundled map name (file stem in `maps_dir`) or a path.
    pub fn resolve(name_or_path: &str, maps_dir: &Path) -> PathBuf {
        let p = Path::new(name_or_path);
        if name_or_path.ends_with(".yaml") || name_or_path.ends_with(".yml") || p.components().count() > 1 {
            p.to_path_buf()
        } else {
            maps_dir.join(format!("{name_or_path}.yaml"))
        }
    }

    /// Every region's cells grown by one cell (its 8 neighbours), indexed like
    /// `regions`: where a touch may land under a hypothesis off the grid by up to a cell
    /// (the object turned by a yaw between two of the hypotheses', [`crate::registration::yaw`]).
    /// Made once per map: about 10 ms for a 400² map of 7 faces.
    pub fn near_regions(&self) -> &[CellSet] {
        self.near.get_or_init(|| {
            self.regions
                .iter()
                .map(|r| {
                    let c = &r.cells;
                    CellSet::from_fn(self.width, self.height, c.contains((-1, -1)), |x, y| {
                        let (x, y) = (x as i32, y as i32);
                        (-1..=1).any(|dy| (-1..=1).any(|dx| c.contains((x + dx, y + dy))))
                    })
                    .indexed()
                })
                .collect()
        })
    }

    /// Region at a cell; off-grid cells are the base plane.
    pub fn region_at(&self, cell: Cell) -> RegionId {
        let (x, y) = cell;
        if x < 0 || y < 0 || x as usize >= self.width || y as usize >= self.height {
            self.base
        } else {
            self.labels[y as usize * self.width + x as usize]
        }
    }

    /// The cell holding a map-frame point (metres).
    pub fn cell_of(&self, p: Vector2<f64>) -> Cell {
        ((p.x / self.resolution_m).floor() as i32, (p.y / self.resolution_m).floor() as i32)
    }

    /// Centre of a cell, map frame (metres).
    pub fn cell_center(&self, c: Cell) -> Vector2<f64> {
        Vector2::new((c.0 as f64 + 0.5) * self.resolution_m, (c.1 as f64 + 0.5) * self.resolution_m)
    }

    /// Map extent in metres.
    pub fn size_m(&self) -> Vector2<f64> {
        Vector2::new(self.width as f64, self.height as f64) * self.resolution_m
    }

    /// Area of one cell (m²).
    pub fn cell_area_m2(&self) -> f64 {
        self.resolution_m * self.resolution_m
    }

    /// The region a measured height (above the base plane) belongs to: the nearest face
    /// within `height_tolerance`, or `None` when no face is that close.
    pub fn classify_height(&self, height_m: f64) -> Option<RegionId> {
        if !height_m.is_finite() {
            return None;
        }
        let (id, r) = self
            .regions
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1.height_m - height_m).abs().total_cmp(&(b.1.height_m - height_m).abs()))?;
        ((r.height_m - height_m).abs() <= self.height_tolerance_m).then_some(id)
    }

    /// Height of the highest face (m above the base plane).
    pub fn top_height_m(&self) -> f64 {
        self.regions.iter().map(|r| r.height_m).fold(0.0, f64::max)
    }

    /// Height of the lowest face (m above the base plane; ≤ 0).
    pub fn bottom_height_m(&self) -> f64 {
        self.regions.iter().map(|r| r.height_m).fold(0.0, f64::min)
    }

    pub fn goal_region(&self) -> &Region {
        &self.regions[self.goal]
    }

    /// A stable fingerprint of what a search sees of the map (grid, resolution, goal, base,
    /// every region's name, height, tolerance and cells): a book is checked against it.
    pub fn fingerprint(&self) -> u64 {
        let mut f = Fnv::new();
        for v in [self.width as u64, self.height as u64, self.goal as u64, self.base as u64] {
            f.u64(v);
        }
        f.u64(self.resolution_m.to_bits());
        f.u64(self.height_tolerance_m.to_bits());
        f.u64(self.goal_cell.0 as i64 as u64);
        f.u64(self.goal_cell.1 as i64 as u64);
        for r in &self.regions {
            f.bytes(r.name.as_bytes());
            f.u64(r.name.len() as u64);
            f.u64(r.height_m.to_bits());
            f.u64(r.cells.fingerprint());
        }
        f.finish()
    }
}

#[cfg(test)]
mod tests;
