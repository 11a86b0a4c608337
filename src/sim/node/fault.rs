//! Fault injection on the K-th approach or the K-th travel: what counts as either, and the
//! faults.

use std::fmt;
use std::str::FromStr;

/// An approach starts when the TCP comes this close above the face under it…
pub const APPROACH_ZONE_M: f64 = 0.003;
/// …while moving towards it faster than this (m/s).
pub const APPROACH_SPEED_MPS: f64 = 0.001;
/// A travel starts when the TCP moves across the map plane faster than this (m/s), at least
/// [`APPROACH_ZONE_M`] above the face under it: well into the acceleration of a travel at the
/// node's `travel_speed` (0.1 m/s), never the creep of a descent or a hold…
pub const TRAVEL_SPEED_MPS: f64 = 0.02;
/// …and ends when it slows below this.
pub const TRAVEL_END_SPEED_MPS: f64 = 0.005;
/// How long an injected force spike lasts (s of simulated time).
pub const SPIKE_DURATION_S: f64 = 0.02;

/// A slide starts when the TCP, on the surface (pressing into the face under it), moves
/// across the map plane faster than this (m/s): well into a slide at the node's
/// `slide_speed` (10 mm/s)…
pub const SLIDE_SPEED_MPS: f64 = 0.003;
/// …and ends when it slows below this or leaves the surface.
pub const SLIDE_END_SPEED_MPS: f64 = 0.0005;

/// What fires a fault: the K-th approach, travel or slide (1-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Trigger {
    Approach(u32),
    Travel(u32),
    Slide(u32),
}

impl fmt::Display for Trigger {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Trigger::Approach(k) => write!(f, "{k}"),
            Trigger::Travel(k) => write!(f, "t{k}"),
            Trigger::Slide(k) => write!(f, "s{k}"),
        }
    }
}

/// A sensor fault and what fires it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fault {
    /// From then on, no wrench sample is published again.
    WrenchDropout { at: Trigger },
    /// The measured force gets `magnitude_n` along +n for [`SPIKE_DURATION_S`]; the arm is
    /// not pushed.
    ForceSpike { at: Trigger, magnitude_n: f64 },
    /// The joint states leave out `fr3_joint{joint}` (1–7): for `duration_s`, or from then
    /// on when `None`.
    JointMissing { at: Trigger, joint: u8, duration_s: Option<f64> },
    /// No wrench sample is published for `duration_s`, then they return.
    WrenchGap { at: Trigger, duration_s: f64 },
    /// No joint state is published for `duration_s`, then they return.
    JointGap { at: Trigger, duration_s: f64 },
}

impl Fault {
    /// What fires the fault.
    pub fn trigger(&self) -> Trigger {
        match *self {
            Fault::WrenchDropout { at }
            | Fault::ForceSpike { at, .. }
            | Fault::JointMissing { at, .. }
            | Fault::WrenchGap { at, .. }
            | Fault::JointGap { at, .. } => at,
        }
    }
}

/// `dropout@K`, `dropout@K:MS` (a gap of MS ms), `jointgap@K:MS`, `spike@K:N` (N newtons,
/// finite), `nojoint@K:J` or `nojoint@K:J:MS` (J in 1–7). K ≥ 1 is the K-th approach, `tK`
/// the K-th travel, `sK` the K-th slide.
impl FromStr for Fault {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let usage = || {
            format!("fault `{text}`: expected dropout@K, dropout@K:MS, jointgap@K:MS, spike@K:N, nojoint@K:J or nojoint@K:J:MS (K ≥ 1 the K-th approach, tK the K-th travel, sK the K-th slide; MS milliseconds > 0, N in newtons, J a joint 1-7)")
        };
        let (kind, rest) = text.split_once('@').ok_or_else(usage)?;
        let mut fields = rest.split(':').map(str::trim);
        let at = fields.next().and_then(trigger).ok_or_else(usage)?;
        let args: Vec<&str> = fields.collect();
        let ms = |a: &str| millis(a).ok_or_else(usage);
        match (kind.trim(), args.as_slice()) {
            ("dropout", []) => Ok(Fault::WrenchDropout { at }),
            ("dropout", [t]) => Ok(Fault::WrenchGap { at, duration_s: ms(t)? }),
            ("jointgap", [t]) => Ok(Fault::JointGap { at, duration_s: ms(t)? }),
            ("spike", [n]) => {
                let magnitude_n = n.parse::<f64>().ok().filter(|n| n.is_finite()).ok_or_else(usage)?;
                Ok(Fault::ForceSpike { at, magnitude_n })
            }
            ("nojoint", [j, rest @ ..]) if rest.len() <= 1 => {
                let joint = j.parse::<u8>().ok().filter(|j| (1..=7).contains(j)).ok_or_else(usage)?;
                let duration_s = rest.first().map(|t| ms(t)).transpose()?;
                Ok(Fault::JointMissing { at, joint, duration_s })
            }
            _ => Err(usage()),
        }
    }
}

