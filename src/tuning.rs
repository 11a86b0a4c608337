//! Tunable values: each has a name, a unit and a range, declared once by the core struct
//! that owns it ([`crate::touch::TouchParams`], [`crate::registration::SearchParams`]). The
//! node's parameter table ([`crate::params`]), its refusal texts, the params file and the
//! bags all take them from there.

use std::fmt;

/// The values a tunable may take.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// A finite real between `min` and `max`; an `open_` end is excluded.
    Real { min: f64, open_min: bool, max: f64, open_max: bool },
    /// An integer in `min..=max`.
    Count { min: u32, max: u32 },
    /// +1.0 or −1.0.
    Sign,
    /// Three finite reals, each within ±`limit`.
    Box3 { limit: f64 },
    /// One of these names.
    OneOf(&'static [&'static str]),
    /// A ROS topic or service name (absolute, relative or `~/` private); `optional` allows "".
    RosName { optional: bool },
    /// A tf2 frame id: a relative ROS name (no leading `/` or `~`).
    FrameId,
    /// A file-system path; `optional` allows "".
    Path { optional: bool },
    /// One or more non-empty file-system paths.
    Paths,
}

impl Range {
    /// `[min, max]`, `(min, max]`, ... as `open_min` and `open_max` say.
    pub const fn real(min: f64, open_min: bool, max: f64, open_max: bool) -> Range {
        Range::Real { min, open_min, max, open_max }
    }

    /// Whether a real lies in the range (only `Real`, `Sign` and `Box3` hold reals).
    pub fn contains_real(&self, x: f64) -> bool {
        match *self {
            Range::Real { min, open_min, max, open_max } => {
                x.is_finite() && if open_min { x > min } else { x >= min } && if open_max { x < max } else { x <= max }
            }
            Range::Sign => x == 1.0 || x == -1.0,
            Range::Box3 { limit } => x.is_finite() && x.abs() <= limit,
            _ => x.is_finite(),
        }
    }

    /// Whether an integer lies in the range.
    pub fn contains_count(&self, n: u32) -> bool {
        match *self {
            Range::Count { min, max } => (min..=max).contains(&n),
            _ => true,
        }
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Range::Real { min, open_min, max, open_max } => {
                write!(f, "{}{min}, {max}{}", if open_min { '(' } else { '[' }, if open_max { ')' } else { ']' })
            }
            Range::Count { min, max } => write!(f, "integer {min}..={max}"),
            Range::Sign => f.write_str("1.0 or -1.0"),
            Range::Box3 { limit } => write!(f, "3 reals within ±{limit}"),
            Range::OneOf(names) => write!(f, "one of {}", names.join(", ")),
            Range::RosName { optional } => f.write_str(if optional { "a ROS name, \"\" = off" } else { "a ROS name" }),
            Range::FrameId => f.write_str("a tf2 frame id (a relative ROS name, no leading /)"),
            Range::Path { optional } => f.write_str(if optional { "a path, \"\" = off" } else { "a path" }),
            Range::Paths => f.write_str("a list of one or more paths"),
        }
    }
}

/// One tunable value: its ROS parameter name, unit ("" when it has none) and range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tunable {
    pub name: &'static str,
    pub unit: &'static str,
    pub range: Range,
}

impl Tunable {
    pub const fn new(name: &'static str, unit: &'static str, range: Range) -> Tunable {
        Tunable { name, unit, range }
    }

    /// The range with its unit, as refusals show it: `(0, 50] N`.
    pub fn range_text(&self) -> String {
        if self.unit.is_empty() {
            self.range.to_string()
        } else {
            format!("{} {}", self.range, self.unit)
        }
    }

    /// `x` if it lies in the range, else the refusal.
    pub fn real(&self, x: f64) -> Result<f64, ParamError> {
        if self.range.contains_real(x) {
            Ok(x)
        } else {
            Err(self.out_of_range(x))
        }
    }

    /// `n` if it lies in the range, else the refusal.
    pub fn count(&self, n: u32) -> Result<u32, ParamError> {
        if self.range.contains_count(n) {
            Ok(n)
        } else {
            Err(self.out_of_range(n))
        }
    }

    /// The refusal of value `got`.
    pub fn out_of_range(&self, got: impl fmt::Display) -> ParamError {
        ParamError { name: self.name, reason: format!("{got} is out of range {}", self.range_text()) }
    }
}

/// A tunable value refused: its name and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("parameter `{name}`: {reason}")]
pub struct ParamError {
    pub name: &'static str,
    pub reason: String,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_check_their_ends_and_say_so() {
        let t = Tunable { name: "force_threshold", unit: "N", range: Range::real(0.0, true, 50.0, false) };
        assert_eq!(t.real(50.0), Ok(50.0));
        assert!(t.real(0.0).is_err() && t.real(f64::NAN).is_err() && t.real(50.1).is_err());
        assert_eq!(t.real(0.0).unwrap_err().to_string(), "parameter `force_threshold`: 0 is out of range (0, 50] N");
        let c = Tunable { name: "n_d", unit: "", range: Range::Count { min: 1, max: 200 } };
        assert!(c.count(0).is_err() && c.count(201).is_err() && c.count(200).is_ok());
        assert!(Range::Sign.contains_real(-1.0) && !Range::Sign.contains_real(0.5));
    }
}
