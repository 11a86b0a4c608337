//! One figure per touch, like the paper's Figs. 3 and 6: the map with the true contacts
//! (left) and the candidate set S_s(k) or the belief (right) with p_e and d.
//!
//! The search is re-run in-process against the bench's seeded touch model
//! ([`crate::bench::TouchModel`]), with exactly the set-up of bench trial `trial`, so the
//! true contact points are known.

use super::{draw_err, font, SIZE};
use crate::bench::{run_trial_setup, Scenario};
use crate::map::{Cell, CellSet, Map};
use crate::registration::{paper_point, Observation, Request, SearchParams};
use anyhow::Result;
use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The right panel's content.
#[derive(Debug, Clone)]
pub enum StepPanel {
    /// Candidate current probe cells (S_s(k) shifted by the probe's offset), deterministic modes.
    Cells(CellSet),
    /// Probability of the probe's current cell: window origin, width, height, values.
    Belief { origin: Cell, w: usize, h: usize, p: Vec<f32> },
    /// Nothing to show (no hypothesis yet, or a sweep).
    Empty,
}

/// The state after touch `k`.
#[derive(Debug, Clone)]
pub struct Step {
    pub k: u32,
    /// True map cells of every contact so far (from the touch model).
    pub contacts: Vec<Cell>,
    pub panel: StepPanel,
    /// The estimated current probe cell.
    pub pe: Option<Cell>,
    pub candidate_cells: usize,
    /// The probe's path so far (map cells), for the sliding searches: drawn under the contacts.
    pub path: Vec<Cell>,
    /// A sliding search records several steps per touch: their number, in the file's name.
    pub record: Option<usize>,
}

/// Runs bench trial `trial` of `scenario` and records every touch.
pub fn record_trial(
    map: &Arc<Map>,
    scenario: &Scenario,
    params: &SearchParams,
    seed: u64,
    trial: u64,
) -> Result<Vec<Step>> {
    let (mut search, mut model) = run_trial_setup(map, scenario, params, seed, trial);
    let mut steps = Vec::new();
    let mut contacts = Vec::new();
    loop {
        let req = search.poll();
        let (obs, target) = match &req {
            Request::Touch { target, .. } => (model.touch(target), *target),
            Request::Slide { to } => (model.slide(to), *to),
            Request::Finished(_) => return Ok(steps),
        };
        if let Observation::Contact(c) = obs {
            contacts.push(map.cell_of(model.map_point(&c).xy()));
        }
        search.observe(obs).map_err(|e| anyhow::anyhow!("{e}"))?;
        let delta = search.offset_of(&target);
        let (panel, pe) = if let Some(b) = search.belief() {
            let (origin, w, h) = b.window();
            let p = (0..h)
                .flat_map(|y| (0..w).map(move |x| (x, y)))
                .map(|(x, y)| b.prob((origin.0 + x as i32, origin.1 + y as i32)))
                .collect();
            (StepPanel::Belief { origin, w, h, p }, b.estimate())
        } else if let Some(h) = search.candidates() {
            let u = h.union(map);
            let shifted = CellSet::from_fn(map.width, map.height, false, |x, y| {
                u.contains((x as i32 - delta.0, y as i32 - delta.1))
            });
            let pe = paper_point(&shifted);
            (StepPanel::Cells(shifted), pe)
        } else {
            (StepPanel::Empty, None)
        };
        steps.push(Step {
            k: search.touches(),
            contacts: contacts.clone(),
            panel,
            pe,
            candidate_cells: search.candidate_cells(),
            path: Vec::new(),
            record: None,
        });
    }
}

/// Colour of region `i` (goal red, base dark grey, others from a palette).
fn region_colour(map: &Map, i: usize) -> RGBColor {
    const PALETTE: [RGBColor; 6] = [
        RGBColor(70, 130, 180),
        RGBColor(60, 179, 113),
        RGBColor(238, 201, 0),
        RGBColor(186, 85, 211),
        RGBColor(255, 140, 0),
        RGBColor(0, 191, 191),
    ];
    if i == map.goal {
        RGBColor(220, 20, 60)
    } else if i == map.base {
        RGBColor(90, 90, 90)
    } else {
        PALETTE[i % PALETTE.len()]
    }
}

