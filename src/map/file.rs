//! The map file format (`maps/*.yaml`, SPEC.md) and its validation.

use super::{CellSet, Map, Region, RegionId, Shape};
use nalgebra::{Matrix3, Rotation3};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// Why a map did not load. Every variant names the file; field errors name the field.
#[derive(Debug, thiserror::Error)]
pub enum MapError {
    #[error("{file}: cannot read map file: {reason}")]
    Read { file: PathBuf, reason: String },
    /// YAML syntax, an unknown key, a missing key or a wrong type (serde names the field).
    #[error("{file}: {reason}")]
    Syntax { file: PathBuf, reason: String },
    #[error("{file}: field `{field}`: {reason}")]
    Field { file: PathBuf, field: String, reason: String },
    /// A path outside the directories maps may be read from.
    #[error(
        "{file}: no such map file under the map directories {dirs} (the node reads maps only there: parameters maps_dir, map_dirs)"
    )]
    NotAllowed { file: PathBuf, dirs: String },
    /// Loading ran past its time budget (a map too large or too complex to use).
    #[error(
        "{file}: loading the map took longer than its {limit_s} s budget (stopped while {stage}); use a coarser resolution or simpler shapes"
    )]
    OverBudget { file: PathBuf, limit_s: f64, stage: &'static str },
}

impl MapError {
    /// The field the error is about, when it is about one.
    pub fn field(&self) -> Option<&str> {
        match self {
            MapError::Field { field, .. } => Some(field),
            _ => None,
        }
    }
}

/// How long a map may take to load. The node loads maps off its event loop and gives each
/// a budget, so a map too large or too complex ends the goal INVALID_GOAL instead of holding
/// the node; everything else (bench, replay, tools) loads without one. The clock is the
/// caller's: `spent` says whether the budget is used up.
#[derive(Clone, Copy)]
pub struct LoadBudget<'a> {
    spent: Option<&'a dyn Fn() -> bool>,
    limit_s: f64,
}

