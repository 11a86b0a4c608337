//! Where a goal's map comes from: files on the node ([`FileMaps`]), the bag on replay
//! ([`FixedMap`]). The driver asks through [`MapSource`] and keeps the map's source bytes,
//! so the bag records the map that is in use.

use crate::map::{LoadBudget, Map, MapError, MapSources};
use crate::params::NodeParams;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// A loaded map and the bytes it was parsed from.
#[derive(Debug, Clone)]
pub struct LoadedMap {
    pub map: Arc<Map>,
    pub sources: Arc<MapSources>,
}

impl LoadedMap {
    /// Parses `sources`.
    pub fn parse(sources: MapSources) -> Result<LoadedMap, MapError> {
        LoadedMap::parse_within(sources, LoadBudget::unlimited())
    }

    /// Parses `sources` within `budget`.
    pub fn parse_within(sources: MapSources, budget: LoadBudget<'_>) -> Result<LoadedMap, MapError> {
        let map = Map::from_sources_within(&sources, budget)?;
        Ok(LoadedMap { map: Arc::new(map), sources: Arc::new(sources) })
    }
}

/// Gives the map a goal names: a bundled name (file stem in `maps_dir`) or a path.
pub trait MapSource: Send {
    fn load(&mut self, name: &str, params: &NodeParams) -> Result<LoadedMap, MapError>;
}

/// Maps read from files, each parsed once per node (by resolved path). A goal's `map` is
/// untrusted: only regular files under `maps_dir` or a `map_dirs` entry, symlinks resolved,
/// and of a map's size are read (see [`crate::map::MapSources::read`]).
#[derive(Default)]
pub struct FileMaps {
    loaded: HashMap<PathBuf, LoadedMap>,
    /// A failed [`FileMaps::preload`], given to the next `load` of that name.
    failed: Option<(String, MapError)>,
}

impl FileMaps {
    /// Loads `name` within `budget`, ahead of the goal that names it: a success is kept (the
    /// goal's `load` finds it), a failure is given to the next `load` of that name.
    pub fn preload(&mut self, name: &str, params: &NodeParams, budget: LoadBudget<'_>) {
        self.failed = self.load_within(name, params, budget).err().map(|e| (name.to_string(), e));
    }

    fn load_within(&mut self, name: &str, params: &NodeParams, budget: LoadBudget<'_>) -> Result<LoadedMap, MapError> {
        let path = Map::resolve(name, Path::new(&params.maps_dir));
        let real = allowed_path(&path, params)?;
        if let Some(m) = self.loaded.get(&real) {
            return Ok(m.clone());
        }
        // Read what was checked (the resolved path), not the name a link could be swapped behind.
        let loaded = LoadedMap::parse_within(MapSources::read(&real)?, budget)?;
        self.loaded.insert(real, loaded.clone());
        Ok(loaded)
    }
}

impl MapSource for FileMaps {
    fn load(&mut self, name: &str, params: &NodeParams) -> Result<LoadedMap, MapError> {
        match self.failed.take() {
            Some((n, e)) if n == name => Err(e),
            _ => self.load_within(name, params, LoadBudget::unlimited()),
        }
    }
}

/// [`FileMaps`] shared between the driver (which asks for a goal's map) and the node (which
/// preloads it off the event loop, so a large map cannot hold the inputs up).
#[derive(Clone, Default)]
pub struct SharedMaps(pub Arc<Mutex<FileMaps>>);

impl SharedMaps {
    fn lock(&self) -> std::sync::MutexGuard<'_, FileMaps> {
        self.0.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// [`FileMaps::preload`] (blocking: call it off the event loop).
    pub fn preload(&self, name: &str, params: &NodeParams, budget: LoadBudget<'_>) {
        self.lock().preload(name, params, budget)
    }
}

impl MapSource for SharedMaps {
    fn load(&mut self, name: &str, params: &NodeParams) -> Result<LoadedMap, MapError> {
        self.lock().load(name, params)
    }
}

/// One map whatever the goal names (a bag's recorded map).
pub struct FixedMap(pub LoadedMap);

impl MapSource for FixedMap {
    fn load(&mut self, _name: &str, _params: &NodeParams) -> Result<LoadedMap, MapError> {
        Ok(self.0.clone())
    }
}

/// `path` with symlinks resolved, if it lies under `maps_dir` or a `map_dirs` entry.
fn allowed_path(path: &Path, params: &NodeParams) -> Result<PathBuf, MapError> {
    let dirs: Vec<PathBuf> = std::iter::once(&params.maps_dir)
        .chain(&params.map_dirs)
        .filter_map(|d| Path::new(d).canonicalize().ok())
        .collect();
    // One answer for a missing file and a file outside: the reply must not tell which paths exist.
    match path.canonicalize() {
        Ok(real) if dirs.iter().any(|d| real.starts_with(d)) => Ok(real),
        _ => {
            let shown: Vec<String> = dirs.iter().map(|d| d.display().to_string()).collect();
            Err(MapError::NotAllowed { file: path.into(), dirs: format!("[{}]", shown.join(", ")) })
        }
    }
}
