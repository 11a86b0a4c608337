//! Loading the bundled maps, the height-image path, and one test per error class.

use super::*;
use std::path::Path;

fn bundled(name: &str) -> Map {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps").join(format!("{name}.yaml"));
    match Map::load(&path) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    }
}

fn parse(yaml: &str) -> Result<Map, MapError> {
    Map::from_yaml(yaml, Path::new("/tmp/test_map.yaml"))
}

const GOOD: &str = "
name: t
resolution: 0.001
size: [0.02, 0.01]
goal: hole
base_name: table
regions:
  - name: top
    height: 0.004
    shape: {rect: {min: [0.0, 0.0], max: [0.01, 0.01]}}
  - name: hole
    height: 0.002
    shape: {circle: {center: [0.005, 0.005], radius: 0.002}}
";

#[test]
fn audio_socket_has_the_spec_dimensions() {
    let m = bundled("audio_socket");
    assert_eq!((m.width, m.height, m.resolution_m), (400, 400, 0.0001));
    let by_name = |n: &str| m.regions.iter().find(|r| r.name == n).unwrap();
    assert_eq!(by_name("housing").height_m, 0.010);
    assert_eq!(by_name("hole").height_m, 0.005);
    assert_eq!(by_name("table").height_m, 0.0);
    let hole_mm2 = by_name("hole").area_cells() as f64 * 0.01;
    assert!((hole_mm2 - std::f64::consts::PI * 1.75 * 1.75).abs() < 0.3, "hole area {hole_mm2} mm²");
    let housing_mm2 = (by_name("housing").area_cells() + by_name("hole").area_cells()) as f64 * 0.01;
    assert!((housing_mm2 - std::f64::consts::PI * 100.0).abs() < 1.5, "housing {housing_mm2}");
    assert_eq!(m.goal_cell, (200, 200));
    assert_eq!(m.regions[m.goal].name, "hole");
    assert!(m.base_from_map.is_none());
    // Off the map is the table.
    assert_eq!(m.region_at((-5, 10)), m.base);
    assert_eq!(m.region_at((200, 200)), m.goal);
}

#[test]
fn taskboard_maps_load_with_their_rotation_and_goal() {
    let p = bundled("taskboard_probe");
    let r = p.base_from_map.expect("taskboard_probe gives R0");
    // Map z (the approach normal) is robot x; map x is robot y.
    assert!((r * nalgebra::Vector3::z() - nalgebra::Vector3::x()).norm() < 1e-12);
    assert!((r * nalgebra::Vector3::x() - nalgebra::Vector3::y()).norm() < 1e-12);
    let hole_mm2 = p.goal_region().area_cells() as f64 * 0.01;
    assert!((hole_mm2 - std::f64::consts::PI * 4.0).abs() < 0.3, "Ø4 mm hole, got {hole_mm2} mm²");
    assert_eq!(p.regions.len(), 7);
    let c = bundled("taskboard_connector");
    assert_eq!(c.regions[c.goal].name, "socket");
    assert!(c.goal_region().height_m < 0.0);
}

#[test]
fn regions_are_sorted_by_height_and_classified_within_tolerance() {
    let m = parse(GOOD).unwrap();
    let heights: Vec<f64> = m.regions.iter().map(|r| r.height_m).collect();
    assert_eq!(heights, vec![0.0, 0.002, 0.004]);
    assert_eq!(m.classify_height(0.0021), Some(m.goal));
    assert_eq!(m.classify_height(0.0052), None, "1.2 mm above the top face, beyond tolerance");
    assert_eq!(m.classify_height(f64::NAN), None);
    assert_eq!(m.cell_of(nalgebra::Vector2::new(0.0055, 0.0049)), (5, 4));
}

fn field_of(e: &MapError) -> String {
    match e {
        MapError::Field { field, file, .. } => {
            assert_eq!(file, Path::new("/tmp/test_map.yaml"));
            field.clone()
        }
        other => panic!("expected a field error, got {other}"),
    }
}

