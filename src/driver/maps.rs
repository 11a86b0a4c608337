//! Where a goal's map comes from: files on the node ([`FileMaps`]), the bag on replay
//! ([`FixedMap`]). The driver asks through [`MapSource`] and keeps the map's source bytes,
//! so the bag records the map that is in use.

use crate::map::{Map, MapError, MapSources};
use crate::params::NodeParams;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A loaded map and the bytes it was parsed from.
#[derive(Debug, Clone)]
pub struct LoadedMap {
    pub map: Arc<Map>,
    pub sources: Arc<MapSources>,
}

impl LoadedMap {
    /// Parses `sources`.
    pub fn parse(sources: MapSources) -> Result<LoadedMap, MapError> {
        let map = Map::from_sources(&sources)?;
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
}

impl MapSource for FileMaps {
    fn load(&mut self, name: &str, params: &NodeParams) -> Result<LoadedMap, MapError> {
        let path = Map::resolve(name, Path::new(&params.maps_dir));
        let real = allowed_path(&path, params)?;
        if let Some(m) = self.loaded.get(&real) {
            return Ok(m.clone());
        }
        // Read what was checked (the resolved path), not the name a link could be swapped behind.
        let loaded = LoadedMap::parse(MapSources::read(&real)?)?;
        self.loaded.insert(real, loaded.clone());
        Ok(loaded)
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
