//! Fault injection on the K-th approach: what counts as an approach, and the faults.

use std::fmt;
use std::str::FromStr;

/// An approach starts when the TCP comes this close above the face under it…
pub const APPROACH_ZONE_M: f64 = 0.003;
/// …while moving towards it faster than this (m/s).
pub const APPROACH_SPEED_MPS: f64 = 0.001;
/// How long an injected force spike lasts (s of simulated time).
pub const SPIKE_DURATION_S: f64 = 0.02;

/// A sensor fault, triggered on the K-th approach (1-based).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fault {
    /// From that approach on, no wrench sample is published again.
    WrenchDropout { on_approach: u32 },
    /// The measured force gets `magnitude_n` along +n for [`SPIKE_DURATION_S`]; the arm is
    /// not pushed.
    ForceSpike { on_approach: u32, magnitude_n: f64 },
    /// From that approach on, the joint states leave out `fr3_joint{joint}` (1–7).
    JointMissing { on_approach: u32, joint: u8 },
    /// At that approach no wrench sample is published for `duration_s`, then they return.
    WrenchGap { on_approach: u32, duration_s: f64 },
    /// At that approach no joint state is published for `duration_s`, then they return.
    JointGap { on_approach: u32, duration_s: f64 },
}

impl Fault {
    /// The approach (1-based) that triggers the fault.
    pub fn on_approach(&self) -> u32 {
        match *self {
            Fault::WrenchDropout { on_approach }
            | Fault::ForceSpike { on_approach, .. }
            | Fault::JointMissing { on_approach, .. }
            | Fault::WrenchGap { on_approach, .. }
            | Fault::JointGap { on_approach, .. } => on_approach,
        }
    }
}

/// `dropout@K`, `dropout@K:MS` (a gap of MS ms), `jointgap@K:MS`, `spike@K:N` (K ≥ 1, N
/// newtons, finite) or `nojoint@K:J` (J in 1–7).
impl FromStr for Fault {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let usage = || {
            format!("fault `{text}`: expected dropout@K, dropout@K:MS, jointgap@K:MS, spike@K:N or nojoint@K:J (K ≥ 1, MS milliseconds > 0, N in newtons, J a joint 1-7)")
        };
        let (kind, rest) = text.split_once('@').ok_or_else(usage)?;
        let approach = |k: &str| k.trim().parse::<u32>().ok().filter(|&k| k >= 1).ok_or_else(usage);
        match kind.trim() {
            "dropout" => match rest.split_once(':') {
                None => Ok(Fault::WrenchDropout { on_approach: approach(rest)? }),
                Some((k, ms)) => {
                    Ok(Fault::WrenchGap { on_approach: approach(k)?, duration_s: millis(ms).ok_or_else(usage)? })
                }
            },
            "jointgap" => {
                let (k, ms) = rest.split_once(':').ok_or_else(usage)?;
                Ok(Fault::JointGap { on_approach: approach(k)?, duration_s: millis(ms).ok_or_else(usage)? })
            }
            "spike" => {
                let (k, n) = rest.split_once(':').ok_or_else(usage)?;
                let magnitude_n = n.trim().parse::<f64>().ok().filter(|n| n.is_finite()).ok_or_else(usage)?;
                Ok(Fault::ForceSpike { on_approach: approach(k)?, magnitude_n })
            }
            "nojoint" => {
                let (k, j) = rest.split_once(':').ok_or_else(usage)?;
                let joint = j.trim().parse::<u8>().ok().filter(|j| (1..=7).contains(j)).ok_or_else(usage)?;
                Ok(Fault::JointMissing { on_approach: approach(k)?, joint })
            }
            _ => Err(usage()),
        }
    }
}

/// A positive, finite number of milliseconds, in seconds.
fn millis(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|ms| ms.is_finite() && *ms > 0.0).map(|ms| ms / 1000.0)
}

impl fmt::Display for Fault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Fault::WrenchDropout { on_approach } => write!(f, "dropout@{on_approach}"),
            Fault::ForceSpike { on_approach, magnitude_n } => write!(f, "spike@{on_approach}:{magnitude_n}"),
            Fault::JointMissing { on_approach, joint } => write!(f, "nojoint@{on_approach}:{joint}"),
            Fault::WrenchGap { on_approach, duration_s } => write!(f, "dropout@{on_approach}:{}", duration_s * 1000.0),
            Fault::JointGap { on_approach, duration_s } => write!(f, "jointgap@{on_approach}:{}", duration_s * 1000.0),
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