/// An unknown key is an error that says where it is and which keys are allowed, but does not
/// quote the file: a goal may name a file, and its text must not come back to the sender.
#[test]
fn unknown_key_is_an_error_saying_where_without_quoting_the_file() {
    let yaml = GOOD.replace("goal: hole", "goal: hole\ncolour: red");
    let line = yaml.lines().position(|l| l.starts_with("colour")).unwrap() + 1;
    let text = parse(&yaml).unwrap_err().to_string();
    assert!(text.contains("/tmp/test_map.yaml") && text.contains("unknown field"), "{text}");
    assert!(text.contains(&format!("line {line} ")) && text.contains("`resolution`"), "{text}");
    assert!(!text.contains("colour"), "{text}");
    let e = parse(&GOOD.replace("radius: 0.002", "radius: 0.002, radiu: 1")).unwrap_err();
    assert!(e.to_string().contains("unknown field") && !e.to_string().contains("radiu`"), "{e}");
}

#[test]
fn missing_goal_region_is_an_error_naming_goal() {
    let e = parse(&GOOD.replace("goal: hole", "goal: socket")).unwrap_err();
    assert_eq!(field_of(&e), "goal");
    assert!(e.to_string().contains("socket"));
    // A goal painted over entirely covers no cell.
    let over = format!(
        "{GOOD}  - name: top\n    height: 0.004\n    shape: {{rect: {{min: [0.0, 0.0], max: [0.02, 0.01]}}}}\n"
    );
    assert_eq!(field_of(&parse(&over).unwrap_err()), "goal");
    let missing = GOOD.replace("goal: hole\n", "");
    assert!(parse(&missing).unwrap_err().to_string().contains("goal"));
}

#[test]
fn clashing_heights_are_an_error_naming_the_region() {
    let e = parse(&GOOD.replace("height: 0.002", "height: 0.0035")).unwrap_err();
    assert_eq!(field_of(&e), "regions[1].height");
    assert!(e.to_string().contains("clashes with `top`"), "{e}");
    // Within tolerance of the base plane.
    let e = parse(&GOOD.replace("height: 0.002", "height: 0.0004")).unwrap_err();
    assert!(e.to_string().contains("`table`"), "{e}");
    // One name, two heights.
    let e = parse(&GOOD.replace("name: hole", "name: top")).unwrap_err();
    assert_eq!(field_of(&e), "regions[1].height");
}

#[test]
fn negative_size_and_bad_numbers_are_errors_naming_the_field() {
    assert_eq!(field_of(&parse(&GOOD.replace("size: [0.02, 0.01]", "size: [0.02, -0.01]")).unwrap_err()), "size[1]");
    assert_eq!(field_of(&parse(&GOOD.replace("resolution: 0.001", "resolution: 0")).unwrap_err()), "resolution");
    assert_eq!(
        field_of(&parse(&GOOD.replace("radius: 0.002", "radius: -1")).unwrap_err()),
        "regions[1].shape.circle.radius"
    );
    assert_eq!(field_of(&parse(&GOOD.replace("size: [0.02, 0.01]", "size: [100.0, 0.01]")).unwrap_err()), "size[0]");
    let rot = GOOD.replace("goal: hole", "goal: hole\nrotation: [[1, 0, 0], [0, 1, 0], [0, 0, 2]]");
    assert_eq!(field_of(&parse(&rot).unwrap_err()), "rotation");
}

#[test]
fn unreadable_files_and_images_are_errors_naming_them() {
    let e = Map::load("/nonexistent/map.yaml").unwrap_err();
    assert!(matches!(e, MapError::Read { .. }) && e.to_string().contains("/nonexistent/map.yaml"));
    let dir = tempfile::tempdir().unwrap();
    let yaml = "name: img\nresolution: 0.001\nsize: [0.004, 0.003]\ngoal: hole\nbase_name: table\nheight_image: h.png\nheight_scale: 0.0001\nregions:\n  - {name: hole, height: 0.002}\n";
    let path = dir.path().join("img.yaml");
    std::fs::write(&path, yaml).unwrap();
    // Missing image.
    let e = Map::load(&path).unwrap_err();
    assert_eq!(e.field(), Some("height_image"));
    assert!(e.to_string().contains("h.png"), "{e}");
    // Not a PNG.
    std::fs::write(dir.path().join("h.png"), b"not an image").unwrap();
    assert!(Map::load(&path).unwrap_err().to_string().contains("not a readable PNG"));
    // Wrong size.
    write_png16(&dir.path().join("h.png"), 5, 3, &[0; 15]);
    assert!(Map::load(&path).unwrap_err().to_string().contains("5x3"));
}