/// Renders one step to `dir/step_KK.png`; returns the path.
pub fn render_step(map: &Map, step: &Step, title: &str, dir: &Path) -> Result<PathBuf> {
    let path = match step.record {
        Some(r) => dir.join(format!("step_{:02}_{r:03}.png", step.k)),
        None => dir.join(format!("step_{:02}.png", step.k)),
    };
    let file = path.clone();
    let root = BitMapBackend::new(&file, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(draw_err)?;
    let (left, right) = root.split_horizontally(SIZE.0 / 2);
    let (w, h) = (map.width as i32, map.height as i32);
    let f = font();

    // Left: the map by region, the true contacts (older black, last blue).
    let mut l = ChartBuilder::on(&left)
        .caption(format!("{title}: map, true contacts (k={})", step.k), (f, 13))
        .margin(6)
        .build_cartesian_2d(0..w, 0..h)
        .map_err(draw_err)?;
    l.draw_series(
        (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .map(|(x, y)| Rectangle::new([(x, y), (x + 1, y + 1)], region_colour(map, map.region_at((x, y))).filled())),
    )
    .map_err(draw_err)?;
    let n = step.contacts.len();
    l.draw_series(step.contacts.iter().enumerate().map(|(i, c)| {
        let col = if i + 1 == n { BLUE } else { BLACK };
        Circle::new((c.0, c.1), if i + 1 == n { 5 } else { 3 }, col.filled())
    }))
    .map_err(draw_err)?;
    l.draw_series(step.contacts.windows(2).map(|p| PathElement::new(vec![p[0], p[1]], BLACK.stroke_width(1))))
        .map_err(draw_err)?;
    // The way the probe was led (a sliding search), over the contacts.
    if step.path.len() > 1 {
        l.draw_series(std::iter::once(PathElement::new(step.path.clone(), RGBColor(200, 30, 30).stroke_width(2))))
            .map_err(draw_err)?;
    }

    // Right: S_s(k) white on black, or the belief as grey; p_e a red square, d a red line.
    let caption = match &step.panel {
        StepPanel::Belief { .. } => format!("belief, support {} cells", step.candidate_cells),
        _ => format!("S_s(k): {} cells", step.candidate_cells),
    };
    let mut r = ChartBuilder::on(&right)
        .caption(caption, (f, 13))
        .margin(6)
        .build_cartesian_2d(0..w, 0..h)
        .map_err(draw_err)?;
    r.plotting_area().fill(&BLACK).map_err(draw_err)?;
    match &step.panel {
        StepPanel::Cells(cells) => {
            r.draw_series(cells.iter().map(|(x, y)| Rectangle::new([(x, y), (x + 1, y + 1)], WHITE.filled())))
                .map_err(draw_err)?;
        }
        StepPanel::Belief { origin, w: bw, h: bh, p } => {
            let max = p.iter().cloned().fold(0.0f32, f32::max).max(f32::MIN_POSITIVE);
            let cells = (0..*bh).flat_map(|y| (0..*bw).map(move |x| (x, y))).filter_map(|(x, y)| {
                let v = p[y * bw + x] / max;
                (v > 0.0).then(|| {
                    let g = (40.0 + 215.0 * v as f64) as u8;
                    let (cx, cy) = (origin.0 + x as i32, origin.1 + y as i32);
                    Rectangle::new([(cx, cy), (cx + 1, cy + 1)], RGBColor(g, g, g).filled())
                })
            });
            r.draw_series(cells).map_err(draw_err)?;
        }
        StepPanel::Empty => {}
    }
    if let Some(pe) = step.pe {
        let g = map.goal_cell;
        r.draw_series(std::iter::once(PathElement::new(vec![(pe.0, pe.1), (g.0, g.1)], RED.stroke_width(2))))
            .map_err(draw_err)?;
        // A 9 px square whatever the map's size.
        r.draw_series(std::iter::once(EmptyElement::at(pe) + Rectangle::new([(-4, -4), (5, 5)], RED.filled())))
            .map_err(draw_err)?;
    }
    root.present().map_err(draw_err)?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bench::scenarios;
    use crate::registration::StrategyKind;

    fn map() -> Arc<Map> {
        Arc::new(Map::load(concat!(env!("CARGO_MANIFEST_DIR"), "/maps/audio_socket.yaml")).unwrap())
    }

    #[test]
    fn one_step_renders_a_coloured_png_of_the_set_size() {
        let map = map();
        let known = scenarios().into_iter().find(|s| s.name == "known").unwrap();
        for strategy in [StrategyKind::Paper, StrategyKind::Probabilistic] {
            let params = SearchParams { strategy, ..SearchParams::default() };
            let steps = record_trial(&map, &known, &params, 3, 0).unwrap();
            assert!(steps.len() >= 2, "{strategy:?}: a search of one touch");
            assert!(steps[1].pe.is_some());
            let dir = tempfile::tempdir().unwrap();
            let path = render_step(&map, &steps[1], "test", dir.path()).unwrap();
            let decoder = png::Decoder::new(std::fs::File::open(&path).unwrap());
            let mut reader = decoder.read_info().unwrap();
            let mut buf = vec![0; reader.output_buffer_size()];
            let info = reader.next_frame(&mut buf).unwrap();
            assert_eq!((info.width, info.height), SIZE);
            let px = info.color_type.samples();
            let colours: std::collections::HashSet<&[u8]> = buf[..info.buffer_size()].chunks(px).collect();
            assert!(colours.len() > 2, "{} colours", colours.len());
        }
    }
}