impl<'a> LoadBudget<'a> {
    /// No limit.
    pub fn unlimited() -> LoadBudget<'static> {
        LoadBudget { spent: None, limit_s: f64::INFINITY }
    }

    /// A budget of `limit_s` seconds (named in the error), used up when `spent()` says so.
    pub fn new(limit_s: f64, spent: &'a dyn Fn() -> bool) -> LoadBudget<'a> {
        LoadBudget { spent: Some(spent), limit_s }
    }

    /// An error if the budget is spent, naming what was being done.
    pub(super) fn check(&self, file: &Path, stage: &'static str) -> Result<(), MapError> {
        match self.spent {
            Some(spent) if spent() => Err(MapError::OverBudget { file: file.into(), limit_s: self.limit_s, stage }),
            _ => Ok(()),
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct MapFile {
    name: String,
    resolution: f64,
    size: [f64; 2],
    goal: String,
    base_name: String,
    #[serde(default)]
    height_tolerance: Option<f64>,
    #[serde(default)]
    regions: Vec<RegionSpec>,
    #[serde(default)]
    height_image: Option<String>,
    #[serde(default)]
    height_scale: Option<f64>,
    /// Extension: the object's usual orientation in the robot frame (R₀, rows of the matrix).
    #[serde(default)]
    rotation: Option<[[f64; 3]; 3]>,
    /// Extension: free text (where dimensions come from, what was assumed).
    #[serde(default)]
    #[allow(dead_code)]
    description: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RegionSpec {
    name: String,
    height: f64,
    #[serde(default)]
    shape: Option<Shape>,
}

const DEFAULT_TOLERANCE_M: f64 = 0.001;
const MAX_CELLS_PER_SIDE: usize = 4096;
/// A map side longer than this is not an object on an FR3's table (m).
const MAX_SIZE_M: f64 = 2.0;
/// A face farther than this from the base plane is not either (m).
const MAX_HEIGHT_M: f64 = 1.0;

/// A map's source bytes: its YAML and the height image it names, if any. A bag carries these,
/// so a recorded map is the one that was in use, whatever happens to the files later.
#[derive(Debug, Clone, PartialEq)]
pub struct MapSources {
    /// Where the YAML was read from (names the map in errors; anchors the image path).
    pub path: PathBuf,
    pub yaml: String,
    /// The `height_image` file's bytes, when the YAML names one.
    pub image: Option<Vec<u8>>,
    /// The opening book's text, when one lies beside the map ([`super::book_path`]).
    pub book: Option<String>,
}

/// Largest map YAML read (bytes): a map is a few kB; anything much larger is not one.
pub const MAX_YAML_BYTES: u64 = 1 << 20;
/// Largest height image read (bytes): a 4096² 16-bit PNG, uncompressed, is 32 MiB.
pub const MAX_IMAGE_BYTES: u64 = 40 << 20;

/// A YAML error as the operator may see it: where it is and what was expected, with every
/// quoted piece of the file's text left out (a goal may name any file; its content must not
/// come back in the answer).
pub(super) fn without_content(e: &serde_yaml::Error) -> String {
    let text = e.to_string();
    let location = e.location().map_or(String::new(), |l| format!(" at line {} column {}", l.line(), l.column()));
    if text.contains("missing field `") {
        // The name is the schema's (a field the file lacks), not the file's text.
        let head = text.split(" at line ").next().unwrap_or("");
        return format!("not a valid map file: {head}{location}");
    }
    let (found, expected) = match text.find(", expected") {
        Some(i) => (&text[..i], &text[i..]),
        None => (text.as_str(), ""),
    };
    let mut out = String::new();
    let mut quote: Option<char> = None;
    for c in found.chars() {
        match quote {
            Some(q) if c == q => {
                out.push('…');
                out.push(c);
                quote = None;
            }
            Some(_) => {}
            None if matches!(c, '`' | '"' | '\'') => {
                out.push(c);
                quote = Some(c);
            }
            None => out.push(c),
        }
    }
    if quote.is_some() {
        out.push('…');
    }
    // A location inside `expected` (serde_yaml appends it) stays; the schema's names are ours.
    let expected = expected.split(" at line ").next().unwrap_or("");
    let out = out.split(" at line ").next().unwrap_or("").to_string();
    format!("not a valid map file: {out}{expected}{location}")
}

/// Reads at most `cap` bytes of a regular file: a FIFO, a device or anything larger than
/// `cap` is refused before it is read (so a goal cannot block the node or fill its memory).
pub fn read_capped(path: &Path, cap: u64) -> Result<Vec<u8>, String> {
    use std::io::Read as _;
    use std::os::unix::fs::OpenOptionsExt as _;
    let meta = std::fs::metadata(path).map_err(|e| e.to_string())?;
    if !meta.is_file() {
        return Err("not a regular file".into());
    }
    if meta.len() > cap {
        return Err(format!("{} bytes, more than the {cap} this file may have", meta.len()));
    }
    // Opened without blocking (O_NONBLOCK), and the opened file checked again: a FIFO swapped
    // in after the check above cannot block the node.
    const O_NONBLOCK: i32 = 0o4000;
    let file = std::fs::OpenOptions::new().read(true).custom_flags(O_NONBLOCK).open(path).map_err(|e| e.to_string())?;
    if !file.metadata().map_err(|e| e.to_string())?.is_file() {
        return Err("not a regular file".into());
    }
    let mut bytes = Vec::new();
    file.take(cap + 1).read_to_end(&mut bytes).map_err(|e| e.to_string())?;
    if bytes.len() as u64 > cap {
        return Err(format!("more than the {cap} bytes this file may have"));
    }
    Ok(bytes)
}

/// Just the `height_image` key, to know which file to read with the YAML.
#[derive(Deserialize)]
struct ImageRef {
    #[serde(default)]
    height_image: Option<String>,
}

impl MapSources {
    /// Reads the YAML at `path` and the height image it names (relative to the YAML).
    pub fn read(path: &Path) -> Result<MapSources, MapError> {
        let mut sources = MapSources::read_without_book(path)?;
        sources.book = read_book(path)?;
        Ok(sources)
    }

    /// [`MapSources::read`] without the opening book beside the map (to rebuild it).
    pub fn read_without_book(path: &Path) -> Result<MapSources, MapError> {
        let read_err = |reason: String| MapError::Read { file: path.into(), reason };
        let bytes = read_capped(path, MAX_YAML_BYTES).map_err(read_err)?;
        let yaml = String::from_utf8(bytes).map_err(|_| read_err("not UTF-8 text".into()))?;
        // A byte-order mark is not YAML content; without this serde reports a missing field.
        let yaml = yaml.strip_prefix('\u{feff}').map(str::to_string).unwrap_or(yaml);
        MapSources::with_image_from_disk(yaml, path)
    }

    /// `yaml` (as if read from `path`) with the height image it names read from disk.
    pub fn with_image_from_disk(yaml: String, path: &Path) -> Result<MapSources, MapError> {
        // Too deep to parse (and `parse` says so): no image is looked for.
        let named = check_nesting(&yaml).ok().and_then(|()| serde_yaml::from_str::<ImageRef>(&yaml).ok());
        let image = match named.and_then(|r| r.height_image) {
            None => None,
            Some(name) => {
                let dir = folder_of(path);
                let image_path = dir.join(&name);
                let field_err =
                    |reason: String| MapError::Field { file: path.into(), field: "height_image".into(), reason };
                // The image lies beside the YAML or below it: a map file cannot reach elsewhere.
                let inside = match (image_path.canonicalize(), dir.canonicalize()) {
                    (Ok(img), Ok(d)) => img.starts_with(d),
                    _ => false,
                };
                if !inside {
                    return Err(field_err(format!(
                        "`{name}`: not a readable file in the map's folder or below it (the image must lie there)"
                    )));
                }
                let bytes = read_capped(&image_path, MAX_IMAGE_BYTES)
                    .map_err(|e| field_err(format!("{}: cannot open image: {e}", image_path.display())))?;
                Some(bytes)
            }
        };
        Ok(MapSources { path: path.into(), yaml, image, book: None })
    }
}

/// The folder a file lies in (`.` for a bare file name).
pub(super) fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// The book beside the map at `path`, if there is one.
fn read_book(path: &Path) -> Result<Option<String>, MapError> {
    let file = super::book_path(path);
    let read_err = |reason: String| MapError::Read { file: file.clone(), reason: format!("opening book: {reason}") };
    match std::fs::symlink_metadata(&file) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(read_err(e.to_string())),
        Ok(_) => {}
    }
    // Beside the map or below its folder, as the height image: a link cannot reach elsewhere.
    // Read where it was checked to lie, not at a name a link could be swapped behind.
    let real = match (file.canonicalize(), folder_of(path).canonicalize()) {
        (Ok(f), Ok(d)) if f.starts_with(&d) => f,
        _ => return Err(read_err("not a readable file in the map's folder (a link out of it is not followed)".into())),
    };
    let bytes = read_capped(&real, super::MAX_BOOK_BYTES).map_err(read_err)?;
    String::from_utf8(bytes).map(Some).map_err(|_| read_err("not UTF-8 text".into()))
}

pub(super) fn load(path: &Path) -> Result<Map, MapError> {
    parse(&MapSources::read(path)?, LoadBudget::unlimited())
}

pub(super) fn parse(sources: &MapSources, budget: LoadBudget<'_>) -> Result<Map, MapError> {
    let mut map = parse_map(sources, budget)?;
    if let Some(text) = &sources.book {
        let file = super::book_path(&sources.path);
        map.book = Some(std::sync::Arc::new(super::Book::parse(text, &map, &file)?));
    }
    Ok(map)
}

fn parse_map(sources: &MapSources, budget: LoadBudget<'_>) -> Result<Map, MapError> {
    let (text, file) = (sources.yaml.as_str(), sources.path.as_path());
    check_nesting(text)
        .map_err(|reason| MapError::Syntax { file: file.into(), reason: format!("not a valid map file: {reason}") })?;
    let spec: MapFile =
        serde_yaml::from_str(text).map_err(|e| MapError::Syntax { file: file.into(), reason: without_content(&e) })?;
    let err = |field: &str, reason: String| MapError::Field { file: file.into(), field: field.into(), reason };

    if !(spec.resolution.is_finite() && spec.resolution > 0.0) {
        return Err(err(
            "resolution",
            format!("must be a positive number of metres per cell, got {}", spec.resolution),
        ));
    }
    let mut cells = [0usize; 2];
    for (i, &s) in spec.size.iter().enumerate() {
        if !(s.is_finite() && s > 0.0 && s <= MAX_SIZE_M) {
            return Err(err(
                &format!("size[{i}]"),
                format!("must be a positive length of at most {MAX_SIZE_M} m (an FR3 reaches 0.855 m), got {s}"),
            ));
        }
        let n = (s / spec.resolution).round();
        if n < 1.0 || n > MAX_CELLS_PER_SIDE as f64 {
            return Err(err(
                &format!("size[{i}]"),
                format!("{s} m at {} m/cell gives {n} cells; allowed 1..={MAX_CELLS_PER_SIDE}", spec.resolution),
            ));
        }
        cells[i] = n as usize;
    }
    let tolerance = spec.height_tolerance.unwrap_or(DEFAULT_TOLERANCE_M);
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(err("height_tolerance", format!("must be a positive height in metres, got {tolerance}")));
    }
    let base_from_map = match spec.rotation {
        None => None,
        Some(rows) => Some(rotation_from_rows(rows).map_err(|reason| err("rotation", reason))?),
    };

    let (w, h) = (cells[0], cells[1]);
    let painted = match &spec.height_image {
        None => paint_shapes(&spec, w, h, tolerance, &err, &|| budget.check(file, "painting the regions"))?,
        Some(image) => levels_from_image(&spec, image, sources.image.as_deref(), file, w, h, tolerance, &err)?,
    };
    budget.check(file, "reading the height image")?;
    assemble(spec, painted, w, h, tolerance, base_from_map, file, &err, &|| budget.check(file, "building the regions"))
}

/// Faces before grouping into the map: (name, height, cells), and each cell's face index.
struct Painted {
    faces: Vec<(String, f64)>,
    labels: Vec<usize>,
}

fn paint_shapes(
    spec: &MapFile,
    w: usize,
    h: usize,
    tolerance: f64,
    err: &dyn Fn(&str, String) -> MapError,
    in_budget: &dyn Fn() -> Result<(), MapError>,
) -> Result<Painted, MapError> {
    if spec.height_scale.is_some() {
        return Err(err("height_scale", "only meaningful together with height_image".into()));
    }
    // Face 0 is the base plane. Each name is one face; names must have distinct heights.
    let mut faces: Vec<(String, f64)> = vec![(spec.base_name.clone(), 0.0)];
    let mut face_of_region = Vec::with_capacity(spec.regions.len());
    for (i, r) in spec.regions.iter().enumerate() {
        let field = |f: &str| format!("regions[{i}].{f}");
        if !(r.height.is_finite() && r.height.abs() <= MAX_HEIGHT_M) {
            return Err(err(
                &field("height"),
                format!("must be a finite height within ±{MAX_HEIGHT_M} m of the base plane, got {}", r.height),
            ));
        }
        let shape = r
            .shape
            .as_ref()
            .ok_or_else(|| err(&field("shape"), "missing: every region needs a shape (or use height_image)".into()))?;
        shape.check().map_err(|(sub, reason)| err(&field(&format!("shape.{sub}")), reason))?;
        face_of_region.push(
            face_index(&mut faces, &r.name, r.height, tolerance).map_err(|reason| err(&field("height"), reason))?,
        );
    }
    let mut labels = vec![0usize; w * h];
    for (r, &face) in spec.regions.iter().zip(&face_of_region) {
        let Some(shape) = &r.shape else { continue };
        for y in 0..h {
            in_budget()?;
            let cy = (y as f64 + 0.5) * spec.resolution;
            shape.paint_row(cy, spec.resolution, &mut labels[y * w..(y + 1) * w], face);
        }
    }
    Ok(Painted { faces, labels })
}

/// The face for `name` at `height`: an existing one of that name (same height), or a new one
/// whose height does not clash with another name's.
fn face_index(faces: &mut Vec<(String, f64)>, name: &str, height: f64, tolerance: f64) -> Result<usize, String> {
    if let Some(i) = faces.iter().position(|(n, _)| n == name) {
        let h0 = faces[i].1;
        if (h0 - height).abs() > 1e-12 {
            return Err(format!(
                "`{name}` is already defined at height {h0} m; one name is one face height, got {height} m"
            ));
        }
        return Ok(i);
    }
    if let Some((other, h0)) = faces.iter().find(|(_, h0)| (h0 - height).abs() <= tolerance) {
        return Err(format!(
            "`{name}` at {height} m clashes with `{other}` at {h0} m: faces closer than height_tolerance ({tolerance} m) cannot be told apart by touch; give them one name or separate their heights"
        ));
    }
    faces.push((name.to_string(), height));
    Ok(faces.len() - 1)
}

#[allow(clippy::too_many_arguments)]
fn levels_from_image(
    spec: &MapFile,
    image: &str,
    bytes: Option<&[u8]>,
    file: &Path,
    w: usize,
    h: usize,
    tolerance: f64,
    err: &dyn Fn(&str, String) -> MapError,
) -> Result<Painted, MapError> {
    let scale = spec.height_scale.ok_or_else(|| {
        err("height_scale", "missing: height_image needs height_scale (metres per grey level)".into())
    })?;
    if !(scale.is_finite() && scale > 0.0) {
        return Err(err("height_scale", format!("must be positive metres per grey level, got {scale}")));
    }
    let path = file.parent().unwrap_or(Path::new(".")).join(image);
    let bytes =
        bytes.ok_or_else(|| err("height_image", format!("{}: the image's bytes were not given", path.display())))?;
    let grey =
        read_grey_png(bytes, w, h).map_err(|reason| err("height_image", format!("{}: {reason}", path.display())))?;

    // Distinct grey levels, grouped while within tolerance of the group's lowest level.
    let mut levels: Vec<u32> = grey.clone();
    levels.sort_unstable();
    levels.dedup();
    let mut groups: Vec<(u32, u32)> = Vec::new(); // inclusive grey ranges
    for &g in &levels {
        match groups.last_mut() {
            Some((lo, hi)) if (g - *lo) as f64 * scale <= tolerance => *hi = g,
            _ => groups.push((g, g)),
        }
    }
    // Group heights: cell-weighted mean; labels from the spec's `regions` (name + height).
    let mut sums = vec![(0.0f64, 0usize); groups.len()];
    let group_of = |g: u32| groups.partition_point(|&(_, hi)| hi < g);
    let mut labels: Vec<usize> = grey.iter().map(|&g| group_of(g)).collect();
    for (&g, &k) in grey.iter().zip(&labels) {
        sums[k].0 += g as f64 * scale;
        sums[k].1 += 1;
    }
    let mut faces: Vec<(String, f64)> = sums.iter().map(|&(s, n)| (String::new(), s / n as f64)).collect();
    if let Some((_, h)) = faces.iter().find(|(_, h)| h.abs() > MAX_HEIGHT_M) {
        return Err(err(
            "height_scale",
            format!(
                "gives a face {h} m above the base plane; at most {MAX_HEIGHT_M} m (check the metres per grey level)"
            ),
        ));
    }
    for (i, r) in spec.regions.iter().enumerate() {
        if r.shape.is_some() {
            return Err(err(
                &format!("regions[{i}].shape"),
                "shapes cannot be combined with height_image; a region entry only names a height level".into(),
            ));
        }
        let k = faces.iter().position(|(_, fh)| (fh - r.height).abs() <= tolerance).ok_or_else(|| {
            err(
                &format!("regions[{i}].height"),
                format!("no height level of the image lies within {tolerance} m of {} m", r.height),
            )
        })?;
        if !faces[k].0.is_empty() {
            return Err(err(
                &format!("regions[{i}].name"),
                format!("`{}` names the same height level as `{}`", r.name, faces[k].0),
            ));
        }
        faces[k].0 = r.name.clone();
    }
    // The base plane (height 0) is a face even where no pixel is at 0.
    match faces.iter().position(|(_, fh)| fh.abs() <= tolerance) {
        Some(k) if faces[k].0.is_empty() || faces[k].0 == spec.base_name => faces[k].0 = spec.base_name.clone(),
        Some(k) => return Err(err("base_name", format!("the level at 0 m is named `{}`", faces[k].0))),
        None => {
            faces.push((spec.base_name.clone(), 0.0));
        }
    }
    for (name, fh) in faces.iter_mut() {
        if name.is_empty() {
            *name = format!("level_{:.2}mm", *fh * 1000.0);
        }
    }
    // Put the base face first, as paint_shapes does.
    let base = faces.iter().position(|(n, _)| n == &spec.base_name).unwrap_or(0);
    faces.swap(0, base);
    for l in labels.iter_mut() {
        if *l == base {
            *l = 0;
        } else if *l == 0 {
            *l = base;
        }
    }
    Ok(Painted { faces, labels })
}

fn read_grey_png(bytes: &[u8], w: usize, h: usize) -> Result<Vec<u32>, String> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder.read_info().map_err(|e| format!("not a readable PNG: {e}"))?;
    // The header's size first: nothing is allocated for an image of the wrong size.
    let (iw, ih) = (reader.info().width as usize, reader.info().height as usize);
    if (iw, ih) != (w, h) {
        return Err(format!("image is {iw}x{ih} pixels but size/resolution give {w}x{h} cells"));
    }
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).map_err(|e| format!("not a readable PNG: {e}"))?;
    if info.color_type != png::ColorType::Grayscale {
        return Err(format!("must be greyscale, is {:?}", info.color_type));
    }
    if (info.width as usize, info.height as usize) != (w, h) {
        return Err(format!("image is {}x{} pixels but size/resolution give {w}x{h} cells", info.width, info.height));
    }
    let data = &buf[..info.buffer_size()];
    match info.bit_depth {
        png::BitDepth::Sixteen => Ok(data.chunks_exact(2).map(|b| u16::from_be_bytes([b[0], b[1]]) as u32).collect()),
        png::BitDepth::Eight => Ok(data.iter().map(|&b| b as u32).collect()),
        d => Err(format!("bit depth {d:?} not supported; use 16-bit (or 8-bit) greyscale")),
    }
}