fn write_png16(path: &Path, w: u32, h: u32, grey: &[u16]) {
    let f = std::fs::File::create(path).unwrap();
    let mut enc = png::Encoder::new(std::io::BufWriter::new(f), w, h);
    enc.set_color(png::ColorType::Grayscale);
    enc.set_depth(png::BitDepth::Sixteen);
    let mut wr = enc.write_header().unwrap();
    let bytes: Vec<u8> = grey.iter().flat_map(|g| g.to_be_bytes()).collect();
    wr.write_image_data(&bytes).unwrap();
}

#[test]
fn a_16_bit_height_image_becomes_regions_by_height() {
    let dir = tempfile::tempdir().unwrap();
    // 4x3 cells: table (0), a face at 100 levels (10 mm) with scanner jitter of ±3 levels, a hole at 20 (2 mm).
    #[rustfmt::skip]
    let grey: [u16; 12] = [
        0, 100, 103, 0,
        0,  98,  20, 0,
        0, 101, 100, 0,
    ];
    write_png16(&dir.path().join("h.png"), 4, 3, &grey);
    let yaml = "name: img\nresolution: 0.001\nsize: [0.004, 0.003]\ngoal: hole\nbase_name: table\nheight_image: h.png\nheight_scale: 0.0001\nregions:\n  - {name: hole, height: 0.002}\n";
    let path = dir.path().join("img.yaml");
    std::fs::write(&path, yaml).unwrap();
    let m = Map::load(&path).unwrap();
    assert_eq!(m.regions.len(), 3);
    assert_eq!(m.regions[m.base].name, "table");
    assert_eq!(m.regions[m.goal].name, "hole");
    assert_eq!(m.goal_cell, (2, 1));
    let face = m.region_at((1, 0));
    assert_eq!(m.regions[face].name, "level_10.04mm");
    assert_eq!(m.region_at((2, 2)), face);
    assert_eq!(m.regions[face].area_cells(), 5);
    // A named level that the image lacks.
    std::fs::write(&path, yaml.replace("height: 0.002", "height: 0.005")).unwrap();
    assert_eq!(Map::load(&path).unwrap_err().field(), Some("regions[0].height"));
    // Shapes cannot be mixed in.
    std::fs::write(
        &path,
        yaml.replace("height: 0.002}", "height: 0.002, shape: {circle: {center: [0, 0], radius: 1}}}"),
    )
    .unwrap();
    assert_eq!(Map::load(&path).unwrap_err().field(), Some("regions[0].shape"));
}

/// Magnitudes no FR3 object has are refused with the field named; a NaN polygon point is
/// named as such (it once read "need at least 3 finite points, got 3").
#[test]
fn magnitudes_beyond_an_fr3_cell_are_refused() {
    let e = parse(&GOOD.replace("height: 0.004", "height: 1000000.0")).unwrap_err();
    assert_eq!(e.field(), Some("regions[0].height"), "{e}");
    let e = parse(&GOOD.replace("size: [0.02, 0.01]", "size: [5000.0, 0.01]")).unwrap_err();
    assert_eq!(e.field(), Some("size[0]"), "{e}");
    let poly = GOOD.replace(
        "shape: {rect: {min: [0.0, 0.0], max: [0.01, 0.01]}}",
        "shape: {polygon: {points: [[0.001, 0.001], [.nan, 0.002], [0.003, 0.001]]}}",
    );
    let e = parse(&poly).unwrap_err().to_string();
    assert!(e.contains("point 1 is not finite"), "{e}");
}

/// Collections nested past MAX_NESTING are refused before the YAML parser (quadratic in the
/// depth: 100 000 levels took 36 s) runs, flow and block style alike, quoting nothing.
#[test]
fn deep_nesting_is_refused_before_parsing() {
    for body in ["[".repeat(100_000) + &"]".repeat(100_000), "- ".repeat(100_000) + "secret"] {
        let e = parse(&format!("name: {body}\n")).unwrap_err().to_string();
        assert!(e.contains("nested deeper than 64 levels at line 1"), "{e}");
        assert!(!e.contains("secret") && !e.contains("[["), "{e}");
    }
    // The bundled maps (four levels at most) and a flow-style map are not affected.
    for name in ["audio_socket", "taskboard_probe", "taskboard_connector"] {
        bundled(name);
    }
    parse(GOOD).unwrap();
}

