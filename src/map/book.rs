//! A map's opening book: probe moves worked out once per map, offline, for the candidate sets
//! a search meets in its first touches (`touch_locator book MAP`; built by
//! `registration::book`).
//!
//! With the base height known and the map's orientation exact, the candidate set after the
//! first touch is the whole face it read, and every later set follows from the moves made
//! and the faces read: the search is one fixed tree per first face. The book holds a move
//! for each set of that tree it reached while it was built, keyed by the first face and the
//! set's fingerprint ([`CellSet::fingerprint`]). `informed` takes the book's move when its
//! set is one of them (and plays its own one-step choice otherwise).
//!
//! The book is the file `NAME.book.yaml` beside `NAME.yaml`, read with the map and checked
//! against it: a book built for another map (or before the map last changed) is refused
//! with the command that rebuilds it. A book is untrusted input like the map: its size is
//! capped, every field is checked, no error quotes its text, and a move is only ever taken
//! when it aims the goal at a cell of the set (the move "as if that placement were true",
//! the same kind every `informed` choice is: [`Book::get`]).

use super::{Cell, CellSet, Map, MapError, RegionId};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The book's `format` field.
pub const BOOK_FORMAT: &str = "touch_locator book 1";
/// Largest book file read (bytes); a 400² map's book is about 30 kB.
pub const MAX_BOOK_BYTES: u64 = 4 << 20;

/// How a book was built, and what it is worth (exact expected touches over a first touch
/// uniform on the map, known base height: `registration::book::exact_touches`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Built {
    /// One-step moves tried at each set, each played out exactly.
    pub candidates: usize,
    /// Sets of fewer cells are left to the one-step choice.
    pub min_cells: usize,
    /// `informed` alone.
    pub informed_touches: f64,
    /// `informed` with this book.
    pub book_touches: f64,
    /// Sets of this many cells or more chose by the rollout of the rollout (absent: none),
    /// among `deep_candidates` moves played out with books of `deep_inner` candidates a set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub deep: Option<Deep>,
}

impl Built {
    /// The `touch_locator book` flags that build a book the way this one was.
    pub fn rebuild_flags(&self) -> String {
        let mut flags = format!(" --candidates {} --min-cells {}", self.candidates, self.min_cells);
        if let Some(d) = self.deep {
            flags += &format!(" --deep-cells {} --deep-candidates {} --deep-inner {}", d.cells, d.candidates, d.inner);
        }
        flags
    }
}

/// The rollout of the book's own rollout, at the sets of `cells` or more: the `candidates`
/// best one-step moves and the plain rollout's choice, each child of each played out with a
/// book of its own (`inner` candidates a set), the cheapest kept. It costs a book build per
/// candidate and child, so it is kept to the few widest sets, where the one-step policy that
/// a plain rollout plays out is furthest from the best (`registration::book::build_deep`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Deep {
    pub cells: usize,
    pub candidates: usize,
    pub inner: usize,
}

/// Moves keyed by (first face, fingerprint of the candidate set).
#[derive(Clone, PartialEq)]
pub struct Book {
    pub built: Built,
    moves: HashMap<(RegionId, u64), Cell>,
}

impl std::fmt::Debug for Book {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Book({} moves, {:?})", self.moves.len(), self.built)
    }
}

/// The file's layout.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct BookFile {
    format: String,
    map: String,
    map_fingerprint: String,
    built: Built,
    moves: Vec<MoveEntry>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct MoveEntry {
    face: String,
    set: String,
    delta: [i32; 2],
}

/// Where the book of the map at `map_path` lies: `NAME.book.yaml` beside `NAME.yaml`.
pub fn book_path(map_path: &Path) -> PathBuf {
    let stem = map_path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    map_path.with_file_name(format!("{stem}.book.yaml"))
}

impl Book {
    pub fn new(built: Built) -> Book {
        Book { built, moves: HashMap::new() }
    }

    pub fn len(&self) -> usize {
        self.moves.len()
    }

    pub fn is_empty(&self) -> bool {
        self.moves.is_empty()
    }

    /// Records the move for candidate set `cells` under first face `face`.
    pub fn insert(&mut self, face: RegionId, cells: &CellSet, delta: Cell) {
        self.moves.insert((face, cells.fingerprint()), delta);
    }