#[allow(clippy::too_many_arguments)]
fn assemble(
    spec: MapFile,
    painted: Painted,
    w: usize,
    h: usize,
    tolerance: f64,
    base_from_map: Option<Rotation3<f64>>,
    file: &Path,
    err: &dyn Fn(&str, String) -> MapError,
    in_budget: &dyn Fn() -> Result<(), MapError>,
) -> Result<Map, MapError> {
    // Regions sorted by height; face 0 (base) keeps its name.
    let mut order: Vec<usize> = (0..painted.faces.len()).collect();
    order.sort_by(|&a, &b| painted.faces[a].1.total_cmp(&painted.faces[b].1));
    let mut id_of_face = vec![0; painted.faces.len()];
    for (id, &f) in order.iter().enumerate() {
        id_of_face[f] = id;
    }
    let labels: Vec<RegionId> = painted.labels.iter().map(|&f| id_of_face[f]).collect();
    let base = id_of_face[0];
    let regions: Vec<Region> = order
        .iter()
        .map(|&f| {
            in_budget()?;
            let id = id_of_face[f];
            Ok(Region {
                name: painted.faces[f].0.clone(),
                height_m: painted.faces[f].1,
                cells: CellSet::from_fn(w, h, id == base, |x, y| labels[y * w + x] == id).indexed(),
            })
        })
        .collect::<Result<_, MapError>>()?;
    let goal = regions
        .iter()
        .position(|r| r.name == spec.goal)
        .ok_or_else(|| err("goal", format!("no region is named `{}`; regions: {}", spec.goal, names(&regions))))?;
    let goal_cells = &regions[goal].cells;
    let centroid = goal_cells.centroid().ok_or_else(|| {
        err("goal", format!("region `{}` covers no cell of the map (painted over, or outside the extent)", spec.goal))
    })?;
    let c = (centroid.0.round() as i32, centroid.1.round() as i32);
    let goal_cell = if goal_cells.contains(c) { c } else { goal_cells.closest_to(centroid).unwrap_or(c) };
    Ok(Map {
        name: spec.name,
        source: file.into(),
        resolution_m: spec.resolution,
        width: w,
        height: h,
        regions,
        labels,
        goal,
        base,
        goal_cell,
        height_tolerance_m: tolerance,
        base_from_map,
        symmetry: std::sync::OnceLock::new(),
        near: std::sync::OnceLock::new(),
        book: None,
    })
}

