//! `touch_locator book MAP`: builds the opening book beside a map ([`crate::map::Book`],
//! [`crate::registration::book`]), or checks the one there.

use crate::map::{book_path, Book, Map, MapSources};
use crate::registration::{book, InformedParams};
use anyhow::{bail, Context as _, Result};
use std::path::PathBuf;

pub struct BookOptions {
    /// Bundled map name or path to a map YAML.
    pub map: String,
    pub maps_dir: PathBuf,
    pub candidates: usize,
    pub min_cells: usize,
    /// The rollout of the rollout at the widest sets ([`crate::map::Deep`]).
    pub deep: Option<crate::map::Deep>,
    pub check: bool,
}

pub fn run(opts: &BookOptions) -> Result<()> {
    let path = Map::resolve(&opts.map, &opts.maps_dir);
    let out = book_path(&path);
    let params = InformedParams::default();
    if opts.check {
        let map = Map::load(&path).with_context(|| format!("loading map {}", path.display()))?;
        let Some(b) = map.book.as_deref() else {
            bail!("{}: no opening book ({} does not exist)", map.name, out.display());
        };
        return check(&map, b, &params, &out);
    }
    // The map without its book: a stale or broken one must not stop its own rebuild.
    let sources = MapSources::read_without_book(&path).with_context(|| format!("loading map {}", path.display()))?;
    let map = Map::from_sources(&sources).with_context(|| format!("loading map {}", path.display()))?;
    let bar = indicatif::ProgressBar::new_spinner();
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} {spinner} {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    // A deep set decides for minutes without a word: the spinner shows it is at work.
    bar.enable_steady_tick(std::time::Duration::from_millis(250));
    let started = std::time::Instant::now();
    let plan = book::Plan { candidates: opts.candidates, min_cells: opts.min_cells, deep: opts.deep, parallel: true };
    let b = book::build_deep(&map, &params, &plan, &mut |p| {
        bar.set_message(format!(
            "face {} ({} of {}): {} candidate sets decided",
            p.face,
            p.faces_done + 1,
            p.faces,
            p.sets
        ));
        bar.tick();
    });
    bar.finish_and_clear();
    let text = b.to_yaml(&map).context("writing the book")?;
    let tmp = out.with_extension("yaml.tmp");
    std::fs::write(&tmp, text).with_context(|| format!("writing {}", tmp.display()))?;
    std::fs::rename(&tmp, &out).with_context(|| format!("writing {}", out.display()))?;
    println!(
        "{}: {} moves in {:.1} s; exact expected touches {:.4} -> {:.4} (informed alone -> with the book); wrote {}",
        map.name,
        b.len(),
        started.elapsed().as_secs_f64(),
        b.built.informed_touches,
        b.built.book_touches,
        out.display()
    );
    Ok(())
}

/// The exact figures now against those the book was built with: they differ when
/// `informed` changed since (the book still plays, and is still no dearer where it plays).
fn check(map: &Map, b: &Book, params: &InformedParams, out: &std::path::Path) -> Result<()> {
    let alone = book::exact_touches(map, params, None);
    let with = book::exact_touches(map, params, Some(b));
    println!(
        "{}: exact expected touches (first touch uniform, base height known): informed alone {alone:.4}, with {} ({} moves) {with:.4}",
        map.name,
        out.display(),
        b.len()
    );
    let built = b.built;
    if (alone - built.informed_touches).abs() > 1e-9 || (with - built.book_touches).abs() > 1e-9 {
        bail!(
            "{}: built with {:.4} / {:.4}: informed changed since; rebuild it with `touch_locator book {}{}`",
            out.display(),
            built.informed_touches,
            built.book_touches,
            map.source.display(),
            built.rebuild_flags()
        );
    }
    Ok(())
}
