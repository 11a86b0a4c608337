//! Where a goal's map comes from: files on the node ([`FileMaps`]), the bag on replay
//! ([`FixedMap`]). The driver asks through [`MapSource`] and keeps the map's source bytes,
//! so the bag records the map that is in use.

use crate::map::{Map, MapError, MapSources};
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
    fn load(&mut self, name: &str, maps_dir: &str) -> Result<LoadedMap, MapError>;
}

/// Maps read from files, each parsed once per node (by resolved path).
#[derive(Default)]
pub struct FileMaps {
    loaded: HashMap<PathBuf, LoadedMap>,
}

impl MapSource for FileMaps {
    fn load(&mut self, name: &str, maps_dir: &str) -> Result<LoadedMap, MapError> {
        let path = Map::resolve(name, Path::new(maps_dir));
        if let Some(m) = self.loaded.get(&path) {
            return Ok(m.clone());
        }
        let loaded = LoadedMap::parse(MapSources::read(&path)?)?;
        self.loaded.insert(path, loaded.clone());
        Ok(loaded)
    }
}

/// One map whatever the goal names (a bag's recorded map).
pub struct FixedMap(pub LoadedMap);

impl MapSource for FixedMap {
    fn load(&mut self, _name: &str, _maps_dir: &str) -> Result<LoadedMap, MapError> {
        Ok(self.0.clone())
    }
}