/// `K` (the K-th approach), `tK` (the K-th travel) or `sK` (the K-th slide), K ≥ 1.
fn trigger(text: &str) -> Option<Trigger> {
    let count = |k: &str| k.parse::<u32>().ok().filter(|&k| k >= 1);
    if let Some(k) = text.strip_prefix('t') {
        return count(k).map(Trigger::Travel);
    }
    match text.strip_prefix('s') {
        Some(k) => count(k).map(Trigger::Slide),
        None => count(text).map(Trigger::Approach),
    }
}

/// A positive, finite number of milliseconds, in seconds.
fn millis(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|ms| ms.is_finite() && *ms > 0.0).map(|ms| ms / 1000.0)
}

impl fmt::Display for Fault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Fault::WrenchDropout { at } => write!(f, "dropout@{at}"),
            Fault::ForceSpike { at, magnitude_n } => write!(f, "spike@{at}:{magnitude_n}"),
            Fault::JointMissing { at, joint, duration_s: None } => write!(f, "nojoint@{at}:{joint}"),
            Fault::JointMissing { at, joint, duration_s: Some(d) } => write!(f, "nojoint@{at}:{joint}:{}", d * 1000.0),
            Fault::WrenchGap { at, duration_s } => write!(f, "dropout@{at}:{}", duration_s * 1000.0),
            Fault::JointGap { at, duration_s } => write!(f, "jointgap@{at}:{}", duration_s * 1000.0),
        }
    }
}

/// Counts approaches: one each time the TCP enters the zone [`APPROACH_ZONE_M`] above the
/// face under it while moving towards it faster than [`APPROACH_SPEED_MPS`]. Leaving the
/// zone (rising, or sliding off onto a lower face) lets the next entry count again; sliding
/// onto a higher face is no approach, as the TCP does not move towards it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ApproachCounter {
    count: u32,
    counted_in_zone: bool,
}

impl ApproachCounter {
    /// Feeds the TCP's clearance above the face under it (m, negative in contact) and its
    /// speed towards that face (m/s); returns the approach's number when one starts.
    pub fn observe(&mut self, clearance_m: f64, speed_toward_mps: f64) -> Option<u32> {
        if clearance_m > APPROACH_ZONE_M {
            self.counted_in_zone = false;
            return None;
        }
        if self.counted_in_zone || speed_toward_mps <= APPROACH_SPEED_MPS {
            return None;
        }
        self.counted_in_zone = true;
        self.count += 1;
        Some(self.count)
    }

    /// Approaches so far.
    pub fn count(&self) -> u32 {
        self.count
    }
}

/// Counts travels: one each time the TCP, at least [`APPROACH_ZONE_M`] above the face under
/// it, moves across the map plane faster than [`TRAVEL_SPEED_MPS`]; it must slow below
/// [`TRAVEL_END_SPEED_MPS`] before the next one counts. A move between touches too short to
/// reach that speed is not counted, so `tK` counts the travels that reach it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TravelCounter {
    count: u32,
    travelling: bool,
}

impl TravelCounter {
    /// Feeds the TCP's clearance (m) and its speed across the map plane (m/s); returns the
    /// travel's number when one starts.
    pub fn observe(&mut self, clearance_m: f64, lateral_speed_mps: f64) -> Option<u32> {
        if lateral_speed_mps < TRAVEL_END_SPEED_MPS {
            self.travelling = false;
            return None;
        }
        if self.travelling || clearance_m <= APPROACH_ZONE_M || lateral_speed_mps <= TRAVEL_SPEED_MPS {
            return None;
        }
        self.travelling = true;
        self.count += 1;
        Some(self.count)
    }

    /// Travels so far.
    pub fn count(&self) -> u32 {
        self.count
    }
}

/// Counts slides: one each time the TCP, pressing into the face under it, starts moving across
/// the map plane faster than [`SLIDE_SPEED_MPS`] after resting or being off the surface.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SlideCounter {
    count: u32,
    sliding: bool,
}

impl SlideCounter {
    /// Feeds the TCP's clearance (m, negative in contact) and its speed across the map plane
    /// (m/s); returns the slide's number when one starts.
    pub fn observe(&mut self, clearance_m: f64, lateral_speed_mps: f64) -> Option<u32> {
        if clearance_m > 0.0 || lateral_speed_mps < SLIDE_END_SPEED_MPS {
            self.sliding = false;
            return None;
        }
        if self.sliding || lateral_speed_mps <= SLIDE_SPEED_MPS {
            return None;
        }
        self.sliding = true;
        self.count += 1;
        Some(self.count)
    }
}