    /// The book's move for candidate set `cells` under first face `face`, if it has one that
    /// aims `goal` at a cell of the set (`goal − delta ∈ cells`): a move the book holds for
    /// another set (a fingerprint collision, a hand-edited file) is never taken.
    pub fn get(&self, face: RegionId, cells: &CellSet, goal: Cell) -> Option<Cell> {
        let d = *self.moves.get(&(face, cells.fingerprint()))?;
        cells.contains((goal.0 - d.0, goal.1 - d.1)).then_some(d)
    }

    /// The book as its file, for `map`.
    pub fn to_yaml(&self, map: &Map) -> Result<String, serde_yaml::Error> {
        let mut moves: Vec<MoveEntry> = self
            .moves
            .iter()
            .map(|(&(face, set), &(dx, dy))| MoveEntry {
                face: map.regions.get(face).map_or_else(String::new, |r| r.name.clone()),
                set: format!("{set:016x}"),
                delta: [dx, dy],
            })
            .collect();
        moves.sort_by(|a, b| (&a.face, &a.set).cmp(&(&b.face, &b.set)));
        let file = BookFile {
            format: BOOK_FORMAT.into(),
            map: map.name.clone(),
            map_fingerprint: format!("{:016x}", map.fingerprint()),
            built: self.built,
            moves,
        };
        let head = format!(
            "# Opening book of map `{}`, written by `touch_locator book` (do not edit: it is checked\n\
             # against the map, and rebuilt with that command whenever the map changes).\n",
            map.name
        );
        Ok(head + &serde_yaml::to_string(&file)?)
    }

    /// Parses and checks a book for `map`; `file` names it in errors, which never quote it.
    pub fn parse(text: &str, map: &Map, file: &Path) -> Result<Book, MapError> {
        let field = |field: String, reason: &str| MapError::Field { file: file.into(), field, reason: reason.into() };
        super::file::check_nesting(text)
            .map_err(|reason| MapError::Syntax { file: file.into(), reason: format!("not a valid book: {reason}") })?;
        let spec: BookFile = serde_yaml::from_str(text).map_err(|e| MapError::Syntax {
            file: file.into(),
            reason: super::file::without_content(&e).replacen("not a valid map file", "not a valid book", 1),
        })?;
        if spec.format != BOOK_FORMAT {
            return Err(field("format".into(), &format!("not a touch_locator book (expected `{BOOK_FORMAT}`)")));
        }
        let b = spec.built;
        let touches_ok = |t: f64| t.is_finite() && t >= 0.0;
        if !(touches_ok(b.informed_touches) && touches_ok(b.book_touches)) {
            return Err(field("built".into(), "expected touches must be finite and not negative"));
        }
        let flag = |n: usize| (1..=1024).contains(&n);
        if !(flag(b.candidates) && b.deep.is_none_or(|d| d.cells >= 1 && flag(d.candidates) && flag(d.inner))) {
            return Err(field("built".into(), "candidates must be 1 to 1024, and a deep pass's cells at least 1"));
        }
        if spec.map_fingerprint != format!("{:016x}", map.fingerprint()) {
            // A deep book is rebuilt with its flags (checked above: whole numbers in range).
            let flags = if b.deep.is_some() { b.rebuild_flags() } else { String::new() };
            return Err(field(
                "map_fingerprint".into(),
                &format!(
                    "the book was built for another map, or before this map last changed: rebuild it with \
                     `touch_locator book {}{flags}`",
                    map.source.display()
                ),
            ));
        }
        let mut book = Book::new(b);
        let (w, h) = (map.width as i64, map.height as i64);
        for (i, m) in spec.moves.iter().enumerate() {
            let at = |f: &str| format!("moves[{i}].{f}");
            let face = map
                .regions
                .iter()
                .position(|r| r.name == m.face)
                .ok_or_else(|| field(at("face"), "not a region of this map"))?;
            if m.set.len() != 16 {
                return Err(field(at("set"), "must be 16 hexadecimal digits"));
            }
            let set = u64::from_str_radix(&m.set, 16).map_err(|_| field(at("set"), "must be 16 hexadecimal digits"))?;
            let [dx, dy] = m.delta;
            if (dx as i64).abs() > w || (dy as i64).abs() > h {
                return Err(field(at("delta"), "a move must stay within the map's extent (cells)"));
            }
            if book.moves.insert((face, set), (dx, dy)).is_some() {
                return Err(field(at("set"), "a second move for the same candidate set"));
            }
        }
        Ok(book)
    }
}