/// A load past its budget ends with the budget and the stage named, not a hang.
#[test]
fn a_spent_budget_ends_the_load_naming_the_stage() {
    let sources = MapSources { path: "/tmp/budget.yaml".into(), yaml: GOOD.into(), image: None, book: None };
    let e = Map::from_sources_within(&sources, LoadBudget::new(2.0, &|| true)).unwrap_err();
    assert!(matches!(e, MapError::OverBudget { .. }), "{e}");
    let text = e.to_string();
    assert!(text.contains("/tmp/budget.yaml") && text.contains("painting the regions"), "{text}");
    assert!(text.contains("its 2 s budget"), "{text}");
    // Spent half-way: the stage it was in is named.
    let checks = std::cell::Cell::new(0);
    let after_rows = || {
        checks.set(checks.get() + 1);
        checks.get() > 21 // 2 regions × 10 rows painted, then one check between the stages
    };
    let e = Map::from_sources_within(&sources, LoadBudget::new(2.0, &after_rows)).unwrap_err();
    assert!(e.to_string().contains("building the regions"), "{e}");
    Map::from_sources_within(&sources, LoadBudget::new(2.0, &|| false)).unwrap();
}

/// A 4096² map with a 2000-point polygon (32 s when every cell tested every edge) paints row
/// by row from the edge crossings; the polygon covers the cells of its area. A polygon with
/// more points than anyone draws is refused, naming the field.
#[test]
fn a_large_map_with_a_detailed_polygon_loads() {
    let points: Vec<String> = (0..2000)
        .map(|i| {
            let a = i as f64 / 2000.0 * std::f64::consts::TAU;
            let r = 0.015 + 0.002 * (7.0 * a).sin();
            format!("[{:.6}, {:.6}]", 0.02048 + r * a.cos(), 0.02048 + r * a.sin())
        })
        .collect();
    let yaml = format!(
        "name: big\nresolution: 0.00001\nsize: [0.04096, 0.04096]\ngoal: hole\nbase_name: table\nregions:\n  - name: hole\n    height: -0.002\n    shape: {{polygon: {{points: [{}]}}}}\n",
        points.join(", ")
    );
    let m = parse(&yaml).unwrap();
    assert_eq!((m.width, m.height), (4096, 4096));
    let area_m2 = m.goal_region().area_cells() as f64 * m.cell_area_m2();
    let expected = std::f64::consts::PI * (0.015f64.powi(2) + 0.002f64.powi(2) / 2.0);
    assert!((area_m2 / expected - 1.0).abs() < 0.01, "{area_m2} vs {expected}");
    let many: Vec<String> = (0..10_001).map(|i| format!("[{}, {}]", i % 7, i % 5)).collect();
    let e = parse(&GOOD.replace(
        "shape: {rect: {min: [0.0, 0.0], max: [0.01, 0.01]}}",
        &format!("shape: {{polygon: {{points: [{}]}}}}", many.join(", ")),
    ))
    .unwrap_err();
    assert_eq!(e.field(), Some("regions[0].shape.polygon.points"), "{e}");
}

/// A region grown by a cell holds its own cells and every cell touching one of them (the
/// diagonals too), nothing farther; the base plane's fill (off-grid = base) stays.
#[test]
fn near_regions_grow_every_face_by_one_cell() {
    let map = bundled("audio_socket");
    let near = map.near_regions();
    assert_eq!(near.len(), map.regions.len());
    for (r, grown) in map.regions.iter().zip(near) {
        assert!(r.cells.is_subset_of(grown), "{} not inside its grown set", r.name);
        assert_eq!(grown.contains((-1, -1)), r.cells.contains((-1, -1)), "{}: fill", r.name);
    }
    let hole = &map.regions[map.goal];
    let grown = &near[map.goal];
    // The hole's cells along the row through its centre, and the cells one and two past them.
    let (gx, gy) = map.goal_cell;
    let last = (gx..).take_while(|&x| hole.cells.contains((x, gy))).last().unwrap();
    assert!(grown.contains((last + 1, gy)) && !grown.contains((last + 2, gy)));
    assert!(grown.contains((last + 1, gy + 1)), "a diagonal neighbour of the rim");
    let (top, _) = (gy..).map(|y| (y, hole.cells.contains((gx, y)))).take_while(|&(_, inside)| inside).last().unwrap();
    assert!(grown.contains((gx, top + 1)) && !grown.contains((gx, top + 2)));
}