/// Deepest nesting of flow collections (`[`, `{`) and block sequences (`- ` runs) a map may
/// have; the bundled maps need 4. Checked before the YAML parser runs, which is quadratic in
/// the depth (100 000 levels took 36 s).
const MAX_NESTING: usize = 64;

/// An error if YAML `text` nests collections deeper than [`MAX_NESTING`] (maps, and the
/// params files a bag or an operator gives, are checked before serde_yaml sees them). It overestimates (a
/// bracket inside a plain scalar counts), which only matters for maps no one writes.
pub fn check_nesting(text: &str) -> Result<(), String> {
    let (mut flow, mut deepest) = (0usize, 0usize);
    for (n, line) in text.lines().enumerate() {
        let body = line.trim_start();
        // Block nesting: the indentation (one level per column at worst) and `- ` runs.
        let (mut dashes, mut run) = (0, 0);
        for token in body.split_whitespace() {
            run = if token == "-" { run + 1 } else { 0 };
            dashes = dashes.max(run);
        }
        let mut quote: Option<char> = None;
        for c in body.chars() {
            match (quote, c) {
                (Some(q), c) if c == q => quote = None,
                (Some(_), _) => {}
                (None, '#') => break,
                (None, '"' | '\'') => quote = Some(c),
                (None, '[' | '{') => {
                    flow += 1;
                    deepest = deepest.max(flow);
                }
                (None, ']' | '}') => flow = flow.saturating_sub(1),
                _ => {}
            }
        }
        deepest = deepest.max(dashes + (line.len() - body.len()) / 2);
        if deepest > MAX_NESTING {
            return Err(format!("collections nested deeper than {MAX_NESTING} levels at line {}", n + 1));
        }
    }
    Ok(())
}

fn names(regions: &[Region]) -> String {
    regions.iter().map(|r| format!("`{}`", r.name)).collect::<Vec<_>>().join(", ")
}

/// A rotation from its matrix rows, checked to be orthonormal with determinant +1.
pub fn rotation_from_rows(rows: [[f64; 3]; 3]) -> Result<Rotation3<f64>, String> {
    let m = Matrix3::from_fn(|r, c| rows[r][c]);
    if !m.iter().all(|v| v.is_finite()) {
        return Err("entries must be finite".into());
    }
    let off = (m.transpose() * m - Matrix3::identity()).abs().max();
    if off > 1e-6 || (m.determinant() - 1.0).abs() > 1e-6 {
        return Err(format!("not a rotation matrix (RᵀR − I off by {off:.2e}, det {:.4})", m.determinant()));
    }
    Ok(Rotation3::from_matrix_unchecked(m))
}