/// A book beside the map is read with it: a bundled map's book loads; a book that is too
/// large, not a file, not UTF-8 or stale makes the load fail naming the book's file, and a
/// map with no book loads without one.
#[test]
fn the_book_beside_a_map_is_read_and_checked() {
    assert!(bundled("audio_socket").book.is_some());
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("t.yaml");
    std::fs::write(&map, GOOD).unwrap();
    assert!(Map::load(&map).unwrap().book.is_none());
    let book = dir.path().join("t.book.yaml");
    assert_eq!(book_path(&map), book);
    let fails = |what: &str| {
        let e = Map::load(&map).unwrap_err().to_string();
        assert!(e.contains(&book.display().to_string()) && !e.contains("SECRET"), "{what}: {e}");
        e
    };
    std::fs::write(&book, vec![b'#'; MAX_BOOK_BYTES as usize + 1]).unwrap();
    assert!(fails("too large").contains("opening book"));
    // The map itself still loads without it (what `touch_locator book` rebuilds from).
    assert!(Map::from_sources(&MapSources::read_without_book(&map).unwrap()).unwrap().book.is_none());
    std::fs::write(&book, [0xff, 0xfe, b'S']).unwrap();
    assert!(fails("not UTF-8").contains("not UTF-8"));
    std::fs::remove_file(&book).unwrap();
    std::fs::create_dir(&book).unwrap();
    assert!(fails("a folder").contains("not a regular file"));
    std::fs::remove_dir(&book).unwrap();
    let outside = tempfile::tempdir().unwrap();
    let secret = outside.path().join("secret.yaml");
    std::fs::write(&secret, "SECRET: 1\n").unwrap();
    std::os::unix::fs::symlink(&secret, &book).unwrap();
    assert!(fails("a link out of the folder").contains("not followed"));
    std::fs::remove_file(&book).unwrap();
    let fingerprint = "0000000000000000";
    let stale = format!(
        "format: touch_locator book 1\nmap: SECRET\nmap_fingerprint: '{fingerprint}'\nbuilt: {{candidates: 1, min_cells: 1, informed_touches: 1.0, book_touches: 1.0}}\nmoves: []\n"
    );
    std::fs::write(&book, &stale).unwrap();
    assert!(fails("stale").contains("rebuild it with `touch_locator book"));
    // A stale deep book names its flags; its deep pass out of range, or with a field of its
    // own, fails naming `built`, quoting nothing.
    let deep = |d: &str| stale.replacen("book_touches: 1.0}", &format!("book_touches: 1.0, deep: {d}}}"), 1);
    std::fs::write(&book, deep("{cells: 20000, candidates: 24, inner: 24}")).unwrap();
    let e = fails("stale deep");
    assert!(e.contains("--candidates 1 --min-cells 1 --deep-cells 20000 --deep-candidates 24 --deep-inner 24`"), "{e}");
    for (what, d) in [
        ("no cells", "{cells: 0, candidates: 24, inner: 24}"),
        ("too many inside", "{cells: 9, candidates: 24, inner: 99999}"),
        ("a field of its own", "{cells: 9, candidates: 24, inner: 24, SECRET: 1}"),
        ("not a number", "{cells: SECRET, candidates: 24, inner: 24}"),
    ] {
        std::fs::write(&book, deep(d)).unwrap();
        let e = fails(what);
        assert!((e.contains("field `built`") || e.contains("built.deep")) && !e.contains("another map"), "{what}: {e}");
    }
}

/// A map named by a bare file name lies in the working folder: its book and image are looked
/// for there (an empty parent would canonicalise to nothing and refuse every book).
#[test]
fn a_bare_file_name_lies_in_the_working_folder() {
    assert_eq!(super::file::folder_of(Path::new("x.yaml")), Path::new("."));
    assert_eq!(super::file::folder_of(Path::new("maps/x.yaml")), Path::new("maps"));
    assert_eq!(book_path(Path::new("x.yaml")), Path::new("x.book.yaml"));
}
